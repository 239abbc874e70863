// The quadric criterion: its price is the corner share of v's planes, computed here by
// brute force over the planes; carried from removal to removal, it keeps a curved surface
// closer to the input than the star-only plane distance at the same vertex count.
#include "decimate/criteria.hpp"
#include "decimate/feature_edges.hpp"
#include "decimate/loop_fills.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/surface_removal.hpp"
#include "geometry/surface_distance.hpp"
#include "geometry/vec3d_ops.hpp"
#include "io/surface_io.hpp"
#include "mesh/mesh_check.hpp"
#include "same_price_plans.hpp"
#include "test_meshes.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace decimo;
using namespace decimo::testing;

namespace {

RawMesh wavy_sphere() {
    return make_wavy_sphere(4);
}

TriangleSurface surface_of(const RawMesh& raw) { // the input as loaded
    return triangle_surface(build_surface(raw, "input"));
}

} // namespace

// Before any removal v's quadric holds the planes of its own faces. For each fan of a
// star, the price must be sqrt(sum_i l_i sum_f A_f dist(p_i, plane_f)^2 / mean face area),
// with l the barycentric coordinates of v's projection (along the star's normal) in the
// fan triangle that holds it.
TEST(QuadricError, PriceIsTheCornerShareOfTheStarsPlanes) {
    const RawMesh raw = wavy_sphere();
    SurfaceMesh m = build_surface(raw, "wavy");
    auto criterion = make_quadric(kUnlimited, m);
    auto at = [&](int v) { return raw.points[v]; };
    double total_area = 0;
    for (size_t f = 0; f < raw.face_count(); ++f) {
        const int* q = &raw.indices[raw.face_offsets[f]];
        total_area += 0.5 * std::sqrt(dot(cross(sub(at(q[1]), at(q[0])), sub(at(q[2]), at(q[0]))),
                                          cross(sub(at(q[1]), at(q[0])), sub(at(q[2]), at(q[0])))));
    }
    const double mean_area = total_area / raw.face_count();
    int priced = 0;
    for (int v = 0; v < 600; v += 15) {
        Star s;
        ASSERT_EQ(gather_star(m, TriMesh::VertexHandle(v), s), StarStatus::Ok);
        const Vec3d pv = at(v), n{s.normal[0], s.normal[1], s.normal[2]};
        const int d = static_cast<int>(s.loop.size());
        auto sum_over_planes = [&](const Vec3d& p) {
            double e = 0;
            for (int i = 0; i < d; ++i) {
                const Vec3d a = at(s.loop[i].idx()), b = at(s.loop[(i + 1) % d].idx());
                const Vec3d c = cross(sub(a, pv), sub(b, pv));
                const double len = std::sqrt(dot(c, c));
                const double dist = dot(c, sub(p, pv)) / len;
                e += 0.5 * len * dist * dist;
            }
            return e;
        };
        for (int apex = 0; apex < d; ++apex) {
            const auto tris = fan_of(s, apex);
            double expected = -1;
            for (const auto& t : tris) {
                const Vec3d a = at(t[0]), b = at(t[1]), c = at(t[2]);
                const double whole = dot(n, cross(sub(b, a), sub(c, a)));
                const double la = dot(n, cross(sub(b, pv), sub(c, pv))) / whole;
                const double lb = dot(n, cross(sub(c, pv), sub(a, pv))) / whole;
                const double lc = 1 - la - lb;
                if (whole > 0 && la > 1e-9 && lb > 1e-9 && lc > 1e-9) // strictly inside
                    expected = std::sqrt((la * sum_over_planes(a) + lb * sum_over_planes(b) +
                                          lc * sum_over_planes(c)) /
                                         mean_area);
            }
            if (expected < 0) continue; // v's projection on a diagonal: two triangles tie
            ++priced;
            EXPECT_NEAR(criterion->cost(m, s, tris, kUnlimited), expected, 1e-9 * (1 + expected));
        }
    }
    EXPECT_GT(priced, 100);
}

