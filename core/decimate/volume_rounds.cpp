// `--order rounds` for tetrahedral meshes: rounds of spatial parts decimated in parallel
// (see parts.hpp for why that is safe and deterministic), each with half the parts and
// its cuts shifted, down to two parts, and two-part rounds split along the other axes
// while they still take a good share; then the one-at-a-time passes, fallbacks included,
// for what the parts' frontiers kept.
#include "decimate/parts.hpp"
#include "decimate/volume_decimator.hpp"
#include "geometry/curve_keys.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace decimo {

struct VolumeDecimator::PartWork : PartRun {
    std::vector<int> freed; // star slots the fills did not use, for the free list
};

// What one thread reuses from part to part.
struct VolumeDecimator::PartScratch {
    VolumeRemover remover;
    TetStar star;
    std::vector<uint32_t> marks;
    uint32_t stamp = 0;
};

namespace {

// Below this many parts a round is the sequential tail.
constexpr int kMinParts = 2;
// Rounds at kMinParts parts, at most.
constexpr int kLastRounds = 4;

// frontier[v]: v shares a tet with a vertex of another part.
void mark_frontier(const TetMesh& m, const std::vector<uint16_t>& part,
                   std::vector<char>& frontier) {
    std::fill(frontier.begin(), frontier.end(), 0);
    tbb::parallel_for(size_t(0), m.tets.size(), [&](size_t t) {
        if (!m.alive[t]) return;
        const auto& v = m.tets[t];
        const uint16_t p = part[v[0]];
        if (part[v[1]] == p && part[v[2]] == p && part[v[3]] == p) return;
        for (int x : v) // several tets may mark one vertex: the same value, stored atomically
            std::atomic_ref<char>(frontier[x]).store(1, std::memory_order_relaxed);
    });
}

} // namespace

bool VolumeDecimator::rounds_allowed() const {
    // The scalar bound carries the removed points in one state for the whole mesh; so
    // does the undo history.
    return !scalar_ && !opt_.keep_history;
}

// Every vertex within two edges of v is in v's part: neither v nor a link vertex is on the
// frontier. Edges between parts stay for the whole round (neither end can go), so the
// frontier is found once per round.
bool VolumeDecimator::owns_two_rings(int v, const std::vector<char>& frontier,
                                     PartScratch& s) const {
    if (frontier[v] || !gather_tet_star(m_, v, s.star, s.marks, s.stamp)) return false;
    for (int w : s.star.link)
        if (frontier[w]) return false;
    return true;
}

// The part's vertices one at a time, in passes of the thesis's path as step() makes them,
// until a pass removes nothing or the part's quota is met. The fallbacks are left to the
// tail: in a part they ran on vertices whose links the emptied part around them had made
// huge (collapses and flips cost milliseconds there), where later rounds' thesis passes
// take most of them anyway; on a 49k-vertex Gmsh mesh that made the rounds 3x slower than
// the queue. A vertex near another part, and a fill with more tets than its star (it would
// need slots the parts share), are left to later rounds and the tail too.
void VolumeDecimator::run_part(PartWork& w, const std::vector<char>& frontier, PartScratch& s) {
    std::vector<int> cur = std::move(w.queue), waiting;
    while (!cur.empty() && w.removed < w.quota) {
        long long removed_in_pass = 0;
        for (int v : cur) {
            if (w.removed >= w.quota) break;
            if (!candidate(v) || !owns_two_rings(v, frontier, s)) continue;
            ++w.attempts;
            VolumeRemovalOptions o = removal_for(v);
            o.fallback = false;
            o.allow_element_increase = opt_.allow_element_increase;
            const Reason r = s.remover.plan(m_, v, o, nullptr);
            w.plans.add(s.remover.local_tet_count(), s.remover.star().link.size());
            if (r != Reason::None) {
                ++w.rejected[static_cast<int>(r)];
                if (!waiting_flag_[v]) waiting_flag_[v] = 1, waiting.push_back(v);
                dirty_[v] = 0;
                continue;
            }
            if (s.remover.new_tet_count() > static_cast<int>(s.remover.star().tets.size()))
                continue;
            ++w.paths[static_cast<int>(s.remover.path())];
            for (int x : s.remover.star().link)
                dirty_[x] = 1, fallback_failed_[x] = 0;
            s.remover.apply_in_place(m_, w.freed);
            ++w.removed;
            ++removed_in_pass;
        }
        if (removed_in_pass == 0) return;
        // The next pass retries the waiting vertices whose star changed.
        cur.clear();
        size_t kept = 0;
        for (int x : waiting) {
            if (!candidate(x))
                waiting_flag_[x] = 0;
            else if (dirty_[x])
                waiting_flag_[x] = 0, dirty_[x] = 0, cur.push_back(x);
            else
                waiting[kept++] = x;
        }
        waiting.resize(kept);
    }
}

