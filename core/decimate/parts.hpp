// Spatial parts for parallel rounds (`--order rounds`, chapter 4's "remove multiple vertices
// per step"). A part may remove a vertex only while every vertex within two edges of it
// belongs to the part. Two removals in different parts are then at least three edges
// apart: their stars and loops share no vertex, neither can create an edge the other
// creates, and neither reads what the other writes (a plan reads the star, the loop and
// the loop vertices' rings). So the parts of a round run at once, each removing its
// vertices one at a time in the run's order, and the result is the same for any number
// of threads: it depends on the parts, which depend on the mesh alone.
#pragma once

#include "decimate/decimate_stats.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace decimo {

// The first round's part count for `vertices` candidates: ranges of `per_part` vertices
// (a part's frontier, where it cannot remove, is then a small share of it), at most 64
// parts, and one part below 2 * kPartVertices candidates.
constexpr long long kPartVertices = 4096;
int part_count(long long vertices, long long per_part = kPartVertices);

// Whether work over this many vertices runs on the calling thread alone, no oneTBB call
// made: a mesh this small is one part, so its rounds would run on one thread anyway, and
// the setup's parallel work saves less than a first call into oneTBB from this thread
// costs (0.4-1 ms on the VMs here; the 5k-vertex shark's whole setup is 2-3 ms).
inline bool runs_alone(long long vertices) {
    return vertices < 2 * kPartVertices;
}

// part[v] for every vertex from its space-filling-curve key (curve_keys.hpp; a range of
// keys is a compact patch): `count` ranges of keys holding about as many of `members`
// (the candidates to balance: the round's, or for tets the first round's, so that shifted
// cuts stay between the earlier ones) each, cut at 2^16 buckets of `key >> shift`. `shifted` moves
// the cuts by half a range, the last half-range joining the first, so a round's parts
// are centred on the previous round's cuts and can remove what those frontiers kept.
void cut_parts(std::span<const uint32_t> key, int shift, std::span<const int> members, int count,
               bool shifted, std::vector<uint16_t>& part);

// What one part of a round is given and what it did; a decimator's own part record adds its
// mesh kind's extras to it.
struct PartRun {
    std::vector<int> queue; // the part's candidates, in the run's order
    long long quota = 0;    // removals this part may make: its share of the target
    long long removed = 0, attempts = 0;
    PlanSizes plans;
    std::array<long long, kReasonCount> rejected{};
    std::array<long long, kPathCount> paths{};
    // The counts into the run's statistics (parts remove interior vertices only).
    void add_to(DecimateStats& s) const;
};

// Queues each vertex of `order` in its part, except those refused since their star last
// changed (waiting and not dirty: they wait, as in the one-at-a-time passes), clearing the
// flags of the queued; then gives each part its share of `goal` removals, by queue length.
template <class Run>
void queue_parts(const std::vector<int>& order, const std::vector<uint16_t>& part,
                 std::vector<char>& waiting, std::vector<char>& dirty, long long goal,
                 std::vector<Run>& work) {
    long long queued = 0;
    for (int v : order) {
        if (waiting[v] && !dirty[v]) continue;
        waiting[v] = 0, dirty[v] = 0;
        work[part[v]].queue.push_back(v), ++queued;
    }
    for (Run& w : work)
        w.quota = queued == 0 ? 0
                              : static_cast<long long>(static_cast<double>(goal) *
                                                       static_cast<double>(w.queue.size()) /
                                                       static_cast<double>(queued));
}

// Runs f on `threads` threads (0: all cores). More than the cores is allowed, so tests can
// show a result does not depend on the count.
template <class F> auto with_threads(int threads, F&& f) {
    if (threads <= 0) threads = tbb::info::default_concurrency();
    std::optional<tbb::global_control> more;
    if (threads > tbb::info::default_concurrency())
        more.emplace(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    return arena.execute(f);
}

// f(range) over `all`: split over oneTBB's threads, or whole on this thread for work that
// runs alone.
template <class Index, class F>
void for_ranges(bool alone, const tbb::blocked_range<Index>& all, F&& f) {
    if (alone)
        f(all);
    else
        tbb::parallel_for(all, f);
}

// Keeps the elements of `ids` that pass `keep`, in order. `keep` runs in parallel (but for
// short lists, runs_alone), so it must only read.
template <class Keep> void keep_in_parallel(std::vector<int>& ids, Keep&& keep) {
    std::vector<char> pass(ids.size());
    for_ranges(runs_alone(static_cast<long long>(ids.size())),
               tbb::blocked_range<size_t>(0, ids.size()), [&](const auto& r) {
                   for (size_t i = r.begin(); i < r.end(); ++i)
                       pass[i] = keep(ids[i]) ? 1 : 0;
               });
    size_t kept = 0;
    for (size_t i = 0; i < ids.size(); ++i)
        if (pass[i]) ids[kept++] = ids[i];
    ids.resize(kept);
}

} // namespace decimo
