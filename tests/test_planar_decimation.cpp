// Property tests on random Delaunay disks, a grid and the Figure 3.12 mesh.
#include "decimate/surface_decimator.hpp"
#include "io/surface_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/mesh_check.hpp"
#include "test_meshes.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace decimo;

namespace {

SurfaceMesh from_points(const std::vector<Vec3d>& pts) {
    RawMesh raw;
    raw.points = pts;
    return build_surface(raw, "generated");
}

double area(const SurfaceMesh& m) {
    return check_surface(m).area;
}

} // namespace

TEST(PlanarDecimation, Disk2kStaysDelaunayAfterEveryRemoval) {
    SurfaceMesh m = from_points(generate_disk(2000, 11));
    ASSERT_EQ(count_non_delaunay_edges(m), 0);
    const double a0 = area(m);
    const auto boundary0 = boundary_edge_set(m);
    SurfaceDecimator dec(m, {});
    const long long interior = dec.stats().interior_vertices_initial;
    long long removed = 0;
    StepRecord rec;
    while (dec.step(&rec) != Outcome::Finished) {
        if (rec.outcome != Outcome::Removed) continue;
        ++removed;
        EXPECT_EQ(rec.path, RemovalPath::Delaunay);
        if (removed % 7 == 0 || removed < 50) { // every removal is slow in debug; sample densely
            ASSERT_EQ(count_non_delaunay_edges(m), 0) << "after removal " << removed;
            ASSERT_NEAR(area(m), a0, 1e-12 * a0);
        }
    }
    EXPECT_EQ(removed, interior);
    EXPECT_EQ(count_non_delaunay_edges(m), 0);
    EXPECT_TRUE(check_surface(m).valid);
    EXPECT_EQ(boundary_edge_set(m), boundary0);
}

TEST(PlanarDecimation, Disk20kPathologicalRemovesAllInterior) {
    SurfaceMesh m = from_points(generate_disk(20000, 5));
    const double a0 = area(m);
    const auto boundary0 = boundary_edge_set(m);
    SurfaceDecimator dec(m, {});
    dec.run();
    const auto& st = dec.stats();
    EXPECT_EQ(st.removed, st.interior_vertices_initial);
    EXPECT_EQ(st.rejected[static_cast<int>(Reason::Classification)], 0);
    EXPECT_EQ(count_non_delaunay_edges(m), 0);
    EXPECT_NEAR(area(m), a0, 1e-10 * a0);
    EXPECT_EQ(boundary_edge_set(m), boundary0);
    EXPECT_TRUE(check_surface(m).valid);
}

// Pathological decimation must remove >= 99.9% of the interior and keep the mesh a valid,
// Delaunay triangulation with the same boundary.
void expect_nearly_all_removed(SurfaceMesh m) {
    ASSERT_EQ(count_non_delaunay_edges(m), 0);
    const auto boundary0 = boundary_edge_set(m);
    SurfaceDecimator dec(m, {});
    dec.run();
    const auto& st = dec.stats();
    EXPECT_GE(st.removed, st.interior_vertices_initial * 999 / 1000);
    EXPECT_TRUE(check_surface(m).valid);
    EXPECT_EQ(count_non_delaunay_edges(m), 0);
    EXPECT_EQ(boundary_edge_set(m), boundary0);
}

TEST(PlanarDecimation, IntegerGridCocircularEverywhere) {
    expect_nearly_all_removed(from_points(generate_grid(40, 30)));
}

TEST(PlanarDecimation, Figure312RobustMesh) {
    expect_nearly_all_removed(from_points(generate_disk(2000, 1, 500)));
}

TEST(PlanarDecimation, ShuffleAndTargetStopExactly) {
    SurfaceMesh m = from_points(generate_disk(3000, 3));
    DecimateOptions o;
    o.order = Order::Shuffle;
    o.seed = 42;
    o.target_vertices = 1000;
    SurfaceDecimator dec(m, o);
    dec.run();
    EXPECT_EQ(dec.vertex_count(), 1000);
    EXPECT_EQ(count_non_delaunay_edges(m), 0);
}

TEST(PlanarDecimation, NonDelaunayInputNeedsTheFallback) {
    // Flip edges of a Delaunay mesh to make it non-Delaunay, then decimate with and
    // without the fallback: the fallback must remove strictly more and stay valid.
    auto make = [] {
        SurfaceMesh m = from_points(generate_disk(1500, 9));
        int flips = 0;
        for (auto e : m.mesh.edges()) {
            if (flips > 300) break;
            if (e.idx() % 3 == 0 && m.mesh.is_flip_ok(e)) {
                auto h = m.mesh.halfedge_handle(e, 0);
                auto p = [&](TriMesh::VertexHandle v) {
                    auto q = m.mesh.point(v);
                    return Vec2{q[0], q[1]};
                };
                auto a = m.mesh.from_vertex_handle(h), b = m.mesh.to_vertex_handle(h);
                auto c = m.mesh.to_vertex_handle(m.mesh.next_halfedge_handle(h));
                auto d = m.mesh.to_vertex_handle(
                    m.mesh.next_halfedge_handle(m.mesh.opposite_halfedge_handle(h)));
                // only flip convex quads, so the mesh stays a valid triangulation
                if (orient2d(p(c), p(a), p(d)) > 0 && orient2d(p(d), p(b), p(c)) > 0) {
                    m.mesh.flip(e);
                    ++flips;
                }
            }
        }
        return m;
    };
    SurfaceMesh a = make(), b = make();
    ASSERT_GT(count_non_delaunay_edges(a), 0);
    const double a0 = area(a);
    DecimateOptions thesis;
    thesis.fallback = false;
    SurfaceDecimator da(a, thesis);
    da.run();
    SurfaceDecimator db(b, {});
    db.run();
    EXPECT_TRUE(check_surface(a).valid);
    EXPECT_TRUE(check_surface(b).valid);
    EXPECT_NEAR(area(a), a0, 1e-10 * a0);
    EXPECT_NEAR(area(b), a0, 1e-10 * a0);
    EXPECT_EQ(da.stats().paths[static_cast<int>(RemovalPath::Fallback)], 0);
    EXPECT_GE(db.stats().removed, da.stats().removed);
    EXPECT_EQ(db.stats().removed, db.stats().interior_vertices_initial);
}

