// `decimo distance`'s measure against brute force: the BVH's nearest point equals a scan
// of every triangle, and with vertex samples only the maxima equal the brute-force ones.
#include "geometry/surface_distance.hpp"
#include "geometry/triangle_bvh.hpp"
#include "test_meshes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <tbb/global_control.h>

using namespace decimo;

namespace {

TriangleSurface surface(const RawMesh& r, double bump) {
    TriangleSurface s;
    s.points = r.points;
    for (auto& p : s.points) { // a wobble so the two spheres differ by a known amount
        const double k = 1 + bump * std::sin(5 * p.x) * std::cos(3 * p.y);
        p = {p.x * k, p.y * k, p.z * k};
    }
    for (size_t f = 0; f < r.face_count(); ++f)
        s.triangles.push_back({r.indices[r.face_offsets[f]], r.indices[r.face_offsets[f] + 1],
                               r.indices[r.face_offsets[f] + 2]});
    return s;
}

double brute2(const TriangleSurface& s, const Vec3d& p) {
    double best = INFINITY;
    for (const auto& t : s.triangles)
        best = std::min(
            best, point_triangle_distance2(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]));
    return best;
}

} // namespace

TEST(SurfaceDistance, BvhNearestEqualsAScanOfEveryTriangle) {
    const TriangleSurface s = surface(decimo::testing::make_sphere(3), 0.1);
    const TriangleBvh bvh(s.points, s.triangles);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    for (int i = 0; i < 2000; ++i) {
        const Vec3d p{u(rng), u(rng), u(rng)};
        int hint = -1;
        ASSERT_EQ(bvh.nearest2(p, INFINITY, -1, &hint), brute2(s, p)) << i;
        // The triangle found, by its place in the list the BVH was given.
        const auto& t = s.triangles[bvh.input_index(hint)];
        ASSERT_EQ(point_triangle_distance2(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]),
                  brute2(s, p))
            << i;
    }
}

TEST(SurfaceDistance, VertexMaximaEqualBruteForceBothWays) {
    const TriangleSurface a = surface(decimo::testing::make_sphere(3), 0.0),
                          b = surface(decimo::testing::make_sphere(2), 0.05);
    const DistanceReport r = surface_distance(a, b, 0, 1);
    double ab = 0, ba = 0;
    for (const auto& p : a.points)
        ab = std::max(ab, std::sqrt(brute2(b, p)));
    for (const auto& p : b.points)
        ba = std::max(ba, std::sqrt(brute2(a, p)));
    EXPECT_DOUBLE_EQ(r.a_to_b.max, ab);
    EXPECT_DOUBLE_EQ(r.b_to_a.max, ba);
    EXPECT_GT(ab, 0.01);
    EXPECT_EQ(r.a_to_b.samples, static_cast<long long>(a.points.size()));
}

TEST(SurfaceDistance, AreaSamplesBoundedByTheirBruteForceMaximumAndThreadCountFree) {
    const TriangleSurface a = surface(decimo::testing::make_sphere(3), 0.0),
                          b = surface(decimo::testing::make_sphere(3), 0.05);
    const DistanceReport r = surface_distance(a, b, 200000, 7);
    DistanceReport one;
    {
        tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = surface_distance(a, b, 200000, 7);
    }
    EXPECT_EQ(r.a_to_b.max, one.a_to_b.max);
    EXPECT_EQ(r.a_to_b.mean, one.a_to_b.mean);
    EXPECT_EQ(r.b_to_a.rms, one.b_to_a.rms);
    // The samples number about what was asked, and the mean lies below the max.
    EXPECT_NEAR(static_cast<double>(r.a_to_b.samples - static_cast<long long>(a.points.size())),
                200000.0, 2000.0);
    EXPECT_GT(r.a_to_b.mean, 0);
    EXPECT_LT(r.a_to_b.mean, r.a_to_b.max);
    EXPECT_LE(r.a_to_b.rms, r.a_to_b.max);
}
