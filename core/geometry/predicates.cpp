#include "geometry/predicates.hpp"

#include "geometry/expansion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gmpxx.h>
#include <initializer_list>
#include <vector>

namespace decimo {

namespace {

using detail::kEpsilon;
using detail::sign_of;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;

// thread_local so several decimators may run in parallel threads.
thread_local PredicateCounters counters;

int sign_of(const mpq_class& v) {
    return sgn(v);
}

// Expansion arithmetic is exact while no product of four differences under- or overflows.
// Coordinates within [1e-30, 1e30] (or zero) keep every component of every intermediate
// far from both ends of the double range; anything else takes the GMP path.
bool in_expansion_range(std::initializer_list<double> coords) {
    for (double c : coords) {
        const double m = std::fabs(c);
        if (m != 0 && !(m >= 1e-30 && m <= 1e30)) return false;
    }
    return true;
}

int orient2d_rational(const Vec2& a, const Vec2& b, const Vec2& c) {
    mpq_class acx = mpq_class(a.x) - c.x, bcx = mpq_class(b.x) - c.x;
    mpq_class acy = mpq_class(a.y) - c.y, bcy = mpq_class(b.y) - c.y;
    return sign_of(mpq_class(acx * bcy - acy * bcx));
}

int incircle_rational(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    mpq_class adx = mpq_class(a.x) - d.x, ady = mpq_class(a.y) - d.y;
    mpq_class bdx = mpq_class(b.x) - d.x, bdy = mpq_class(b.y) - d.y;
    mpq_class cdx = mpq_class(c.x) - d.x, cdy = mpq_class(c.y) - d.y;
    mpq_class alift = adx * adx + ady * ady;
    mpq_class blift = bdx * bdx + bdy * bdy;
    mpq_class clift = cdx * cdx + cdy * cdy;
    mpq_class det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                    clift * (adx * bdy - bdx * ady);
    return sign_of(det);
}

int orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
    ++counters.exact_orient2d;
    if (!in_expansion_range({a.x, a.y, b.x, b.y, c.x, c.y})) return orient2d_rational(a, b, c);
    using namespace expansion;
    const auto acx = difference(a.x, c.x), bcx = difference(b.x, c.x);
    const auto acy = difference(a.y, c.y), bcy = difference(b.y, c.y);
    return expansion::difference(product(acx, bcy), product(acy, bcx)).sign();
}

int incircle_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    ++counters.exact_incircle;
    if (!in_expansion_range({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}))
        return incircle_rational(a, b, c, d);
    using namespace expansion;
    const auto adx = difference(a.x, d.x), ady = difference(a.y, d.y);
    const auto bdx = difference(b.x, d.x), bdy = difference(b.y, d.y);
    const auto cdx = difference(c.x, d.x), cdy = difference(c.y, d.y);
    const auto alift = sum(product(adx, adx), product(ady, ady));
    const auto blift = sum(product(bdx, bdx), product(bdy, bdy));
    const auto clift = sum(product(cdx, cdx), product(cdy, cdy));
    const auto bc = expansion::difference(product(bdx, cdy), product(cdx, bdy));
    const auto ca = expansion::difference(product(cdx, ady), product(adx, cdy));
    const auto ab = expansion::difference(product(adx, bdy), product(bdx, ady));
    return sum(sum(product(alift, bc), product(blift, ca)), product(clift, ab)).sign();
}

// The 3D determinants multiply up to five differences (insphere's lift times a 3x3 minor);
// inputs within [1e-20, 1e20] keep every component of every product, the smallest error
// terms included, inside the normal range.
bool in_expansion_range_3d(const Vec3d* const* p, int n) {
    for (int i = 0; i < n; ++i)
        for (double c : {p[i]->x, p[i]->y, p[i]->z}) {
            const double m = std::fabs(c);
            if (m != 0 && !(m >= 1e-20 && m <= 1e20)) return false;
        }
    return true;
}

