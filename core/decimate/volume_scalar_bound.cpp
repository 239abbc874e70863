#include "decimate/volume_scalar_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace decimo {

namespace {

// Barycentric coordinates of p in tet abcd (signed volumes; the tet is positive).
std::array<double, 4> barycentric(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c,
                                  const Vec3d& d) {
    const double whole = tet_volume(a, b, c, d);
    return {tet_volume(p, b, c, d) / whole, tet_volume(a, p, c, d) / whole,
            tet_volume(a, b, p, d) / whole, tet_volume(a, b, c, p) / whole};
}

} // namespace

double VolumeScalarBound::error(const TetMesh& m, int v, std::span<const int> star,
                                std::span<const std::array<int, 4>> tets, double stop_above) {
    points_.assign(1, v);
    for (int t : star)
        if (static_cast<size_t>(t) < carried_.size())
            points_.insert(points_.end(), carried_[t].begin(), carried_[t].end());
    owner_.resize(points_.size());
    double worst = 0;
    for (size_t i = 0; i < points_.size(); ++i) {
        const Vec3d& p = m.points[points_[i]];
        // The tet that holds p: the one whose smallest barycentric coordinate is largest
        // (>= 0 inside; a point on a shared face may pick either side).
        double best = -std::numeric_limits<double>::infinity(), value = 0;
        for (size_t t = 0; t < tets.size(); ++t) {
            const auto& q = tets[t];
            const auto w =
                barycentric(p, m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
            const double inside = std::min({w[0], w[1], w[2], w[3]});
            if (inside > best) {
                best = inside, owner_[i] = static_cast<int>(t);
                value = w[0] * field_[q[0]] + w[1] * field_[q[1]] + w[2] * field_[q[2]] +
                        w[3] * field_[q[3]];
                // Inside this tet: the fill tiles the star, so no other holds p (on a face
                // they share, both interpolate the same value).
                if (inside >= 0) break;
            }
        }
        worst = std::max(worst, std::fabs(value - field_[points_[i]]));
        // Most fills the fallbacks price are refused, usually on an early point: the rest
        // would not change the answer (and owner_ serves only a fill that is accepted).
        if (worst > stop_above) return worst;
    }
    return worst;
}

void VolumeScalarBound::removed(std::span<const int> star, std::span<const int> fresh) {
    for (int t : star)
        if (static_cast<size_t>(t) < carried_.size()) carried_[t].clear();
    for (int t : fresh)
        if (static_cast<size_t>(t) >= carried_.size()) carried_.resize(t + 1);
    for (size_t i = 0; i < points_.size(); ++i)
        carried_[fresh[owner_[i]]].push_back(points_[i]);
}

std::vector<std::vector<int>> VolumeScalarBound::carried(std::span<const int> tets) const {
    std::vector<std::vector<int>> out;
    for (int t : tets)
        out.push_back(static_cast<size_t>(t) < carried_.size() ? carried_[t] : std::vector<int>{});
    return out;
}

void VolumeScalarBound::restore(std::span<const int> tets, std::span<const int> fresh,
                                const std::vector<std::vector<int>>& saved) {
    for (int t : fresh)
        if (static_cast<size_t>(t) < carried_.size()) carried_[t].clear();
    for (size_t i = 0; i < tets.size(); ++i) {
        if (static_cast<size_t>(tets[i]) >= carried_.size()) carried_.resize(tets[i] + 1);
        carried_[tets[i]] = saved[i];
    }
}

} // namespace decimo
