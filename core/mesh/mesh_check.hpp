// Validity checks of a decimated triangle mesh, shared by `decimo check` and the tests.
#pragma once

#include "mesh/tri_mesh.hpp"

#include <string>
#include <vector>

namespace decimo {

struct CheckReport {
    bool valid = true;
    std::vector<std::string> problems; // one line each
    long long non_delaunay_edges = 0;
    double area = 0; // planar: signed area (in the mesh's orientation)
    long long boundary_edges = 0;
    int genus = 0, boundary_loops = 0, components = 0;
    void fail(std::string p) {
        valid = false;
        if (problems.size() < 20) problems.push_back(std::move(p));
    }
};

// Topology (manifold, oriented), planar orientation, no duplicate faces.
CheckReport check_surface(const SurfaceMesh& m);

// Every interior edge locally Delaunay under the exact perturbed incircle (planar meshes).
long long count_non_delaunay_edges(const SurfaceMesh& m);

// The boundary edges as sorted coordinate pairs, for comparing two meshes by position.
std::vector<std::array<double, 6>> boundary_edge_set(const SurfaceMesh& m);

// A decimated mesh against the input it came from (both as loaded, side faces included),
// by vertex position: the same boundary edges, non-manifold edges and components, and
// every input face whose three vertices survive still there. One line per problem.
std::vector<std::string> compare_with_reference(const SurfaceMesh& reference,
                                                const SurfaceMesh& result);

// Counts connected components (through shared vertices), boundary loops and the genus
// (Euler characteristic), with each pinch vertex split into its fans.
void topology_summary(const SurfaceMesh& m, int& components, int& boundary_loops, int& genus);

} // namespace decimo