// Run to the same vertex count on a curved closed surface, the quadric order keeps the
// two-sided distance to the input well below the plane distance's (eq. 5.2, the star
// alone), and the genus. Planes carried to the corners are what make the difference: a
// quadric that forgets them, or prices v's place alone, loses most of the margin.
TEST(QuadricError, KeepsACurvedSurfaceCloserThanThePlaneDistance) {
    const RawMesh raw = wavy_sphere();
    const TriangleSurface input = surface_of(raw);
    double hausdorff[2], mean[2];
    for (int k = 0; k < 2; ++k) {
        SurfaceMesh m = build_surface(raw, "wavy");
        DecimateOptions o;
        o.criterion = k == 0 ? "quadric" : "plane";
        o.order = Order::Priority;
        o.target_ratio = 0.08;
        SurfaceDecimator dec(m, o);
        dec.run();
        const CheckReport check = check_surface(m);
        EXPECT_TRUE(check.valid);
        EXPECT_EQ(check.genus, 0);
        const DistanceReport r = surface_distance(input, triangle_surface(m), 100000, 1);
        hausdorff[k] = r.hausdorff() / r.diagonal_a;
        mean[k] = 0.5 * (r.a_to_b.mean + r.b_to_a.mean) / r.diagonal_a;
    }
    std::printf("quadric: Hausdorff %.4f%% mean %.5f%%; plane: %.4f%% %.5f%%\n", 100 * hausdorff[0],
                100 * mean[0], 100 * hausdorff[1], 100 * mean[1]);
    EXPECT_LT(hausdorff[0], 0.7 * hausdorff[1]);
    EXPECT_LT(mean[0], 0.7 * mean[1]);
}

// Flat parts and straight feature lines cost nothing: a tolerance of 1e-9 of the diagonal
// takes most of a bracket's vertices and leaves its shape exactly. Run far down, every
// fill it takes still passed the checks (they are deferred until a fill can win): the
// mesh stays a valid surface of the input's genus.
TEST(QuadricError, FlatPartsGoFreeAndDeepRunsStayValid) {
    const RawMesh raw = make_bracket(2, 4);
    {
        SurfaceMesh m = build_surface(raw, "bracket");
        DecimateOptions o;
        o.criterion = "quadric";
        o.tolerance = 1e-9;
        SurfaceDecimator dec(m, o);
        dec.run();
        EXPECT_GT(dec.stats().removed, static_cast<long long>(raw.points.size()) / 2);
        const DistanceReport r = surface_distance(surface_of(raw), triangle_surface(m), 20000, 1);
        EXPECT_LT(r.hausdorff(), 1e-9 * r.diagonal_a);
    }
    for (const RawMesh& in : {raw, wavy_sphere()}) {
        SurfaceMesh m = build_surface(in, "in");
        const int genus = check_surface(m).genus;
        DecimateOptions o;
        o.criterion = "quadric";
        o.order = Order::Priority;
        o.target_ratio = 0.02;
        SurfaceDecimator dec(m, o);
        dec.run();
        const CheckReport check = check_surface(m);
        EXPECT_TRUE(check.valid) << (check.problems.empty() ? "" : check.problems[0]);
        EXPECT_EQ(check.genus, genus);
    }
}

// A star met on CGAL's armadillo (vertex 0 of the fixture, its two rings around it) where
// the Delaunay fill, every fan and the best-shaped fill fail their checks and only the
// constrained fallback fills the hole. With checks deferred (a criterion that prices fills:
// `original` here), the remover must still get there: a plan whose every fill is refused is
// made again with the checks up front. The quadric's least-cost fill (its cheapest triangle
// and the best shape around it) is a triangulation none of those is, and passes.
TEST(QuadricError, AStarOnlyTheFallbackFillsIsStillRemoved) {
    const std::string path = std::string(DECIMO_SOURCE_DIR) + "/tests/data/fallback-only-star.off";
    auto removal_path = [&](bool quadric) { // vertex 0 removed: by which fill
        SurfaceMesh m = load_surface(path);
        auto criterion = quadric ? make_quadric(kUnlimited, m) : make_original(kUnlimited, m);
        RemovalOptions opt;
        opt.best_fill = true;
        SurfaceRemover remover;
        EXPECT_EQ(remover.plan(m, TriMesh::VertexHandle(0), opt, criterion.get(), nullptr),
                  Reason::None);
        const RemovalPath p = remover.path();
        remover.apply(m, criterion.get());
        m.mesh.garbage_collection();
        EXPECT_TRUE(check_surface(m).valid);
        EXPECT_EQ(m.mesh.n_vertices(), 23u);
        return p;
    };
    EXPECT_EQ(removal_path(false), RemovalPath::Fallback);
    EXPECT_EQ(removal_path(true), RemovalPath::LeastCost);
}

