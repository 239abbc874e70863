// The filtered predicates against GMP rationals on near-degenerate inputs at scales from
// 1e-150 to 1e150: where products of coordinate differences under- or overflow, the
// filters' error bounds no longer hold and the predicates must take the exact path.
#include "geometry/predicates.hpp"
#include "gmp_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>

using namespace decimo;
using namespace decimo::testing;

namespace {

// Cases per predicate and scale; the sanitizer build may lower it (DECIMO_PREDICATE_CASES).
int case_count() {
    if (const char* s = std::getenv("DECIMO_PREDICATE_CASES")) return std::atoi(s);
    return 100000;
}

const double kScales[] = {1e-150, 1e-100, 1e-80, 1e-64, 1e-30, 1.0, 1e30, 1e64, 1e100, 1e150};

struct Generator {
    std::mt19937_64 rng;
    double scale;
    std::uniform_real_distribution<double> unit{-1.0, 1.0};
    std::uniform_int_distribution<int> ulps{-2, 2};

    double jitter(double v) {
        for (int u = ulps(rng); u != 0; u += u > 0 ? -1 : 1)
            v = std::nextafter(v, u > 0 ? HUGE_VAL : -HUGE_VAL);
        return v;
    }
    double coord() { return scale * unit(rng); }
    // Half the cases leave the computed degenerate point as rounded, half move it by ulps.
    bool move(int k) const { return k % 2 == 1; }
    // Case k: four points on one circle as rounded, the first three counter-clockwise, the
    // fourth moved by ulps in half the cases.
    void cocircular(int k, Vec2 (&p)[4]) {
        const double cx = coord(), cy = coord(), r = scale * (0.1 + std::fabs(unit(rng)));
        for (auto& q : p) {
            const double t = 3.14159 * unit(rng);
            q = {cx + r * std::cos(t), cy + r * std::sin(t)};
        }
        if (orient2d(p[0], p[1], p[2]) < 0) std::swap(p[0], p[1]);
        if (move(k)) p[3] = {jitter(p[3].x), jitter(p[3].y)};
    }
};

} // namespace

TEST(PredicateScales, UnderflowedProductsAreNotZero) {
    // Both products underflow to 0 in double; the determinant is 1e-340 > 0.
    EXPECT_EQ(orient2d({1e-170, 0}, {0, 1e-170}, {0, 0}), 1);
    EXPECT_EQ(orient2d({0, 1e-170}, {1e-170, 0}, {0, 0}), -1);
    EXPECT_EQ(orient3d({1e-110, 0, 0}, {0, 1e-110, 0}, {0, 0, 1e-110}, {0, 0, 0}),
              sign_orient3d({1e-110, 0, 0}, {0, 1e-110, 0}, {0, 0, 1e-110}, {0, 0, 0}));
}

TEST(PredicateScales, Orient2dMatchesGmpOnNearlyCollinearPoints) {
    const int n = case_count();
    for (double s : kScales) {
        Generator g{std::mt19937_64(1), s};
        int bad = 0, zero = 0;
        for (int k = 0; k < n; ++k) {
            Vec2 a{g.coord(), g.coord()}, b{g.coord(), g.coord()};
            const double t = g.unit(g.rng);
            Vec2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            if (g.move(k)) c = {g.jitter(c.x), g.jitter(c.y)};
            const int want = sign_orient2d(a, b, c);
            bad += orient2d(a, b, c) != want;
            zero += want == 0;
        }
        EXPECT_EQ(bad, 0) << "scale " << s;
        EXPECT_LT(zero, n) << "scale " << s; // not all degenerate: signs are tested too
    }
}

TEST(PredicateScales, IncircleMatchesGmpOnNearlyCocircularPoints) {
    const int n = case_count();
    for (double s : kScales) {
        Generator g{std::mt19937_64(2), s};
        int bad = 0, zero = 0;
        for (int k = 0; k < n; ++k) {
            Vec2 p[4];
            g.cocircular(k, p);
            const int want = sign_incircle(p[0], p[1], p[2], p[3]);
            bad += incircle(p[0], p[1], p[2], p[3]) != want;
            zero += want == 0;
        }
        EXPECT_EQ(bad, 0) << "scale " << s;
        EXPECT_LT(zero, n) << "scale " << s;
    }
}

