#include "decimate/criteria.hpp"

#include "geometry/curve_keys.hpp"
#include "geometry/surface_distance.hpp"
#include "geometry/triangle_bvh.hpp"
#include "geometry/vec3d_ops.hpp"
#include "mesh/triangle_hash.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace decimo {

namespace {

// The distance a star's removal moves the surface by at v, from the star alone: to the
// average plane (eq. 5.2), or for a vertex on a feature line to the segment that will
// replace its two feature edges (Schroeder's edge distance).
double star_distance(const Star& s) {
    return s.feature ? s.feature_distance : s.plane_distance;
}

class Pathological final : public Criterion {
  public:
    std::string name() const override { return "pathological"; }
    double value(const SurfaceMesh&, const Star&) const override { return 0.0; }
    bool accepts(const SurfaceMesh&, const Star&) const override { return true; }
};

class PlaneDistance final : public Criterion {
  public:
    explicit PlaneDistance(double tol) : tol_(tol) {}
    std::string name() const override { return "plane"; }
    double value(const SurfaceMesh&, const Star& s) const override { return star_distance(s); }
    bool accepts(const SurfaceMesh&, const Star& s) const override {
        return star_distance(s) <= tol_;
    }
    double tolerance() const override { return tol_; }

  private:
    double tol_;
};

Vec3d to3d(const Vec3& p) {
    return {p[0], p[1], p[2]};
}

// Every vertex's position by index, the removed ones too (vertices() skips them), and the
// live faces as triangles, with each one's face index when `face_of` is given.
void points_and_triangles(const SurfaceMesh& m, std::vector<Vec3d>& pts,
                          std::vector<std::array<int, 3>>& tris,
                          std::vector<int>* face_of = nullptr) {
    for (size_t v = 0; v < m.mesh.n_vertices(); ++v)
        pts.push_back(to3d(m.mesh.point(TriMesh::VertexHandle(static_cast<int>(v)))));
    for (auto f : m.mesh.faces()) {
        std::array<int, 3> t;
        int k = 0;
        for (auto v : m.mesh.fv_range(f))
            t[k++] = v.idx();
        tris.push_back(t);
        if (face_of) face_of->push_back(f.idx());
    }
}

class OriginalDistance final : public Criterion {
  public:
    OriginalDistance(double tol, const SurfaceMesh& m, const OriginalOptions& o)
        : tol_(tol), samples_(std::clamp(o.samples, 1, 7)),
          carried_(o.later ? 0 : m.mesh.n_faces()), near_only_(!o.nearest_owners) {
        std::vector<Vec3d> pts;
        std::vector<std::array<int, 3>> tris;
        points_and_triangles(m, pts, tris);
        tris.insert(tris.end(), m.side_faces.begin(), m.side_faces.end());
        // Distances below a millionth of the diagonal are noise to this bound; a side-2
        // query may stop at any original triangle that near.
        const double floor = 1e-6 * bounding_box_diagonal(pts);
        floor2_ = floor * floor;
        tie2_ = 1e-12 * floor2_;
        if (!o.later) size_side2(tris.size()); // else start_measuring() sizes it
        original_ = TriangleBvh(std::move(pts), std::move(tris));
    }
    std::string name() const override { return "original"; }
    bool prices_fill() const override { return true; }
    double value(const SurfaceMesh&, const Star& s) const override { return star_distance(s); }
    bool accepts(const SurfaceMesh&, const Star& s) const override {
        return star_distance(s) <= tol_;
    }
    double tolerance() const override { return tol_; }
    double cost(const SurfaceMesh& m, const Star& s, NewTriangles tris, double bound) override {
        // Side 1: the carried original points (and v) to the new triangles.
        points_.clear();
        points_.push_back(s.v.idx());
        for (auto f : s.faces) {
            const auto& c = carried_[f.idx()];
            points_.insert(points_.end(), c.begin(), c.end());
        }
        corners_.clear();
        boxes_.clear();
        for (const auto& t : tris) {
            const std::array<Vec3d, 3> c{to3d(m.mesh.point(TriMesh::VertexHandle(t[0]))),
                                         to3d(m.mesh.point(TriMesh::VertexHandle(t[1]))),
                                         to3d(m.mesh.point(TriMesh::VertexHandle(t[2])))};
            corners_.push_back(c);
            boxes_.push_back(
                {Vec3d{std::min({c[0].x, c[1].x, c[2].x}), std::min({c[0].y, c[1].y, c[2].y}),
                       std::min({c[0].z, c[1].z, c[2].z})},
                 Vec3d{std::max({c[0].x, c[1].x, c[2].x}), std::max({c[0].y, c[1].y, c[2].y}),
                       std::max({c[0].z, c[1].z, c[2].z})}});
        }
        // Only the largest distance matters here: a point whose nearest triangle so far
        // (first the previous point's: points of one old face lie close together) is within
        // it changes nothing. removed() finds each point's own triangle, for the fill
        // applied alone (a fifth of the points' share of a plan on the armadillo), or takes
        // near_'s (guided).
        double worst2 = 0;
        int guess = 0;
        near_.resize(points_.size());
        for (size_t i = 0; i < points_.size(); ++i) {
            const Vec3d p = to3d(m.mesh.point(TriMesh::VertexHandle(points_[i])));
            const auto& g = corners_[guess];
            near_[i] = guess;
            if (point_triangle_distance2(p, g[0], g[1], g[2]) <= worst2) continue;
            double best;
            near_[i] = guess = nearest_triangle(p, guess, best, worst2);
            worst2 = std::max(worst2, best);
        }
        if (std::sqrt(worst2) >= bound) return std::sqrt(worst2);
        // Side 2: points of the new triangles to the original surface. Only the largest
        // distance matters, so a sample's query stops at any original triangle nearer than
        // the largest found so far (the early exit of Hausdorff distance algorithms).
        for (size_t t = 0; t < corners_.size(); ++t) {
            worst2 = std::max(worst2, side2(tris[t], corners_[t], worst2));
            if (std::sqrt(worst2) >= bound) return std::sqrt(worst2);
        }
        return std::sqrt(worst2);
    }

