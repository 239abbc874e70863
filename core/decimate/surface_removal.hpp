// Removal of one vertex from a planar or surface triangle mesh (chapters 3 and 5): gather
// the star, project the loop, tessellate it with the local Delaunay, classify, fall back
// to the constrained hole triangulation if allowed, check, and only then change the mesh.
#pragma once

#include "decimate/classify.hpp"
#include "decimate/criteria.hpp"
#include "decimate/feature_edges.hpp"
#include "decimate/step_record.hpp"
#include "geometry/delaunay_2d.hpp"
#include "mesh/star.hpp"

#include <array>
#include <cmath>
#include <span>
#include <tuple>
#include <vector>

namespace decimo {

struct RemovalOptions {
    bool fallback = true;           // constrained fallback when the thesis path fails
    double boundary_tolerance = -1; // absolute; < 0 keeps every boundary vertex
    // Surfaces: the feature edges (see feature_edges.hpp); null turns features off, the
    // thesis's behaviour.
    const FeatureEdges* features = nullptr;
    bool best_fill = false;        // also the fans and the best-shaped fill; least cost wins
    double min_angle = 0;          // degrees: no new angle below min(this, the star's smallest)
    double max_normal_change = 90; // degrees: a new face against the old face on its loop edge
    // Per-vertex attributes whose interpolation error at the removed vertex, times the
    // weight, adds to a fill's cost (--attribute-weight NAME=W).
    struct AttributeWeight {
        const std::vector<double>* values; // per vertex id
        double weight;
    };
    std::vector<AttributeWeight> attribute_weights;
};

// Enough to put a removed vertex back exactly: the vertex and its loop. The old faces are
// (vertex, loop[i], loop[i+1]); the faces the removal made are found in the mesh (what
// lies inside the loop), since undo runs last-in first-out and so sees the mesh as the
// removal left it. Recording is then a copy of the loop and nothing else.
struct RemovalUndo {
    int vertex = -1;
    bool boundary = false; // open loop: d - 1 old faces
    std::vector<int> loop;
};

class SurfaceRemover {
  public:
    // Plans the removal of v without touching the mesh. Reason::None means it can go;
    // the plan stays until the next call. record (may be null) receives the drawing data.
    Reason plan(const SurfaceMesh& m, TriMesh::VertexHandle v, const RemovalOptions& opt,
                Criterion* criterion, StepRecord* record);

    // The least any fill of v's star can cost by the criterion (Criterion::cheapest_triangle),
    // no fill made or checked: v's price whenever its least-cost fill passes the checks, and
    // a lower bound of it always. On a feature line, the cost all fills of its two halves
    // share (Criterion::segment_cost). False where there is none (a boundary star, a loop
    // longer than the least-cost fill takes, a criterion without such a cost, a corner).
    // With `corners`, a corner (a star on one feature edge, or three or more, which the
    // features keep) is bounded as if there were no features, as the caller prices such a
    // corner; bounded_corner() says so. Leaves no plan.
    bool least_cost_bound(const SurfaceMesh& m, TriMesh::VertexHandle v, const RemovalOptions& opt,
                          Criterion* criterion, double& bound, bool corners = false);
    bool bounded_corner() const { return bounded_ && bounded_corner_; }
    // Whether the last call was a least_cost_bound() that found a bound, which
    // plan_bounded() may take up (a plan since leaves none).
    bool holds_bound() const { return bounded_; }
    // The cheapest triangle least_cost_bound() found v's bound with; null where the bound was
    // a feature line's segment, or there was none.
    const std::array<int, 3>* bounded_triangle() const {
        return bounded_ && !star_.feature ? &bounded_triangle_ : nullptr;
    }
    // For the next plan() only: its star's cheapest triangle, as bounded_triangle() gave it
    // for this same star (the caller knows nothing around v changed since), priced again
    // without the search.
    void expect_cheapest(const std::array<int, 3>& t) { expected_ = t, expecting_ = true; }
    // Right after least_cost_bound() found v's bound, with the mesh and the criterion as they
    // were, the plan() of v with those options: the star and its cheapest triangle as the
    // bound found them, not gathered and named again (they were a third of a plan).
    Reason plan_bounded(const SurfaceMesh& m, const RemovalOptions& opt, Criterion* criterion);

    // Applies the last successful plan. What undoing it takes is the star's vertex and
    // loop (RemovalUndo), still here until the next plan.
    void apply(SurfaceMesh& m, Criterion* criterion);

    // A remover that only prices vertices (the priority order's) may stop at the first fill
    // that passes the checks when the criterion's cost cannot depend on the fill (it prices
    // the star alone and there are no attribute weights): cost and feasibility are then
    // those of the full choice, at the price of one fill instead of a dozen.
    void set_pricing_only(bool on) { pricing_only_ = on; }
    // Whether the last plan weighed every fill (so it is the plan a full remover makes).
    bool planned_in_full() const { return !first_fill_enough_; }

