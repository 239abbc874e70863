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

// A slotted Delaunay disk with edges flipped to make it far from Delaunay.
SurfaceMesh flipped_slotted_disk() {
    // A disk with a thin slot cut into it: a non-convex boundary whose long edges the
    // local Delaunay tessellation of the last loops misses, whatever the order.
    const std::vector<Vec3d> pts = generate_disk(1500, 9);
    std::vector<int> tri;
    delaunay_faces(pts, tri);
    RawMesh raw;
    raw.points = pts;
    for (size_t f = 0; f < tri.size(); f += 3) {
        const double cx = (pts[tri[f]].x + pts[tri[f + 1]].x + pts[tri[f + 2]].x) / 3;
        const double cy = (pts[tri[f]].y + pts[tri[f + 1]].y + pts[tri[f + 2]].y) / 3;
        if (cx > -0.2 && std::fabs(cy) < 0.04) continue;
        raw.indices.insert(raw.indices.end(), {tri[f], tri[f + 1], tri[f + 2]});
        raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
    }
    SurfaceMesh m = build_surface(raw, "slotted disk");
    // Three sweeps of flips make it far from Delaunay; a last one makes edges between
    // two boundary vertices (the far corners of a convex quad across the slot or the
    // rim), which outlive every removal.
    auto p = [&](TriMesh::VertexHandle v) {
        auto q = m.mesh.point(v);
        return Vec2{q[0], q[1]};
    };
    for (int sweep = 0; sweep < 4; ++sweep)
        for (auto e : m.mesh.edges()) {
            if (!m.mesh.is_flip_ok(e)) continue;
            auto h = m.mesh.halfedge_handle(e, 0);
            auto a = m.mesh.from_vertex_handle(h), b = m.mesh.to_vertex_handle(h);
            auto c = m.mesh.to_vertex_handle(m.mesh.next_halfedge_handle(h));
            auto d = m.mesh.to_vertex_handle(
                m.mesh.next_halfedge_handle(m.mesh.opposite_halfedge_handle(h)));
            const bool wanted = sweep < 3 ? (e.idx() + sweep) % 2 == 0
                                          : m.mesh.is_boundary(c) && m.mesh.is_boundary(d);
            // only flip convex quads, so the mesh stays a valid triangulation
            if (wanted && orient2d(p(c), p(a), p(d)) > 0 && orient2d(p(d), p(b), p(c)) > 0)
                m.mesh.flip(e);
        }
    m.planar_delaunay.set(false); // what load verified no longer holds
    return m;
}