// Without the fallback the star above stays, and the plan says why the thesis's fill could
// not go: why its local Delaunay made no fill (or the checks that fill failed), as a plan
// that checks each fill as it is made says, not why the last fill tried was refused.
TEST(QuadricError, AStarNoFillPassesSaysWhyItsDelaunayFillWasRefused) {
    const std::string path = std::string(DECIMO_SOURCE_DIR) + "/tests/data/fallback-only-star.off";
    SurfaceMesh m = load_surface(path);
    auto criterion = make_original(kUnlimited, m);
    RemovalOptions opt;
    opt.best_fill = true;
    opt.fallback = false;
    SurfaceRemover remover;
    StepRecord record;
    // Its loop's Delaunay triangulation leaves a loop face out (the thesis's stacks fail);
    // the fans and the best-shaped fill were made and refused after it.
    EXPECT_EQ(remover.plan(m, TriMesh::VertexHandle(0), opt, criterion.get(), &record),
              Reason::Classification);
    EXPECT_EQ(record.reason, Reason::Classification);
    EXPECT_NE(remover.classify_failure(), ClassifyFailure::None);
    EXPECT_EQ(remover.plan(m, TriMesh::VertexHandle(0), opt, criterion.get(), nullptr),
              Reason::Classification);
}

// The viewer's undo: a removal's quadric share is taken back with it. Removals made and
// undone in reverse leave every price as a criterion made fresh on the mesh prices it; without the
// take-back, the loop vertices of the undone removals keep v's planes and price dearer.
TEST(QuadricError, UndoTakesBackWhatARemovalHandedOn) {
    SurfaceMesh m = build_surface(wavy_sphere(), "wavy");
    auto criterion = make_quadric(kUnlimited, m);
    criterion->keep_undo();
    RemovalOptions opt;
    opt.best_fill = true;
    SurfaceRemover remover;
    std::vector<RemovalUndo> undos;
    for (int v = 0; v < 600; v += 5) {
        if (remover.plan(m, TriMesh::VertexHandle(v), opt, criterion.get(), nullptr) !=
            Reason::None)
            continue;
        remover.apply(m, criterion.get());
        RemovalUndo u;
        u.vertex = v;
        u.boundary = remover.star().boundary;
        for (auto h : remover.star().loop)
            u.loop.push_back(h.idx());
        undos.push_back(u);
    }
    ASSERT_GT(undos.size(), 50u);
    for (auto u = undos.rbegin(); u != undos.rend(); ++u) {
        std::vector<TriMesh::FaceHandle> deleted, restored;
        undo_removal(m, *u, &deleted, &restored);
        criterion->unremoved(deleted, restored);
    }
    auto fresh = make_quadric(kUnlimited, m);
    int compared = 0;
    for (int v = 0; v < 700; ++v) {
        Star s;
        if (gather_star(m, TriMesh::VertexHandle(v), s) != StarStatus::Ok) continue;
        for (int apex = 0; apex < static_cast<int>(s.loop.size()); ++apex) {
            const auto tris = fan_of(s, apex);
            // The undone faces come back under new indices, so a fresh criterion sums the
            // planes in another order: equal up to rounding.
            const double want = fresh->cost(m, s, tris, kUnlimited);
            EXPECT_NEAR(criterion->cost(m, s, tris, kUnlimited), want, 1e-12 * (1 + want))
                << "vertex " << v;
            ++compared;
        }
    }
    EXPECT_GT(compared, 3000);
}