    void removed(const SurfaceMesh& m, const Star& s,
                 std::span<const TriMesh::FaceHandle> fresh) override {
        if (keep_undo_) {
            undo_.emplace_back();
            for (auto f : s.faces)
                undo_.back().push_back(std::move(carried_[f.idx()]));
        }
        for (auto f : s.faces) {
            carried_[f.idx()].clear();
            carried_[f.idx()].shrink_to_fit();
        }
        for (auto f : fresh)
            if (static_cast<size_t>(f.idx()) >= carried_.size()) carried_.resize(f.idx() + 1);
        int owner = 0;
        for (size_t k = 0; k < points_.size(); ++k) {
            const int i = points_[k];
            double best;
            owner = near_only_ ? near_[k]
                               : nearest_triangle(to3d(m.mesh.point(TriMesh::VertexHandle(i))),
                                                  owner, best, -1);
            carried_[fresh[owner].idx()].push_back(i);
        }
    }

    // Each removed vertex to its nearest face of m now, as removals would have handed it on.
    bool start_measuring(const SurfaceMesh& m) override {
        std::vector<Vec3d> pts;
        std::vector<std::array<int, 3>> tris;
        std::vector<int> face_of;
        points_and_triangles(m, pts, tris, &face_of);
        const int n = static_cast<int>(pts.size());
        if (tris.empty()) return false;
        size_side2(tris.size());
        const TriangleBvh now(pts, std::move(tris));
        for (auto& c : carried_)
            c.clear();
        carried_.resize(m.mesh.n_faces());
        // Along a Morton curve, so that each query's hint (the last one's face) is near.
        std::vector<Vec3d> removed;
        std::vector<int> ids;
        for (int v = 0; v < n; ++v)
            if (m.mesh.status(TriMesh::VertexHandle(v)).deleted())
                removed.push_back(pts[v]), ids.push_back(v);
        std::vector<uint32_t> key;
        morton_keys(removed, key);
        std::vector<int> order(ids.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
        // In parallel, in fixed blocks (each its own hints), so that the faces ties go to
        // are the same for any thread count.
        std::vector<int> face(order.size());
        std::vector<double> d2(order.size());
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, order.size(), 512),
            [&](const tbb::blocked_range<size_t>& r) {
                int hint = -1;
                for (size_t k = r.begin(); k < r.end(); ++k) {
                    d2[k] = now.nearest2(pts[ids[order[k]]], kUnlimited, -1, &hint);
                    face[k] = face_of[now.input_index(hint)];
                }
            },
            tbb::simple_partitioner());
        carried_error2_ = 0;
        for (size_t k = 0; k < order.size(); ++k) {
            carried_error2_ = std::max(carried_error2_, d2[k]);
            carried_[face[k]].push_back(ids[order[k]]);
        }
        return true;
    }
    double carried_error() const override { return std::sqrt(carried_error2_); }

