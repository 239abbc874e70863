// Geometric predicates: exact signs for orientation and in-circle/in-sphere tests.
//
// Each predicate first evaluates the determinant in double precision and trusts the
// sign when it exceeds a forward error bound (Shewchuk's stage-A bounds); otherwise it
// recomputes the determinant exactly with GMP rationals. Inputs are doubles, which are
// exact dyadic rationals, so the exact result is the true sign.
//
// The *_sos variants add a symbolic perturbation keyed on global vertex ids: every point
// is lifted by an infinitesimal weight that grows with its id, so four co-circular points
// (five co-spherical) never tie. Because the perturbation depends only on the ids, the
// global Delaunay triangulation and every local re-tessellation agree on how ties break.
#pragma once

#include <cstdint>

namespace decimo {

struct Vec2 {
    double x = 0, y = 0;
};

// > 0 if a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear. Returns -1, 0 or +1.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

// > 0 if d lies strictly inside the circle through a, b, c (given counter-clockwise).
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// incircle with the symbolic perturbation; never returns 0 when orient2d(a, b, c) != 0.
int incircle_sos(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int64_t ia, int64_t ib,
                 int64_t ic, int64_t id);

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

} // namespace decimo
