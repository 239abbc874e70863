// --order rounds: spatial parts removed in parallel. The result must not depend on the
// number of threads, and must pass the same checks as a one-at-a-time run.
#include "decimate/part_ownership.hpp"
#include "decimate/parts.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/volume_decimator.hpp"
#include "geometry/delaunay_2d.hpp"
#include "geometry/delaunay_3d.hpp"
#include "geometry/surface_distance.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/mesh_check.hpp"
#include "test_meshes.hpp"

#include <gtest/gtest.h>
#include <random>

using namespace decimo;

namespace {

SurfaceMesh planar_disk(int n) {
    RawMesh raw;
    raw.points = generate_disk(n, 7);
    return build_surface(raw, "generated");
}

// The mesh as the decimator left it: faces in slot order, deleted ones as -1.
std::vector<int> face_slots(const SurfaceMesh& m) {
    std::vector<int> out;
    for (auto f : m.mesh.faces()) {
        if (m.mesh.status(f).deleted()) {
            out.push_back(-1);
            continue;
        }
        for (auto v : m.mesh.fv_range(f))
            out.push_back(v.idx());
    }
    return out;
}

struct SurfaceRun {
    std::vector<int> faces;
    DecimateStats stats;
    int genus;
};

SurfaceRun decimate_surface(SurfaceMesh m, DecimateOptions opt, int threads) {
    opt.order = Order::Rounds;
    opt.threads = threads;
    SurfaceDecimator dec(m, opt);
    dec.run();
    const CheckReport report = check_surface(m);
    EXPECT_TRUE(report.valid);
    return {face_slots(m), dec.stats(), report.genus};
}

} // namespace

// A bucket's part is floor(x * count / n), x the members in the buckets before it (plus
// half a range, modulo n, when shifted): cut_parts steps the part up instead of dividing
// per bucket, and must give exactly the parts of that formula, for clustered keys (empty
// buckets, and buckets holding many members), any count and either cut.
TEST(ParallelRounds, CutPartsAreTheRangesOfEqualMemberCounts) {
    std::mt19937 rng(5);
    std::vector<uint32_t> key(30000);
    for (auto& k : key)
        k = (rng() % 3 == 0 ? rng() % (1u << 24) : rng()) >> 2; // 30-bit keys, a cluster
    std::vector<int> members;
    for (int v = 0; v < static_cast<int>(key.size()); v += 1 + v % 3)
        members.push_back(v);
    const int shift = 14;
    std::vector<long long> below(size_t(1) << 16 | 1, 0);
    for (int v : members)
        ++below[(key[v] >> shift) + 1];
    for (size_t b = 1; b < below.size(); ++b)
        below[b] += below[b - 1];
    const long long n = static_cast<long long>(members.size());
    std::vector<uint16_t> part;
    for (int count : {2, 3, 7, 12, 64})
        for (bool shifted : {false, true}) {
            cut_parts(key, shift, members, count, shifted, part);
            const long long half = shifted ? n / (2LL * count) : 0;
            std::vector<long long> size(count, 0);
            for (size_t v = 0; v < key.size(); ++v) {
                const size_t b = key[v] >> shift;
                ASSERT_EQ(part[v], (below[b] + half) % n * count / n)
                    << "vertex " << v << ", " << count << " parts" << (shifted ? ", shifted" : "");
            }
            for (int v : members)
                ++size[part[v]];
            for (long long c : size)
                EXPECT_NEAR(static_cast<double>(c), static_cast<double>(n) / count, 0.05 * n);
        }
}