// The same through the decimator, as the viewer's undo runs it: after its removals are
// undone, every vertex must be priced as by a decimator made fresh on the restored mesh.
TEST(QuadricError, DecimatorUndoLeavesThePricesOfAFreshRun) {
    SurfaceMesh m = build_surface(wavy_sphere(), "wavy");
    DecimateOptions o;
    o.criterion = "quadric";
    o.order = Order::Priority;
    o.target_ratio = 0.05; // no tolerance: every vertex is priced
    o.keep_history = true;
    SurfaceDecimator dec(m, o);
    int removed = 0;
    for (int k = 0; k < 400 && removed < 150; ++k)
        removed += dec.step() == Outcome::Removed;
    ASSERT_EQ(removed, 150);
    for (int k = 0; k < removed; ++k)
        ASSERT_TRUE(dec.undo());
    SurfaceMesh restored = m;
    SurfaceDecimator fresh(restored, o);
    int compared = 0;
    StepRecord a, b;
    for (int v = 0; v < static_cast<int>(m.mesh.n_vertices()); v += 3) {
        const Reason ra = dec.preview(v, a), rb = fresh.preview(v, b);
        ASSERT_EQ(ra, rb) << "vertex " << v;
        if (ra != Reason::None) continue;
        // Rebuilt faces sum the planes in another order, and the price is the root of a
        // quadric's value, which cancels where the surface is nearly flat: 1e-9 apart.
        EXPECT_NEAR(a.cost, b.cost, 1e-7 * b.cost + 1e-12) << "vertex " << v;
        ++compared;
    }
    EXPECT_GT(compared, 100);
}

// The greedy order keys a vertex not yet priced by the quadric's lower bound (the
// cheapest neighbour's collapse), and plans it only when that key comes to the top; a
// bound above a fill's price would hold a cheap vertex back. Every plan's price must be
// at least the bound: on a bracket (crease vertices priced along their feature line) and
// on a wavy sheet with boundary decimation (boundary chords), before any removal and
// after a third of the vertices went (quadrics handed on).
TEST(QuadricError, NoFillCostsLessThanTheLowerBound) {
    for (const RawMesh& raw : {make_bracket(2, 4), make_sheet(24, 24, 0.3)}) {
        SurfaceMesh m = build_surface(raw, "in");
        auto criterion = make_quadric(kUnlimited, m);
        FeatureEdges features;
        features.find(m.mesh, 30);
        RemovalOptions opt;
        opt.best_fill = true;
        opt.features = &features;
        opt.boundary_tolerance = 0.05;
        SurfaceRemover remover;
        int compared = 0, removed = 0;
        auto compare_all = [&] {
            for (auto v : m.mesh.vertices()) {
                if (m.mesh.status(v).deleted()) continue;
                if (remover.plan(m, v, opt, criterion.get(), nullptr) != Reason::None) continue;
                const double low = criterion->lower_bound(m, v);
                EXPECT_GE(remover.cost(), low * (1 - 1e-12)) << "vertex " << v.idx();
                ++compared;
            }
        };
        compare_all();
        const int n = static_cast<int>(m.mesh.n_vertices());
        for (int v = 0; v < n; v += 3) {
            const TriMesh::VertexHandle h(v);
            if (m.mesh.status(h).deleted()) continue;
            if (remover.plan(m, h, opt, criterion.get(), nullptr) != Reason::None) continue;
            remover.apply(m, criterion.get());
            ++removed;
        }
        compare_all();
        EXPECT_GT(removed, n / 5);
        EXPECT_GT(compared, n);
    }
}

