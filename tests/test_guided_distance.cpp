// The guided criterion: `original`'s two-sided distance, priced on the fill the quadrics
// pick. Run to a target without a tolerance, the quadrics take the first removals (in
// greedy rounds) and the distances the last ones.
#include "decimate/surface_decimator.hpp"
#include "geometry/surface_distance.hpp"
#include "geometry/triangle_bvh.hpp"
#include "io/surface_io.hpp"
#include "mesh/mesh_check.hpp"
#include "test_meshes.hpp"

#include <gtest/gtest.h>

using namespace decimo;
using decimo::testing::make_bracket;
using decimo::testing::make_torus;
using decimo::testing::make_wavy_sphere;

namespace {

struct Result {
    TriangleSurface out;
    DecimateStats stats;
};

Result decimate(const SurfaceMesh& input, const char* criterion, double ratio, int threads) {
    SurfaceMesh m = input;
    DecimateOptions o;
    o.criterion = criterion;
    o.order = Order::Priority;
    o.target_ratio = ratio;
    o.threads = threads;
    SurfaceDecimator dec(m, o);
    dec.run();
    EXPECT_TRUE(check_surface(m).valid) << criterion;
    return {triangle_surface(m), dec.stats()};
}

// The largest distance from a point of `from` to the surface `to` (BVH, exact).
double farthest_vertex(const TriangleSurface& from, const TriangleSurface& to) {
    const TriangleBvh bvh(to.points, to.triangles);
    double worst2 = 0;
    for (const Vec3d& p : from.points)
        worst2 = std::max(worst2, bvh.nearest2(p, INFINITY));
    return std::sqrt(worst2);
}

} // namespace

// When it starts measuring, every vertex the quadrics removed is carried by its nearest
// face, so the error it reports bounds every input vertex's distance to the output, those
// removed before it measured included; and it ends nearer the input than the quadrics
// alone at the same count.
TEST(GuidedDistance, ToATargetItsErrorBoundsEveryRemovedVertexAndBeatsTheQuadrics) {
    for (const RawMesh& raw : {make_wavy_sphere(5), make_torus(80, 40)}) {
        const SurfaceMesh input = build_surface(raw, "input");
        const TriangleSurface in = triangle_surface(input);
        const double diag = bounding_box_diagonal(in.points);
        const Result guided = decimate(input, "guided", 0.1, 0);
        const Result quadric = decimate(input, "quadric", 0.1, 0);
        ASSERT_EQ(guided.out.points.size(), quadric.out.points.size());
        ASSERT_TRUE(guided.stats.has_error);
        EXPECT_GT(guided.stats.max_error, 0);
        EXPECT_LE(farthest_vertex(in, guided.out), guided.stats.max_error * diag * (1 + 1e-9));
        const double g = surface_distance(in, guided.out, 100000, 1).hausdorff();
        const double q = surface_distance(in, quadric.out, 100000, 1).hausdorff();
        std::printf("Hausdorff %% of the diagonal: guided %.4f, quadric %.4f\n", 100 * g / diag,
                    100 * q / diag);
        EXPECT_LT(g, 0.9 * q);
    }
}

// Its first part runs in greedy rounds; the mesh is the same for any thread count, the
// switch to distances included.
TEST(GuidedDistance, ToATargetTheMeshIsTheSameForAnyThreadCount) {
    const SurfaceMesh input = build_surface(make_bracket(6, 10), "bracket");
    ASSERT_GT(input.mesh.n_vertices(), 9000u); // more than one part
    const Result one = decimate(input, "guided", 0.15, 1);
    EXPECT_GT(one.stats.parallel_removed, 0);
    for (int threads : {2, 3}) {
        const Result r = decimate(input, "guided", 0.15, threads);
        EXPECT_EQ(r.out.triangles, one.out.triangles) << threads << " threads";
        EXPECT_EQ(r.stats.max_error, one.stats.max_error);
        EXPECT_EQ(r.stats.mean_error, one.stats.mean_error);
    }
}