TEST(PredicateScales, Orient3dMatchesGmpOnNearlyCoplanarPoints) {
    const int n = case_count();
    for (double s : kScales) {
        Generator g{std::mt19937_64(3), s};
        int bad = 0;
        for (int k = 0; k < n; ++k) {
            Vec3d a{g.coord(), g.coord(), g.coord()}, b{g.coord(), g.coord(), g.coord()},
                c{g.coord(), g.coord(), g.coord()};
            const double u = g.unit(g.rng), v = g.unit(g.rng);
            Vec3d d{a.x + u * (b.x - a.x) + v * (c.x - a.x),
                    a.y + u * (b.y - a.y) + v * (c.y - a.y),
                    a.z + u * (b.z - a.z) + v * (c.z - a.z)};
            if (g.move(k)) d = {g.jitter(d.x), g.jitter(d.y), g.jitter(d.z)};
            bad += orient3d(a, b, c, d) != sign_orient3d(a, b, c, d);
        }
        EXPECT_EQ(bad, 0) << "scale " << s;
    }
}

TEST(PredicateScales, InsphereMatchesGmpOnNearlyCosphericalPoints) {
    const int n = case_count();
    for (double s : kScales) {
        Generator g{std::mt19937_64(4), s};
        int bad = 0, tested = 0;
        for (int k = 0; k < n; ++k) {
            const Vec3d c{g.coord(), g.coord(), g.coord()};
            const double r = s * (0.1 + std::fabs(g.unit(g.rng)));
            Vec3d p[5];
            for (auto& q : p) {
                const double z = g.unit(g.rng), t = 3.14159 * g.unit(g.rng);
                const double w = std::sqrt(std::max(0.0, 1 - z * z));
                q = {c.x + r * w * std::cos(t), c.y + r * w * std::sin(t), c.z + r * z};
            }
            const int o = sign_orient3d(p[0], p[1], p[2], p[3]);
            if (o == 0) continue; // insphere is defined for a proper tetrahedron only
            if (o < 0) std::swap(p[0], p[1]);
            if (g.move(k)) p[4] = {g.jitter(p[4].x), g.jitter(p[4].y), g.jitter(p[4].z)};
            bad += insphere(p[0], p[1], p[2], p[3], p[4]) !=
                   sign_insphere(p[0], p[1], p[2], p[3], p[4]);
            ++tested;
        }
        EXPECT_EQ(bad, 0) << "scale " << s;
        EXPECT_GT(tested, n * 9 / 10) << "scale " << s;
    }
}

// The *_in_range forms skip the range check, so in_filter_range must refuse every point set
// whose differences could under- or overflow; where it accepts, they must match GMP.
TEST(PredicateScales, InRangeFormsMatchGmpWhereverTheRangeCheckLetsThemRun) {
    const int n = case_count();
    int accepted_scales = 0;
    for (double s : kScales) {
        Generator g{std::mt19937_64(5), s};
        int bad = 0, accepted = 0;
        for (int k = 0; k < n; ++k) {
            Vec2 p[4];
            g.cocircular(k, p);
            if (!in_filter_range(p)) continue;
            ++accepted;
            const int in = sign_incircle(p[0], p[1], p[2], p[3]);
            const int sos = incircle_sos_in_range(p[0], p[1], p[2], p[3], 0, 1, 2, 3);
            bad +=
                (in != 0 && sos != in) || sos != incircle_sos(p[0], p[1], p[2], p[3], 0, 1, 2, 3);
            // Three of the points, made nearly collinear, for orient2d.
            const double t = g.unit(g.rng);
            Vec2 c{p[0].x + t * (p[1].x - p[0].x), p[0].y + t * (p[1].y - p[0].y)};
            if (g.move(k)) c = {g.jitter(c.x), g.jitter(c.y)};
            const Vec2 q[3] = {p[0], p[1], c};
            if (in_filter_range(q))
                bad += orient2d_in_range(p[0], p[1], c) != sign_orient2d(p[0], p[1], c);
        }
        EXPECT_EQ(bad, 0) << "scale " << s;
        // Coordinates near 1e-30 (2^-100) or 1e64 are outside the range; 1 and 1e30 inside.
        if (s == 1.0 || s == 1e30) {
            EXPECT_GT(accepted, n * 9 / 10) << "scale " << s;
        }
        if (s <= 1e-30 || s >= 1e64) {
            EXPECT_LT(accepted, n / 100) << "scale " << s;
        }
        accepted_scales += accepted > 0;
    }
    EXPECT_GE(accepted_scales, 2);
    // Zero is always in range; a lone tiny coordinate is not.
    const Vec2 zero[2] = {{0, 0}, {1, 0}}, tiny[2] = {{1e-40, 0}, {1, 0}};
    EXPECT_TRUE(in_filter_range(zero));
    EXPECT_FALSE(in_filter_range(tiny));
}
