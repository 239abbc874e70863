#include "geometry/planar_embedding.hpp"

#include "geometry/predicates.hpp"
#include "geometry/simple_polygon.hpp"

#include <algorithm>
#include <vector>

namespace decimo {

bool is_planar_embedding(const SurfaceMesh& m) {
    if (m.kind != MeshKind::Planar) return false;
    const TriMesh& mesh = m.mesh;
    auto at = [&](TriMesh::VertexHandle v) {
        const Vec3& q = mesh.point(v);
        return Vec2{q[0], m.planar_orientation * q[1]};
    };
    for (auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        auto h = mesh.halfedge_handle(f);
        Vec2 a = at(mesh.from_vertex_handle(h)), b = at(mesh.to_vertex_handle(h));
        Vec2 c = at(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
        if (orient2d(a, b, c) <= 0) return false;
    }
    // Exactly one boundary loop, visiting each of its vertices once.
    TriMesh::HalfedgeHandle start;
    size_t boundary_halfedges = 0;
    for (auto h : mesh.halfedges()) {
        if (mesh.status(mesh.edge_handle(h)).deleted() || !mesh.is_boundary(h)) continue;
        ++boundary_halfedges;
        if (!start.is_valid()) start = h;
    }
    if (!start.is_valid()) return false;
    std::vector<Vec2> loop;
    std::vector<char> seen(mesh.n_vertices(), 0);
    auto h = start;
    do {
        auto v = mesh.to_vertex_handle(h);
        if (seen[v.idx()]) return false; // the boundary touches itself at a vertex
        seen[v.idx()] = 1;
        loop.push_back(at(v));
        h = mesh.next_halfedge_handle(h);
    } while (h != start && loop.size() <= boundary_halfedges);
    if (loop.size() != boundary_halfedges) return false; // more than one loop
    return is_simple_polygon(loop);
}

} // namespace decimo