// The mesh's triangles, each from its smallest vertex id, sorted: the same set whatever
// order the faces were made in.
std::vector<std::array<int, 3>> sorted_triangles(const SurfaceMesh& m) {
    std::vector<std::array<int, 3>> out;
    for (auto f : m.mesh.faces()) {
        std::array<int, 3> t;
        int k = 0;
        for (auto v : m.mesh.fv_range(f))
            t[k++] = v.idx();
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// run() (the spoke shortcut wherever it holds) against a step-by-step run with a record
// (always the thesis's tessellation and stacks), with the thesis's options: no fallback,
// which would fill at once what the stacks refuse.
void expect_run_is_stepped_thesis(const SurfaceMesh& input) {
    DecimateOptions no_fallback;
    no_fallback.fallback = false;
    SurfaceMesh shortcut = input, thesis = input;
    SurfaceDecimator fast(shortcut, no_fallback);
    fast.run();
    SurfaceDecimator slow(thesis, no_fallback);
    StepRecord rec;
    while (slow.step(&rec) != Outcome::Finished) {
    }
    EXPECT_EQ(fast.stats().removed, slow.stats().removed);
    EXPECT_EQ(fast.stats().rejected, slow.stats().rejected);
    EXPECT_EQ(sorted_triangles(shortcut), sorted_triangles(thesis));
    EXPECT_TRUE(check_surface(shortcut).valid);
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
    // A Delaunay disk needs nothing beyond the thesis: every removal took its path.
    EXPECT_EQ(st.paths[static_cast<int>(RemovalPath::Fallback)], 0);
    EXPECT_EQ(st.paths[static_cast<int>(RemovalPath::Delaunay)], st.removed);
    EXPECT_EQ(count_non_delaunay_edges(m), 0);
    EXPECT_NEAR(area(m), a0, 1e-10 * a0);
    EXPECT_EQ(boundary_edge_set(m), boundary0);
    EXPECT_TRUE(check_surface(m).valid);
}

// Pathological decimation by the thesis's path alone (no fallback) must remove >= 99.9%
// of the interior and keep the mesh a valid, Delaunay triangulation with the same boundary.
void expect_nearly_all_removed(SurfaceMesh m) {
    ASSERT_EQ(count_non_delaunay_edges(m), 0);
    const auto boundary0 = boundary_edge_set(m);
    DecimateOptions thesis;
    thesis.fallback = false;
    SurfaceDecimator dec(m, thesis);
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

TEST(PlanarDecimation, NonDelaunayInputIsEmptiedByTheThesisPathAlone) {
    // Flip edges of a slotted Delaunay disk to make it far from Delaunay, then decimate
    // with and without the fallback: both stay valid and keep the area.
    auto make = flipped_slotted_disk;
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
    // Both empty the interior: a loop edge with the whole loop on one side of it is always
    // in the loop's Delaunay tessellation, and a vertex the thesis path refuses is
    // re-queued until its neighbours have gone. With the fallback on, the thesis path still
    // does most of the work (the fallback takes a refused vertex at once rather than
    // re-queueing it; issue 13 changes that order).
    EXPECT_EQ(da.stats().removed, da.stats().interior_vertices_initial);
    EXPECT_GT(da.stats().rejected[static_cast<int>(Reason::Classification)], 0);
    EXPECT_LT(10 * db.stats().paths[static_cast<int>(RemovalPath::Fallback)], db.stats().removed);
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

// Where every spoke of a star is locally Delaunay, a removal fills the loop with its
// constrained Delaunay triangulation directly (star_delaunay_inside); a step drawn for the
// viewer builds the thesis's whole tessellation and its stacks. Both runs must make the same
// mesh, on a Delaunay disk (the shortcut everywhere), a grid (cocircular: the ids decide)
// and a disk flipped far from Delaunay (the shortcut here and there, rejections between).
TEST(PlanarDecimation, TheSpokeShortcutMakesTheThesisMesh) {
    const SurfaceMesh meshes[] = {from_points(generate_disk(3000, 21)),
                                  from_points(generate_grid(30, 25)), flipped_slotted_disk()};
    for (const SurfaceMesh& input : meshes)
        expect_run_is_stepped_thesis(input);
}

// The load verifies that a planar mesh is Delaunay, and so its removals skip the spoke
// tests. A removal by any fill but an interior star's Delaunay one clears that (here
// boundary decimation, cleared to be safe), so a later run tests spokes again and still
// makes the thesis's mesh.
TEST(PlanarDecimation, TheDelaunayFlagIsVerifiedAtLoadAndClearedByOtherFills) {
    SurfaceMesh disk = from_points(generate_disk(3000, 22));
    EXPECT_TRUE(disk.planar_delaunay.get());
    SurfaceMesh flipped = flipped_slotted_disk();
    const std::string path = ::testing::TempDir() + "flipped_disk.off";
    save_surface(flipped, path);
    EXPECT_FALSE(load_surface(path).planar_delaunay.get());

    DecimateOptions boundary;
    boundary.boundary_tolerance = 0.2;
    boundary.target_vertices = 300;
    SurfaceDecimator first(disk, boundary);
    first.run();
    ASSERT_GT(first.stats().removed - first.stats().removed_interior, 0);
    EXPECT_FALSE(disk.planar_delaunay.get());
    expect_run_is_stepped_thesis(disk);
}