    // Undo puts the star's faces back under new indices; they take back what the old ones
    // carried, and the removal's faces (gone now) carry nothing.
    void keep_undo() override { keep_undo_ = true; }
    void unremoved(std::span<const TriMesh::FaceHandle> deleted,
                   std::span<const TriMesh::FaceHandle> restored) override {
        if (undo_.empty()) return;
        for (auto f : deleted)
            if (static_cast<size_t>(f.idx()) < carried_.size()) carried_[f.idx()].clear();
        std::vector<std::vector<int>>& before = undo_.back();
        for (size_t k = 0; k < restored.size() && k < before.size(); ++k) {
            const size_t f = static_cast<size_t>(restored[k].idx());
            if (f >= carried_.size()) carried_.resize(f + 1);
            carried_[f] = std::move(before[k]);
        }
        undo_.pop_back();
    }

  private:
    // Of the last cost() call's triangles, the one nearest p, the first of equal distances
    // (`best` its squared distance), starting from `guess`: most triangles are dropped on
    // their boxes alone; the margin keeps a rounding tie from being dropped. Stops at the
    // first triangle within `enough2`.
    int nearest_triangle(const Vec3d& p, int guess, double& best, double enough2) const {
        const auto& g = corners_[guess];
        best = point_triangle_distance2(p, g[0], g[1], g[2]);
        int owner = guess;
        for (int t = 0; t < static_cast<int>(corners_.size()) && best > enough2; ++t) {
            if (t == guess) continue;
            const double low = box_distance2(p, boxes_[t][0], boxes_[t][1]);
            if (low > best * (1 + 1e-9) + tie2_) continue;
            const auto& c = corners_[t];
            const double d2 = point_triangle_distance2(p, c[0], c[1], c[2]);
            if (d2 < best || (d2 == best && t < owner)) best = d2, owner = t;
        }
        return owner;
    }
    bool keep_undo_ = false;
    std::vector<std::vector<std::vector<int>>> undo_; // per removal: its star faces' points
    // The largest squared distance from the samples of new triangle t (corners c) to the
    // original surface, exact where it exceeds `enough2` (the caller's largest so far);
    // at or below that, an upper bound (a query may stop at any original triangle that
    // near), which cannot change the caller's maximum. Vertices never move, so it depends
    // on t alone: kept per triangle with the threshold it was computed under, since the
    // fills of one star share triangles and so do the pricings of a vertex before and
    // after its neighbours go.
    double side2(std::array<int, 3> t, const std::array<Vec3d, 3>& c, double enough2) {
        std::sort(t.begin(), t.end());
        Side2Entry& e = side2_[side2_slot(t)];
        if (e.t == t && (e.d2 > e.exact_above || e.d2 <= enough2)) return e.d2;
        const double threshold = std::max(floor2_, enough2);
        static constexpr double kSamples[7][3] = {{0.5, 0.5, 0},
                                                  {0, 0.5, 0.5},
                                                  {0.5, 0, 0.5},
                                                  {1 / 3.0, 1 / 3.0, 1 / 3.0},
                                                  {2 / 3.0, 1 / 6.0, 1 / 6.0},
                                                  {1 / 6.0, 2 / 3.0, 1 / 6.0},
                                                  {1 / 6.0, 1 / 6.0, 2 / 3.0}};
        double worst2 = 0;
        for (int i = 0; i < samples_; ++i) {
            const auto& w = kSamples[i];
            const Vec3d p{w[0] * c[0].x + w[1] * c[1].x + w[2] * c[2].x,
                          w[0] * c[0].y + w[1] * c[1].y + w[2] * c[2].y,
                          w[0] * c[0].z + w[1] * c[1].z + w[2] * c[2].z};
            // A sample nearer than the largest so far changes nothing: stop there.
            worst2 = std::max(
                worst2, original_.nearest2(p, kUnlimited, std::max(threshold, worst2), &hint_));
        }
        e = {t, worst2, threshold};
        return worst2;
    }
    // Direct-mapped, a slot overwritten on collision: memory stays a few times the
    // input's face count however long the run, and a lost entry costs only a recount.
    struct Side2Entry {
        std::array<int, 3> t{-1, -1, -1};
        double d2 = 0;
        double exact_above = 0; // d2 is exact if above this, else an upper bound
    };
    // A few times the faces that may be priced: 10 MB for the armadillo's input, which took
    // 25 ms to touch (guided sizes it for the faces left when it starts measuring).
    void size_side2(size_t faces) {
        side2_.assign(std::bit_ceil(std::clamp<size_t>(4 * faces, 1024, size_t(1) << 21)), {});
    }
    size_t side2_slot(const std::array<int, 3>& t) const {
        return (triangle_hash(t) >> 20) & (side2_.size() - 1);
    }
    std::vector<Side2Entry> side2_;
    double tol_;
    int samples_; // of kSamples, the first
    TriangleBvh original_;
    std::vector<std::vector<int>> carried_; // per face index: removed original vertices
    std::vector<int> points_;               // of the last cost() call
    std::vector<int> near_;  // per point of points_: a triangle within cost()'s price of it
    bool near_only_ = false; // removed() hands each point to near_'s triangle
    std::vector<std::array<Vec3d, 3>> corners_;
    std::vector<std::array<Vec3d, 2>> boxes_; // of corners_: lower, upper
    int hint_ = -1;                           // the original triangle the last side-2 query found
    double floor2_ = 0;
    double carried_error2_ = 0;
    double tie2_ = 0; // below rounding at the diagonal's scale
};