    // The fill a plan chose, in loop indices, kept to apply it later without planning again:
    // the priority order prices every vertex with a full plan and removes it, often much
    // later, on the same star. Loops longer than kMaxKept are planned again.
    static constexpr int kMaxKept = 12;
    // The longest loop the least-cost fill is tried on (the best-shaped fill's limit too).
    static constexpr int kMaxLeastCostLoop = 12;
    struct KeptChoice {
        std::array<std::array<uint8_t, 3>, kMaxKept - 2> tris;
        uint8_t count = 0; // 0: nothing kept
        RemovalPath path = RemovalPath::None;
        uint8_t local = 0;      // the plan's local Delaunay triangles, for the statistics
        uint32_t loop_hash = 0; // of the loop's vertex ids in order: the star it was for
    };
    // The last successful plan's choice; false (and `out` emptied) if it cannot be kept.
    bool keep_choice(KeptChoice& out) const;
    // Plans v with a choice kept from an earlier plan of the same star (the caller knows
    // nothing around v changed since): the star, its feature split and the criterion's
    // price of that fill only. False if the star does not take the choice; plan() then.
    bool replan(const SurfaceMesh& m, TriMesh::VertexHandle v, const RemovalOptions& opt,
                Criterion* criterion, const KeptChoice& kept);

    RemovalPath path() const { return path_; }
    double cost() const { return cost_; } // the planned fill's error by the criterion
    // The planned fill's triangles, in vertex ids.
    const std::vector<std::array<int, 3>>& planned() const { return planned_; }
    ClassifyFailure classify_failure() const { return classification_.failure; }
    const Star& star() const { return star_; }
    size_t local_triangle_count() const { return replanned_ ? replanned_local_ : local_.size(); }
    // Faces the last apply() created or reused (the star's faces are the others it touched).
    const std::vector<TriMesh::FaceHandle>& fresh_faces() const { return fresh_; }

  private:
    // The candidate picked for each patch (a loop split at a feature has two).
    using Pick = std::array<size_t, 2>;
    bool pricing_only_ = false;
    bool recording_ = false; // this plan fills a StepRecord: the thesis's path, stacks shown
    // The star's cheapest triangle and its price, named by least_cost_bound() for
    // plan_bounded(); only for the plan that follows it.
    bool bounded_ = false;
    bool bounded_corner_ = false; // the star is a corner, bounded without the features
    std::array<int, 3> bounded_triangle_{};
    double bounded_cost_ = 0;
    std::array<int, 3> expected_{}; // expect_cheapest()'s: set for the next plan,
    bool expecting_ = false;        // which takes it into knows_cheapest_
    bool knows_cheapest_ = false;
    bool replanned_ = false; // the last plan was replan()'s
    size_t replanned_local_ = 0;
    bool first_fill_enough_ = false; // of this plan: see set_pricing_only()
    // Of this plan: fills are checked only when choose() reaches them, cheapest first. For
    // a criterion that prices fills, a check (the diagonals' edge searches, normals,
    // angles) costs more than the price, and most fills lose on price alone.
    bool defer_checks_ = false;
    bool shape_ranked_ = false; // of this plan: every fill costs the same (see plan())
    bool guide_ranked_ = false; // of this plan: the criterion's guide ranks the fills
    std::vector<std::tuple<double, double, size_t>> guide_order_; // guide price, -shape, fill
    bool all_refused_ = false; // the last choose() found no fill passing its checks
    // Per patch, why its local Delaunay made no fill (None where it made one, the first).
    Reason delaunay_reason_[2] = {Reason::None, Reason::None};
    // A polygon to fill: the whole loop, or one half of a loop split at a feature line.
    struct Patch {
        std::vector<int> idx; // loop indices, counter-clockwise
        std::vector<Vec2> p2d;
        Vec3 normal{0, 0, 0};
        bool open = false; // closed by the chord idx.back() -> idx.front()
    };
    struct Candidate {
        std::vector<std::array<int, 3>> tris; // patch-local
        RemovalPath path;
        // Minus the cosine of its smallest angle: larger is better-shaped; -1 for planar
        // input, where shape does not choose.
        double shape;
        bool checked;   // false while its checks are deferred
        Reason verdict; // of the checks, once run
    };
    // plan() once the star is gathered.
    Reason plan_star(const SurfaceMesh& m, const RemovalOptions& opt, Criterion* criterion);
    bool split_at_feature(const SurfaceMesh& m, const RemovalOptions& opt, Reason& reason);
    void make_half(const SurfaceMesh& m, int from, int to, Patch& p);
    bool cheapest_fill_passes(const SurfaceMesh& m, const RemovalOptions& opt,
                              Criterion* criterion);
    Reason gather_candidates(const SurfaceMesh& m, const RemovalOptions& opt, size_t which);
    void add_candidate(size_t which, std::span<const std::array<int, 3>> tris, RemovalPath path,
                       double shape, bool checked);
    // After choose() found every deferred fill refused: the plan's outcome with each fill
    // checked as it is made, which leaves no fill but the constrained fallback's.
    Reason after_all_refused(const SurfaceMesh& m, const RemovalOptions& opt, Criterion* criterion);
    // The checks every fill passes. shape: minus the cosine of its smallest angle (surfaces,
    // where want_shape or a --min-angle asks for it; 1 otherwise).
    Reason check(const SurfaceMesh& m, const RemovalOptions& opt, const Patch& p,
                 std::span<const std::array<int, 3>> tris, double& shape, bool want_shape = true);
    double shape_of(const SurfaceMesh& m, const Patch& p,
                    std::span<const std::array<int, 3>> tris) const;
    Reason choose(const SurfaceMesh& m, const RemovalOptions& opt, Criterion* criterion);
    bool passes(const SurfaceMesh& m, const RemovalOptions& opt, size_t patch, size_t c,
                Reason& refused);
    double attribute_error(const SurfaceMesh& m, const RemovalOptions& opt) const;
    void assemble(const Pick& pick);
    void plan_chosen();
    void fill_record(const SurfaceMesh& m, StepRecord& r) const;
    void begin_plan();
    void rewire_interior(TriMesh& mesh);
    // The checks of chosen_ that read beyond the star, which removals elsewhere change: its
    // new edges are not edges of the mesh (nor of its side faces) yet, and no triangle
    // folds onto the face across its loop edge.
    bool fits_outside(const SurfaceMesh& m) const;