using Diff = expansion::Expansion<2>;

// p*q - r*s, exactly.
expansion::Expansion<16> minor2(const Diff& p, const Diff& q, const Diff& r, const Diff& s) {
    return expansion::difference(expansion::product(p, q), expansion::product(r, s));
}

// The 3x3 determinant of rows (x, y, z), expanded along the first row.
expansion::Expansion<192> det3(const std::array<Diff, 3>& r0, const std::array<Diff, 3>& r1,
                               const std::array<Diff, 3>& r2) {
    using namespace expansion;
    return sum(difference(product(minor2(r1[1], r2[2], r1[2], r2[1]), r0[0]),
                          product(minor2(r1[0], r2[2], r1[2], r2[0]), r0[1])),
               product(minor2(r1[0], r2[1], r1[1], r2[0]), r0[2]));
}

std::array<Diff, 3> differences(const Vec3d& p, const Vec3d& o) {
    return {expansion::difference(p.x, o.x), expansion::difference(p.y, o.y),
            expansion::difference(p.z, o.z)};
}

int orient3d_expansion(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    return det3(differences(a, d), differences(b, d), differences(c, d)).sign();
}

// Four lift-times-minor products of up to 9216 components each do not fit a stack frame
// comfortably; they live in per-thread buffers, allocated once.
struct InsphereScratch {
    std::vector<double> term[4], spare, part[2], total, small;
    InsphereScratch() {
        for (auto& t : term)
            t.resize(9216);
        spare.resize(9216);
        part[0].resize(2 * 9216);
        part[1].resize(2 * 9216);
        total.resize(4 * 9216);
        small.resize(2 * 192);
    }
};

int insphere_expansion(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d,
                       const Vec3d& e) {
    using namespace expansion;
    thread_local InsphereScratch s;
    const std::array<std::array<Diff, 3>, 4> r = {differences(a, e), differences(b, e),
                                                  differences(c, e), differences(d, e)};
    // det = -L0 D(1,2,3) + L1 D(0,2,3) - L2 D(0,1,3) + L3 D(0,1,2), rows relative to e.
    static constexpr int rows[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    int n[4];
    for (int i = 0; i < 4; ++i) {
        const auto lift = sum(sum(product(r[i][0], r[i][0]), product(r[i][1], r[i][1])),
                              product(r[i][2], r[i][2]));
        auto minor = det3(r[rows[i][0]], r[rows[i][1]], r[rows[i][2]]);
        if (i % 2 == 0) minor = negated(minor);
        n[i] = product_into(lift.v, lift.n, minor.v, minor.n, s.term[i].data(), s.spare.data(),
                            s.small.data());
    }
    const int n01 = sum_into(s.term[0].data(), n[0], s.term[1].data(), n[1], s.part[0].data());
    const int n23 = sum_into(s.term[2].data(), n[2], s.term[3].data(), n[3], s.part[1].data());
    const int nt = sum_into(s.part[0].data(), n01, s.part[1].data(), n23, s.total.data());
    const double top = s.total[nt - 1];
    return (top > 0) - (top < 0);
}

int orient3d_exact(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    ++counters.exact_orient3d;
    const Vec3d* p[4] = {&a, &b, &c, &d};
    if (in_expansion_range_3d(p, 4)) return orient3d_expansion(a, b, c, d);
    mpq_class adx = mpq_class(a.x) - d.x, ady = mpq_class(a.y) - d.y, adz = mpq_class(a.z) - d.z;
    mpq_class bdx = mpq_class(b.x) - d.x, bdy = mpq_class(b.y) - d.y, bdz = mpq_class(b.z) - d.z;
    mpq_class cdx = mpq_class(c.x) - d.x, cdy = mpq_class(c.y) - d.y, cdz = mpq_class(c.z) - d.z;
    mpq_class det = adx * (bdy * cdz - bdz * cdy) + bdx * (cdy * adz - cdz * ady) +
                    cdx * (ady * bdz - adz * bdy);
    return sign_of(det);
}

int insphere_exact(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e) {
    ++counters.exact_insphere;
    const Vec3d* q[5] = {&a, &b, &c, &d, &e};
    if (in_expansion_range_3d(q, 5)) return insphere_expansion(a, b, c, d, e);
    std::array<const Vec3d*, 4> p = {&a, &b, &c, &d};
    std::array<std::array<mpq_class, 4>, 4> m;
    for (int i = 0; i < 4; ++i) {
        mpq_class x = mpq_class(p[i]->x) - e.x, y = mpq_class(p[i]->y) - e.y,
                  z = mpq_class(p[i]->z) - e.z;
        m[i] = {x, y, z, x * x + y * y + z * z};
    }
    // 4x4 determinant by expansion over the lift column; minors are 3x3 orientation terms.
    auto det3 = [&](int r0, int r1, int r2) {
        return mpq_class(m[r0][0] * (m[r1][1] * m[r2][2] - m[r1][2] * m[r2][1]) -
                         m[r0][1] * (m[r1][0] * m[r2][2] - m[r1][2] * m[r2][0]) +
                         m[r0][2] * (m[r1][0] * m[r2][1] - m[r1][1] * m[r2][0]));
    };
    mpq_class det = -m[0][3] * det3(1, 2, 3) + m[1][3] * det3(0, 2, 3) - m[2][3] * det3(0, 1, 3) +
                    m[3][3] * det3(0, 1, 2);
    return sign_of(det);
}

} // namespace