namespace {

// The wavy sphere taken to half its vertices by `plane`, so that its stars' degrees vary.
SurfaceMesh half_decimated_sphere() {
    SurfaceMesh m = build_surface(wavy_sphere(), "wavy");
    DecimateOptions o;
    o.criterion = "plane";
    o.target_ratio = 0.5;
    SurfaceDecimator dec(m, o);
    dec.run();
    m.mesh.garbage_collection();
    return m;
}

// Every triangulation of the polygon lo..hi (closed by the edge hi-lo), by the apex k of
// the triangle on that edge.
std::vector<std::vector<std::array<int, 3>>> triangulations(int lo, int hi) {
    if (hi - lo < 2) return {{}};
    std::vector<std::vector<std::array<int, 3>>> out;
    for (int k = lo + 1; k < hi; ++k)
        for (const auto& left : triangulations(lo, k))
            for (const auto& right : triangulations(k, hi)) {
                out.push_back(left);
                out.back().insert(out.back().end(), right.begin(), right.end());
                out.back().push_back({lo, k, hi});
            }
    return out;
}

} // namespace

// The least-cost fill: the cheapest triangle the quadric names, and the best shape around
// it, costs no more than any triangulation of the loop (all of them, brute force, on the
// stars of a sphere half decimated so that degrees vary), holds that triangle, and costs
// what the quadric named with it.
TEST(QuadricError, TheLeastCostFillCostsNoMoreThanAnyTriangulation) {
    SurfaceMesh m = half_decimated_sphere();
    auto criterion = make_quadric(kUnlimited, m);
    Star star;
    std::vector<std::array<int, 3>> fill, global;
    std::vector<double> scratch;
    std::vector<Vec3> points;
    int stars = 0, by_degree[9] = {};
    for (auto v : m.mesh.vertices()) {
        if (gather_star(m, v, star) != StarStatus::Ok || star.loop.size() > 8) continue;
        const int d = static_cast<int>(star.loop.size());
        std::array<int, 3> t;
        double named = 0;
        if (!criterion->cheapest_triangle(m, star, t, named)) continue;
        points.clear();
        for (auto w : star.loop)
            points.push_back(m.mesh.point(w));
        fill_around(points, t, fill, scratch);
        ASSERT_EQ(fill.size(), size_t(d - 2));
        EXPECT_EQ(fill.front(), t);
        auto price = [&](const std::vector<std::array<int, 3>>& f) {
            global.clear();
            for (const auto& x : f)
                global.push_back(
                    {star.loop[x[0]].idx(), star.loop[x[1]].idx(), star.loop[x[2]].idx()});
            return criterion->cost(m, star, global, kUnlimited);
        };
        const double least = price(fill);
        EXPECT_NEAR(named, least, 1e-12 * (1 + least));
        double best = kUnlimited;
        for (const auto& tris : triangulations(0, d - 1))
            best = std::min(best, price(tris));
        EXPECT_LE(least, best * (1 + 1e-9) + 1e-15) << "vertex " << v.idx() << ", degree " << d;
        ++stars, ++by_degree[d];
    }
    EXPECT_GT(stars, 200);
    EXPECT_GT(by_degree[4] + by_degree[5], 20);
    EXPECT_GT(by_degree[7] + by_degree[8], 20);
}

