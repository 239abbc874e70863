// lowest_triangle_at_origin against every triple, on point sets round the origin as a
// removed vertex's loop is, on sets in no order (its fallback), and on ties; and
// triangle_at_origin, given the triangle found, giving the same answer bit for bit.
#include "geometry/lowest_triangle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace decimo;

namespace {

// The least interpolated value at the origin over every triangle i < j < k that turns
// counter-clockwise and holds it, or NaN. Round the origin in order that is every triangle
// holding it.
double least_by_every_triple(const double (*r)[2], const double* e, int d) {
    double best = NAN;
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j < d; ++j)
            for (int k = j + 1; k < d; ++k) {
                const double* p[3] = {r[i], r[j], r[k]};
                const double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                                    (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
                if (!(area > 0)) continue;
                double l[3], sum = 0;
                for (int c = 0; c < 3; ++c) {
                    const double *a = p[(c + 1) % 3], *b = p[(c + 2) % 3];
                    l[c] = (a[0] * b[1] - a[1] * b[0]) / area;
                    sum += l[c];
                }
                if (std::min({l[0], l[1], l[2]}) < 0) continue;
                const double value = (l[0] * e[i] + l[1] * e[j] + l[2] * e[k]) / sum;
                if (!(value >= best)) best = value;
            }
    return best;
}

// d points at increasing angles once round the origin, each gap under half a turn.
void loop_round_origin(std::mt19937& rng, int d, double (*r)[2]) {
    std::uniform_real_distribution<double> jitter(0.2, 1.0), radius(0.3, 2.0);
    double angles[kLowestTriangleMaxPoints], total = 0;
    for (int i = 0; i < d; ++i)
        total += angles[i] = jitter(rng);
    double at = jitter(rng);
    for (int i = 0; i < d; ++i) {
        at += 2 * M_PI * angles[i] / total;
        const double len = radius(rng);
        r[i][0] = len * std::cos(at), r[i][1] = len * std::sin(at);
    }
}

void expect_lowest(const double (*r)[2], const double* e, int d, const char* what) {
    LowestTriangle t;
    const double want = least_by_every_triple(r, e, d);
    ASSERT_EQ(lowest_triangle_at_origin(r, e, d, t), !std::isnan(want)) << what;
    if (std::isnan(want)) return;
    EXPECT_NEAR(t.value, want, 1e-12 * (1 + std::fabs(want))) << what << ", d " << d;
    EXPECT_LT(t.corner[0], t.corner[1]);
    EXPECT_LT(t.corner[1], t.corner[2]);
    // The weights are the origin's barycentrics in the named triangle, and price it.
    double x = 0, y = 0, sum = 0, value = 0;
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(t.weight[c], 0);
        x += t.weight[c] * r[t.corner[c]][0], y += t.weight[c] * r[t.corner[c]][1];
        sum += t.weight[c], value += t.weight[c] * e[t.corner[c]];
    }
    EXPECT_NEAR(sum, 1, 1e-12);
    EXPECT_NEAR(x, 0, 1e-12);
    EXPECT_NEAR(y, 0, 1e-12);
    EXPECT_NEAR(value, t.value, 1e-12 * (1 + value));
    // The triangle priced again as a plan does when its pricing found it: exactly the same,
    // or a removal would choose differently from its price.
    LowestTriangle again;
    triangle_at_origin(r, e, t.corner, again);
    EXPECT_EQ(again.corner, t.corner) << what;
    EXPECT_EQ(again.weight, t.weight) << what << ", d " << d;
    EXPECT_EQ(again.value, t.value) << what << ", d " << d;
}

} // namespace

TEST(LowestTriangle, IsTheLowestOfEveryTripleRoundTheOrigin) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(0.0, 1.0);
    double r[kLowestTriangleMaxPoints][2], e[kLowestTriangleMaxPoints];
    for (int trial = 0; trial < 4000; ++trial) {
        const int d = 3 + trial % (kLowestTriangleMaxPoints - 2);
        loop_round_origin(rng, d, r);
        for (int i = 0; i < d; ++i)
            e[i] = value(rng);
        expect_lowest(r, e, d, "round the origin");
    }
}

TEST(LowestTriangle, IsTheLowestOfEveryTripleInAnyOrder) {
    // A loop with a stretch reversed does not wind once round the origin in order: the
    // walk has no start, and every counter-clockwise triple is tried.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> value(0.0, 1.0);
    double r[kLowestTriangleMaxPoints][2], e[kLowestTriangleMaxPoints];
    for (int trial = 0; trial < 1000; ++trial) {
        const int d = 4 + trial % (kLowestTriangleMaxPoints - 3);
        loop_round_origin(rng, d, r);
        for (int i = 0; i < d; ++i)
            e[i] = value(rng);
        std::reverse(r + 1, r + 3);
        std::reverse(e + 1, e + 3);
        expect_lowest(r, e, d, "out of order");
    }
    // Twice round the origin, every step counter-clockwise by less than half a turn.
    for (int trial = 0; trial < 500; ++trial) {
        const int d = 5 + trial % (kLowestTriangleMaxPoints - 4);
        std::uniform_real_distribution<double> radius(0.3, 2.0);
        for (int i = 0; i < d; ++i) {
            const double at = 4 * M_PI * (i + 0.3 * value(rng)) / d, len = radius(rng);
            r[i][0] = len * std::cos(at), r[i][1] = len * std::sin(at), e[i] = value(rng);
        }
        expect_lowest(r, e, d, "twice round");
    }
}

TEST(LowestTriangle, TiesAndFlatValuesGiveATriangleHoldingTheOrigin) {
    std::mt19937 rng(3);
    double r[kLowestTriangleMaxPoints][2], e[kLowestTriangleMaxPoints];
    for (int trial = 0; trial < 500; ++trial) {
        const int d = 3 + trial % (kLowestTriangleMaxPoints - 2);
        loop_round_origin(rng, d, r);
        // All equal (a flat star's errors), then a plane (every triangle ties).
        for (int i = 0; i < d; ++i)
            e[i] = trial % 2 ? 0.0 : 1 + 0.5 * r[i][0] - 0.25 * r[i][1];
        expect_lowest(r, e, d, "ties");
    }
}

TEST(LowestTriangle, NoTriangleWhenTheOriginIsOutside) {
    const double r[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    const double e[4] = {0, 0, 0, 0};
    LowestTriangle t;
    EXPECT_FALSE(lowest_triangle_at_origin(r, e, 4, t));
}