// A part may remove a vertex only while its two rings are the part's own and it is not on
// the boundary: owns_two_rings (the queue rounds ask it) and find_owned (the greedy rounds)
// must give exactly that, here against walking each vertex's two rings, on an open sheet
// cut into parts by stripes and by a checkerboard (frontiers that meet the boundary, and
// corners where four parts meet).
TEST(ParallelRounds, OwnedVerticesAreThoseWhoseTwoRingsAreTheirPartsOwn) {
    const SurfaceMesh m = build_surface(decimo::testing::make_sheet(40, 30, 0.2), "sheet");
    const TriMesh& tm = m.mesh;
    const int n = static_cast<int>(tm.n_vertices());
    std::vector<char> interior(n);
    for (int v = 0; v < n; ++v)
        interior[v] = !tm.is_boundary(TriMesh::VertexHandle(v));
    auto stripes = [&](const Vec3& p) { return static_cast<uint16_t>(p[0] * 3.999); };
    auto checkers = [&](const Vec3& p) {
        return static_cast<uint16_t>(int(p[0] * 5) % 2 + 2 * (int(p[1] * 4) % 2));
    };
    for (int split = 0; split < 2; ++split) {
        std::vector<uint16_t> part(n);
        for (int v = 0; v < n; ++v) {
            const Vec3& p = tm.point(TriMesh::VertexHandle(v));
            part[v] = split == 0 ? stripes(p) : checkers(p);
        }
        std::vector<char> frontier, owned;
        find_frontier(tm, part, frontier);
        find_owned(tm, frontier, interior, owned);
        int count = 0;
        for (int v = 0; v < n; ++v) {
            const TriMesh::VertexHandle h(v);
            bool own = interior[v] != 0;
            each_outgoing(tm, h, [&](TriMesh::HalfedgeHandle out) {
                const auto u = tm.to_vertex_handle(out);
                own = own && part[u.idx()] == part[v];
                each_outgoing(tm, u, [&](TriMesh::HalfedgeHandle o2) {
                    own = own && part[tm.to_vertex_handle(o2).idx()] == part[v];
                    return true;
                });
                return true;
            });
            ASSERT_EQ(owned[v] != 0, own) << "vertex " << v << ", split " << split;
            ASSERT_EQ(interior[v] && owns_two_rings(tm, h, frontier), own)
                << "vertex " << v << ", split " << split;
            count += own;
        }
        EXPECT_GT(count, n / 5);
        EXPECT_LT(count, n - n / 10);
    }
}

TEST(ParallelRounds, PlanarDiskIsTheSameForAnyThreadCountAndStaysDelaunay) {
    const SurfaceMesh input = planar_disk(40000);
    const auto boundary0 = boundary_edge_set(input);
    const SurfaceRun one = decimate_surface(input, {}, 1);
    EXPECT_EQ(one.stats.removed, one.stats.interior_vertices_initial);
    // Most removals happen in the parallel parts, not in the sequential tail.
    EXPECT_GT(one.stats.parallel_removed, one.stats.removed * 9 / 10);
    for (int threads : {2, 3}) {
        SurfaceMesh m = input;
        DecimateOptions opt;
        opt.order = Order::Rounds;
        opt.threads = threads;
        SurfaceDecimator dec(m, opt);
        dec.run();
        EXPECT_EQ(face_slots(m), one.faces) << threads << " threads";
        EXPECT_EQ(dec.stats().threads, threads);
        EXPECT_EQ(count_non_delaunay_edges(m), 0);
        EXPECT_EQ(boundary_edge_set(m), boundary0);
    }
}

TEST(ParallelRounds, PlanarTargetIsMetExactly) {
    const SurfaceMesh input = planar_disk(30000);
    DecimateOptions opt;
    opt.target_vertices = 9000;
    const SurfaceRun a = decimate_surface(input, opt, 1), b = decimate_surface(input, opt, 2);
    EXPECT_EQ(a.stats.vertices_final, 9000);
    EXPECT_EQ(a.faces, b.faces);
}

