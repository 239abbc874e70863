// Geometric predicates: exact signs for orientation and in-circle/in-sphere tests.
//
// Each predicate first evaluates the determinant in double precision and trusts the
// sign when it exceeds a forward error bound (Shewchuk's stage-A bounds); otherwise it
// recomputes the determinant exactly. Inputs are doubles, which are exact dyadic rationals,
// so the exact result is the true sign. The planar predicates recompute with floating-point
// expansions on the stack (expansion.hpp: no allocation, a run must not allocate), the 3D
// ones and out-of-range planar input with GMP rationals.
//
// The *_sos variants add a symbolic perturbation keyed on global vertex ids: every point
// is lifted by an infinitesimal weight that grows with its id, so four co-circular points
// (five co-spherical) never tie. Because the perturbation depends only on the ids, the
// global Delaunay triangulation and every local re-tessellation agree on how ties break.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

namespace decimo {

struct Vec2 {
    double x = 0, y = 0;
};

// > 0 if a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear. Returns -1, 0 or +1.
inline int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

// > 0 if d lies strictly inside the circle through a, b, c (given counter-clockwise).
inline int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// incircle with the symbolic perturbation; never returns 0 when orient2d(a, b, c) != 0.
inline int incircle_sos(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int64_t ia,
                        int64_t ib, int64_t ic, int64_t id);

// The filters trust a floating-point sign only where no product underflows or overflows,
// which the forms above check on every call, at a cost like the determinant's own. A
// caller that runs many predicates on one small point set checks its coordinates once
// here and, if they pass, calls the *_in_range forms, which skip that check.
inline bool in_filter_range(std::span<const Vec2> points);
inline int orient2d_in_range(const Vec2& a, const Vec2& b, const Vec2& c);
inline int incircle_sos_in_range(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                                 int64_t ia, int64_t ib, int64_t ic, int64_t id);

struct Vec3d {
    double x = 0, y = 0, z = 0;
};

// > 0 if d lies below the plane through a, b, c seen counter-clockwise from above, i.e. the
// tetrahedron (a, b, c, d) is positively oriented in the sense of Shewchuk's orient3d.
int orient3d(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);

// > 0 if e lies strictly inside the sphere through a, b, c, d (with orient3d(a,b,c,d) > 0).
int insphere(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e);

int insphere_sos(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e,
                 int64_t ia, int64_t ib, int64_t ic, int64_t id, int64_t ie);

// The exact fallbacks alone, for tests that check the filter against them.
namespace exact {
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
int orient3d(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);
int insphere(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& e);
} // namespace exact

// How often the exact fallback ran; for the benchmark and for tests that the filter works.
struct PredicateCounters {
    uint64_t exact_orient2d = 0, exact_incircle = 0, exact_orient3d = 0, exact_insphere = 0;
};
PredicateCounters& predicate_counters();

// The planar predicates run tens of times per removal, so their floating-point filters are
// inline here; only the rare uncertain cases call out to the exact code.
namespace detail {
constexpr double kEpsilon = 1.1102230246251565e-16; // 2^-53
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
int orient2d_uncertain(const Vec2& a, const Vec2& b, const Vec2& c);
int incircle_uncertain(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
int incircle_tie(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int64_t ia, int64_t ib,
                 int64_t ic, int64_t id);
inline int sign_of(double v) {
    return (v > 0) - (v < 0);
}
// The filters' error bounds assume every rounding is relative, i.e. that no product
// underflows into the subnormal range or overflows. With every coordinate difference zero
// or within [2^-150, 2^150], products of up to five of them (insphere's degree), and the
// differences of such products, stay normal; outside it the predicates take the exact path.
inline bool filter_safe(double d) {
    const double m = std::fabs(d);
    return m == 0 || (m >= 0x1p-150 && m <= 0x1p150);
}
template <class... D> inline bool filter_safe(double d, D... rest) {
    return filter_safe(d) && filter_safe(rest...);
}
} // namespace detail

namespace detail {
template <bool kCheckRange> inline int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
    const double acx = a.x - c.x, bcy = b.y - c.y, acy = a.y - c.y, bcx = b.x - c.x;
    double detleft = acx * bcy;
    double detright = acy * bcx;
    double det = detleft - detright;
    double bound = kOrient2dBound * (std::fabs(detleft) + std::fabs(detright));
    if ((det > bound || -det > bound) && (!kCheckRange || filter_safe(acx, bcy, acy, bcx)))
        return sign_of(det);
    return orient2d_uncertain(a, b, c);
}

template <bool kCheckRange>
inline int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
    double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
    double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    double alift = adx * adx + ady * ady;
    double cdxady = cdx * ady, adxcdy = adx * cdy;
    double blift = bdx * bdx + bdy * bdy;
    double adxbdy = adx * bdy, bdxady = bdx * ady;
    double clift = cdx * cdx + cdy * cdy;
    double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                       (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                       (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
    double bound = kIncircleBound * permanent;
    if ((det > bound || -det > bound) &&
        (!kCheckRange || filter_safe(adx, bdx, cdx, ady, bdy, cdy)))
        return sign_of(det);
    return incircle_uncertain(a, b, c, d);
}
} // namespace detail

inline int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
    return detail::orient2d<true>(a, b, c);
}

inline int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    return detail::incircle<true>(a, b, c, d);
}

inline int incircle_sos(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int64_t ia,
                        int64_t ib, int64_t ic, int64_t id) {
    int s = incircle(a, b, c, d);
    return s != 0 ? s : detail::incircle_tie(a, b, c, d, ia, ib, ic, id);
}

// A coordinate that is 0 or of magnitude in [2^-97, 2^149] is a multiple of 2^-149 (its
// last bit is worth at least that), so the difference of two such is 0 or at least 2^-149,
// and at most 2^150: the range filter_safe asks of every difference.
inline bool in_filter_range(std::span<const Vec2> points) {
    bool ok = true;
    for (const Vec2& p : points)
        for (double c : {p.x, p.y}) {
            const double m = std::fabs(c);
            ok &= (m == 0) | ((m >= 0x1p-97) & (m <= 0x1p149));
        }
    return ok;
}

inline int orient2d_in_range(const Vec2& a, const Vec2& b, const Vec2& c) {
    return detail::orient2d<false>(a, b, c);
}

inline int incircle_sos_in_range(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                                 int64_t ia, int64_t ib, int64_t ic, int64_t id) {
    int s = detail::incircle<false>(a, b, c, d);
    return s != 0 ? s : detail::incircle_tie(a, b, c, d, ia, ib, ic, id);
}

} // namespace decimo