// The greedy order keys a vertex by its least-cost fill's price before pricing it in full
// (SurfaceRemover::least_cost_bound): that key must never exceed the price a full plan
// finds, and must be that price wherever the plan takes the least-cost fill, or the order
// would take vertices out of turn.
TEST(QuadricError, TheLeastCostKeyBoundsThePlanAndIsItWhereThePlanTakesThatFill) {
    SurfaceMesh m = half_decimated_sphere();
    auto criterion = make_quadric(kUnlimited, m);
    RemovalOptions opt;
    opt.best_fill = true;
    SurfaceRemover bounder, planner;
    int equal = 0, below = 0;
    for (auto v : m.mesh.vertices()) {
        double key = 0;
        if (!bounder.least_cost_bound(m, v, opt, criterion.get(), key)) continue;
        // The plan that follows the key on its star and triangle is the plan made afresh.
        const Reason bounded = bounder.plan_bounded(m, opt, criterion.get());
        const Reason reason = planner.plan(m, v, opt, criterion.get(), nullptr);
        ASSERT_EQ(bounded, reason) << "vertex " << v.idx();
        if (reason != Reason::None) continue;
        EXPECT_EQ(bounder.cost(), planner.cost()) << "vertex " << v.idx();
        EXPECT_EQ(bounder.path(), planner.path()) << "vertex " << v.idx();
        EXPECT_EQ(bounder.planned(), planner.planned()) << "vertex " << v.idx();
        const double cost = planner.cost();
        EXPECT_LE(key, cost * (1 + 1e-9) + 1e-15) << "vertex " << v.idx();
        if (planner.path() == RemovalPath::LeastCost) {
            EXPECT_NEAR(key, cost, 1e-12 * (1 + cost)) << "vertex " << v.idx();
            ++equal;
        } else {
            ++below;
        }
    }
    EXPECT_GT(equal, 200);
    // The armadillo star whose least-cost fill passes: its key is its price too.
    SurfaceMesh f =
        load_surface(std::string(DECIMO_SOURCE_DIR) + "/tests/data/fallback-only-star.off");
    auto fc = make_quadric(kUnlimited, f);
    double key = 0;
    ASSERT_TRUE(bounder.least_cost_bound(f, TriMesh::VertexHandle(0), opt, fc.get(), key));
    ASSERT_EQ(planner.plan(f, TriMesh::VertexHandle(0), opt, fc.get(), nullptr), Reason::None);
    EXPECT_NEAR(key, planner.cost(), 1e-12 * (1 + key));
    EXPECT_GT(below, 0); // a few stars whose least-cost fill fails its checks
}

// A run to a target lets corners go, priced as if there were no features (and made
// dearer by the decimator): their least-cost key must then be that same unfeatured price,
// bounded on the same star. A feature line's vertex is split in two halves whose fills
// all cost its segment's price: its key must be that price, and its plan from the key the
// plan made afresh.
// (The bracket's lines are straight, priced 0; the wavy sphere's, at a low feature
// angle, bend.)
TEST(QuadricError, CornerAndFeatureLineKeysAreTheirPrices) {
    for (int mesh = 0; mesh < 2; ++mesh) {
        SurfaceMesh m = build_surface(mesh ? make_wavy_sphere(4) : make_bracket(2, 4), "in");
        auto criterion = make_quadric(kUnlimited, m);
        FeatureEdges features;
        features.find(m.mesh, mesh ? 8 : 30);
        RemovalOptions opt, unfeatured;
        opt.best_fill = unfeatured.best_fill = true;
        opt.features = &features;
        SurfaceRemover bounder, planner;
        int corners = 0, lines = 0, priced_line = 0, priced_corner = 0;
        for (auto v : m.mesh.vertices()) {
            if (m.mesh.is_boundary(v)) continue;
            const Reason featured = planner.plan(m, v, opt, criterion.get(), nullptr);
            const bool on_line = featured == Reason::None && planner.star().feature;
            const double line_price = planner.cost();
            double key = 0;
            if (featured == Reason::Feature) { // a corner: keyed only when corners may go
                EXPECT_FALSE(bounder.least_cost_bound(m, v, opt, criterion.get(), key));
            }
            if (!bounder.least_cost_bound(m, v, opt, criterion.get(), key, true)) continue;
            if (on_line) {
                EXPECT_FALSE(bounder.bounded_corner()) << "vertex " << v.idx();
                EXPECT_EQ(key, line_price) << "vertex " << v.idx();
                ASSERT_EQ(bounder.plan_bounded(m, opt, criterion.get()), Reason::None);
                EXPECT_EQ(bounder.planned(), planner.planned()) << "vertex " << v.idx();
                EXPECT_EQ(bounder.cost(), line_price) << "vertex " << v.idx();
                ++lines;
                priced_line += line_price > 0;
                continue;
            }
            EXPECT_EQ(bounder.bounded_corner(), featured == Reason::Feature)
                << "vertex " << v.idx();
            if (!bounder.bounded_corner()) continue;
            const Reason bounded = bounder.plan_bounded(m, unfeatured, criterion.get());
            ASSERT_EQ(bounded, planner.plan(m, v, unfeatured, criterion.get(), nullptr));
            if (bounded != Reason::None) continue;
            EXPECT_EQ(bounder.planned(), planner.planned()) << "vertex " << v.idx();
            EXPECT_EQ(bounder.cost(), planner.cost()) << "vertex " << v.idx();
            EXPECT_LE(key, planner.cost() * (1 + 1e-9) + 1e-15) << "vertex " << v.idx();
            ++corners;
            priced_corner += planner.cost() > 0;
        }
        EXPECT_GT(corners, 4);
        EXPECT_GT(lines, 4);
        if (mesh) { // on the wavy sphere, where lines bend
            EXPECT_GT(priced_line, 4);
            EXPECT_GT(priced_corner, 4);
        }
    }
}

