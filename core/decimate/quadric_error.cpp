// The quadric criterion: Garland and Heckbert's error quadrics (the measure of
// vtkQuadricDecimation and meshoptimizer) carried by vertex removal.
//
// Each vertex holds the area-weighted sum of the squared distances to the planes of its
// faces. Removing v with a fill puts v's place at p*, the point of the fill over v (along
// the normal of the average plane the fill was made in), or the nearest point of the
// segment that replaces a feature line or a boundary chord. v's quadric passes to the
// corners of the fill triangle that holds p*, each in proportion to p*'s barycentric
// coordinate, so that later removals nearby pay for the planes v stood for; the cost is
// what that share adds at the corners, sum_i l_i Q_v(p_i). With the fan from u that is
// Q_v(p_u), the half-edge collapse cost of meshoptimizer; measured at the corners rather
// than at p* it also sees how far the fill's vertices stand from v's planes, which halved
// the Hausdorff distance on CGAL's fandisk and elephant at 85% against Q_v(p*).
//
// The sum is not divided by the quadric's weight (meshoptimizer's normalised mean):
// a vertex that stands for more area costs more, which at 95% reduction gave 0.94% of the
// diagonal on the armadillo against 1.31% normalised. It is divided by the input's mean
// face area instead, so the cost is a length: an RMS distance scaled by the square root
// of the area v's planes stand for, in mean faces. This prices a fill in a few dozen
// operations where `original` measures distances to the input.
#include "decimate/criteria.hpp"
#include "geometry/lowest_triangle.hpp"
#include "mesh/huge_pages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace decimo {

namespace {

// The symmetric 4x4 quadric of a sum of weighted squared plane distances.
struct Quadric {
    double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, b0 = 0, b1 = 0, b2 = 0, c = 0;

    void add_plane(const Vec3& n, double d, double weight) { // n . x + d = 0, n unit
        a00 += weight * n[0] * n[0], a01 += weight * n[0] * n[1], a02 += weight * n[0] * n[2];
        a11 += weight * n[1] * n[1], a12 += weight * n[1] * n[2], a22 += weight * n[2] * n[2];
        b0 += weight * d * n[0], b1 += weight * d * n[1], b2 += weight * d * n[2];
        c += weight * d * d;
    }
    void add(const Quadric& q, double s) {
        a00 += s * q.a00, a01 += s * q.a01, a02 += s * q.a02, a11 += s * q.a11;
        a12 += s * q.a12, a22 += s * q.a22, b0 += s * q.b0, b1 += s * q.b1, b2 += s * q.b2;
        c += s * q.c;
    }
    double sum2(const Vec3& p) const {
        const double x = p[0], y = p[1], z = p[2];
        const double r = x * (a00 * x + 2 * (a01 * y + a02 * z + b0)) +
                         y * (a11 * y + 2 * (a12 * z + b1)) + z * (a22 * z + 2 * b2) + c;
        return std::max(0.0, r); // rounding can take a zero error below zero
    }
};

// Vertex id -> loop index for the loop last priced on this thread. cost() runs for every
// candidate fill of one star in a row, so the table is built once per star; a scan per
// corner took a tenth of a run, most of it in the scan's unpredictable exit.
struct LoopIndex {
    static constexpr int kMaxLoop = 64; // longer loops are scanned
    static constexpr uint32_t kMask = 2 * kMaxLoop - 1;
    int d = 0;
    int ids[kMaxLoop];
    int key[2 * kMaxLoop];
    uint8_t value[2 * kMaxLoop];

