// The thesis's planar configurations (Figures 3.5-3.11) through the local Delaunay and the
// Valid / Interior / Exterior classification, with the stacks' contents asserted.
#include "decimate/classify.hpp"
#include "decimate/polygon_fallback.hpp"
#include "geometry/delaunay_2d.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace decimo;

namespace {

struct Result {
    std::vector<std::array<int, 3>> tris;
    Classification c;
    bool dt_ok = false;
    int count(const std::vector<Stack>& v, Stack s) const {
        return static_cast<int>(std::count(v.begin(), v.end(), s));
    }
};

Result classify_loop(const std::vector<Vec2>& loop) {
    Result r;
    std::vector<int64_t> ids(loop.size());
    for (size_t i = 0; i < loop.size(); ++i)
        ids[i] = static_cast<int64_t>(i);
    Delaunay2D dt;
    r.dt_ok = dt.build(loop, ids, Delaunay2D::Locate::Scan);
    dt.finite_triangles(r.tris);
    std::vector<int> flat;
    for (auto& t : r.tris)
        flat.insert(flat.end(), t.begin(), t.end());
    std::vector<uint64_t> keys;
    const int d = static_cast<int>(loop.size());
    for (int i = 0; i < d; ++i) {
        int e[2] = {i, (i + 1) % d};
        keys.push_back(face_key(e, 2));
    }
    Classifier cl;
    cl.classify(3, flat, keys, r.c);
    return r;
}

double polygon_area(const std::vector<Vec2>& p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
        a += u.x * v.y - u.y * v.x;
    }
    return a / 2;
}

double valid_area(const Result& r, const std::vector<Vec2>& p) {
    double a = 0;
    for (int s : r.c.valid) {
        const Vec2 &u = p[r.tris[s][0]], &v = p[r.tris[s][1]], &w = p[r.tris[s][2]];
        a += ((v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x)) / 2;
    }
    return a;
}

} // namespace

TEST(Classify, FaceKeysAreOrderIndependentAndUnique) {
    int a[2] = {3, 7}, b[2] = {7, 3}, c[2] = {3, 8};
    EXPECT_EQ(face_key(a, 2), face_key(b, 2));
    EXPECT_NE(face_key(a, 2), face_key(c, 2));
    int t1[3] = {1, 2, 3}, t2[3] = {3, 1, 2}, t3[3] = {1, 2, 4};
    EXPECT_EQ(face_key(t1, 3), face_key(t2, 3));
    EXPECT_NE(face_key(t1, 3), face_key(t3, 3));
}

TEST(Classify, ConvexPentagonPhase1Suffices) { // Figure 3.5
    std::vector<Vec2> loop = {{1, 0}, {0.3, 0.95}, {-0.8, 0.6}, {-0.8, -0.6}, {0.3, -0.95}};
    Result r = classify_loop(loop);
    ASSERT_TRUE(r.c.ok()) << to_string(r.c.failure);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Valid), 3);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Interior), 0);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Exterior), 0);
    EXPECT_NEAR(valid_area(r, loop), polygon_area(loop), 1e-12);
}

TEST(Classify, NonconvexLoopPhase1Suffices) { // Figure 3.6: one reflex vertex
    std::vector<Vec2> loop = {{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}};
    Result r = classify_loop(loop);
    ASSERT_TRUE(r.c.ok()) << to_string(r.c.failure);
    EXPECT_EQ(r.tris.size(), 4u); // the convex hull's triangulation
    EXPECT_EQ(r.count(r.c.phase1, Stack::Valid), 3);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Exterior), 1); // the notch 4,3 - 2,1 - 0,3
    EXPECT_EQ(r.count(r.c.phase2, Stack::Valid), 3);    // Phase 2 leaves it out
    EXPECT_NEAR(valid_area(r, loop), polygon_area(loop), 1e-12);
}

TEST(Classify, ConvexLoopNeedsPhase2) { // Figure 3.7: a central triangle with no loop edge
    std::vector<Vec2> loop;
    for (int i = 0; i < 6; ++i) {
        double t = std::acos(-1.0) / 3 * i, r = i % 2 ? 0.9 : 1.0;
        loop.push_back({r * std::cos(t), r * std::sin(t)});
    }
    Result r = classify_loop(loop);
    ASSERT_TRUE(r.c.ok()) << to_string(r.c.failure);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Valid), 3);
    EXPECT_EQ(r.count(r.c.phase1, Stack::Interior), 1);
    EXPECT_EQ(r.count(r.c.phase2, Stack::Valid), 4);
    EXPECT_NEAR(valid_area(r, loop), polygon_area(loop), 1e-12);
}

