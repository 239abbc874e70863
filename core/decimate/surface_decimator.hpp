// The stepping decimator for planar and surface meshes: owns the candidate queue, the
// criteria (global and per region), statistics and undo history. step() processes one
// candidate; run() steps to the end or the target.
#pragma once

#include "decimate/criteria.hpp"
#include "decimate/decimate_options.hpp"
#include "decimate/decimate_stats.hpp"
#include "decimate/step_record.hpp"
#include "decimate/surface_removal.hpp"
#include "decimate/vertex_heap.hpp"
#include "mesh/huge_pages.hpp"

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

namespace decimo {

class SurfaceDecimator {
  public:
    // Throws std::invalid_argument on inconsistent options (unknown criterion...).
    SurfaceDecimator(SurfaceMesh& mesh, const DecimateOptions& options);

    // Processes one candidate: Removed, Rejected, or Finished when nothing is left or the
    // target is reached. record may be null (batch runs).
    Outcome step(StepRecord* record = nullptr);

    // Plans the removal of v and fills record without changing anything (GUI preview).
    Reason preview(int v, StepRecord& record);
    // Removes v now if it can go (the GUI's "commit" after a preview); undoable.
    Reason remove(int v, StepRecord* record = nullptr);

    // Steps until finished; progress(removed, target_removals) is called now and then.
    void run(const std::function<void(long long, long long)>& progress = {});
    // Steps for about `seconds` (the clock is read every 32 steps), or until at most
    // `stop_at_vertices` remain or nothing is left: one timing for the batch instead of
    // one per step. True when decimation is over. For the viewer's run thread.
    // A run in parallel rounds (--order rounds, or priority with threads) makes all its
    // rounds in the first call, however long they take: a round cannot stop half way.
    // between_rounds, if given, is called after each round; false stops the rounds, and
    // later calls go on one vertex at a time.
    bool run_for(double seconds, long long stop_at_vertices,
                 const std::function<bool()>& between_rounds = {});
    // Whether the next run() or run_for() starts with parallel rounds.
    bool rounds_pending() const { return rounds_pending_ || heap_pending_; }

    // With options.report_changes: face indices changed since the last call (removed,
    // reused or added), so a viewer can update only those; `structural` is set when faces
    // were appended or re-created (undo, boundary removals, parallel rounds) and a full
    // refresh is simpler. `out` is swapped in, so the two buffers keep their capacity
    // between calls.
    void take_changed_faces(std::vector<int>& out, bool& structural);

    bool undo(); // the last removal; false if none
    bool redo();
    size_t history_size() const { return history_entries_; }
    size_t redo_size() const { return redo_.size(); }

    bool finished() const { return finished_; }
    long long vertex_count() const { return alive_; }
    long long target_vertices() const { return target_; }
    const DecimateStats& stats();
    const SurfaceMesh& mesh() const { return m_; }

  private:
    Criterion* criterion_for(int v);
    bool candidate(int v) const;
    bool next_candidate(int& v);
    void requeue_neighbours();
    void push_priority(int v);
    // Prices v with the evaluator, as a new version of v; whether it can go now. least: as
    // price()'s.
    bool reprice(int v, bool least = false);
    Reason remove_now(int v, StepRecord* record);
    void note_changed_faces();
    // --order rounds (surface_rounds.cpp): parallel parts, then the queue for the rest.
    struct PartWork;
    bool rounds_allowed() const;
    // The first criterion that carries removed points for the whole mesh now, or "".
    std::string carrying_criterion() const;
    // The rounds stop at `stop_at` vertices, or when between_rounds returns false.
    void run_parallel(long long stop_at, const std::function<bool()>& between_rounds);
    void run_rounds(long long stop_at, const std::function<bool()>& between_rounds);
    void run_rounds_in_arena(long long stop_at, const std::function<bool()>& between_rounds);
    bool rounds_pending_ = false; // --order rounds, until run() or run_for() makes them
    void run_part(PartWork& w, const std::vector<char>& frontier, SurfaceRemover& r);
    void note_part_removal(PartWork& w, const SurfaceRemover& r);
    void size_attributes_for_parts();
    void merge_parts(const std::vector<PartWork>& work);

