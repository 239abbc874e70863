#include "decimate/feature_edges.hpp"

#include "decimate/parts.hpp"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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
    // The test in parallel (it was 4 ms of the armadillo's 19 ms setup), the lists filled
    // in edge order after it, so they hold the same order for any thread count.
    const int edges = static_cast<int>(mesh.n_edges());
    std::vector<char> sharp(edges, 0);
    for_ranges(runs_alone(static_cast<long long>(mesh.n_vertices())),
               tbb::blocked_range<int>(0, edges), [&](const tbb::blocked_range<int>& r) {
                   for (int i = r.begin(); i < r.end(); ++i) {
                       const TriMesh::EdgeHandle e(i);
                       if (mesh.status(e).deleted() || mesh.is_boundary(e)) continue;
                       const Vec3 n0 = normal(mesh.halfedge_handle(e, 0));
                       const Vec3 n1 = normal(mesh.halfedge_handle(e, 1));
                       const double l = n0.norm() * n1.norm();
                       sharp[i] = l > 0 && OpenMesh::dot(n0, n1) < limit * l;
                   }
               });
    for (int i = 0; i < edges; ++i) {
        if (!sharp[i]) continue;
        const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(i), 0);
        const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
        nb_[a].push_back(b);
        nb_[b].push_back(a);
        any_ = true;
    }
}

} // namespace decimo