class ScalarField final : public Criterion {
  public:
    ScalarField(double threshold, std::vector<double> field)
        : threshold_(threshold), field_(std::move(field)) {}
    std::string name() const override { return "scalar"; }
    double value(const SurfaceMesh&, const Star& s) const override { return field_[s.v.idx()]; }
    bool accepts(const SurfaceMesh&, const Star& s) const override {
        return field_[s.v.idx()] <= threshold_;
    }
    double tolerance() const override { return threshold_; }

  private:
    double threshold_;
    std::vector<double> field_;
};

} // namespace

std::unique_ptr<Criterion> make_pathological() {
    return std::make_unique<Pathological>();
}
std::unique_ptr<Criterion> make_plane(double t) {
    return std::make_unique<PlaneDistance>(t);
}
std::unique_ptr<Criterion> make_original(double tolerance, const SurfaceMesh& m,
                                         const OriginalOptions& options) {
    return std::make_unique<OriginalDistance>(tolerance, m, options);
}
std::unique_ptr<Criterion> make_scalar(double t, std::vector<double> f) {
    return std::make_unique<ScalarField>(t, std::move(f));
}

double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    auto d = [](const Vec3& q) { return Vec3d{q[0], q[1], q[2]}; };
    return point_triangle_distance2(d(p), d(a), d(b), d(c));
}

} // namespace decimo
