// The guided criterion: `original`'s two-sided distance to the input, priced on the one
// fill the error quadrics pick.
//
// `original` prices every candidate fill of every star it plans (the fans, the local
// Delaunay fill, the best-shaped one) against the points the star carries and a BVH of the
// input: a dozen distance computations a plan. The quadrics find their least-cost fill in
// closed form (quadric_error.cpp), and it is mostly among the nearest to the input too. So
// this criterion takes that fill, or where it fails the checks the candidate the quadrics
// price least that passes, and measures only it (Criterion::guide). A stale vertex is keyed
// first by its carried points' side alone (the partial price), and measured against the
// input only when that key comes up. The tolerance and the reported errors are
// `original`'s.
//
// Run to a target without a tolerance it begins as the quadrics alone (measuring false):
// those remove the first, cheap vertices in greedy rounds on every core, and the distances
// order only the last removals, which set the error (start_measuring: each vertex removed
// so far goes to its nearest face; SurfaceDecimator says when). Then each new triangle is
// sampled at its edge midpoints and centroid, not at 7 points: on CGAL's fandisk and
// armadillo to 15%, 11% and 7% fewer instructions, and on four CGAL meshes at 85% and 95%
// no Hausdorff distance over vtkQuadricDecimation's either way.
//
// A removal hands each carried point to the new triangle its pricing found within the
// price, not to the nearest found again (which `original` does, for the same files as
// before): the bound holds either way, and it was a sixth of the shark's run to 5% (15%
// fewer instructions there, 2% on fandisk and the armadillo to 15%; fandisk at 95% came
// out at 0.3989% Hausdorff against 0.3786%).
#include "decimate/criteria.hpp"

namespace decimo {

namespace {

class GuidedDistance final : public Criterion {
  public:
    GuidedDistance(double tol, const SurfaceMesh& m, bool measuring)
        : distance_(make_original(tol, m, {!measuring, measuring ? 7 : 4, false})),
          quadric_(make_quadric(kUnlimited, m)), measuring_(measuring) {}
    std::string name() const override { return "guided"; }
    bool prices_fill() const override { return true; }
    bool exact_at_any_bound() const override { return !measuring_; }
    Criterion* guide() override { return measuring_ ? quadric_.get() : nullptr; }
    bool has_partial_price() const override { return measuring_; }
    void price_partially(bool on) override { partial_ = on; }
    double value(const SurfaceMesh& m, const Star& s) const override {
        return distance_->value(m, s);
    }
    bool accepts(const SurfaceMesh& m, const Star& s) const override {
        return !measuring_ || distance_->accepts(m, s);
    }
    double tolerance() const override { return measuring_ ? distance_->tolerance() : kUnlimited; }
    double lower_bound(const SurfaceMesh& m, TriMesh::VertexHandle v) const override {
        return measuring_ ? Criterion::lower_bound(m, v) : quadric_->lower_bound(m, v);
    }

    // Both criteria keep the state of their last call for the fill that is applied.
    double cost(const SurfaceMesh& m, const Star& s, NewTriangles tris, double bound) override {
        const double q = quadric_->cost(m, s, tris, kUnlimited);
        if (!measuring_) return q;
        return distance_->cost(m, s, tris, partial_ ? 0.0 : bound);
    }
    // Before measuring, the quadrics' own; after, plans ask the guide.
    bool cheapest_triangle(const SurfaceMesh& m, const Star& s, std::array<int, 3>& out,
                           double& cost, const std::array<int, 3>* known) override {
        return quadric_->cheapest_triangle(m, s, out, cost, known);
    }
    bool segment_cost(const SurfaceMesh& m, const Star& s, double& cost) override {
        return quadric_->segment_cost(m, s, cost);
    }
    bool start_measuring(const SurfaceMesh& m) override {
        measuring_ = distance_->start_measuring(m);
        return measuring_;
    }
    double carried_error() const override { return distance_->carried_error(); }
    void removed(const SurfaceMesh& m, const Star& s,
                 std::span<const TriMesh::FaceHandle> fresh) override {
        quadric_->removed(m, s, fresh);
        if (measuring_) distance_->removed(m, s, fresh);
    }
    void keep_undo() override { quadric_->keep_undo(), distance_->keep_undo(); }
    void unremoved(std::span<const TriMesh::FaceHandle> deleted,
                   std::span<const TriMesh::FaceHandle> restored) override {
        quadric_->unremoved(deleted, restored);
        if (measuring_) distance_->unremoved(deleted, restored);
    }

  private:
    std::unique_ptr<Criterion> distance_, quadric_;
    bool measuring_ = true;
    bool partial_ = false;
};

} // namespace

std::unique_ptr<Criterion> make_guided(double tolerance, const SurfaceMesh& m, bool measuring) {
    return std::make_unique<GuidedDistance>(tolerance, m, measuring);
}

} // namespace decimo
