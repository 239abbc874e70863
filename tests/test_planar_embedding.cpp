// The planar-embedding test, and that skipping the edge searches it allows changes nothing.
#include "decimate/surface_decimator.hpp"
#include "geometry/planar_embedding.hpp"
#include "io/surface_io.hpp"
#include "mesh/generate.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace decimo;

namespace {

SurfaceMesh planar(std::vector<Vec3d> pts, std::vector<int> tris) {
    RawMesh raw;
    raw.points = std::move(pts);
    for (size_t i = 0; i < tris.size(); i += 3) {
        raw.indices.insert(raw.indices.end(), {tris[i], tris[i + 1], tris[i + 2]});
        raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
    }
    return build_surface(raw, "test");
}

// The alive faces, for comparing two decimated meshes of the same input.
std::vector<std::array<int, 3>> face_set(const SurfaceMesh& m) {
    std::vector<Vec3d> points;
    std::vector<int> faces;
    compact_surface(m, points, faces);
    return decimo::testing::canonical_triangles(faces);
}

} // namespace

TEST(PlanarEmbedding, DelaunayDiskIsAnEmbedding) {
    RawMesh raw;
    raw.points = generate_disk(3000, 4);
    EXPECT_TRUE(build_surface(raw, "disk").planar_embedding);
}

TEST(PlanarEmbedding, SquareFanIsAnEmbeddingInEitherOrientation) {
    std::vector<Vec3d> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
    EXPECT_TRUE(planar(p, {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}).planar_embedding);
    EXPECT_TRUE(planar(p, {1, 0, 4, 2, 1, 4, 3, 2, 4, 0, 3, 4}).planar_embedding);
}

TEST(PlanarEmbedding, FoldedMeshIsNot) {
    // Vertex 4 lies outside the square: the fan around it folds over itself, every
    // triangle still a manifold neighbour of the next, one with the wrong orientation.
    std::vector<Vec3d> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0.5, 0}};
    EXPECT_FALSE(planar(p, {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}).planar_embedding);
}

TEST(PlanarEmbedding, OverlapWithPositiveTrianglesIsNot) {
    // A strip wound 1.25 times round: every triangle positive, one boundary loop, but the
    // end lies over the start, so the loop is not simple.
    std::vector<Vec3d> p;
    std::vector<int> t;
    const int k = 30;
    for (int i = 0; i <= k; ++i) {
        double a = 2.5 * M_PI * i / k;
        p.push_back({std::cos(a), std::sin(a), 0});
        p.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
    }
    for (int i = 0; i < k; ++i) {
        int in0 = 2 * i, out0 = 2 * i + 1, in1 = 2 * i + 2, out1 = 2 * i + 3;
        t.insert(t.end(), {in0, out0, out1, in0, out1, in1});
    }
    SurfaceMesh m = planar(p, t);
    EXPECT_FALSE(m.planar_embedding);
    // The same strip wound 0.75 times is an embedding.
    p.clear();
    for (int i = 0; i <= k; ++i) {
        double a = 1.5 * M_PI * i / k;
        p.push_back({std::cos(a), std::sin(a), 0});
        p.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
    }
    EXPECT_TRUE(planar(p, t).planar_embedding);
}

TEST(PlanarEmbedding, HoleOrSurfaceIsNotVerified) {
    // An annulus: two boundary loops, reported as not verified (the remover then checks).
    std::vector<Vec3d> p;
    std::vector<int> t;
    const int n = 12;
    for (int i = 0; i < n; ++i) {
        double a = 2 * M_PI * i / n;
        p.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
        p.push_back({std::cos(a), std::sin(a), 0});
    }
    for (int i = 0; i < n; ++i) {
        int o0 = 2 * i, i0 = 2 * i + 1, o1 = 2 * ((i + 1) % n), i1 = o1 + 1;
        t.insert(t.end(), {o0, o1, i1, o0, i1, i0});
    }
    EXPECT_FALSE(planar(p, t).planar_embedding);
    EXPECT_FALSE(build_surface(::decimo::testing::make_sphere(2), "sphere").planar_embedding);
}

TEST(PlanarEmbedding, SkippingTheEdgeSearchesChangesNothing) {
    // The searches the embedding makes redundant, run anyway, must reach the same mesh.
    RawMesh raw;
    raw.points = generate_disk(4000, 9, 600);
    SurfaceMesh fast = build_surface(raw, "disk");
    ASSERT_TRUE(fast.planar_embedding);
    SurfaceMesh checked = fast;
    checked.planar_embedding = false;
    for (Order order : {Order::Queue, Order::Shuffle}) {
        SurfaceMesh a = fast, b = checked;
        DecimateOptions o;
        o.order = order;
        SurfaceDecimator da(a, o), db(b, o);
        da.run();
        db.run();
        EXPECT_EQ(da.stats().removed, db.stats().removed);
        EXPECT_EQ(db.stats().rejected[static_cast<int>(Reason::EdgeExists)], 0);
        EXPECT_EQ(face_set(a), face_set(b));
        EXPECT_TRUE(is_planar_embedding(a)); // removals kept the embedding
    }
}