namespace exact {
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
    return orient2d_exact(a, b, c);
}
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    return incircle_exact(a, b, c, d);
}
int orient3d(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    return -orient3d_exact(a, b, c, d);
}
int insphere(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e) {
    return -insphere_exact(a, b, c, d, e);
}
} // namespace exact

PredicateCounters& predicate_counters() {
    return counters;
}

namespace detail {

int orient2d_uncertain(const Vec2& a, const Vec2& b, const Vec2& c) {
    // Both products zero means the determinant is zero, but only if a factor of each is
    // zero: a product of nonzero differences may merely have underflowed.
    if ((a.x == c.x || b.y == c.y) && (a.y == c.y || b.x == c.x)) return 0;
    return orient2d_exact(a, b, c);
}

int incircle_uncertain(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    return incircle_exact(a, b, c, d);
}

} // namespace detail

int orient3d(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
    double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
    double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
    double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    double cdxady = cdx * ady, adxcdy = adx * cdy;
    double adxbdy = adx * bdy, bdxady = bdx * ady;
    double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                       (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                       (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
    double bound = kOrient3dBound * permanent;
    // Shewchuk's sign convention: positive when d is below the plane of counter-clockwise
    // a, b, c. We flip it so that positive means "positively oriented tetrahedron" in the
    // usual right-handed sense (d above the counter-clockwise triangle a, b, c).
    if ((det > bound || -det > bound) &&
        detail::filter_safe(adx, bdx, cdx, ady, bdy, cdy, adz, bdz, cdz))
        return -sign_of(det);
    return -orient3d_exact(a, b, c, d);
}

int insphere(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e) {
    double aex = a.x - e.x, bex = b.x - e.x, cex = c.x - e.x, dex = d.x - e.x;
    double aey = a.y - e.y, bey = b.y - e.y, cey = c.y - e.y, dey = d.y - e.y;
    double aez = a.z - e.z, bez = b.z - e.z, cez = c.z - e.z, dez = d.z - e.z;
    double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey;
    double cd = cex * dey - dex * cey, da = dex * aey - aex * dey;
    double ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
    double abc = aez * bc - bez * ac + cez * ab;
    double bcd = bez * cd - cez * bd + dez * bc;
    double cda = cez * da + dez * ac + aez * cd;
    double dab = dez * ab + aez * bd + bez * da;
    double alift = aex * aex + aey * aey + aez * aez;
    double blift = bex * bex + bey * bey + bez * bez;
    double clift = cex * cex + cey * cey + cez * cez;
    double dlift = dex * dex + dey * dey + dez * dez;
    double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
    auto fa = [](double v) { return std::fabs(v); };
    double permanent =
        ((fa(cex * dey) + fa(dex * cey)) * fa(bez) + (fa(dex * bey) + fa(bex * dey)) * fa(cez) +
         (fa(bex * cey) + fa(cex * bey)) * fa(dez)) *
            alift +
        ((fa(dex * aey) + fa(aex * dey)) * fa(cez) + (fa(aex * cey) + fa(cex * aey)) * fa(dez) +
         (fa(cex * dey) + fa(dex * cey)) * fa(aez)) *
            blift +
        ((fa(aex * bey) + fa(bex * aey)) * fa(dez) + (fa(bex * dey) + fa(dex * bey)) * fa(aez) +
         (fa(dex * aey) + fa(aex * dey)) * fa(bez)) *
            clift +
        ((fa(bex * cey) + fa(cex * bey)) * fa(aez) + (fa(cex * aey) + fa(aex * cey)) * fa(bez) +
         (fa(aex * bey) + fa(bex * aey)) * fa(cez)) *
            dlift;
    double bound = kInsphereBound * permanent;
    // Shewchuk's insphere is positive for e inside when orient3d (his sign) is positive,
    // i.e. for our negatively oriented order. Flip so that "inside" is positive for our
    // positively oriented tetrahedra.
    if ((det > bound || -det > bound) &&
        detail::filter_safe(aex, bex, cex, dex, aey, bey, cey, dey, aez, bez, cez, dez))
        return -sign_of(det);
    return -insphere_exact(a, b, c, d, e);
}

namespace {

// Indices 0..N-1 ordered by decreasing perturbation id: the largest id's lift dominates.
template <size_t N> std::array<int, N> by_decreasing_id(const std::array<int64_t, N>& ids) {
    std::array<int, N> order;
    for (size_t i = 0; i < N; ++i)
        order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int l, int r) { return ids[l] > ids[r]; });
    return order;
}

} // namespace

