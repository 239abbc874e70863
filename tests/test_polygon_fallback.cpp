// The constrained fallback on large loops: a triangulation of the polygon (d - 2 positive
// triangles tiling its area) that is constrained Delaunay, and a refusal for polygons
// that are not simple.
#include "decimate/polygon_fallback.hpp"
#include "geometry/simple_polygon.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>

using namespace decimo;

namespace {

std::vector<Vec2> wavy_loop(int d) {
    std::vector<Vec2> p(d);
    for (int i = 0; i < d; ++i) {
        const double t = 2 * M_PI * i / d, r = 1 + 0.05 * std::sin(9.0 * t) + 0.02 * (i % 3);
        p[i] = {r * std::cos(t), r * std::sin(t)};
    }
    return p;
}

double twice_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

} // namespace

TEST(PolygonFallback, LargeWavyLoopGetsAConstrainedDelaunayTriangulation) {
    for (int d : {50, 777, 3000}) {
        const std::vector<Vec2> p = wavy_loop(d);
        std::vector<int64_t> ids(d);
        for (int i = 0; i < d; ++i)
            ids[i] = i;
        std::vector<std::array<int, 3>> tris;
        ASSERT_TRUE(triangulate_polygon(p, ids, tris)) << d;
        ASSERT_EQ(static_cast<int>(tris.size()), d - 2);
        double area = 0, polygon = 0;
        for (int i = 0; i < d; ++i)
            polygon += twice_area({0, 0}, p[i], p[(i + 1) % d]);
        std::map<std::pair<int, int>, int> opposite; // directed edge -> third vertex
        for (const auto& t : tris) {
            ASSERT_GT(orient2d(p[t[0]], p[t[1]], p[t[2]]), 0);
            area += twice_area(p[t[0]], p[t[1]], p[t[2]]);
            for (int k = 0; k < 3; ++k)
                ASSERT_TRUE(
                    opposite.emplace(std::pair{t[k], t[(k + 1) % 3]}, t[(k + 2) % 3]).second)
                    << "an edge used twice in one direction";
        }
        EXPECT_NEAR(area, polygon, 1e-9 * polygon);
        int interior = 0;
        for (const auto& [e, c] : opposite) {
            auto back = opposite.find({e.second, e.first});
            if (back == opposite.end()) continue; // a polygon edge
            ++interior;
            const int a = e.first, b = e.second, dd = back->second;
            EXPECT_LE(incircle_sos(p[a], p[b], p[c], p[dd], ids[a], ids[b], ids[c], ids[dd]), 0)
                << "edge " << a << "-" << b << " of the " << d << "-gon is not locally Delaunay";
        }
        EXPECT_EQ(interior, 2 * (d - 3));
    }
}

TEST(PolygonFallback, NonSimpleLoopsAreRefused) {
    std::vector<int64_t> ids = {0, 1, 2, 3, 4};
    std::vector<std::array<int, 3>> tris;
    // A bow tie, a loop that visits one point twice, a clockwise square.
    const std::vector<Vec2> bow = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    const std::vector<Vec2> touch = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {1, 1}};
    const std::vector<Vec2> cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    EXPECT_FALSE(triangulate_polygon(bow, std::span(ids).first(4), tris));
    EXPECT_FALSE(triangulate_polygon(touch, ids, tris));
    EXPECT_FALSE(triangulate_polygon(cw, std::span(ids).first(4), tris));
    EXPECT_TRUE(tris.empty());
    EXPECT_FALSE(is_simple_polygon(touch));
    std::vector<Vec2> big = wavy_loop(2000);
    std::swap(big[10], big[1500]); // two far edges now cross
    EXPECT_FALSE(is_simple_polygon(big));
}