    static uint32_t slot(int id) { return (uint32_t(id) * 0x9E3779B1u >> 9) & kMask; }
    // Whether ids now index this loop; false for a loop too long for the table.
    bool index(const std::vector<TriMesh::VertexHandle>& loop) {
        const int n = static_cast<int>(loop.size());
        if (n > kMaxLoop) return false;
        bool same = n == d;
        for (int i = 0; i < n && same; ++i)
            same = ids[i] == loop[i].idx();
        if (same) return true;
        d = n;
        std::fill(key, key + 2 * kMaxLoop, -1);
        for (int i = 0; i < n; ++i) {
            ids[i] = loop[i].idx();
            uint32_t k = slot(ids[i]);
            while (key[k] >= 0)
                k = (k + 1) & kMask;
            key[k] = ids[i], value[k] = static_cast<uint8_t>(i);
        }
        return true;
    }
    int find(int id) const {
        uint32_t k = slot(id);
        while (key[k] != id)
            k = (k + 1) & kMask;
        return value[k];
    }
};

class QuadricError final : public Criterion {
  public:
    QuadricError(double tol, const SurfaceMesh& m) : tol_(tol), q_(m.mesh.n_vertices()) {
        double area = 0;
        long long faces = 0;
        for (auto f : m.mesh.faces()) {
            if (m.mesh.status(f).deleted()) continue;
            Vec3 p[3];
            TriMesh::VertexHandle vh[3];
            int k = 0;
            for (auto v : m.mesh.fv_range(f))
                vh[k] = v, p[k++] = m.mesh.point(v);
            Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
            const double len = n.norm();
            if (!(len > 0)) continue; // a degenerate face has no plane
            n /= len;
            const double d = -OpenMesh::dot(n, p[0]);
            for (auto v : vh)
                q_[v.idx()].add_plane(n, d, 0.5 * len);
            area += 0.5 * len, ++faces;
        }
        mean_area_ = faces && area > 0 ? area / faces : 1.0;
    }
    std::string name() const override { return "quadric"; }
    bool prices_fill() const override { return true; }
    bool exact_at_any_bound() const override { return true; }
    double value(const SurfaceMesh&, const Star& s) const override {
        return s.feature ? s.feature_distance : s.plane_distance;
    }
    bool accepts(const SurfaceMesh&, const Star&) const override { return true; }
    double tolerance() const override { return tol_; }

    double cost(const SurfaceMesh& m, const Star& s, NewTriangles tris, double) override {
        const Vec3 pv = m.mesh.point(s.v);
        auto point = [&](int id) { return m.mesh.point(TriMesh::VertexHandle(id)); };
        count_ = 0;
        if (s.feature || s.boundary) {
            // v's place is on the segment that replaces its feature edges or boundary edges.
            const int a = s.feature ? s.loop[s.feature_ends[0]].idx() : s.loop.front().idx();
            const int b = s.feature ? s.loop[s.feature_ends[1]].idx() : s.loop.back().idx();
            const Vec3 pa = point(a), ab = point(b) - pa;
            const double len2 = OpenMesh::dot(ab, ab);
            const double t =
                len2 > 0 ? std::clamp(OpenMesh::dot(pv - pa, ab) / len2, 0.0, 1.0) : 0.0;
            share_[0] = {a, 1 - t}, share_[1] = {b, t};
            count_ = 2;
        } else {
            // The fill triangle over v: the one whose projection onto the average plane
            // (the star's 2D frame) holds v's, taken as the one where v's smallest
            // barycentric coordinate is largest (a tie on an edge, or v just outside after
            // rounding). Each corner's place in the loop comes from a small hash table: a
            // scan per corner cost a tenth of a run, most of it in its unpredictable exit.
            LoopIndex& index = loop_index_;
            const bool indexed = index.index(s.loop);
            auto at = [&](int id) -> const Vec2& {
                if (indexed) return s.loop2d[index.find(id)];
                size_t i = 0;
                while (i + 1 < s.loop.size() && s.loop[i].idx() != id)
                    ++i;
                return s.loop2d[i];
            };
            auto area2 = [](const Vec2& a, const Vec2& b, const Vec2& c) {
                return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            };
            const Vec2& q = s.v2d;
            double best = -INFINITY;
            for (const auto& t : tris) {
                const Vec2 &pa = at(t[0]), &pb = at(t[1]), &pc = at(t[2]);
                const double whole = area2(pa, pb, pc);
                if (!(whole > 0)) continue;
                const double la = area2(q, pb, pc) / whole, lb = area2(pa, q, pc) / whole;
                const double lc = 1 - la - lb;
                const double low = std::min({la, lb, lc});
                if (low <= best) continue;
                best = low;
                const double ca = std::max(la, 0.0), cb = std::max(lb, 0.0), cc = std::max(lc, 0.0);
                const double sum = ca + cb + cc;
                share_[0] = {t[0], ca / sum}, share_[1] = {t[1], cb / sum};
                share_[2] = {t[2], cc / sum};
                count_ = 3;
            }
            if (count_ == 0) return kUnlimited; // no triangle faces the average plane's way
        }
        double e = 0;
        for (int i = 0; i < count_; ++i)
            e += share_[i].weight * q_[s.v.idx()].sum2(point(share_[i].vertex));
        return std::sqrt(e / mean_area_);
    }

