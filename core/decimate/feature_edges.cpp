#include "decimate/feature_edges.hpp"

#include <cmath>

namespace decimo {

void FeatureEdges::find(const TriMesh& mesh, double angle_deg) {
    keys_.clear();
    if (!(angle_deg < 180)) return;
    const double limit = std::cos(angle_deg * M_PI / 180);
    auto normal = [&](TriMesh::HalfedgeHandle h) {
        const Vec3& a = mesh.point(mesh.from_vertex_handle(h));
        const Vec3& b = mesh.point(mesh.to_vertex_handle(h));
        const Vec3& c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
        return OpenMesh::cross(b - a, c - a);
    };
    for (auto e : mesh.edges()) {
        if (mesh.status(e).deleted() || mesh.is_boundary(e)) continue;
        const auto h = mesh.halfedge_handle(e, 0), g = mesh.halfedge_handle(e, 1);
        const Vec3 n0 = normal(h), n1 = normal(g);
        const double l = n0.norm() * n1.norm();
        if (l > 0 && OpenMesh::dot(n0, n1) < limit * l)
            add(mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx());
    }
}

} // namespace decimo