TEST(ParallelRounds, SurfaceWithFeaturesIsTheSameForAnyThreadCount) {
    // A machined part: flat faces, creases and holes, so the plane criterion refuses some
    // vertices and feature lines run through the parts' frontiers.
    const SurfaceMesh input = build_surface(decimo::testing::make_bracket(6, 10), "bracket");
    ASSERT_GT(input.mesh.n_vertices(), 9000u);
    const SurfaceRun one = decimate_surface(input, {}, 1);
    EXPECT_GT(one.stats.parallel_removed, 0);
    EXPECT_GT(one.stats.rejected[static_cast<int>(Reason::Feature)] +
                  one.stats.rejected[static_cast<int>(Reason::Criterion)],
              0);
    EXPECT_LE(one.stats.max_error, 0.001 + 1e-12);
    for (int threads : {2, 3}) {
        const SurfaceRun r = decimate_surface(input, {}, threads);
        EXPECT_EQ(r.faces, one.faces) << threads << " threads";
        EXPECT_EQ(r.stats.removed, one.stats.removed);
        EXPECT_EQ(r.stats.mean_error, one.stats.mean_error); // summed in part order
    }
    EXPECT_EQ(one.genus, check_surface(input).genus);
}

// The quadric criterion hands each removal's quadric to its loop vertices: within a part,
// and never to a vertex another thread reads, so the result is the same for any thread
// count too; the shape stays (flat parts and straight creases cost nothing, the rest only
// within the tolerance).
TEST(ParallelRounds, QuadricIsTheSameForAnyThreadCount) {
    const SurfaceMesh input = build_surface(decimo::testing::make_bracket(6, 10), "bracket");
    DecimateOptions opt;
    opt.criterion = "quadric";
    const SurfaceRun one = decimate_surface(input, opt, 1);
    EXPECT_GT(one.stats.parallel_removed, one.stats.removed / 2);
    EXPECT_GT(one.stats.removed, static_cast<long long>(input.mesh.n_vertices()) / 2);
    for (int threads : {2, 3}) {
        const SurfaceRun r = decimate_surface(input, opt, threads);
        EXPECT_EQ(r.faces, one.faces) << threads << " threads";
    }
    EXPECT_EQ(one.genus, check_surface(input).genus);
    // One at a time, the same criterion lands within a few percent of the same count.
    SurfaceMesh m = input;
    SurfaceDecimator queue(m, opt);
    queue.run();
    EXPECT_NEAR(double(one.stats.removed), double(queue.stats().removed),
                0.05 * queue.stats().removed);
}

// --order priority --threads N: greedy rounds. The same faces for 1, 2 and 3 threads, the
// target met exactly, most removals in the parts, and the two-sided distance to the
// input close to the one-at-a-time greedy order's: within 1.5x (measured with parts of
// 2048: quadric 0.76x, plane 1.38x, whose star-only prices fall more often as loops
// change; with parts of 4096 0.74x and 1.22x; after the fills' triangles came in another
// order, so that ties of equal price fall otherwise, quadric 0.76x and plane 1.44x, both
// runs nearer the input than before: plane 0.52% one at a time, 0.75% in rounds).
TEST(ParallelRounds, GreedyRoundsAreTheSameForAnyThreadCountAndNearTheGreedyOrder) {
    const SurfaceMesh mesh = build_surface(decimo::testing::make_wavy_sphere(5), "wavy");
    const TriangleSurface input = triangle_surface(mesh);
    auto hausdorff = [&](const SurfaceMesh& m) {
        const DistanceReport r = surface_distance(input, triangle_surface(m), 50000, 1);
        return r.hausdorff() / r.diagonal_a;
    };
    for (const char* criterion : {"quadric", "plane"}) {
        DecimateOptions opt;
        opt.criterion = criterion;
        opt.order = Order::Priority;
        opt.target_ratio = 0.1;
        SurfaceMesh greedy = mesh;
        SurfaceDecimator one_at_a_time(greedy, opt);
        one_at_a_time.run();
        std::vector<int> faces;
        for (int threads : {1, 2, 3}) {
            SurfaceMesh m = mesh;
            opt.threads = threads;
            SurfaceDecimator dec(m, opt);
            dec.run();
            EXPECT_EQ(dec.vertex_count(), one_at_a_time.vertex_count());
            EXPECT_GT(dec.stats().parallel_removed, dec.stats().removed / 2) << criterion;
            const CheckReport check = check_surface(m);
            EXPECT_TRUE(check.valid);
            EXPECT_EQ(check.genus, 0);
            if (threads == 1) {
                faces = face_slots(m);
                const double rounds = hausdorff(m), queue = hausdorff(greedy);
                std::printf("%s: Hausdorff %.4f%% in greedy rounds, %.4f%% one at a time\n",
                            criterion, 100 * rounds, 100 * queue);
                EXPECT_LT(rounds, 1.5 * queue) << criterion;
            } else {
                EXPECT_EQ(face_slots(m), faces) << criterion << ", " << threads << " threads";
            }
        }
    }
}