    SurfaceMesh& m_;
    DecimateOptions opt_;
    RemovalOptions removal_;
    std::vector<std::unique_ptr<Criterion>> criteria_; // [0] global, then one per region
    std::vector<int16_t> region_of_;                   // -1: global; -2: frozen
    // Held by pointer: the two trade places when a pricing plan becomes the removal's,
    // which member-wise was a tenth of a small mesh's run.
    std::unique_ptr<SurfaceRemover> remover_ = std::make_unique<SurfaceRemover>();
    DecimateStats stats_;
    long long alive_ = 0, target_ = 0;
    bool finished_ = false;
    uint64_t step_count_ = 0;

    // Queue and shuffle orders: passes over a deque; rejected vertices wait for a change.
    std::deque<int> current_;
    std::vector<int> waiting_;
    std::vector<char> dirty_, waiting_flag_;
    long long removed_in_pass_ = 0;
    // Priority order: a min-heap keyed by criterion value, one entry per vertex, versioned
    // per vertex (vertex_heap.hpp). 16 bytes, the flags packed beside the vertex: the heaps
    // move hundreds of thousands.
    static constexpr size_t kMaxPriorityVertices = size_t(1) << 29;
    struct Entry {
        double value;
        int v : 30; // vertex ids below kMaxPriorityVertices
        // Not v's price on the star as it is (the price before a neighbour changed the
        // star, or a lower bound): price again when popped.
        bool stale : 1;
        // Of a stale entry: the key is the least-cost fill's price (SurfaceRemover::
        // least_cost_bound), priced in full when popped; else a cheaper bound, which gives
        // way to that key first where there is one.
        bool least : 1;
        uint32_t version;
        Entry(double value, int v, uint32_t version, bool stale, bool least = false)
            : value(value), v(v), stale(stale), least(least), version(version) {}
        bool operator>(const Entry& o) const {
            return value > o.value || (value == o.value && v > o.v);
        }
    };
    static_assert(sizeof(Entry) == 16);
    using Heap = VertexHeap<Entry>;
    // Whether e, just priced, would be the next off the heap (its price was its key, the
    // common case): then it is taken at once rather than pushed and popped.
    static bool comes_next(const Heap& heap, const Entry& e) {
        return heap.empty() || heap.top() > e;
    }
    // Per vertex, its entry's index in the heap that holds it: the tail's heap_, or in the
    // greedy rounds its part's (a vertex is in one part), which come and go before heap_.
    std::vector<int32_t> heap_slot_;
    Heap heap_{heap_slot_};
    // Prices v with `pricer` (cost_, corner_); whether v can go now. bounded: the pricer's
    // last call was least_cost_bound() of v, on the mesh as it is (SurfaceRemover::
    // plan_bounded). least: v's least-cost key came up, nothing changed around v since
    // least_key() found it (its cheapest triangle is least_triangle_'s).
    bool price(int v, SurfaceRemover& pricer, bool bounded = false, bool least = false);
    void keep(int v, const SurfaceRemover& pricer);
    bool least_key(int v, SurfaceRemover& pricer, double& least, bool& within);
    // --order priority --threads N (surface_rounds.cpp): greedy rounds in parallel parts,
    // then the heap for the rest; the heap is built there, not in the constructor.
    void run_priority_rounds(long long stop_at, const std::function<bool()>& between_rounds);
    void run_priority_rounds_in_arena(long long stop_at,
                                      const std::function<bool()>& between_rounds);
    // owned: per vertex, whether it may go in this round's part (find_owned).
    void run_priority_part(PartWork& w, const std::vector<char>& owned, SurfaceRemover& r,
                           SurfaceRemover& pricer, const Entry& limit);
    bool heap_pending_ = false;
    // Greedy rounds: what cost_ holds for v. Its price on the mesh as it is (kPriced); a
    // key from the criterion's cheap lower bound, replaced by the least-cost key when it
    // comes up (kBounded); that least-cost key, v's price wherever its least-cost fill
    // passes the checks, priced in full when it comes up (kLeast); or nothing usable
    // (kStale: priced, or bounded, before the round uses it).
    enum Fresh : char { kStale = 0, kPriced = 1, kBounded = 2, kLeast = 3 };
    std::vector<char> fresh_;
    HugeVector<uint32_t> version_;
    HugeVector<double> cost_;   // the last price of each vertex
    std::vector<char> corner_;  // priced as a corner let go (soft corners)
    RemovalOptions unfeatured_; // removal_ without the features
    bool soft_corners_ = false;
    // Measured on CGAL's armadillo and fandisk_large at 85% and 95% (original, to a target):
    // 2 gave the lowest Hausdorff distance of 2, 4 and 8 (0.24-0.51% against 0.35-2.0%),
    // and with no soft corners the features pinned the scan at 2.7%.
    static constexpr double kCornerPenalty = 2;
    void mark_stale(int v);
    void push_stale(int v, double key); // queued under `key`, priced when it comes up
    // The key of a vertex whose price is stale, from the criterion's lower bound: the larger
    // of the bound and the old price; NaN if the criterion has no bound.
    double bound_key(int v);
    // Greedy rounds: v's price is stale; keyed by the bound (kBounded, cost_ the key) where
    // the criterion has one, else kStale. Both take a new version.
    void rekey(int v);
    void key_or_price(int v, SurfaceRemover& pricer);
    // Greedy rounds: v's heap entry as fresh_ and cost_ hold it now (not kStale).
    Entry entry_of(int v) const {
        return {cost_[v], v, version_[v], fresh_[v] != kPriced, fresh_[v] == kLeast};
    }
    // Plans a vertex to price it, leaving remover_'s plan alone.
    std::unique_ptr<SurfaceRemover> evaluator_ = std::make_unique<SurfaceRemover>();
    // The vertex evaluator_ planned last, while that plan still holds (no removal since):
    // when it comes off the heap at once, its plan is applied instead of made again.
    int evaluated_ = -1;
    // The vertex whose least-cost key evaluator_ found last, while nothing came between.
    int bounded_ = -1;
    // Priority order: the fill each vertex's last pricing plan chose, valid while its
    // version is the one it was priced at (a neighbour's removal or undo bumps it), so that
    // a vertex that comes off the heap later is applied without planning it again.
    HugeVector<SurfaceRemover::KeptChoice> kept_;
    HugeVector<uint32_t> kept_version_;
    // Priority order: the cheapest triangle of each vertex's last least-cost key (its loop
    // indices, four bits each), for the full pricing when that key comes up, which then
    // skips the triangle's search (on the 5k-vertex shark to 5%, 3% of a run). kNoTriangle
    // where the key was a feature line's segment.
    HugeVector<uint16_t> least_triangle_;
    static constexpr uint16_t kNoTriangle = 0xffff;
    uint32_t popped_version_ = 0; // of the entry next_candidate() took last
    void note_error();
    void note_feature_line();
    bool relax_features();
    FeatureEdges features_;
    double diagonal_ = 0, error_sum_ = 0;
    bool measures_error_ = false;
    long long measured_ = 0; // removals whose error was measured (mean_error's count)
    // The guided criterion to a target without a tolerance: its quadrics alone until
    // measure_at_ vertices are left, then its distances (start_measuring()).
    bool two_phase_ = false;
    long long measure_at_ = -1;
    void start_measuring();

    // Undo history as one flat sequence of ints, so recording costs a few appends and no
    // allocation per removal: each removal appends its loop, then {vertex, d, boundary},
    // which undo reads first, from the back (see RemovalUndo for why the loop is enough).
    // A deque, because its small blocks reuse freed heap memory, where a growing vector
    // faults in fresh pages (on this project's VMs a long run took 40% longer). Redo
    // needs only the vertex.
    void record_history(); // the removal remover_ just applied
    std::deque<int> history_;
    size_t history_entries_ = 0;
    std::vector<int> redo_;
    long long faces_alive_ = 0;
    void count_faces_changed();
    std::vector<int> changed_faces_;
    bool structural_change_ = false;
    std::chrono::steady_clock::time_point batch_start_; // of the current run or run_for
    double busy_seconds_ = 0, block_busy_start_ = 0;
    bool in_run_ = false;
};

} // namespace decimo
