#include "decimate/feature_edges.hpp"

#include <cmath>

namespace decimo {

void FeatureEdges::find(const TriMesh& mesh, double angle_deg) {
    nb_.clear();
    any_ = false;
    if (!(angle_deg < 180)) return;
    nb_.resize(mesh.n_vertices());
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
        if (l > 0 && OpenMesh::dot(n0, n1) < limit * l) {
            const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
            nb_[a].push_back(b);
            nb_[b].push_back(a);
            any_ = true;
        }
    }
}

} // namespace decimo
