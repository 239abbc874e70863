// Removal of one interior vertex from a tetrahedral mesh (chapter 6): gather the star,
// tessellate the link with the local 3D Delaunay, classify its tets with the same stack
// algorithm, check, and replace. Beyond the thesis: when that fails, collapse the vertex
// onto the link vertex that keeps every new tet positive with the best minimum quality.
#pragma once

#include "decimate/classify.hpp"
#include "decimate/step_record.hpp"
#include "geometry/delaunay_3d.hpp"
#include "mesh/tet_mesh.hpp"

#include <array>
#include <vector>

namespace decimo {

struct VolumeRemovalOptions {
    bool fallback = true;
    bool allow_element_increase = false;
};

// Enough to put a removed vertex back exactly (LIFO: the outside tets are as they were).
struct VolumeUndo {
    int vertex = -1;
    std::vector<std::array<int, 4>> old_tets;
    std::vector<int> old_ids, new_tets;
    std::vector<OutsideFace> outside;
};
void undo_volume_removal(TetMesh& m, const VolumeUndo& undo);

class VolumeRemover {
  public:
    Reason plan(const TetMesh& m, int v, const VolumeRemovalOptions& opt, StepRecord* record);
    void apply(TetMesh& m, VolumeUndo* undo = nullptr);
    RemovalPath path() const { return path_; }
    const TetStar& star() const { return star_; }
    size_t local_tet_count() const { return local_.size(); }
    int new_tet_count() const { return static_cast<int>(chosen_.size()); }

  private:
    Reason check(const TetMesh& m);
    bool try_collapse(const TetMesh& m);
    template <class Visit> bool any_tet_around(const TetMesh& m, int a, Visit visit);
    bool adjacent(const TetMesh& m, int a, int b); // a and b share an edge in the mesh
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
    std::vector<uint64_t> euler_edges_; // scratch for the Euler check
    std::vector<int> euler_verts_;
    std::vector<std::pair<int, int>> checked_edges_;
    std::vector<uint64_t> link_edges_, sorted_loop_keys_; // scratch for check()
    std::vector<std::pair<uint64_t, int>> face_index_;
    std::vector<std::array<int, 4>> collapse_candidate_,
        collapse_best_; // try_collapse scratch    // link face key -> index
    std::vector<std::array<int, 4>> inserted_;
};

} // namespace decimo