namespace detail {

int incircle_tie(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int64_t ia, int64_t ib,
                 int64_t ic, int64_t id) {
    // Lift point i by eps_i, eps growing with the id, so the largest id dominates. The
    // derivative of the 4x4 lifted determinant with respect to each lift is +-orient2d of
    // the three other points (signs from the cofactor expansion along the lift column).
    for (int which : by_decreasing_id<4>({ia, ib, ic, id})) {
        int o = 0;
        switch (which) {
        case 0:
            o = orient2d(b, c, d);
            break;
        case 1:
            o = -orient2d(a, c, d);
            break;
        case 2:
            o = orient2d(a, b, d);
            break;
        case 3:
            o = -orient2d(a, b, c);
            break;
        }
        if (o != 0) return o;
    }
    return 0;
}

} // namespace detail

int insphere_sos(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e,
                 int64_t ia, int64_t ib, int64_t ic, int64_t id, int64_t ie) {
    int s = insphere(a, b, c, d, e);
    if (s != 0) return s;
    // Same lifting argument as in 2D: raising e's lift moves it outside, so the derivative
    // is -orient3d(a, b, c, d); the other terms follow by swapping e with that point.
    for (int which : by_decreasing_id<5>({ia, ib, ic, id, ie})) {
        int o = 0;
        switch (which) {
        case 0:
            o = -orient3d(b, c, d, e);
            break;
        case 1:
            o = orient3d(a, c, d, e);
            break;
        case 2:
            o = -orient3d(a, b, d, e);
            break;
        case 3:
            o = orient3d(a, b, c, e);
            break;
        case 4:
            o = -orient3d(a, b, c, d);
            break;
        }
        if (o != 0) return o;
    }
    return 0;
}

} // namespace decimo