// The viewer runs the rounds through run_for, in batches, with a hook between rounds that
// may stop them (its Stop button). Run to the end, that is the CLI's run(); stopped after
// the first round, the one-at-a-time tail still reaches the target with a valid mesh.
TEST(ParallelRounds, RunForInBatchesIsTheCliRunAndCanStopBetweenRounds) {
    const SurfaceMesh mesh = build_surface(decimo::testing::make_wavy_sphere(6), "wavy");
    const long long target = static_cast<long long>(mesh.mesh.n_vertices()) / 5;
    for (int priority = 0; priority < 2; ++priority) {
        DecimateOptions opt;
        opt.criterion = "quadric";
        opt.order = priority ? Order::Priority : Order::Rounds;
        opt.threads = 2;
        opt.target_vertices = target;
        SurfaceMesh expected = mesh;
        SurfaceDecimator run(expected, opt);
        run.run();
        for (bool stop : {false, true}) {
            SurfaceMesh m = mesh;
            opt.report_changes = true;
            SurfaceDecimator dec(m, opt);
            EXPECT_TRUE(dec.rounds_pending());
            int rounds = 0, batches = 0;
            auto between = [&] { return ++rounds, !stop; };
            while (!dec.run_for(0.001, target, between))
                ++batches;
            EXPECT_FALSE(dec.rounds_pending());
            EXPECT_EQ(dec.vertex_count(), target);
            EXPECT_TRUE(check_surface(m).valid);
            std::vector<int> changed;
            bool structural = false;
            dec.take_changed_faces(changed, structural);
            EXPECT_TRUE(structural) << "the rounds changed faces all over";
            if (stop) {
                EXPECT_EQ(rounds, 1) << "priority " << priority;
                EXPECT_GT(batches, 0) << "priority " << priority << ": the tail did the rest";
            } else {
                EXPECT_GT(rounds, 1) << "priority " << priority;
                EXPECT_EQ(face_slots(m), face_slots(expected)) << "priority " << priority;
            }
        }
    }
}

TEST(ParallelRounds, OriginalCriterionIsRefused) {
    SurfaceMesh m = build_surface(decimo::testing::make_sphere(3), "sphere");
    DecimateOptions opt;
    opt.order = Order::Rounds;
    opt.criterion = "original";
    EXPECT_THROW(SurfaceDecimator(m, opt), std::invalid_argument);
}

TEST(ParallelRounds, VolumeIsTheSameForAnyThreadCountAndStaysDelaunay) {
    TetMesh input = tetrahedralize(generate_ball_points(12000, 3), "ball");
    ASSERT_EQ(finish_tet_mesh(input), "");
    std::vector<std::array<int, 4>> tets1;
    long long removed1 = 0;
    for (int threads : {1, 2, 3}) {
        TetMesh m = input;
        DecimateOptions opt;
        opt.order = Order::Rounds;
        opt.threads = threads;
        VolumeDecimator dec(m, opt);
        dec.run();
        const DecimateStats& st = dec.stats();
        EXPECT_EQ(st.removed, st.interior_vertices_initial);
        // Two-part rounds along the other axes take what the first cut left.
        EXPECT_GT(st.parallel_removed, st.removed * 9 / 10) << st.parallel_removed;
        EXPECT_TRUE(check_volume(m).empty());
        EXPECT_EQ(count_non_delaunay_faces(m), 0);
        EXPECT_EQ(boundary_by_position(m), boundary_by_position(input));
        std::vector<std::array<int, 4>> tets;
        for (size_t t = 0; t < m.tets.size(); ++t)
            tets.push_back(m.alive[t] ? m.tets[t] : std::array<int, 4>{-1, -1, -1, -1});
        if (threads == 1) {
            tets1 = tets, removed1 = st.removed;
        } else {
            EXPECT_EQ(tets, tets1) << threads << " threads";
            EXPECT_EQ(st.removed, removed1);
        }
    }
}

