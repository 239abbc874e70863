#include "mesh/tet_quality.hpp"

#include "geometry/vec3d_ops.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace decimo {

namespace {

double norm(const Vec3d& a) {
    return std::sqrt(dot(a, a));
}

} // namespace

DihedralRange dihedral_range(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    const Vec3d p[4] = {a, b, c, d};
    // Outward normal of the face opposite each vertex, oriented by the tet's sign rather
    // than face by face, so that a nearly flat tet still shows its angles near 0 and 180:
    // (p[i+1], p[i+2], p[i+3], p[i]) is an odd permutation of (p[i], ...), so the normal
    // below points towards p[i] exactly when (-1)^(i+1) times the volume is positive.
    const double volume = dot(sub(b, a), cross(sub(c, a), sub(d, a)));
    if (volume == 0) return {0, 180};
    Vec3d n[4];
    for (int i = 0; i < 4; ++i) {
        const Vec3d &u = p[(i + 1) % 4], &v = p[(i + 2) % 4], &w = p[(i + 3) % 4];
        n[i] = cross(sub(v, u), sub(w, u));
        if ((i % 2 ? volume : -volume) > 0) n[i] = {-n[i].x, -n[i].y, -n[i].z};
    }
    DihedralRange r;
    // The dihedral angle at the edge opposite edge (i, j) is between faces i and j.
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            const double len = norm(n[i]) * norm(n[j]);
            const double cosine = len > 0 ? std::clamp(-dot(n[i], n[j]) / len, -1.0, 1.0) : 1.0;
            const double deg = std::acos(cosine) * 180 / std::numbers::pi;
            r.min_deg = std::min(r.min_deg, deg);
            r.max_deg = std::max(r.max_deg, deg);
        }
    return r;
}

double radius_ratio(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    const Vec3d ab = sub(b, a), ac = sub(c, a), ad = sub(d, a);
    const double six_volume = std::fabs(dot(ab, cross(ac, ad)));
    const double area2 = norm(cross(ab, ac)) + norm(cross(ab, ad)) + norm(cross(ac, ad)) +
                         norm(cross(sub(c, b), sub(d, b))); // twice the surface area
    if (!(six_volume > 0) || !(area2 > 0)) return 0;
    const double inradius = six_volume / area2; // 3V / area
    // Circumradius: |a|^2 (b x c) + ... relative to a, over 12 V.
    const Vec3d num = {dot(ab, ab) * cross(ac, ad).x + dot(ac, ac) * cross(ad, ab).x +
                           dot(ad, ad) * cross(ab, ac).x,
                       dot(ab, ab) * cross(ac, ad).y + dot(ac, ac) * cross(ad, ab).y +
                           dot(ad, ad) * cross(ab, ac).y,
                       dot(ab, ab) * cross(ac, ad).z + dot(ac, ac) * cross(ad, ab).z +
                           dot(ad, ad) * cross(ab, ac).z};
    const double circumradius = norm(num) / (2 * six_volume);
    return std::clamp(3 * inradius / circumradius, 0.0, 1.0);
}

TetQuality tet_quality(const TetMesh& m) {
    TetQuality q;
    double sum = 0;
    for (size_t t = 0; t < m.tets.size(); ++t) {
        if (!m.alive[t]) continue;
        const auto& v = m.tets[t];
        const Vec3d &a = m.points[v[0]], &b = m.points[v[1]], &c = m.points[v[2]],
                    &d = m.points[v[3]];
        const DihedralRange r = dihedral_range(a, b, c, d);
        q.min_dihedral_deg = std::min(q.min_dihedral_deg, r.min_deg);
        q.max_dihedral_deg = std::max(q.max_dihedral_deg, r.max_deg);
        const double rr = radius_ratio(a, b, c, d);
        q.min_radius_ratio = std::min(q.min_radius_ratio, rr);
        sum += rr;
        ++q.radius_ratio_deciles[std::min(9, static_cast<int>(rr * 10))];
        ++q.tets;
    }
    q.mean_radius_ratio = q.tets ? sum / static_cast<double>(q.tets) : 0;
    return q;
}

} // namespace decimo
