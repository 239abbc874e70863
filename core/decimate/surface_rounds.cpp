// `--order rounds` for planar and surface meshes: rounds of spatial parts decimated in
// parallel (see parts.hpp for why that is safe and deterministic), each round with half the
// parts and its cuts shifted, down to two parts; then the one-at-a-time queue for the
// vertices the parts' frontiers kept.
#include "decimate/parts.hpp"
#include "decimate/surface_decimator.hpp"
#include "geometry/curve_keys.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace decimo {

struct SurfaceDecimator::PartWork : PartRun {
    long long faces_delta = 0;
    double error_sum = 0, max_error = 0;
};

namespace {

// Below this many parts a round is the sequential tail.
constexpr int kMinParts = 2;

// Calls visit(w) for each neighbour w of a until it returns false; false if it did.
template <class Visit>
bool each_neighbour(const TriMesh& mesh, TriMesh::VertexHandle a, Visit&& visit) {
    const TriMesh::HalfedgeHandle start = mesh.halfedge_handle(a);
    if (!start.is_valid()) return true;
    TriMesh::HalfedgeHandle h = start;
    do {
        if (!visit(mesh.to_vertex_handle(h))) return false;
        h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
    } while (h != start);
    return true;
}

// Whether every vertex within two edges of v is in v's part: neither v nor a neighbour is
// on the part's frontier (has a neighbour in another part). Edges between parts stay as
// they are for the whole round (neither end can go), so the frontier is found once.
bool owns_two_rings(const TriMesh& mesh, TriMesh::VertexHandle v,
                    const std::vector<char>& frontier) {
    return !frontier[v.idx()] &&
           each_neighbour(mesh, v, [&](TriMesh::VertexHandle y) { return !frontier[y.idx()]; });
}

} // namespace

bool SurfaceDecimator::rounds_allowed() const {
    // A criterion that carries points from removal to removal has one state for the whole
    // mesh; so does the undo history. (The quadric criterion's state is per vertex, written
    // only at the loop vertices of a removal: parts never share one.)
    if (opt_.keep_history) return false;
    for (const auto& c : criteria_)
        if (c->name() == "original") return false;
    return true;
}

// The part's vertices one at a time, in passes as the queue order makes them, until a pass
// removes nothing or the part's quota is met. A boundary vertex (its removal appends faces
// to arrays the parts share) and a vertex near another part are left to later rounds and
// the tail.
void SurfaceDecimator::run_part(PartWork& w, const std::vector<char>& frontier, SurfaceRemover& r) {
    const TriMesh& tm = m_.mesh;
    std::vector<int> cur = std::move(w.queue), waiting, next;
    while (!cur.empty() && w.removed < w.quota) {
        long long removed_in_pass = 0;
        for (int v : cur) {
            if (w.removed >= w.quota) break;
            const TriMesh::VertexHandle h(v);
            if (!candidate(v) || tm.is_boundary(h) || !owns_two_rings(tm, h, frontier)) continue;
            ++w.attempts;
            Criterion* crit = criterion_for(v);
            const Reason reason = r.plan(m_, h, removal_, crit, nullptr);
            w.local_simplices += static_cast<long long>(r.local_triangle_count());
            w.loop_vertices += static_cast<long long>(r.star().loop.size());
            if (reason != Reason::None) {
                ++w.rejected[static_cast<int>(reason)];
                if (!waiting_flag_[v]) waiting_flag_[v] = 1, waiting.push_back(v);
                dirty_[v] = 0;
                continue;
            }
            r.apply(m_, crit);
            const Star& s = r.star();
            w.faces_delta += static_cast<long long>(r.fresh_faces().size()) - s.face_count();
            ++w.removed;
            ++removed_in_pass;
            ++w.paths[static_cast<int>(r.path())];
            if (measures_error_ && diagonal_ > 0) {
                const double e = r.cost() / diagonal_;
                w.max_error = std::max(w.max_error, e);
                w.error_sum += e;
            }
            if (s.feature)
                features_.add(s.loop[s.feature_ends[0]].idx(), s.loop[s.feature_ends[1]].idx());
            for (auto x : s.loop)
                dirty_[x.idx()] = 1;
        }
        if (removed_in_pass == 0) break;
        // As the queue order does: the next pass tries the rejected vertices whose
        // neighbourhood changed since.
        next.clear();
        size_t kept = 0;
        for (int x : waiting) {
            if (!candidate(x)) {
                waiting_flag_[x] = 0;
            } else if (dirty_[x]) {
                waiting_flag_[x] = 0;
                next.push_back(x);
            } else {
                waiting[kept++] = x;
            }
        }
        waiting.resize(kept);
        for (int x : next)
            dirty_[x] = 0;
        cur.swap(next);
    }
}

