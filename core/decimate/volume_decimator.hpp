// The stepping decimator for tetrahedral meshes: removal of interior vertices in input
// order, passes of the thesis's path that retry a rejected vertex only after its
// neighbourhood changed, fallback passes when those stall, targets, and the statistics of
// Tables 6.1-6.3.
#pragma once

#include "decimate/decimate_options.hpp"
#include "decimate/decimate_stats.hpp"
#include "decimate/step_record.hpp"
#include "decimate/volume_removal.hpp"

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace decimo {

class VolumeDecimator {
  public:
    VolumeDecimator(TetMesh& mesh, const DecimateOptions& options);
    Outcome step(StepRecord* record = nullptr);
    void run(const std::function<void(long long, long long)>& progress = {});
    // Steps for about `seconds` (the clock is read every 32 steps), or until at most
    // `stop_at_vertices` remain or nothing is left; true when decimation is over.
    // --order rounds makes all its rounds in the first call, calling between_rounds (if
    // given) after each; false stops the rounds, and later calls go on one at a time.
    bool run_for(double seconds, long long stop_at_vertices,
                 const std::function<bool()>& between_rounds = {});
    // Whether the next run() or run_for() starts with parallel rounds.
    bool rounds_pending() const { return rounds_pending_; }
    const DecimateStats& stats();
    long long vertex_count() const { return alive_; }
    // With options.keep_history (the GUI): undo the last removal exactly, redo it.
    bool undo();
    bool redo();
    // The record of removing v, without changing the mesh (the GUI's preview).
    Reason preview(int v, StepRecord& record);
    // Removes v now if it can go; an edit, so what was undone can no longer be redone.
    Reason remove(int v, StepRecord* record);

  private:
    // --order rounds (volume_rounds.cpp): parallel parts, then the passes for the rest.
    struct PartWork;
    struct PartScratch;
    bool rounds_allowed() const;
    bool owns_two_rings(int v, const std::vector<char>& frontier, PartScratch& s) const;
    // The rounds stop at `stop_at` vertices, or when between_rounds returns false.
    void run_parallel(long long stop_at, const std::function<bool()>& between_rounds);
    void run_rounds_in_arena(long long stop_at, const std::function<bool()>& between_rounds);
    bool rounds_pending_ = false; // --order rounds, until run() or run_for() makes them
    void run_part(PartWork& w, const std::vector<char>& frontier, PartScratch& s);
    Reason not_a_candidate(int v) const;
    bool candidate(int v) const;
    // The last successful plan, with its bookkeeping; `flips`: the link flips it needed.
    void apply_plan(RemovalPath path, const std::vector<LinkFlip>* flips = nullptr);
    bool remove_by_link_flip(int v, const VolumeRemovalOptions& o);
    VolumeRemovalOptions options_for(const std::string& criteria, double min_dihedral,
                                     double tolerance, double scalar_tolerance);
    const PointField& scalar_field() const;
    double scalar_tolerance(double fraction, double absolute) const;
    std::unique_ptr<VolumeScalarBound> scalar_;        // one for all criteria: the carried points
    std::vector<VolumeRemovalOptions> region_removal_; // per region of the options
    std::vector<int16_t> region_options_;              // per vertex: its region, or -1
    // v's criteria (its region's, else the run's) with the current pass's fallback flags.
    VolumeRemovalOptions removal_for(int v) const {
        if (region_options_[v] < 0) return removal_;
        VolumeRemovalOptions o = region_removal_[region_options_[v]];
        o.fallback = removal_.fallback;
        o.allow_element_increase = removal_.allow_element_increase;
        return o;
    }

    TetMesh& m_;
    DecimateOptions opt_;
    VolumeRemovalOptions removal_;
    VolumeRemover remover_;
    DecimateStats stats_;
    long long alive_ = 0, target_ = 0;
    bool finished_ = false;
    std::deque<int> current_;
    std::vector<int> waiting_;
    std::vector<char> dirty_, waiting_flag_, region_frozen_;
    std::vector<char> fallback_failed_; // failed a fallback pass since its star last changed
    bool fallback_pass_ = false;
    long long removed_in_pass_ = 0, increase_in_pass_ = 0;
    uint64_t step_count_ = 0;
    double seconds_ = 0, block_start_ = 0; // busy seconds; when the current block began
    std::vector<VolumeUndo> history_;
    struct Redo {
        int vertex;
        std::vector<LinkFlip> link_flips;
    };
    std::vector<Redo> redo_;
    std::vector<LinkFlip> link_flips_; // of the last removal by link flips
    std::vector<uint64_t> kept_edges_; // kept_edge_keys(): never flipped away
    LinkFlipScratch link_flip_scratch_;
};

// Validity of a tet mesh: every tet positively oriented, each interior face shared by two
// tets with opposite orientation. Returns problems (empty: valid).
std::vector<std::string> check_volume(const TetMesh& m);
// Boundary triangles as sorted coordinate triples, to compare two meshes by position.
std::vector<std::array<double, 9>> boundary_by_position(const TetMesh& m);
double total_volume(const TetMesh& m);
// Faces whose opposite vertex lies strictly inside the neighbour's circumsphere
// (exact insphere with the global perturbation).
long long count_non_delaunay_faces(const TetMesh& m);

} // namespace decimo
