// Parallel rounds for planar and surface meshes: rounds of spatial parts decimated in
// parallel (see parts.hpp for why that is safe and deterministic), each round with fewer
// parts and its cuts shifted, down to two parts (a few such rounds, while they remove
// enough). `--order rounds` runs the queue's passes in each part, each round with half
// the parts, then the one-at-a-time queue for the vertices the parts' frontiers kept;
// `--order priority --threads N` (greedy rounds, below) the greedy order up to a price
// limit per round, with parts of kGreedyPartVertices candidates, then the greedy heap.
#include "decimate/part_ownership.hpp"
#include "decimate/parts.hpp"
#include "decimate/surface_decimator.hpp"
#include "geometry/curve_keys.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

namespace decimo {

struct SurfaceDecimator::PartWork : PartRun {
    long long faces_delta = 0;
    double error_sum = 0, max_error = 0;
    // Greedy rounds: the heap entries of the queue's vertices as priced, made on the part's
    // thread while their data is at hand (the round's limit and the part's heap read them).
    std::vector<Entry> priced;
};

namespace {

// Below this many parts a round is the sequential tail.
constexpr int kMinParts = 2;
// At most this many two-part rounds after the ones with more parts: in --order rounds,
// and in the greedy rounds.
constexpr int kLastQueueRounds = 4;
constexpr int kLastGreedyRounds = 8;
// Greedy rounds cut finer than the queue's: parts of 2048 candidates where a mesh has parts
// at all. Against 4096, to 15% with quadric on 2 threads (best of 7): fandisk_large 0.171 s
// against 0.197 s (7 parts, not 3), refined_elephant 0.469 against 0.498, armadillo 0.339
// against 0.344, with Hausdorff 0.97-1.01x at 85% and 95%. (On mech-holes-shark, 5246
// vertices, two parts of 2048 took its 95% run from 14.4% to 16.9%: it stays one part.)
constexpr long long kGreedyPartVertices = 2048;
// The last tenth of a greedy run's removals, which set its error, are the sequential
// tail's: in the exact greedy order. Left to the rounds (2% in the tail), `plane` on
// fandisk_large to 5 / 10 / 15% had 2.2 / 1.7 / 1.4x the mean error of one vertex at a
// time; with this tail 1.08 / 1.09 / 0.97x (1.27 / 1.23 / 0.96x with the halving rounds).
constexpr long long kGreedyTailShare = 10;

// A remover for the greedy rounds' prices (see SurfaceRemover::set_pricing_only).
SurfaceRemover pricing_remover() {
    SurfaceRemover r;
    r.set_pricing_only(true);
    return r;
}

// The space-filling-curve keys of the positions at the first round, and per round the
// parts, their frontiers and, for the greedy rounds, which vertices they may remove.
struct Cuts {
    std::vector<uint32_t> key;
    int shift = 0;
    std::vector<uint16_t> part;
    std::vector<char> frontier;
    // Greedy rounds: per round, whether a vertex may go in its part (find_owned). Boundary
    // vertices are left to the tail, as their removal appends faces to arrays the parts
    // share; no vertex becomes a boundary one in the rounds.
    bool with_owned = false;
    std::vector<char> owned, interior;

    Cuts(const SurfaceMesh& m, bool with_owned) : with_owned(with_owned) {
        const TriMesh& tm = m.mesh;
        auto point = [&](size_t v) { return tm.point(TriMesh::VertexHandle(static_cast<int>(v))); };
        const bool planar = m.kind == MeshKind::Planar;
        if (planar)
            hilbert_keys(tm.n_vertices(), point, key);
        else
            morton_keys(tm.n_vertices(), point, key);
        shift = planar ? 16 : 14; // 32- and 30-bit keys
        if (!with_owned) return;
        interior.resize(tm.n_vertices());
        tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(interior.size())),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int v = r.begin(); v < r.end(); ++v)
                                  interior[v] = !tm.is_boundary(TriMesh::VertexHandle(v));
                          });
    }
    void cut(const TriMesh& tm, std::span<const int> members, int count, bool shifted) {
        cut_parts(key, shift, members, count, shifted, part);
        find_frontier(tm, part, frontier);
        if (with_owned) find_owned(tm, frontier, interior, owned);
    }
};

} // namespace

