#include "decimate/part_ownership.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>

namespace decimo {

void find_frontier(const TriMesh& mesh, std::span<const uint16_t> part,
                   std::vector<char>& frontier) {
    frontier.assign(mesh.n_vertices(), 0);
    tbb::parallel_for(
        tbb::blocked_range<int>(0, static_cast<int>(mesh.n_edges())),
        [&](const tbb::blocked_range<int>& r) {
            for (int e = r.begin(); e < r.end(); ++e) {
                const TriMesh::EdgeHandle eh(e);
                if (mesh.status(eh).deleted()) continue;
                const auto h = mesh.halfedge_handle(eh, 0);
                const int a = mesh.from_vertex_handle(h).idx();
                const int b = mesh.to_vertex_handle(h).idx();
                if (part[a] == part[b]) continue;
                std::atomic_ref<char>(frontier[a]).store(1, std::memory_order_relaxed);
                std::atomic_ref<char>(frontier[b]).store(1, std::memory_order_relaxed);
            }
        });
}

void find_owned(const TriMesh& mesh, const std::vector<char>& frontier,
                std::span<const char> interior, std::vector<char>& owned) {
    owned.assign(interior.begin(), interior.end());
    tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(frontier.size())),
                      [&](const tbb::blocked_range<int>& r) {
                          auto hold = [&](int u) {
                              std::atomic_ref<char>(owned[u]).store(0, std::memory_order_relaxed);
                          };
                          for (int v = r.begin(); v < r.end(); ++v) {
                              if (!frontier[v]) continue;
                              hold(v);
                              each_outgoing(mesh, TriMesh::VertexHandle(v),
                                            [&](TriMesh::HalfedgeHandle h) {
                                                hold(mesh.to_vertex_handle(h).idx());
                                                return true;
                                            });
                          }
                      });
}

} // namespace decimo
