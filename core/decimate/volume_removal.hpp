// Removal of one interior vertex from a tetrahedral mesh (chapter 6): gather the star,
// tessellate the link with the local 3D Delaunay, classify its tets with the same stack
// algorithm, check, and replace. Beyond the thesis, when fallbacks are on: seed the
// classification by orientation, else collapse the vertex onto the link vertex that keeps
// every new tet positive with the best minimum quality, else remove it by flips.
#pragma once

#include "decimate/classify.hpp"
#include "decimate/link_flips.hpp"
#include "decimate/step_record.hpp"
#include "decimate/volume_flips.hpp"
#include "decimate/volume_scalar_bound.hpp"
#include "geometry/delaunay_3d.hpp"
#include "mesh/tet_mesh.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace decimo {

struct VolumeRemovalOptions {
    bool fallback = true;
    bool allow_element_increase = false;
    // `--criterion quality`: no new tet's smallest dihedral angle below the smaller of
    // min_dihedral (degrees; NaN: none) and the star's own smallest, and likewise for the
    // radius ratio with min_radius_ratio (0: off), so quality never drops below the input's.
    bool quality = false;
    double min_dihedral = NAN;
    double min_radius_ratio = 0;
    VolumeScalarBound* scalar = nullptr; // `--criterion scalar`, within scalar_tolerance
    double scalar_tolerance = 0;
};

// Enough to put a removed vertex back exactly (LIFO: the outside tets are as they were).
struct VolumeUndo {
    int vertex = -1;
    std::vector<std::array<int, 4>> old_tets;
    std::vector<int> old_ids, new_tets;
    std::vector<OutsideFace> outside;
    std::vector<std::vector<int>> carried; // the scalar bound's points of old_ids
    RemovalPath path = RemovalPath::None;  // how it was filled, for the counts undo takes back
    std::vector<LinkFlip> link_flips;      // done just before the removal, undone after it
};
// Puts the star back, then undoes the link flips that made the removal possible.
void undo_volume_removal(TetMesh& m, const VolumeUndo& undo);

class VolumeRemover {
  public:
    Reason plan(const TetMesh& m, int v, const VolumeRemovalOptions& opt, StepRecord* record);
    void apply(TetMesh& m, VolumeUndo* undo = nullptr);
    // For a parallel round's part (parts.hpp): the new tets take the star's own slots (the
    // plan must not add tets), and the slots left over go to `freed`.
    void apply_in_place(TetMesh& m, std::vector<int>& freed);
    const std::vector<int>& new_tet_ids() const { return fresh_; } // of the last apply
    RemovalPath path() const { return path_; }
    const TetStar& star() const { return star_; }
    size_t local_tet_count() const { return local_.size(); }
    int new_tet_count() const { return static_cast<int>(chosen_.size()); }

  private:
    void prepare_apply(); // outside_ and inserted_ from the plan
    Reason check(const TetMesh& m);
    Reason criteria(const TetMesh& m); // quality and scalar bounds of chosen_
    // The fallbacks try many fills; the criteria refuse most of those they refuse for
    // less than the checks' walks round the link cost, so they go first.
    // Their fills are built, not classified, so that they pair up face by face is checked
    // too: what the thesis's classification guarantees for its own.
    bool acceptable(const TetMesh& m) {
        return criteria(m) == Reason::None && faces_pair_up() && check(m) == Reason::None;
    }
    bool faces_pair_up();
    bool try_collapse(const TetMesh& m);
    bool try_flips(const TetMesh& m);
    bool face_exists(const TetMesh& m, int a, int b, int c);
    void fill_record(const TetMesh& m, StepRecord& r) const;

    TetStar star_;
    std::vector<uint32_t> marks_;
    uint32_t stamp_ = 0;
    std::vector<Vec3d> link_pts_;
    std::vector<int64_t> ids_;
    std::vector<int> order_;
    Delaunay3D dt_;
    std::vector<std::array<int, 4>> local_, chosen_; // link-local
    std::vector<int> flat_, seeds_;
    std::vector<uint64_t> loop_keys_;
    Classifier classifier_;
    Classification classification_;
    RemovalPath path_ = RemovalPath::None;
    std::vector<int> around_; // scratch for adjacency walks
    std::vector<OutsideFace> outside_;
    std::vector<uint32_t> neighbour_marks_; // per mesh vertex: a neighbour of the walked vertex
    uint32_t neighbour_stamp_ = 0;
    // Scratch for check(): bit rows over the link's local ids, and the sorted loop keys.
    std::vector<uint64_t> new_edges_, link_edge_bits_, sorted_loop_keys_;
    std::vector<uint64_t> face_chain_;                 // scratch for faces_pair_up()
    std::vector<std::pair<uint64_t, int>> face_index_; // link face key -> index
    std::vector<std::array<int, 4>> collapse_candidate_, collapse_best_; // try_collapse scratch
    std::vector<std::array<int, 4>> inserted_;
    std::vector<Vec3d> flip_points_; // try_flips: the link's points, then v's
    TetList flip_star_;
    FlipScratch flip_scratch_;
    VolumeRemovalOptions opt_;                                   // of the current plan
    double star_min_dihedral_ = -1, star_min_radius_ratio_ = -1; // -1: not yet measured
    TetList global_fill_;    // chosen_ in mesh ids, for the scalar bound
    std::vector<int> fresh_; // the tet ids the last apply() made
};

} // namespace decimo