bool SurfaceDecimator::rounds_allowed() const {
    // A criterion that carries points from removal to removal has one state for the whole
    // mesh; so does the undo history. (The quadric criterion's state is per vertex, written
    // only at the loop vertices of a removal: parts never share one.)
    return !opt_.keep_history && carrying_criterion().empty();
}

std::string SurfaceDecimator::carrying_criterion() const {
    for (const auto& c : criteria_)
        if (c->name() == "original" || (c->name() == "guided" && !two_phase_)) return c->name();
    return "";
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
            w.plans.add(r.local_triangle_count(), r.star().loop.size());
            if (reason != Reason::None) {
                ++w.rejected[static_cast<int>(reason)];
                if (!waiting_flag_[v]) waiting_flag_[v] = 1, waiting.push_back(v);
                dirty_[v] = 0;
                continue;
            }
            r.apply(m_, crit);
            note_part_removal(w, r);
            ++removed_in_pass;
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

// What a part's removal (just applied by r) adds to the part's counts and to the mesh's
// per-vertex state, which only the part's own vertices take.
void SurfaceDecimator::note_part_removal(PartWork& w, const SurfaceRemover& r) {
    const Star& s = r.star();
    w.faces_delta += static_cast<long long>(r.fresh_faces().size()) - s.face_count();
    ++w.removed;
    ++w.paths[static_cast<int>(r.path())];
    if (measures_error_ && diagonal_ > 0) {
        const double e = r.cost() / diagonal_;
        w.max_error = std::max(w.max_error, e);
        w.error_sum += e;
    }
    if (s.feature) features_.add(s.loop[s.feature_ends[0]].idx(), s.loop[s.feature_ends[1]].idx());
    for (auto x : s.loop)
        dirty_[x.idx()] = 1;
}

// Attribute arrays sized once before the rounds, so the parts' removals only write into
// them.
void SurfaceDecimator::size_attributes_for_parts() {
    for (FaceAttribute& a : m_.face_attributes)
        a.values.resize(m_.mesh.n_faces(), 0.0);
    for (CornerAttribute& a : m_.corner_attributes)
        a.halfedge_entry.resize(m_.mesh.n_halfedges(), -1);
}

// The parts' counts in part order, so the sums (the error's too) are the same for any
// number of threads.
void SurfaceDecimator::merge_parts(const std::vector<PartWork>& work) {
    for (const PartWork& w : work) {
        alive_ -= w.removed;
        w.add_to(stats_);
        faces_alive_ += w.faces_delta;
        stats_.max_error = std::max(stats_.max_error, w.max_error);
        error_sum_ += w.error_sum;
        if (measures_error_) measured_ += w.removed;
    }
    // The parts' removals changed faces all over the mesh: a full refresh.
    if (opt_.report_changes) structural_change_ = true;
    ++stats_.passes;
}

void SurfaceDecimator::run_rounds(long long stop_at, const std::function<bool()>& between_rounds) {
    stats_.threads = opt_.threads > 0 ? opt_.threads : tbb::info::default_concurrency();
    with_threads(stats_.threads, [&] { run_rounds_in_arena(stop_at, between_rounds); });
}

void SurfaceDecimator::run_rounds_in_arena(long long stop_at,
                                           const std::function<bool()>& between_rounds) {
    const TriMesh& tm = m_.mesh;
    // The run's order: what is queued, then what waits for a change.
    std::vector<int> order(current_.begin(), current_.end());
    order.insert(order.end(), waiting_.begin(), waiting_.end());
    current_.clear();
    waiting_.clear(); // their flags stay: they wait for a change in the rounds too
    const int parts = part_count(static_cast<long long>(order.size()));

    if (parts > 1) {
        size_attributes_for_parts();
        Cuts cuts(m_, false); // keys of the current positions' curve: compact patches of the mesh
        std::vector<PartWork> work;
        tbb::enumerable_thread_specific<SurfaceRemover> removers;
        // Each round's parts are fewer (larger) and cut elsewhere: the vertices a frontier
        // kept have long edges across the emptied part beside them, and a larger part can
        // hold their rings.
        int count = parts, two_part_rounds = 0;
        for (int round = 0; alive_ > stop_at; ++round) {
            // What is left of the run's order: only candidates are cut and queued. (Before
            // any removal the order is the constructor's, all candidates: a 1M-vertex
            // disk's filter took 2% of its run on 2 threads.)
            if (round > 0 || stats_.removed > 0)
                keep_in_parallel(order, [&](int v) { return candidate(v); });
            cuts.cut(tm, order, count, round % 2 == 1);
            work.assign(count, PartWork{});
            // With a target, each part takes its share of the removals still wanted.
            queue_parts(order, cuts.part, waiting_flag_, dirty_, alive_ - stop_at, work);
            tbb::parallel_for(
                0, count, [&](int p) { run_part(work[p], cuts.frontier, removers.local()); },
                tbb::simple_partitioner());
            const long long before = alive_;
            merge_parts(work);
            if (between_rounds && !between_rounds()) break;
            // Two-part rounds, their cuts shifted in turn, go on while one removes a quarter
            // of what is left: the tail's last vertices have large loops, one at a time
            // (a 1M-vertex disk's tail went from 6394 removals to 571: 1.63x -> 1.71x the
            // queue on 2 threads).
            if (count == kMinParts &&
                (++two_part_rounds > kLastQueueRounds || 4 * (before - alive_) < before))
                break;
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

// `--order priority --threads N`: the greedy order in parallel rounds. A round prices every
// candidate that owns its two rings in its part (in parallel; a criterion with a lower
// bound keys stale ones by it instead, as the one-at-a-time order does), takes the key C
// of the k-th cheapest over all parts, k a third of the removals still wanted, and lets
// each part remove its vertices cheapest first, pricing stale and bound-keyed ones as they
// come up, until the cheapest left costs more than C. Removals in different parts do not change
// each other's prices, so a part does what the one-at-a-time greedy order does in it while that
// order's prices stay under C; only the interleaving differs. Each part may make as many
// removals as it had candidates at or under C, so a round never passes the target. The
// parts depend on the mesh alone and the limit on the prices, so the result is the same
// for any number of threads. The sequential greedy order finishes (the tail), from the
// prices the rounds left.
void SurfaceDecimator::run_priority_rounds(long long stop_at,
                                           const std::function<bool()>& between_rounds) {
    stats_.threads = opt_.threads > 0 ? opt_.threads : tbb::info::default_concurrency();
    // A mesh that runs alone is one part: no rounds, the tail at once.
    const bool alone = runs_alone(static_cast<long long>(m_.mesh.n_vertices()));
    if (!alone)
        with_threads(stats_.threads,
                     [&] { run_priority_rounds_in_arena(stop_at, between_rounds); });
    // The tail's heap: the prices and bound keys still fresh, the rest keyed or priced now
    // (in parallel: nothing changes the mesh meanwhile), in vertex order.
    std::vector<int> order(m_.mesh.n_vertices());
    std::iota(order.begin(), order.end(), 0);
    keep_in_parallel(order, [&](int v) { return candidate(v); });
    auto key_range = [&](const tbb::blocked_range<size_t>& range, SurfaceRemover& pricer) {
        for (size_t i = range.begin(); i < range.end(); ++i) {
            const int v = order[i];
            if (fresh_[v] == kStale) key_or_price(v, pricer);
        }
    };
    const tbb::blocked_range<size_t> all(0, order.size());
    if (alone) {
        SurfaceRemover pricer = pricing_remover();
        key_range(all, pricer);
    } else {
        with_threads(stats_.threads, [&] {
            tbb::enumerable_thread_specific<SurfaceRemover> pricers(pricing_remover);
            tbb::parallel_for(all, [&](const auto& range) { key_range(range, pricers.local()); });
        });
    }
    std::vector<Entry> entries;
    for (int v : order)
        if (fresh_[v] != kStale) entries.push_back(entry_of(v));
    heap_.assign(std::move(entries));
    heap_pending_ = false;
}

// A stale vertex keyed by its criterion's lower bound where it has one (priced when it
// comes up), else priced now.
void SurfaceDecimator::key_or_price(int v, SurfaceRemover& pricer) {
    rekey(v);
    if (fresh_[v] == kStale) fresh_[v] = price(v, pricer) ? kPriced : kStale;
}

void SurfaceDecimator::rekey(int v) {
    const double key = bound_key(v);
    ++version_[v];
    fresh_[v] = std::isnan(key) ? kStale : kBounded;
    if (!std::isnan(key)) cost_[v] = key;
}

void SurfaceDecimator::run_priority_rounds_in_arena(long long stop_at,
                                                    const std::function<bool()>& between_rounds) {
    const TriMesh& tm = m_.mesh;
    std::vector<int> order(tm.n_vertices());
    std::iota(order.begin(), order.end(), 0);
    keep_in_parallel(order, [&](int v) { return candidate(v); });
    const int parts = part_count(static_cast<long long>(order.size()), kGreedyPartVertices);
    if (parts <= 1 || alive_ <= stop_at) return;
    size_attributes_for_parts();
    Cuts cuts(m_, true);
    std::vector<PartWork> work;
    tbb::enumerable_thread_specific<SurfaceRemover> removers;
    tbb::enumerable_thread_specific<SurfaceRemover> pricers(pricing_remover);
    std::vector<Entry> priced;
    int count = parts, last_rounds = 0;
    const long long goal = alive_ - stop_at;
    for (int round = 0; alive_ > stop_at; ++round) {
        // What the last round's parts kept of their queues, in part order. A vertex stops
        // being a candidate in the rounds only by its removal: the parts remove interior
        // vertices alone, so no vertex becomes a boundary one or isolated.
        if (round > 0) {
            order.clear();
            for (const PartWork& w : work)
                order.insert(order.end(), w.queue.begin(), w.queue.end());
        }
        cuts.cut(tm, order, count, round % 2 == 1);
        work.assign(count, PartWork{});
        for (int v : order)
            work[cuts.part[v]].queue.push_back(v);
        // Price what each part may remove (its vertices that own their two rings), keeping
        // the prices still fresh from the last round.
        tbb::parallel_for(
            0, count,
            [&](int p) {
                SurfaceRemover& pricer = pricers.local();
                for (int v : work[p].queue) {
                    if (!cuts.owned[v]) continue;
                    if (fresh_[v] == kStale) key_or_price(v, pricer);
                    if (fresh_[v] != kStale) work[p].priced.push_back(entry_of(v));
                }
            },
            tbb::simple_partitioner());
        // The limit: the k-th cheapest of all (ties by vertex, as the heap orders them).
        // Gathered from the parts' entries: reading the prices again here, one vertex after
        // another across the mesh, was most of a round's sequential time after the cut.
        priced.clear();
        for (const PartWork& w : work)
            priced.insert(priced.end(), w.priced.begin(), w.priced.end());
        // A third of what is still wanted: prices move as the mesh coarsens (they rise,
        // and some fall as a loop's fills change), so a limit set now for the whole goal
        // would let the parts take removals the greedy order leaves for later. (The whole
        // goal at once: fandisk_large to 15% with quadric at 0.31% Hausdorff against the
        // queue's 0.14%; a half, a third, a quarter: 0.21%, 0.14%, 0.14%, with a third
        // the fastest of the last two.)
        const long long wanted =
            std::min<long long>((alive_ - stop_at + 2) / 3, static_cast<long long>(priced.size()));
        if (wanted <= 0) break;
        std::nth_element(priced.begin(), priced.begin() + (wanted - 1), priced.end(),
                         [](const Entry& a, const Entry& b) { return b > a; });
        const Entry limit = priced[wanted - 1];
        tbb::parallel_for(
            0, count,
            [&](int p) {
                PartWork& w = work[p];
                run_priority_part(w, cuts.owned, removers.local(), pricers.local(), limit);
                std::erase_if(w.queue,
                              [&](int v) { return tm.status(TriMesh::VertexHandle(v)).deleted(); });
            },
            tbb::simple_partitioner());
        merge_parts(work);
        // Parts of kGreedyPartVertices candidates (at least one fewer each round) down to
        // two parts, then two-part rounds with the cuts moved, while a round still does an
        // eighth of what it was given, until the tail's share is left. Halving the count
        // each round instead left 16% of refined_elephant's removals to 15% to the tail
        // (10% now) and most rounds to two large parts, one thread each however unequal:
        // 2 threads took 0.159 s against 0.133 s now (best of 7; armadillo 0.111 against
        // 0.099), with quadric's Hausdorff distance 1.02x and mean error 1.01x over 18 runs
        // (fandisk_large, refined_elephant, armadillo at 4-6% and 14-16%). Four parts at
        // the least held vertices at the frontiers: fandisk_large to 5% went from 0.45% to
        // 0.75% Hausdorff.
        const long long done =
            std::accumulate(work.begin(), work.end(), 0LL,
                            [](long long s, const PartWork& w) { return s + w.removed; });
        if (between_rounds && !between_rounds()) break;
        if (count == kMinParts && (8 * done < wanted || ++last_rounds > kLastGreedyRounds)) break;
        if (kGreedyTailShare * (alive_ - stop_at) < goal) break;
        const long long by_size = static_cast<long long>(order.size()) / kGreedyPartVertices;
        count = static_cast<int>(
            std::max<long long>(kMinParts, std::min<long long>(by_size, count - 1)));
    }
}

// One part of a greedy round: cheapest first up to `limit`, stale prices renewed when they
// come up. No quota is needed: a vertex is priced again only when it comes up under the
// limit, so every removal is of a vertex that was under it as the round began, and the
// round makes at most `wanted` removals in all.
void SurfaceDecimator::run_priority_part(PartWork& w, const std::vector<char>& owned,
                                         SurfaceRemover& r, SurfaceRemover& pricer,
                                         const Entry& limit) {
    // Only the entries at or under the limit: the part stops at the first one over it, so
    // the others would never come up (in the late rounds most of the part's candidates).
    std::vector<Entry> under;
    for (const Entry& e : w.priced)
        if (!(e > limit)) under.push_back(e);
    Heap heap(heap_slot_);
    heap.assign(std::move(under));
    int priced_last = -1;  // the vertex whose plan the pricer holds, if nothing came between
    int bounded_last = -1; // the vertex whose least-cost key the pricer holds, likewise
    while (!heap.empty()) {
        Entry e = heap.top();
        heap.pop();
        const int v = e.v;
        if (e.version != version_[v] || !candidate(v)) continue;
        if (e > limit) break;
        const TriMesh::VertexHandle h(v);
        if (!owned[v]) continue;
        if (e.stale) {
            ++version_[v];
            priced_last = -1;
            const bool bounded_now = v == bounded_last;
            bounded_last = -1;
            // A cheap bound first makes way for the least-cost fill's price (no fill made or
            // checked), which is v's price nearly always: v is priced in full only when that
            // comes up too, and then mostly removed at once with its pricing plan. Of the
            // vertices priced only to be changed by a neighbour's removal before theirs, most
            // now cost that key alone.
            double least = 0;
            bool within = false;
            if (fresh_[v] == kBounded && least_key(v, pricer, least, within)) {
                fresh_[v] = within ? kLeast : kStale;
                cost_[v] = least;
                if (fresh_[v] == kLeast) {
                    heap.push({least, v, version_[v], true, true});
                    if (pricer.holds_bound()) bounded_last = v;
                }
                continue;
            }
            fresh_[v] = price(v, pricer, bounded_now, e.least) ? kPriced : kStale;
            priced_last = fresh_[v] == kPriced ? v : -1;
            if (fresh_[v] != kPriced) continue;
            const Entry priced(cost_[v], v, version_[v], false);
            if (priced > limit || !comes_next(heap, priced)) {
                heap.push(priced);
                continue;
            }
            e = priced;
        }
        ++w.attempts;
        ++version_[v], fresh_[v] = kStale; // consumed
        Criterion* crit = criterion_for(v);
        const RemovalOptions& opt = corner_[v] ? unfeatured_ : removal_;
        // Priced just now, nothing priced since (the heap's top once its price is known,
        // the common case): the pricing plan is the removal's, as in the one-at-a-time
        // order, criterion state included. Priced earlier on this same star (its version is
        // the price's): the fill that pricing chose, priced again and applied.
        const bool priced_now = v == priced_last && pricer.planned_in_full();
        SurfaceRemover& doer = priced_now ? pricer : r;
        priced_last = bounded_last = -1;
        Reason reason = Reason::None;
        if (!priced_now && !(kept_version_[v] == e.version && r.replan(m_, h, opt, crit, kept_[v])))
            reason = r.plan(m_, h, opt, crit, nullptr);
        w.plans.add(doer.local_triangle_count(), doer.star().loop.size());
        if (reason != Reason::None) {
            ++w.rejected[static_cast<int>(reason)];
            continue;
        }
        doer.apply(m_, crit);
        note_part_removal(w, doer);
        for (auto x : doer.star().loop) {
            const int a = x.idx();
            if (!candidate(a)) continue;
            rekey(a);
            heap.push({cost_[a], a, version_[a], true});
        }
    }
}

} // namespace decimo