    // The cost of a fill is that of its triangle over v, sum_i l_i Q_v(p_i) with l the
    // barycentrics of v's projection: the least is the lowest triangle over v of the loop
    // lifted to those errors, in the star's frame with v at the origin.
    bool cheapest_triangle(const SurfaceMesh& m, const Star& s, std::array<int, 3>& out,
                           double& cost, const std::array<int, 3>* known) override {
        const int d = static_cast<int>(s.loop.size());
        if (s.feature || s.boundary || d > kLowestTriangleMaxPoints) return false;
        const Quadric& q = q_[s.v.idx()];
        double r[kLowestTriangleMaxPoints][2], err[kLowestTriangleMaxPoints];
        auto corner = [&](int i) { // v at the origin
            r[i][0] = s.loop2d[i].x - s.v2d.x, r[i][1] = s.loop2d[i].y - s.v2d.y;
        };
        LowestTriangle t;
        if (known) {
            for (int c : *known)
                corner(c), err[c] = q.sum2(m.mesh.point(s.loop[c]));
            triangle_at_origin(r, err, *known, t);
        } else {
            for (int i = 0; i < d; ++i)
                corner(i);
            for (int i = 0; i < d; ++i)
                err[i] = q.sum2(m.mesh.point(s.loop[i]));
            if (!lowest_triangle_at_origin(r, err, d, t)) return false;
        }
        // cost()'s share and price for a fill holding the triangle: v is inside it.
        out = t.corner;
        for (int e = 0; e < 3; ++e)
            share_[e] = {s.loop[out[e]].idx(), t.weight[e]};
        count_ = 3;
        cost = std::sqrt(std::max(0.0, t.value) / mean_area_);
        return true;
    }

    bool segment_cost(const SurfaceMesh& m, const Star& s, double& cost) override {
        if (!s.feature) return false;
        cost = this->cost(m, s, {}, kUnlimited); // the segment's ends alone
        return true;
    }

    // Every fill weighs Q_v at corners that are v's neighbours, with weights that sum to
    // one (the corners of the triangle over v, or a segment's two ends), so no fill costs
    // less than the cheapest neighbour: that neighbour's fan, meshoptimizer's collapse cost.
    double lower_bound(const SurfaceMesh& m, TriMesh::VertexHandle v) const override {
        const Quadric& q = q_[v.idx()];
        const TriMesh& mesh = m.mesh;
        double low = INFINITY;
        each_outgoing(mesh, v, [&](TriMesh::HalfedgeHandle h) {
            low = std::min(low, q.sum2(mesh.point(mesh.to_vertex_handle(h))));
            return true;
        });
        return std::isfinite(low) ? std::sqrt(low / mean_area_) : NAN;
    }

    void removed(const SurfaceMesh&, const Star& s, std::span<const TriMesh::FaceHandle>) override {
        const Quadric q = q_[s.v.idx()];
        if (keep_undo_) {
            Undo u{count_, {}};
            for (int i = 0; i < count_; ++i)
                u.before[i] = {share_[i].vertex, q_[share_[i].vertex]};
            undo_.push_back(u);
        }
        for (int i = 0; i < count_; ++i)
            q_[share_[i].vertex].add(q, share_[i].weight);
    }
    // The corners' quadrics as they were, not the share subtracted: exact, so a run after
    // undos prices as if the undone removals never happened.
    void keep_undo() override { keep_undo_ = true; }
    void unremoved(std::span<const TriMesh::FaceHandle>,
                   std::span<const TriMesh::FaceHandle>) override {
        if (undo_.empty()) return;
        const Undo& u = undo_.back();
        for (int i = 0; i < u.count; ++i)
            q_[u.before[i].first] = u.before[i].second;
        undo_.pop_back();
    }

  private:
    struct Share {
        int vertex;
        double weight;
    };
    double tol_;
    // Per vertex. Parallel rounds write only the loop vertices of removals at least three
    // edges apart, so no two threads touch one entry.
    HugeVector<Quadric> q_;
    double mean_area_ = 1;
    struct Undo {
        int count;
        std::array<std::pair<int, Quadric>, 3> before;
    };
    bool keep_undo_ = false;
    std::vector<Undo> undo_; // one per removal, with undo history kept
    // Of the last cost() call on this thread: where v's quadric goes. A removal is planned
    // and applied on one thread, so per thread is per removal.
    inline static thread_local Share share_[3]{};
    inline static thread_local int count_ = 0;
    inline static thread_local LoopIndex loop_index_;
};

} // namespace

std::unique_ptr<Criterion> make_quadric(double tolerance, const SurfaceMesh& m) {
    return std::make_unique<QuadricError>(tolerance, m);
}

} // namespace decimo