// The mean local tessellation size counts the plans that built one: the least-cost fill
// needs none, and counted as zero it took the mean of a quadric run far below any loop's.
TEST(QuadricError, TheMeanLocalTessellationCountsOnlyPlansThatBuiltOne) {
    SurfaceMesh m = build_surface(wavy_sphere(), "wavy");
    DecimateOptions o;
    o.target_ratio = 0.3;
    o.order = Order::Priority;
    SurfaceDecimator dec(m, o);
    dec.run();
    const DecimateStats& s = dec.stats();
    ASSERT_GT(s.paths[static_cast<int>(RemovalPath::LeastCost)], s.attempts / 2);
    EXPECT_GT(s.plans.local_tessellations, 0);
    EXPECT_LT(s.plans.local_tessellations, s.attempts / 2);
    // Each tessellation of a loop of d >= 3 holds at least d - 2 >= 1 triangles.
    EXPECT_GE(s.plans.local_simplices, s.plans.local_tessellations);
}

// A feature line's two halves all cost the line's new segment, so each half takes its
// best-shaped fill that passes, checked best first. Against a criterion that gives every
// fill one price without saying so (each half then weighed with the other's best held,
// every fill checked), each half's smallest angle is at least as large. (Larger only
// rarely: on fandisk_large the first removal where the two differ is the 13293rd.)
TEST(QuadricError, EachHalfOfAFeatureLineTakesItsBestShapedFill) {
    // The smallest angle of the record's triangles with every corner on the loop from
    // `from` to `to` (a half, ends included).
    auto half_angle = [](const StepRecord& r, int from, int to) {
        const int d = static_cast<int>(r.loop.size());
        auto in_half = [&](int i) { return (i - from + d) % d <= (to - from + d) % d; };
        auto point = [&](int i) {
            const Vec3d& p = r.loop_positions[i];
            return Vec3(p.x, p.y, p.z);
        };
        double smallest = 180;
        for (size_t t = 0; t + 2 < r.inserted.size(); t += 3) {
            const int a = r.inserted[t], b = r.inserted[t + 1], c = r.inserted[t + 2];
            if (in_half(a) && in_half(b) && in_half(c))
                smallest = std::min(smallest, smallest_angle_deg(point(a), point(b), point(c)));
        }
        return smallest;
    };
    int lines = 0, better = 0;
    for (const RawMesh& raw : {make_wavy_sphere(4), make_bracket(6, 10)}) {
        SurfaceMesh m = coarsened_by_plane(raw, 8);
        auto quadric = make_quadric(kUnlimited, m);
        plan_against_same_price(
            m, 8, *quadric, [&](int v, const StepRecord& a, const StepRecord& b) {
                if (a.feature_ends[0] < 0) return;
                const int e0 = a.feature_ends[0], e1 = a.feature_ends[1];
                for (auto [from, to] : {std::pair{e0, e1}, std::pair{e1, e0}}) {
                    const double mine = half_angle(a, from, to), theirs = half_angle(b, from, to);
                    EXPECT_GE(mine, theirs - 1e-9) << "vertex " << v;
                    better += mine > theirs + 1e-9;
                }
                ++lines;
            });
    }
    std::printf("%d feature-line plans, %d halves better shaped\n", lines, better);
    EXPECT_GT(lines, 100);
}