    Star star_;
    Delaunay2D dt_;
    Classifier classifier_;
    Classification classification_, classification2_; // the first patch's, the second's
    std::vector<int64_t> ids_;
    std::vector<std::array<int, 3>> local_; // local Delaunay triangles, loop-local
    std::vector<int> flat_;                 // same, flattened for the classifier
    std::vector<int> face_ids_;             // their edges' ids, from the cut-and-flip Delaunay
    std::vector<uint64_t> loop_keys_;
    std::vector<std::array<int, 3>> chosen_;  // loop-local triangles to insert
    std::vector<std::array<int, 3>> planned_; // global ids
    std::vector<TriMesh::VertexHandle> fvh_;
    std::vector<TriMesh::FaceHandle> fresh_;
    std::vector<double> star_values_;                    // the star's face attribute values
    std::vector<std::pair<uint64_t, int>> star_corners_; // (attribute, vertex) key -> entry
    std::vector<TriMesh::HalfedgeHandle> spokes_;
    struct Diagonal {
        int i, j;
        TriMesh::HalfedgeHandle h; // loop[i] -> loop[j]
    };
    std::vector<Diagonal> diagonals_;
    // For loops of up to kTableLoop vertices, the halfedge loop[i] -> loop[j] of each
    // diagonal at [i * kTableLoop + j] (-1: none yet), reset after each rewire: the search
    // through diagonals_, its branches hard to predict, cost a planar removal 6%.
    static constexpr int kTableLoop = 16;
    std::array<int, kTableLoop* kTableLoop> diagonal_table_ = [] {
        std::array<int, kTableLoop * kTableLoop> t;
        t.fill(-1);
        return t;
    }();
    RemovalPath path_ = RemovalPath::None;
    double cost_ = 0;
    double star_min_angle_ = 0;
    double normal_cos_ = -1, floor_cos_ = 1; // of this plan's options
    double normal_cos_degrees_ = NAN;        // the max_normal_change normal_cos_ is of
    static constexpr double kNoFill = -2;    // below every shape: no fill chosen yet
    std::vector<Patch> patches_;             // 1, or 2 at a feature line
    size_t patch_count_ = 0;
    std::vector<std::vector<Candidate>> candidates_; // per patch: checked valid, or deferred
    std::vector<size_t> candidate_count_;
    std::vector<std::array<int, 3>> scratch_tris_;
    std::vector<double> shape_scratch_;
    std::vector<Vec3> patch_points_;
    std::vector<uint64_t> patch_keys_;
    Pick pick_{}, best_pick_{};
    std::vector<std::pair<double, size_t>> order_; // (lower bound of cost, candidate)
};

// Puts a removed vertex back: deletes the faces inside its loop (those its removal made)
// and re-adds the old star. Exact, because positions never change. Returns the change in
// the number of faces.
int undo_removal(SurfaceMesh& m, const RemovalUndo& undo,
                 std::vector<TriMesh::FaceHandle>* deleted = nullptr,
                 std::vector<TriMesh::FaceHandle>* restored = nullptr);

// Gives the faces a removal or an undo made the value their star had, per face attribute.
void label_new_faces(SurfaceMesh& m, const std::vector<double>& star_values,
                     const std::vector<TriMesh::FaceHandle>& fresh);

} // namespace decimo
