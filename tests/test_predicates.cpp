#include "geometry/predicates.hpp"
#include "gmp_reference.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace decimo;

TEST(Predicates, Orient2dBasicAndCollinear) {
    EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
    EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
    EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
    // Collinear points whose coordinates are not exactly representable sums: only exact
    // arithmetic gets the zero right.
    EXPECT_EQ(orient2d({0.1, 0.1}, {0.2, 0.2}, {0.30000000000000004, 0.30000000000000004}), 0);
}

TEST(Predicates, Orient2dNearlyDegenerateMatchesExact) {
    // Shewchuk's classic: points near the line y = x perturbed by a few ulps.
    int disagreements = 0;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) {
            Vec2 a{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53}, b{12, 12}, c{24, 24};
            if (orient2d(a, b, c) != exact::orient2d(a, b, c)) ++disagreements;
        }
    EXPECT_EQ(disagreements, 0);
}

TEST(Predicates, IncircleExactlyCocircularIntegerGrid) {
    // The four corners of a unit grid cell are co-circular: incircle is exactly zero.
    EXPECT_EQ(incircle({0, 0}, {1, 0}, {1, 1}, {0, 1}), 0);
    EXPECT_EQ(incircle({0, 0}, {1, 0}, {1, 1}, {0.5, 0.5}), 1);
    EXPECT_EQ(incircle({0, 0}, {1, 0}, {1, 1}, {2, 2}), -1);
}

TEST(Predicates, IncircleOnComputedCircleMatchesExact) {
    // Points on a circle from cos/sin are only nearly co-circular; the filter must defer.
    std::vector<Vec2> p;
    for (int i = 0; i < 40; ++i) {
        double t = 2 * std::acos(-1.0) * i / 40;
        p.push_back({std::cos(t), std::sin(t)});
    }
    predicate_counters() = {};
    int mismatches = 0;
    for (int i = 0; i + 3 < 40; ++i)
        if (incircle(p[i], p[i + 1], p[i + 2], p[i + 3]) !=
            exact::incircle(p[i], p[i + 1], p[i + 2], p[i + 3]))
            ++mismatches;
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(predicate_counters().exact_incircle, 0u); // the fallback really ran
}

TEST(Predicates, FilterAgreesWithExactOnRandomInput) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 2000; ++k) {
        Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)}, d{u(rng), u(rng)};
        ASSERT_EQ(orient2d(a, b, c), exact::orient2d(a, b, c));
        ASSERT_EQ(incircle(a, b, c, d), exact::incircle(a, b, c, d));
        Vec3d p{u(rng), u(rng), u(rng)}, q{u(rng), u(rng), u(rng)}, r{u(rng), u(rng), u(rng)},
            s{u(rng), u(rng), u(rng)}, t{u(rng), u(rng), u(rng)};
        ASSERT_EQ(orient3d(p, q, r, s), exact::orient3d(p, q, r, s));
        ASSERT_EQ(insphere(p, q, r, s, t), exact::insphere(p, q, r, s, t));
    }
}

TEST(Predicates, Orient3dAndInsphereConventions) {
    Vec3d o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    EXPECT_EQ(orient3d(o, x, y, z), 1);
    EXPECT_EQ(orient3d(o, y, x, z), -1);
    EXPECT_EQ(insphere(o, x, y, z, {0.2, 0.2, 0.2}), 1);
    EXPECT_EQ(insphere(o, x, y, z, {3, 3, 3}), -1);
    // Unit cube corners are co-spherical.
    EXPECT_EQ(insphere(o, x, y, z, {1, 1, 1}), 0);
}

TEST(Predicates, PerturbationBreaksEveryTieConsistently) {
    Vec2 p[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int64_t id[4] = {3, 9, 4, 7};
    int s = incircle_sos(p[0], p[1], p[2], p[3], id[0], id[1], id[2], id[3]);
    EXPECT_NE(s, 0);
    // Exactly one diagonal of the co-circular square is Delaunay: if d is "inside" abc
    // (so diagonal b-d wins), then b is also "inside" cda, and vice versa.
    int t = incircle_sos(p[2], p[3], p[0], p[1], id[2], id[3], id[0], id[1]);
    EXPECT_NE(t, 0);
    EXPECT_EQ(s, t);
    // A cyclic relabelling of the same triangle gives the same answer.
    EXPECT_EQ(s, incircle_sos(p[1], p[2], p[0], p[3], id[1], id[2], id[0], id[3]));

    Vec3d c[5] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    int u = insphere_sos(c[0], c[1], c[2], c[3], c[4], 0, 1, 2, 3, 4);
    EXPECT_NE(u, 0);
    // Swapping two points of the tet flips orientation and the sign of insphere.
    EXPECT_EQ(-u, insphere_sos(c[1], c[0], c[2], c[3], c[4], 1, 0, 2, 3, 4));
}

TEST(Predicates, ExactPlanarPredicatesMatchRationalArithmetic) {
    // Inputs where the double filter gives up: grid cells (co-circular), the same cells
    // moved by a few ulps, points on a computed circle, all at several scales and offsets,
    // and a few outside the expansion range (the rational path).
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<int> ulps(-3, 3);
    int compared = 0, nonzero = 0;
    for (double scale : {1e-25, 1e-6, 1.0, 3e4, 1e20, 1e-200, 1e200})
        for (double offset : {0.0, 1.0, 12345.678})
            for (int k = 0; k < 300; ++k) {
                auto jitter = [&](double v) {
                    for (int u = ulps(rng); u != 0; u += u > 0 ? -1 : 1)
                        v = std::nextafter(v, u > 0 ? HUGE_VAL : -HUGE_VAL);
                    return v;
                };
                Vec2 p[4];
                if (k % 2 == 0) {
                    const double cell[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                    for (int i = 0; i < 4; ++i)
                        p[i] = {jitter(offset + scale * cell[i][0]),
                                jitter(offset + scale * cell[i][1])};
                } else {
                    for (int i = 0; i < 4; ++i) {
                        const double t = 0.7 * (k + 1) * (i + 1);
                        p[i] = {offset + scale * std::cos(t), offset + scale * std::sin(t)};
                    }
                }
                ASSERT_EQ(exact::incircle(p[0], p[1], p[2], p[3]),
                          decimo::testing::sign_incircle(p[0], p[1], p[2], p[3]))
                    << "scale " << scale << " offset " << offset << " case " << k;
                ASSERT_EQ(exact::orient2d(p[0], p[1], p[2]),
                          decimo::testing::sign_orient2d(p[0], p[1], p[2]));
                ASSERT_EQ(exact::orient2d(p[0], p[2], p[3]),
                          decimo::testing::sign_orient2d(p[0], p[2], p[3]));
                nonzero += exact::incircle(p[0], p[1], p[2], p[3]) != 0;
                ++compared;
            }
    // Both answers occur: the test would notice a predicate stuck at zero or never zero.
    EXPECT_GT(nonzero, compared / 4);
    EXPECT_LT(nonzero, compared);
}