void VolumeDecimator::run_parallel(long long stop_at, const std::function<bool()>& between_rounds) {
    stats_.threads = opt_.threads > 0 ? opt_.threads : tbb::info::default_concurrency();
    const auto t0 = std::chrono::steady_clock::now();
    with_threads(stats_.threads, [&] { run_rounds_in_arena(stop_at, between_rounds); });
    rounds_pending_ = false;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_.add_parallel_block_rates(seconds);
    seconds_ += seconds;
    block_start_ = seconds_;
}

void VolumeDecimator::run_rounds_in_arena(long long stop_at,
                                          const std::function<bool()>& between_rounds) {
    const int n = static_cast<int>(m_.points.size());
    std::vector<int> order(current_.begin(), current_.end());
    order.insert(order.end(), waiting_.begin(), waiting_.end());
    current_.clear();
    waiting_.clear();
    keep_in_parallel(order, [&](int v) { return candidate(v); });
    const int parts = part_count(static_cast<long long>(order.size()));
    if (parts > 1) {
        // Morton keys of the points with their axes turned 0, 1 or 2 times (30 bits: 2^16
        // buckets of key >> 14); the turned ones are made when a round first needs them.
        std::array<std::vector<uint32_t>, 3> keys;
        auto keys_turned = [&](int turn) -> const std::vector<uint32_t>& {
            if (keys[turn].empty())
                morton_keys(
                    m_.points.size(),
                    [&](size_t i) {
                        const Vec3d& p = m_.points[i];
                        return turn == 0   ? std::array{p.x, p.y, p.z}
                               : turn == 1 ? std::array{p.y, p.z, p.x}
                                           : std::array{p.z, p.x, p.y};
                    },
                    keys[turn]);
            return keys[turn];
        };
        std::vector<uint16_t> part;
        std::vector<char> frontier(n);
        std::vector<PartWork> work;
        tbb::enumerable_thread_specific<PartScratch> scratch;
        // Cut by the first round's candidates in every round: cut by what is left, the
        // two-part rounds put their shifted cuts right into the slabs the last cuts left.
        const std::vector<int> first_candidates = order;
        int count = parts;
        for (int round = 0, last_rounds = 0; alive_ > stop_at; ++round) {
            keep_in_parallel(order, [&](int v) { return candidate(v); });
            const long long queued = static_cast<long long>(order.size()), removed = stats_.removed;
            // After the first two-part round its cut, a plane of the curve's first split, is
            // what the parts left; shifting a Morton curve's cuts keeps that plane among the
            // parts' boundaries, so the next rounds split along the other axes instead.
            const int turn = count == kMinParts ? last_rounds % 3 : 0;
            cut_parts(keys_turned(turn), 14, first_candidates, count, !turn && round % 2 == 1,
                      part);
            mark_frontier(m_, part, frontier);
            work.assign(count, PartWork{});
            queue_parts(order, part, waiting_flag_, dirty_, alive_ - stop_at, work);
            tbb::parallel_for(
                0, count, [&](int p) { run_part(work[p], frontier, scratch.local()); },
                tbb::simple_partitioner());
            // Counts and freed slots in part order: the same for any number of threads.
            for (PartWork& w : work) {
                alive_ -= w.removed;
                w.add_to(stats_);
                m_.free_slots.insert(m_.free_slots.end(), w.freed.begin(), w.freed.end());
            }
            ++stats_.passes;
            // At two parts the rounds go on with the cuts turned, at least once and then
            // while a round still takes a good share: each takes most of the last one's
            // frontier, whose stars only grow in the sequential tail (on a 100k cube the
            // tail was 14% of the removals and 28% of the time; on a 20k cube, whose first
            // two-part round took 232 of 9196 after four parts, 44%).
            if (between_rounds && !between_rounds()) break;
            if (count == kMinParts &&
                (++last_rounds > kLastRounds ||
                 (last_rounds > 1 && (stats_.removed - removed) * 8 < queued)))
                break;
            count = std::max(kMinParts, count / 2);
        }
        if (stats_.parallel_removed) stats_.quality_final.reset();
    }
    // The tail: step()'s passes over what is left, the refused vertices waiting for a change.
    keep_in_parallel(order, [&](int v) { return candidate(v); });
    // Smallest stars first: what the parts' frontiers kept has stars that grew as the parts
    // around them emptied, and removing the small ones first keeps the others from growing
    // further (on a 100k ball and a 49k Gmsh mesh the tail ran 10-20% faster).
    std::vector<int> incident(m_.points.size(), 0);
    for (size_t t = 0; t < m_.tets.size(); ++t)
        if (m_.alive[t])
            for (int x : m_.tets[t])
                ++incident[x];
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return incident[a] < incident[b]; });
    for (int v : order) {
        if (waiting_flag_[v] && !dirty_[v])
            waiting_.push_back(v);
        else
            waiting_flag_[v] = 0, dirty_[v] = 0, current_.push_back(v);
    }
    removed_in_pass_ = 0;
    fallback_pass_ = false;
    removal_.fallback = false;
    removal_.allow_element_increase = opt_.allow_element_increase;
}

} // namespace decimo
