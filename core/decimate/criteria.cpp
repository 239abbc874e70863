#include "decimate/criteria.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

namespace {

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
    double value(const SurfaceMesh&, const Star& s) const override { return s.plane_distance; }
    bool accepts(const SurfaceMesh&, const Star& s) const override {
        return s.plane_distance <= tol_;
    }

  private:
    double tol_;
};

class OriginalDistance final : public Criterion {
  public:
    OriginalDistance(double tol, const SurfaceMesh& m)
        : tol2_(tol * tol), carried_(m.mesh.n_faces()) {}
    std::string name() const override { return "original"; }
    double value(const SurfaceMesh&, const Star& s) const override { return s.plane_distance; }
    bool accepts(const SurfaceMesh&, const Star& s) const override {
        return s.plane_distance * s.plane_distance <= tol2_;
    }

    bool accepts_result(const SurfaceMesh& m, const Star& s, NewTriangles tris) override {
        points_.clear();
        points_.push_back(s.v.idx());
        for (auto f : s.faces) {
            const auto& c = carried_[f.idx()];
            points_.insert(points_.end(), c.begin(), c.end());
        }
        owner_.resize(points_.size());
        for (size_t i = 0; i < points_.size(); ++i) {
            const Vec3& p = m.mesh.point(TriMesh::VertexHandle(points_[i]));
            double best = kUnlimited;
            for (size_t t = 0; t < tris.size(); ++t) {
                double d2 =
                    point_triangle_distance2(p, m.mesh.point(TriMesh::VertexHandle(tris[t][0])),
                                             m.mesh.point(TriMesh::VertexHandle(tris[t][1])),
                                             m.mesh.point(TriMesh::VertexHandle(tris[t][2])));
                if (d2 < best) best = d2, owner_[i] = static_cast<int>(t);
            }
            if (best > tol2_) return false;
        }
        return true;
    }

    void removed(const SurfaceMesh&, const Star& s,
                 std::span<const TriMesh::FaceHandle> fresh) override {
        for (auto f : s.faces) {
            carried_[f.idx()].clear();
            carried_[f.idx()].shrink_to_fit();
        }
        for (auto f : fresh)
            if (static_cast<size_t>(f.idx()) >= carried_.size()) carried_.resize(f.idx() + 1);
        for (size_t i = 0; i < points_.size(); ++i)
            carried_[fresh[owner_[i]].idx()].push_back(points_[i]);
    }

  private:
    double tol2_;
    std::vector<std::vector<int>> carried_; // per face index: removed original vertices
    std::vector<int> points_, owner_;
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
std::unique_ptr<Criterion> make_original(double t, const SurfaceMesh& m) {
    return std::make_unique<OriginalDistance>(t, m);
}
std::unique_ptr<Criterion> make_scalar(double t, std::vector<double> f) {
    return std::make_unique<ScalarField>(t, std::move(f));
}

double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Ericson, Real-Time Collision Detection 5.1.5: closest point by Voronoi regions.
    Vec3 ab = b - a, ac = c - a, ap = p - a;
    double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return ap.sqrnorm();
    Vec3 bp = p - b;
    double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return bp.sqrnorm();
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        double v = d1 / (d1 - d3);
        return (p - (a + v * ab)).sqrnorm();
    }
    Vec3 cp = p - c;
    double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return cp.sqrnorm();
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        double w = d2 / (d2 - d6);
        return (p - (a + w * ac)).sqrnorm();
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + w * (c - b))).sqrnorm();
    }
    double denom = 1.0 / (va + vb + vc);
    double v = vb * denom, w = vc * denom;
    return (p - (a + ab * v + ac * w)).sqrnorm();
}

} // namespace decimo