TEST(PlanarDecimation, UndoRestoresTheMeshExactly) {
    SurfaceMesh m = from_points(generate_disk(500, 4));
    std::vector<Vec3d> p0;
    std::vector<int> f0;
    compact_surface(m, p0, f0);
    DecimateOptions o;
    o.keep_history = true;
    SurfaceDecimator dec(m, o);
    auto alive_faces = [&] {
        long long n = 0;
        for (auto f : m.mesh.faces())
            n += !m.mesh.status(f).deleted();
        return n;
    };
    for (int i = 0; i < 100; ++i)
        dec.step();
    size_t done = dec.history_size();
    ASSERT_GT(done, 50u);
    EXPECT_EQ(dec.stats().elements_final, alive_faces()); // counted as it goes
    for (int i = 0; i < 10; ++i)
        ASSERT_TRUE(dec.undo());
    EXPECT_EQ(dec.stats().elements_final, alive_faces());
    while (dec.undo()) {
    }
    EXPECT_EQ(dec.stats().elements_final, static_cast<long long>(f0.size() / 3));
    std::vector<Vec3d> p1;
    std::vector<int> f1;
    compact_surface(m, p1, f1);
    ASSERT_EQ(p0.size(), p1.size());
    EXPECT_EQ(decimo::testing::canonical_triangles(f0), decimo::testing::canonical_triangles(f1));
    EXPECT_TRUE(dec.redo());
    EXPECT_EQ(dec.vertex_count(), static_cast<long long>(p0.size()) - 1);
}

TEST(PlanarDecimation, StepRecordDescribesTheRemoval) {
    SurfaceMesh m = from_points(generate_disk(400, 8));
    SurfaceDecimator dec(m, {});
    StepRecord rec;
    int checked = 0;
    while (checked < 50 && dec.step(&rec) != Outcome::Finished) {
        if (rec.outcome != Outcome::Removed) continue;
        ++checked;
        const size_t d = rec.loop.size();
        ASSERT_GE(d, 3u);
        ASSERT_EQ(rec.loop_projected.size(), d);
        const size_t tris = rec.local_simplices.size() / 3;
        ASSERT_EQ(rec.circles.size(), tris);
        ASSERT_EQ(rec.classification.phase1.size(), tris);
        ASSERT_EQ(rec.classification.phase2.size(), tris);
        EXPECT_EQ(rec.inserted.size() / 3, d - 2);
        EXPECT_EQ(rec.classification.valid.size(), d - 2);
        EXPECT_EQ(rec.path, RemovalPath::Delaunay);
        for (size_t t = 0; t < tris; ++t) {
            const Circle& c = rec.circles[t];
            EXPECT_FALSE(c.holds_vertex); // Delaunay: no loop vertex inside any circle
            for (int k = 0; k < 3; ++k) {
                const Vec2& p = rec.loop_projected[rec.local_simplices[3 * t + k]];
                EXPECT_NEAR(std::hypot(p.x - c.centre.x, p.y - c.centre.y), c.radius,
                            1e-9 * (1 + c.radius));
            }
        }
        // The candidate is gone and its loop vertices are still there.
        EXPECT_TRUE(m.mesh.status(TriMesh::VertexHandle(rec.candidate)).deleted());
        for (int v : rec.loop)
            EXPECT_FALSE(m.mesh.status(TriMesh::VertexHandle(v)).deleted());
    }
    EXPECT_EQ(checked, 50);
}

TEST(PlanarDecimation, RunForStopsAtTheVertexCountAndAccountsItsTime) {
    SurfaceMesh m = from_points(generate_disk(3000, 8));
    SurfaceDecimator dec(m, {});
    const long long stop_at = dec.vertex_count() - 1000;
    bool over = false;
    int batches = 0;
    while (!over && batches < 100000) {
        over = dec.run_for(0.0005, stop_at);
        ++batches;
    }
    EXPECT_TRUE(over);
    EXPECT_EQ(dec.vertex_count(), stop_at); // one removal at a time: exactly at the count
    EXPECT_EQ(dec.stats().removed, 1000);
    EXPECT_GT(dec.stats().seconds, 0.0);
    // Nothing left to do at that count: further batches return at once.
    EXPECT_TRUE(dec.run_for(0.0005, stop_at));
    EXPECT_EQ(dec.stats().removed, 1000);
}
