// The star of a triangle-mesh vertex: its loop of neighbours in counter-clockwise order,
// the area-weighted average plane of its triangles (eq. 5.1) and the projection of the
// loop into that plane. Gathered once per candidate; criteria and removal both read it.
#pragma once

#include "geometry/predicates.hpp"
#include "mesh/tri_mesh.hpp"

#include <vector>

namespace decimo {

struct Star {
    TriMesh::VertexHandle v;
    bool boundary = false; // a boundary vertex: the loop is open, closed by a new chord
    std::vector<TriMesh::VertexHandle> loop;
    std::vector<TriMesh::FaceHandle> faces;
    // loop[i] -> loop[i+1], the halfedge of face i on the loop: its opposite is the face
    // across, which the checks read for every fill.
    std::vector<TriMesh::HalfedgeHandle> loop_halfedges;
    Vec3 normal{0, 0, 0};      // unit normal of the average plane
    Vec3 centroid{0, 0, 0};    // area-weighted centroid of the star's triangles
    double area = 0;           // total area of the star's triangles
    double plane_distance = 0; // eq. 5.2: |n . (v - x)|
    // Projection frame (eq. 5.9-5.13): origin at the centroid, x/y in the plane.
    Vec3 axis_x{1, 0, 0}, axis_y{0, 1, 0};
    std::vector<Vec2> loop2d;
    Vec2 v2d;
    // Set by the remover for a vertex on a feature line (two feature edges): the loop
    // indices of the two feature neighbours, and v's distance to the segment between them.
    bool feature = false;
    int feature_ends[2] = {-1, -1};
    double feature_distance = 0;

    // Triangles (v, loop[i], loop[i+1]) of the star: d round an interior vertex, d - 1 for
    // a boundary vertex, whose loop is open.
    int face_count() const {
        const int d = static_cast<int>(loop.size());
        return boundary ? d - 1 : d;
    }
};

// The loop index after i: (i + 1) % d without the division, which the per-removal loops
// would otherwise pay several times per triangle.
inline int next_in_loop(int i, int d) {
    return i + 1 == d ? 0 : i + 1;
}

enum class StarStatus { Ok, NonManifold, Degenerate };

// Fills star for v. Planar meshes project exactly (x, +-y) so that Delaunay predicates see
// the input coordinates; surfaces use the average plane.
StarStatus gather_star(const SurfaceMesh& m, TriMesh::VertexHandle v, Star& star);

// Inline: it runs for every loop vertex of every plan.
inline Vec2 project(const Star& s, const Vec3& p, MeshKind kind, int planar_orientation) {
    if (kind == MeshKind::Planar) return {p[0], planar_orientation * p[1]};
    const Vec3 d = p - s.centroid;
    return {OpenMesh::dot(d, s.axis_x), OpenMesh::dot(d, s.axis_y)};
}

} // namespace decimo
