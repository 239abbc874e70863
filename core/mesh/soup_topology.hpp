// Topology of a triangle soup (vertex ids, no halfedges), for what OpenMesh cannot hold or
// hides: non-manifold edges (three or more faces), pinch vertices (two fans meeting at one
// vertex), duplicate faces, winding that disagrees across an edge. The loader uses it to
// keep such input intact, `info` to report it, `check --reference` to compare against it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace decimo {

using Triangle = std::array<int, 3>;

struct SoupTopology {
    long long boundary_edges = 0;     // edges of one face
    long long non_manifold_edges = 0; // edges of three or more faces
    long long pinch_vertices = 0;     // vertices whose faces form two or more edge-connected fans
    long long non_manifold_vertices = 0; // pinch vertices and vertices on non-manifold edges
    long long duplicate_faces = 0;       // faces on the same three vertices as an earlier one
    long long components = 0;            // edge-connected components of faces
    std::vector<char> vertex_defect;     // per vertex: pinch or on a non-manifold edge
};

struct Reorientation {
    long long flipped = 0;                 // faces turned to agree with their neighbours
    long long unorientable_components = 0; // left as they were: no consistent winding exists
};

// Makes the winding agree across every edge with exactly two faces, component by
// component (components joined through such edges); in each, the winding of the majority
// of faces is kept. A component whose faces cannot all agree (a Moebius strip) is left as
// it was. Then measures the topology of the result.
SoupTopology orient_and_measure(size_t vertex_count, std::vector<Triangle>& faces,
                                Reorientation& turned);

} // namespace decimo