void SurfaceDecimator::run_rounds() {
    stats_.threads = opt_.threads > 0 ? opt_.threads : tbb::info::default_concurrency();
    with_threads(stats_.threads, [&] { run_rounds_in_arena(); });
}

void SurfaceDecimator::run_rounds_in_arena() {
    const TriMesh& tm = m_.mesh;
    const int n = static_cast<int>(tm.n_vertices());
    // The run's order: what is queued, then what waits for a change.
    std::vector<int> order(current_.begin(), current_.end());
    order.insert(order.end(), waiting_.begin(), waiting_.end());
    current_.clear();
    waiting_.clear(); // their flags stay: they wait for a change in the rounds too
    const int parts = part_count(static_cast<long long>(order.size()));

    if (parts > 1) {
        // Attribute arrays sized once here, so the parts' removals only write into them.
        for (FaceAttribute& a : m_.face_attributes)
            a.values.resize(tm.n_faces(), 0.0);
        for (CornerAttribute& a : m_.corner_attributes)
            a.halfedge_entry.resize(tm.n_halfedges(), -1);
        // Keys of the current positions' curve: compact patches of the mesh.
        std::vector<uint32_t> key;
        auto point = [&](size_t v) { return tm.point(TriMesh::VertexHandle(static_cast<int>(v))); };
        const bool planar = m_.kind == MeshKind::Planar;
        if (planar)
            hilbert_keys(static_cast<size_t>(n), point, key);
        else
            morton_keys(static_cast<size_t>(n), point, key);
        const int shift = planar ? 16 : 14; // 32- and 30-bit keys
        std::vector<uint16_t> part;
        std::vector<char> frontier(n);
        std::vector<PartWork> work;
        tbb::enumerable_thread_specific<SurfaceRemover> removers;
        // Each round's parts are fewer (larger) and cut elsewhere: the vertices a frontier
        // kept have long edges across the emptied part beside them, and a larger part can
        // hold their rings.
        int count = parts;
        for (int round = 0; alive_ > target_; ++round) {
            // What is left of the run's order: only candidates are cut and queued.
            keep_in_parallel(order, [&](int v) { return candidate(v); });
            cut_parts(key, shift, order, count, round % 2 == 1, part);
            tbb::parallel_for(0, n, [&](int v) {
                const uint16_t p = part[v];
                frontier[v] =
                    !each_neighbour(tm, TriMesh::VertexHandle(v),
                                    [&](TriMesh::VertexHandle y) { return part[y.idx()] == p; });
            });
            work.assign(count, PartWork{});
            // With a target, each part takes its share of the removals still wanted.
            queue_parts(order, part, waiting_flag_, dirty_, alive_ - target_, work);
            tbb::parallel_for(
                0, count, [&](int p) { run_part(work[p], frontier, removers.local()); },
                tbb::simple_partitioner());
            // The parts' counts in part order, so the sums (the error's too) are the same
            // for any number of threads.
            for (const PartWork& w : work) {
                alive_ -= w.removed;
                w.add_to(stats_);
                faces_alive_ += w.faces_delta;
                stats_.max_error = std::max(stats_.max_error, w.max_error);
                error_sum_ += w.error_sum;
            }
            ++stats_.passes;
            if (count == kMinParts) break;
            count = std::max(kMinParts, count / 2);
        }
    }
    // The tail: the queue order's passes over what is left, the refused vertices waiting for
    // a change.
    keep_in_parallel(order, [&](int v) { return candidate(v); });
    for (int v : order) {
        if (waiting_flag_[v] && !dirty_[v])
            waiting_.push_back(v);
        else
            waiting_flag_[v] = 0, dirty_[v] = 0, current_.push_back(v);
    }
    removed_in_pass_ = 0;
}

} // namespace decimo