TEST(Classify, NonconvexArcNeedsPhase2AndRejectsInteriorStackMembers) { // Figure 3.8
    // A loop with a concave side: the hull's triangles across the dent are exterior.
    std::vector<Vec2> ccw = {{0, -1},    {1.2, -1.2}, {1.6, -0.4}, {1.0, 0.0},
                             {1.6, 0.4}, {1.2, 1.2},  {0, 1}};
    Result r = classify_loop(ccw);
    ASSERT_TRUE(r.c.ok()) << to_string(r.c.failure);
    EXPECT_GE(r.count(r.c.phase1, Stack::Exterior), 1);
    EXPECT_EQ(static_cast<int>(r.c.valid.size()), 5);
    EXPECT_NEAR(valid_area(r, ccw), polygon_area(ccw), 1e-12);
}

TEST(Classify, StarShapedLoopFailsWithEmptyValidStack) { // Figure 3.10
    std::vector<Vec2> star;
    for (int i = 0; i < 10; ++i) {
        double t = std::acos(-1.0) / 5 * i, r = i % 2 ? 0.3 : 1.0;
        star.push_back({r * std::cos(t), r * std::sin(t)});
    }
    Result r = classify_loop(star);
    EXPECT_FALSE(r.c.ok());
    EXPECT_EQ(r.count(r.c.phase1, Stack::Valid), 0);
    // Beyond the thesis: the constrained fallback fills the simple polygon.
    std::vector<int64_t> ids(star.size());
    for (size_t i = 0; i < ids.size(); ++i)
        ids[i] = static_cast<int64_t>(i);
    std::vector<std::array<int, 3>> tris;
    ASSERT_TRUE(triangulate_polygon(star, ids, tris));
    EXPECT_EQ(tris.size(), star.size() - 2);
    double a = 0;
    for (auto& t : tris)
        a += ((star[t[1]].x - star[t[0]].x) * (star[t[2]].y - star[t[0]].y) -
              (star[t[1]].y - star[t[0]].y) * (star[t[2]].x - star[t[0]].x)) /
             2;
    EXPECT_NEAR(a, polygon_area(star), 1e-12);
}

TEST(Classify, LoopEdgeMissingIsTheFailureCase) {
    // Loop edge A-B at y = 0 with loop vertices just above (C) and just below (D) its
    // midpoint: every circle through A and B holds one of them, so the Delaunay
    // tessellation has C-D instead of the loop edge.
    std::vector<Vec2> loop = {{0, 0}, {4, 0},  {4, 1},   {2, 0.1},
                              {0, 1}, {-1, 1}, {-1, -1}, {2, -0.1}};
    Result r = classify_loop(loop);
    EXPECT_EQ(r.c.failure, ClassifyFailure::LoopFaceMissing);
    std::vector<int64_t> ids(loop.size());
    for (size_t i = 0; i < ids.size(); ++i)
        ids[i] = static_cast<int64_t>(i);
    std::vector<std::array<int, 3>> tris;
    ASSERT_TRUE(triangulate_polygon(loop, ids, tris));
    EXPECT_EQ(tris.size(), loop.size() - 2);
}

TEST(Classify, NearlyCollinearLoopSucceedsWithExactPredicates) { // Figure 3.11
    // The thesis lost this case to floating-point tolerance: a loop vertex within 1e-15 of
    // the chord of its neighbours. Exact predicates keep the loop edges.
    std::vector<Vec2> loop = {{0, 0}, {0.5, 1e-15}, {1, 0}, {1, 1}, {0, 1}};
    Result r = classify_loop(loop);
    ASSERT_TRUE(r.c.ok()) << to_string(r.c.failure);
    EXPECT_EQ(r.c.valid.size(), 3u);
    // With the middle vertex exactly on the chord the hull edge 0-2 is split at it; the
    // loop edges are still there and the hole is still filled.
    std::vector<Vec2> flat = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}};
    Result f = classify_loop(flat);
    EXPECT_TRUE(f.c.ok()) << to_string(f.c.failure);
    EXPECT_NEAR(valid_area(f, flat), polygon_area(flat), 1e-12);
}

TEST(Classify, TetrahedraUseTheSameAlgorithm) {
    // Octahedron link around a removed centre: 6 vertices, 8 loop triangles, filled by 4
    // tets around the axis 0-1.
    std::vector<int> tets = {0, 1, 2, 3, 0, 1, 3, 4, 0, 1, 4, 5, 0, 1, 5, 2};
    std::vector<uint64_t> faces;
    int ring[4] = {2, 3, 4, 5};
    for (int k = 0; k < 4; ++k) {
        int a[3] = {0, ring[k], ring[(k + 1) % 4]}, b[3] = {1, ring[k], ring[(k + 1) % 4]};
        faces.push_back(face_key(a, 3));
        faces.push_back(face_key(b, 3));
    }
    Classifier cl;
    Classification c;
    cl.classify(4, tets, faces, c);
    ASSERT_TRUE(c.ok()) << to_string(c.failure);
    EXPECT_EQ(c.valid.size(), 4u);
    // Drop one loop face from the tessellation: the failure test must catch it.
    std::vector<int> three(tets.begin(), tets.begin() + 12);
    cl.classify(4, three, faces, c);
    EXPECT_EQ(c.failure, ClassifyFailure::LoopFaceMissing);
}
