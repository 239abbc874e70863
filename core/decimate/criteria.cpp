#include "decimate/criteria.hpp"

#include "geometry/triangle_bvh.hpp"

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
    auto d = [](const Vec3& q) { return Vec3d{q[0], q[1], q[2]}; };
    return point_triangle_distance2(d(p), d(a), d(b), d(c));
}

} // namespace decimo