// Volumes too: run_for with a hook is run(), and a hook that stops after the first round
// leaves the tail to finish.
TEST(ParallelRounds, VolumeRunForIsTheCliRunAndCanStopBetweenRounds) {
    TetMesh input = tetrahedralize(generate_ball_points(12000, 3), "ball");
    ASSERT_EQ(finish_tet_mesh(input), "");
    DecimateOptions opt;
    opt.order = Order::Rounds;
    opt.threads = 2;
    TetMesh expected = input;
    VolumeDecimator run(expected, opt);
    run.run();
    for (bool stop : {false, true}) {
        TetMesh m = input;
        VolumeDecimator dec(m, opt);
        int rounds = 0;
        while (!dec.run_for(0.001, 0, [&] { return ++rounds, !stop; })) {
        }
        EXPECT_FALSE(dec.rounds_pending());
        EXPECT_TRUE(check_volume(m).empty());
        EXPECT_EQ(count_non_delaunay_faces(m), 0);
        if (stop) {
            EXPECT_EQ(rounds, 1);
            EXPECT_LT(dec.stats().parallel_removed, run.stats().parallel_removed);
        } else {
            EXPECT_GT(rounds, 1);
            EXPECT_EQ(m.tets, expected.tets);
            EXPECT_EQ(m.alive, expected.alive);
        }
        EXPECT_EQ(dec.stats().removed, run.stats().removed);
    }
}

// Parallel parts build their links on whichever thread is free, after other builds: a
// tessellation, and the order its simplices come out in, must not depend on them.
TEST(ParallelRounds, LocalDelaunayDoesNotDependOnEarlierBuilds) {
    const std::vector<Vec3d> ball = generate_ball_points(400, 9),
                             other = generate_ball_points(300, 4);
    std::vector<int64_t> ids(ball.size());
    std::vector<int> order(ball.size()), other_order(other.size());
    for (size_t i = 0; i < ball.size(); ++i)
        ids[i] = static_cast<int64_t>(i), order[i] = static_cast<int>(i);
    for (size_t i = 0; i < other.size(); ++i)
        other_order[i] = static_cast<int>(i);
    std::vector<std::array<int, 4>> fresh, after;
    Delaunay3D a, b;
    ASSERT_TRUE(a.build(ball, ids, order));
    a.finite_tets(fresh);
    ASSERT_TRUE(b.build(other, ids, other_order));
    ASSERT_TRUE(b.build(ball, ids, order));
    b.finite_tets(after);
    EXPECT_EQ(after, fresh);

    std::vector<Vec2> disk, other2;
    for (const Vec3d& p : generate_disk(400, 9))
        disk.push_back({p.x, p.y});
    for (const Vec3d& p : generate_disk(300, 4))
        other2.push_back({p.x, p.y});
    std::vector<std::array<int, 3>> tris, tris_after;
    Delaunay2D c, d;
    ASSERT_TRUE(c.build(disk, ids, Delaunay2D::Locate::Walk));
    c.finite_triangles(tris);
    ASSERT_TRUE(d.build(other2, ids, Delaunay2D::Locate::Walk));
    ASSERT_TRUE(d.build(disk, ids, Delaunay2D::Locate::Walk));
    d.finite_triangles(tris_after);
    EXPECT_EQ(tris_after, tris);
}
