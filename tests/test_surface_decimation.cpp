// Surfaces: genus, boundary loops and manifoldness survive; `original` keeps the input
// within tolerance (measured); regions freeze what they cover.
#include "decimate/criteria.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/surface_removal.hpp"
#include "geometry/surface_distance.hpp"
#include "geometry/triangle_bvh.hpp"
#include "io/surface_io.hpp"
#include "mesh/mesh_check.hpp"
#include "same_price_plans.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <thread>

using namespace decimo;
using namespace decimo::testing;

namespace {

struct Topology {
    int components, loops, genus;
    bool operator==(const Topology&) const = default;
};
Topology topology(const SurfaceMesh& m) {
    Topology t{};
    topology_summary(m, t.components, t.loops, t.genus);
    return t;
}

double diagonal(const RawMesh& r) {
    Vec3d lo = r.points[0], hi = r.points[0];
    for (auto& p : r.points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                     (hi.z - lo.z) * (hi.z - lo.z));
}

// Largest distance from an input vertex to the decimated surface (brute force).
double max_distance_to(const RawMesh& original, const SurfaceMesh& m) {
    std::vector<Vec3d> p;
    std::vector<int> f;
    compact_surface(m, p, f);
    double worst = 0;
    for (const auto& q : original.points) {
        double best = INFINITY;
        for (size_t i = 0; i < f.size(); i += 3) {
            auto v = [&](int k) { return Vec3(p[f[i + k]].x, p[f[i + k]].y, p[f[i + k]].z); };
            best = std::min(best, point_triangle_distance2(Vec3(q.x, q.y, q.z), v(0), v(1), v(2)));
        }
        worst = std::max(worst, std::sqrt(best));
    }
    return worst;
}

// Decimates step by step: topology, boundary and validity are kept; with the plane
// criterion every removed vertex was within the tolerance when it went: of its star's
// average plane (eq. 5.2), or for a vertex on a feature line of the segment that replaced
// its two feature edges. The removals split by fill as `stats` says; with the thesis's
// fill the thesis path carries at least `min_delaunay_share` of them.
void expect_preserved(const RawMesh& raw, const DecimateOptions& opt, long long* removed = nullptr,
                      double min_delaunay_share = 0.9) {
    SurfaceMesh m = build_surface(raw, "generated");
    ASSERT_EQ(m.kind, MeshKind::Surface);
    Topology t0 = topology(m);
    auto b0 = boundary_edge_set(m);
    const bool plane = opt.criterion.empty() || opt.criterion == "plane";
    const double bound = (std::isnan(opt.tolerance) ? 0.001 : opt.tolerance) * diagonal(raw);
    SurfaceDecimator dec(m, opt);
    StepRecord rec;
    long long removals = 0, by_path[kPathCount] = {}, on_features = 0;
    double worst = 0;
    for (Outcome o; (o = dec.step(&rec)) != Outcome::Finished;) {
        if (o != Outcome::Removed) continue;
        ++removals;
        ++by_path[static_cast<int>(rec.path)];
        const Vec3d& v = rec.candidate_position;
        double distance;
        if (rec.feature_ends[0] >= 0) {
            ++on_features;
            const Vec3d &a = rec.loop_positions[rec.feature_ends[0]],
                        &b = rec.loop_positions[rec.feature_ends[1]];
            distance = std::sqrt(point_triangle_distance2(v, a, b, b));
        } else {
            const Vec3d &c = rec.plane_origin, &n = rec.plane_normal;
            distance = std::fabs((v.x - c.x) * n.x + (v.y - c.y) * n.y + (v.z - c.z) * n.z);
        }
        worst = std::max(worst, distance);
    }
    if (plane) {
        EXPECT_LE(worst, bound * (1 + 1e-9)) << "a removal beyond the plane tolerance";
        // A tolerance meant to be used must have been (1e-9 on the bracket keeps to flats).
        if (bound > 1e-6 * diagonal(raw)) {
            EXPECT_GT(worst, 0.2 * bound) << "the tolerance was not used: the test shows nothing";
        }
    }
    const DecimateStats& st = dec.stats();
    EXPECT_EQ(st.removed, removals);
    for (int p = 0; p < kPathCount; ++p)
        EXPECT_EQ(st.paths[p], by_path[p]) << to_string(RemovalPath(p));
    EXPECT_EQ(by_path[int(RemovalPath::None)] + by_path[int(RemovalPath::Collapse)], 0);
    if (opt.fill == Fill::Delaunay) {
        EXPECT_GE(by_path[int(RemovalPath::Delaunay)], min_delaunay_share * removals);
    }
    if (opt.feature_angle >= 180) {
        EXPECT_EQ(on_features, 0);
    }
    CheckReport r = check_surface(m);
    EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
    EXPECT_EQ(topology(m), t0);
    EXPECT_EQ(boundary_edge_set(m), b0);
    EXPECT_GT(removals, 0);
    if (removed) *removed = removals;
}

// The viewer's way of working: `rounds` times, `steps` removals and then `undos` of them.
void step_and_undo(SurfaceDecimator& dec, int rounds, int steps, int undos) {
    for (int round = 0; round < rounds; ++round) {
        for (int k = 0; k < steps; ++k)
            dec.step();
        for (int k = 0; k < undos; ++k)
            dec.undo();
    }
}

} // namespace

TEST(SurfaceDecimation, SpherePlaneCriterion) {
    DecimateOptions o;
    o.tolerance = 0.01;
    expect_preserved(make_sphere(4), o);
}

TEST(SurfaceDecimation, SpherePathologicalKeepsGenusZero) {
    DecimateOptions o;
    o.criterion = "pathological";
    long long removed = 0;
    expect_preserved(make_sphere(3), o, &removed);
    EXPECT_GT(removed, 500); // of 642
}

TEST(SurfaceDecimation, TorusKeepsGenusOne) {
    DecimateOptions o;
    o.criterion = "pathological";
    long long removed = 0;
    expect_preserved(make_torus(48, 24), o, &removed);
    EXPECT_GT(removed, 48 * 24 / 2);
}

TEST(SurfaceDecimation, OpenSheetKeepsItsBoundary) {
    DecimateOptions o;
    o.tolerance = 0.002;
    long long removed = 0;
    expect_preserved(make_sheet(60, 50, 0.2), o, &removed);
    EXPECT_GT(removed, 100);
}

TEST(SurfaceDecimation, BracketKeepsHolesAndSharpEdges) {
    RawMesh raw = make_bracket(2, 4);
    SurfaceMesh m = build_surface(raw, "bracket");
    EXPECT_EQ(topology(m).genus, 2);
    DecimateOptions o;
    o.tolerance = 1e-9; // flat regions only
    long long removed = 0;
    expect_preserved(raw, o, &removed);
    EXPECT_GT(removed, static_cast<long long>(raw.points.size()) / 2);
    // Sharp edges survive: the result is exactly as far from the input as before (zero).
    SurfaceMesh m2 = build_surface(raw, "bracket");
    SurfaceDecimator dec(m2, o);
    dec.run();
    EXPECT_LT(max_distance_to(raw, m2), 1e-9);
}

TEST(SurfaceDecimation, OriginalCriterionBoundsDistanceToInput) {
    RawMesh raw = make_sheet(50, 50, 0.3);
    const double tol = 0.004, diag = diagonal(raw);
    for (const char* crit : {"original", "guided", "plane"}) {
        SurfaceMesh m = build_surface(raw, "sheet");
        DecimateOptions o;
        o.criterion = crit;
        o.tolerance = tol;
        SurfaceDecimator dec(m, o);
        dec.run();
        double d = max_distance_to(raw, m);
        if (std::string(crit) != "plane") {
            EXPECT_LE(d, tol * diag * (1 + 1e-9)) << "original drifted to " << d / diag;
            EXPECT_GT(dec.stats().removed, 500);
        } else {
            // The thesis's criterion on the current surface drifts past the tolerance.
            EXPECT_GT(d, tol * diag) << "plane criterion unexpectedly stayed within tolerance";
        }
    }
}

TEST(SurfaceDecimation, PriorityToTargetRatio) {
    SurfaceMesh m = build_surface(make_sphere(4), "sphere");
    DecimateOptions o;
    o.criterion = "original";
    o.order = Order::Priority;
    o.target_ratio = 0.15;
    SurfaceDecimator dec(m, o);
    const long long n0 = dec.vertex_count();
    dec.run();
    EXPECT_EQ(dec.vertex_count(), std::llround(0.15 * n0));
    EXPECT_TRUE(check_surface(m).valid);
}

TEST(SurfaceDecimation, FrozenRegionSurvives) {
    RawMesh raw = make_sheet(40, 40, 0.0 + 0.05);
    SurfaceMesh m = build_surface(raw, "sheet");
    Region box;
    box.shape = Region::Shape::Box;
    box.lo = {0.2, 0.2, -1};
    box.hi = {0.6, 0.6, 1};
    box.frozen = true;
    DecimateOptions o;
    o.criterion = "pathological";
    o.regions = {box};
    SurfaceDecimator dec(m, o);
    dec.run();
    long long inside = 0;
    for (size_t i = 0; i < raw.points.size(); ++i) {
        if (!box.contains(static_cast<int>(i), raw.points[i])) continue;
        ++inside;
        EXPECT_FALSE(m.mesh.status(TriMesh::VertexHandle(static_cast<int>(i))).deleted());
    }
    EXPECT_GT(inside, 50);
    EXPECT_GT(dec.stats().removed, 500);
}

TEST(SurfaceDecimation, BoundaryDecimationRemovesStraightBoundaryVertices) {
    RawMesh raw = make_sheet(30, 30, 0.0);
    // Planar sheet: straight boundary sides; corners must stay.
    SurfaceMesh m = build_surface(raw, "sheet");
    DecimateOptions o;
    o.boundary_tolerance = 1e-9;
    SurfaceDecimator dec(m, o);
    dec.run();
    EXPECT_TRUE(check_surface(m).valid);
    long long boundary = 0;
    for (auto v : m.mesh.vertices())
        if (!m.mesh.status(v).deleted() && m.mesh.is_boundary(v)) ++boundary;
    EXPECT_EQ(boundary, 4); // only the corners
    EXPECT_NEAR(check_surface(m).area, 1.0, 1e-12);
}

TEST(SurfaceDecimation, UndoRestoresInteriorAndBoundaryRemovals) {
    // A wavy sheet with boundary decimation on: the history holds open (boundary) loops
    // as well as closed ones, and undoing everything must give the input faces back.
    RawMesh raw = make_sheet(16, 16, 0.05);
    SurfaceMesh m = build_surface(raw, "sheet");
    std::vector<Vec3d> p0;
    std::vector<int> f0;
    compact_surface(m, p0, f0);
    DecimateOptions o;
    o.keep_history = true;
    o.boundary_tolerance = 1e-3;
    o.tolerance = 0.02;
    SurfaceDecimator dec(m, o);
    dec.run();
    long long boundary_removed = dec.stats().removed - dec.stats().removed_interior;
    ASSERT_GT(boundary_removed, 0);
    ASSERT_GT(dec.stats().removed_interior, 0);
    auto alive_faces = [&] {
        long long n = 0;
        for (auto f : m.mesh.faces())
            n += !m.mesh.status(f).deleted();
        return n;
    };
    auto path_total = [&] {
        long long n = 0;
        for (long long c : dec.stats().paths)
            n += c;
        return n;
    };
    ASSERT_EQ(path_total(), dec.stats().removed);
    while (dec.undo()) {
        ASSERT_EQ(dec.stats().elements_final, alive_faces()); // each undo's face count
        ASSERT_EQ(path_total(), dec.stats().removed);         // and its fill's count
    }

    std::vector<Vec3d> p1;
    std::vector<int> f1;
    compact_surface(m, p1, f1);
    EXPECT_EQ(p0.size(), p1.size());
    EXPECT_EQ(decimo::testing::canonical_triangles(f0), decimo::testing::canonical_triangles(f1));
    EXPECT_EQ(dec.stats().elements_final, static_cast<long long>(f0.size() / 3));
}

TEST(SurfaceDecimation, BlockRatesCountBusyTimeNotPauses) {
    // A viewer steps, pauses and runs again; the removal rate of a block of 500 removals
    // must not count the pause (as wall time it would be under 500 / 0.3 s).
    SurfaceMesh m = build_surface(make_torus(48, 24), "generated");
    DecimateOptions o;
    o.criterion = "pathological";
    SurfaceDecimator dec(m, o);
    int removed = 0;
    while (removed < 250)
        removed += dec.step(nullptr) == Outcome::Removed;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    dec.run_for(10.0, 0); // the rest of the block, and beyond, in one batch
    ASSERT_GE(dec.stats().block_rates.size(), 2u);
    for (double rate : dec.stats().block_rates)
        EXPECT_GT(rate, 500 / 0.3);
}

namespace {

// The two-sided distance between the input and the result, Metro-style (vertices and
// 50k area samples per side).
double hausdorff(const RawMesh& raw, const SurfaceMesh& m) {
    TriangleSurface a;
    a.points = raw.points;
    for (size_t f = 0; f < raw.face_count(); ++f)
        a.triangles.push_back({raw.indices[raw.face_offsets[f]],
                               raw.indices[raw.face_offsets[f] + 1],
                               raw.indices[raw.face_offsets[f] + 2]});
    return surface_distance(a, triangle_surface(m), 50000, 3).hausdorff();
}

// A bumpy sphere: smooth, curved everywhere, with detail at two scales.
RawMesh bumpy_sphere(int subdivisions = 5) {
    RawMesh r = make_sphere(subdivisions);
    for (auto& p : r.points) {
        const double k =
            1 + 0.08 * std::sin(4 * p.x) * std::cos(5 * p.y) + 0.02 * std::sin(13 * p.z);
        p = {p.x * k, p.y * k, p.z * k};
    }
    return r;
}

} // namespace

// The greedy order is greedy: run to a vertex count in cost order, the error matches a
// tolerance run that lands on the same count (issue 12: Hausdorff within 1.2x of it).
TEST(SurfaceDecimation, TargetRunMatchesToleranceRunAtTheSameCount) {
    for (const RawMesh& raw : {bumpy_sphere(), make_sheet(80, 80, 0.3)}) {
        SurfaceMesh tol_mesh = build_surface(raw, "in");
        DecimateOptions t;
        t.criterion = "original";
        t.tolerance = 0.002;
        SurfaceDecimator by_tolerance(tol_mesh, t);
        by_tolerance.run();
        const long long count = by_tolerance.vertex_count();
        ASSERT_LT(count, static_cast<long long>(raw.points.size()) / 3);

        SurfaceMesh target_mesh = build_surface(raw, "in");
        DecimateOptions g;
        g.criterion = "original";
        g.order = Order::Priority;
        g.target_vertices = count;
        SurfaceDecimator greedy(target_mesh, g);
        greedy.run();
        ASSERT_EQ(greedy.vertex_count(), count);
        const double h_tol = hausdorff(raw, tol_mesh), h_target = hausdorff(raw, target_mesh);
        EXPECT_LE(h_target, 1.2 * h_tol)
            << "target run " << h_target << ", tolerance run " << h_tol;
        EXPECT_TRUE(check_surface(target_mesh).valid);
    }
}

// `original` with --boundary-tolerance: boundary vertices carry and bound their points like
// any other (issue 12, item 6: the bound broke and the points were lost).
TEST(SurfaceDecimation, OriginalBoundHoldsWithBoundaryDecimation) {
    const RawMesh raw = make_sheet(40, 40, 0.2);
    SurfaceMesh m = build_surface(raw, "sheet");
    DecimateOptions o;
    o.criterion = "original";
    o.tolerance = 0.002;
    o.boundary_tolerance = 0.001;
    SurfaceDecimator dec(m, o);
    dec.run();
    const double diag = diagonal(raw);
    EXPECT_GT(dec.stats().removed, 400);
    EXPECT_GT(dec.stats().removed, dec.stats().removed_interior); // boundary vertices went too
    EXPECT_LE(max_distance_to(raw, m), 0.002 * diag * (1 + 1e-9));
    // Both sides, sampled: the 7-point check per new triangle leaves a small slack.
    EXPECT_LE(hausdorff(raw, m), 0.002 * diag * 1.25);
}

// Feature lines and corners (Schroeder 1992): on a plate with square holes every edge is
// straight and every corner has three feature edges, so removing every vertex that may go
// (pathological) must keep the geometry exactly with features on, and changes it with
// features off. Feature vertices do go, along their lines, with their loops split.
TEST(SurfaceDecimation, FeaturesKeepCornersAndCreaseLines) {
    const RawMesh raw = make_bracket(2, 4);
    const double diag = diagonal(raw);
    for (double angle : {30.0, 180.0}) {
        SurfaceMesh m = build_surface(raw, "bracket");
        DecimateOptions o;
        o.criterion = "pathological";
        o.feature_angle = angle;
        SurfaceDecimator dec(m, o);
        StepRecord r;
        long long split = 0, removed = 0;
        for (Outcome out; (out = dec.step(&r)) != Outcome::Finished;)
            if (out == Outcome::Removed) ++removed, split += r.feature_ends[0] >= 0;
        EXPECT_TRUE(check_surface(m).valid);
        EXPECT_GT(removed, static_cast<long long>(raw.points.size()) / 2);
        const double h = hausdorff(raw, m);
        if (angle < 180) {
            EXPECT_LT(h, 1e-9 * diag) << "features on: the plate changed shape";
            EXPECT_GT(split, 20) << "no vertex went along a feature line";
            EXPECT_GT(dec.stats().rejected[int(Reason::Feature)], 0);
        } else {
            EXPECT_GT(h, 0.01 * diag) << "features off should round the plate off";
            EXPECT_EQ(split, 0);
        }
    }
}

// --attribute-weight: red dots on a flat sheet (no coarser mesh can carry them) survive when
// their interpolation error is priced, and go when only the geometry is.
TEST(SurfaceDecimation, AttributeWeightKeepsColourDetail) {
    RawMesh raw = make_sheet(40, 40, 0.001);
    VertexAttribute red{"red", "uchar", {}};
    for (size_t v = 0; v < raw.points.size(); ++v)
        red.values.push_back((v % 40 * 3 + v / 40 * 5) % 11 == 0 ? 255 : 0);
    raw.attributes.push_back(red);
    long long dots_left[2] = {0, 0};
    for (int weighted = 0; weighted < 2; ++weighted) {
        SurfaceMesh m = build_surface(raw, "sheet");
        DecimateOptions o;
        o.criterion = "plane";
        o.tolerance = 0.01;
        if (weighted) o.attribute_weights.push_back({"red", 1.0});
        SurfaceDecimator dec(m, o);
        dec.run();
        EXPECT_GT(dec.stats().removed, 300);
        for (auto v : m.mesh.vertices())
            if (!m.mesh.status(v).deleted() && m.attributes[0].values[v.idx()] == 255 &&
                !m.mesh.is_boundary(v))
                ++dots_left[weighted];
    }
    EXPECT_GT(dots_left[1], 3 * dots_left[0] + 20)
        << "weighted " << dots_left[1] << ", unweighted " << dots_left[0];
    DecimateOptions bad;
    bad.attribute_weights.push_back({"no_such", 1.0});
    SurfaceMesh m = build_surface(raw, "sheet");
    EXPECT_THROW(SurfaceDecimator(m, bad), std::invalid_argument);
}

// A run to a target goes past the corners (priced as if featureless, then doubled, or at
// last with the features let go) rather than stop short; a run to a tolerance keeps them.
TEST(SurfaceDecimation, FeaturesAreLetGoOnlyToReachATarget) {
    const RawMesh raw = make_bracket(2, 4);
    for (int to_target = 0; to_target < 2; ++to_target) {
        SurfaceMesh m = build_surface(raw, "bracket");
        DecimateOptions o;
        o.criterion = "original";
        o.order = Order::Priority;
        if (to_target)
            o.target_vertices = 20;
        else
            o.tolerance = 0.05;
        SurfaceDecimator dec(m, o);
        dec.run();
        EXPECT_TRUE(check_surface(m).valid);
        if (to_target) {
            EXPECT_EQ(dec.vertex_count(), 20); // below the 24 corners: corners went too
        } else {
            EXPECT_EQ(dec.stats().features_relaxed_at, -1);
            EXPECT_EQ(dec.vertex_count(), 24); // the plate's and the holes' corners stay
        }
    }
}

// The `original` cost of a fill, priced in any order and again, is the two-sided distance
// computed by brute force: v to the new triangles, and the 7 points of each new triangle
// (edge midpoints, centroid, three inner points) to every original triangle. Guards the
// per-triangle memo of the second side as well as the BVH.
TEST(SurfaceDecimation, OriginalCostIsTheTwoSidedDistanceInAnyOrder) {
    const RawMesh raw = bumpy_sphere(3);
    SurfaceMesh m = build_surface(raw, "bumpy");
    auto criterion = make_original(kUnlimited, m);
    auto brute = [&](const Star& s, const std::vector<std::array<int, 3>>& tris) {
        auto at = [&](int v) { return raw.points[v]; };
        double worst2 = 0, to_fill = kUnlimited;
        for (const auto& t : tris)
            to_fill = std::min(
                to_fill, point_triangle_distance2(at(s.v.idx()), at(t[0]), at(t[1]), at(t[2])));
        worst2 = to_fill;
        const double w[7][3] = {{.5, .5, 0},
                                {0, .5, .5},
                                {.5, 0, .5},
                                {1. / 3, 1. / 3, 1. / 3},
                                {2. / 3, 1. / 6, 1. / 6},
                                {1. / 6, 2. / 3, 1. / 6},
                                {1. / 6, 1. / 6, 2. / 3}};
        for (const auto& t : tris)
            for (const auto& k : w) {
                const Vec3d a = at(t[0]), b = at(t[1]), c = at(t[2]);
                const Vec3d p{k[0] * a.x + k[1] * b.x + k[2] * c.x,
                              k[0] * a.y + k[1] * b.y + k[2] * c.y,
                              k[0] * a.z + k[1] * b.z + k[2] * c.z};
                double nearest = kUnlimited;
                for (size_t f = 0; f < raw.face_count(); ++f) {
                    const int* q = &raw.indices[raw.face_offsets[f]];
                    nearest = std::min(nearest,
                                       point_triangle_distance2(p, at(q[0]), at(q[1]), at(q[2])));
                }
                worst2 = std::max(worst2, nearest);
            }
        return std::sqrt(worst2);
    };
    // Every fan of 40 stars: fans of neighbouring stars share triangles.
    struct Case {
        Star star;
        std::vector<std::array<int, 3>> tris;
        double expected;
    };
    std::vector<Case> cases;
    for (int v = 0; v < 400; v += 10) {
        Star s;
        ASSERT_EQ(gather_star(m, TriMesh::VertexHandle(v), s), StarStatus::Ok);
        for (int apex = 0; apex < static_cast<int>(s.loop.size()); ++apex) {
            auto tris = fan_of(s, apex);
            const double e = brute(s, tris);
            cases.push_back({s, std::move(tris), e});
        }
    }
    const double slack = 2e-6 * diagonal(raw); // samples nearer than 1e-6 of it stop early
    std::mt19937 rng(7);
    for (int round = 0; round < 2; ++round) {
        std::shuffle(cases.begin(), cases.end(), rng);
        for (const Case& c : cases)
            EXPECT_NEAR(criterion->cost(m, c.star, c.tris, kUnlimited), c.expected, slack);
    }
}

// The priority order prices vertices with a remover that stops at the first valid fill
// when the cost cannot depend on the fill: its cost and its verdict must be those of the
// full choice, for a criterion of the star (plane) and one of the fill (original).
TEST(SurfaceDecimation, PricingOnlyGivesTheFullPlansCost) {
    const RawMesh raw = bumpy_sphere(3);
    SurfaceMesh m = build_surface(raw, "bumpy");
    RemovalOptions opt;
    opt.best_fill = true;
    for (int which = 0; which < 2; ++which) {
        auto criterion = which == 0 ? make_plane(kUnlimited) : make_original(kUnlimited, m);
        SurfaceRemover full, pricing;
        pricing.set_pricing_only(true);
        int compared = 0;
        for (int v = 0; v < static_cast<int>(m.mesh.n_vertices()); v += 3) {
            const TriMesh::VertexHandle h(v);
            const Reason a = full.plan(m, h, opt, criterion.get(), nullptr);
            const Reason b = pricing.plan(m, h, opt, criterion.get(), nullptr);
            ASSERT_EQ(a, b) << criterion->name() << " at vertex " << v;
            if (a != Reason::None) continue;
            EXPECT_EQ(full.cost(), pricing.cost()) << criterion->name() << " at vertex " << v;
            ++compared;
        }
        EXPECT_GT(compared, 100) << criterion->name();
    }
}

// The priority order applies a vertex's kept pricing fill without planning again, but a
// removal that is not a neighbour's can still make one of that fill's diagonals an edge:
// on an octahedron, removing the south pole with the diagonal +x -x makes that edge, and the
// north pole's kept fill (the same diagonal) must then be refused, not applied twice over.
TEST(SurfaceDecimation, AKeptFillIsRefusedWhereARemovalElsewhereMadeItsDiagonal) {
    RawMesh raw;
    raw.points = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        for (int f : {i, j, 4})
            raw.indices.push_back(f);
        raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
        for (int f : {j, i, 5})
            raw.indices.push_back(f);
        raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
    }
    SurfaceMesh m = build_surface(raw, "octahedron");
    RemovalOptions opt;
    SurfaceRemover north, south;
    ASSERT_EQ(north.plan(m, TriMesh::VertexHandle(4), opt, nullptr, nullptr), Reason::None);
    SurfaceRemover::KeptChoice kept;
    ASSERT_TRUE(north.keep_choice(kept));
    ASSERT_EQ(kept.count, 2);
    // The north fill's diagonal, as loop indices of the north star.
    std::array<int, 2> diagonal{-1, -1};
    for (int k = 0; k < kept.count; ++k)
        for (int e = 0; e < 3; ++e) {
            const int i = kept.tris[k][e], j = kept.tris[k][(e + 1) % 3];
            if ((i + 1) % 4 != j && (j + 1) % 4 != i) diagonal = {i, j};
        }
    ASSERT_GE(diagonal[0], 0);
    const int a = north.star().loop[diagonal[0]].idx(), b = north.star().loop[diagonal[1]].idx();
    // The south pole goes with a fill along the same diagonal (the loop is the same square,
    // and the ids break the co-circular tie the same way).
    ASSERT_EQ(south.plan(m, TriMesh::VertexHandle(5), opt, nullptr, nullptr), Reason::None);
    south.apply(m, nullptr);
    bool same = false;
    for (auto h : m.mesh.voh_range(TriMesh::VertexHandle(a)))
        same |= m.mesh.to_vertex_handle(h).idx() == b;
    ASSERT_TRUE(same) << "the south fill took the other diagonal";
    SurfaceRemover again;
    EXPECT_FALSE(again.replan(m, TriMesh::VertexHandle(4), opt, nullptr, kept));
}

// Undo gives the undone vertex's loop new stars; their kept fills must not be applied to
// them. A priority run with undos in the middle must end as a valid surface of its genus.
TEST(SurfaceDecimation, APriorityRunWithUndosInTheMiddleStaysValid) {
    for (const char* criterion : {"quadric", "original"}) {
        SurfaceMesh m = build_surface(make_wavy_sphere(4), "wavy");
        DecimateOptions o;
        o.criterion = criterion;
        o.order = Order::Priority;
        o.target_ratio = 0.1;
        o.keep_history = true;
        SurfaceDecimator dec(m, o);
        step_and_undo(dec, 6, 120, 60);
        dec.run();
        const CheckReport check = check_surface(m);
        EXPECT_TRUE(check.valid) << criterion;
        EXPECT_EQ(check.genus, 0) << criterion;
        EXPECT_EQ(dec.vertex_count(), std::llround(0.1 * static_cast<double>(m.mesh.n_vertices())))
            << criterion;
    }
}

// Undo hands the removed star's carried points back to its faces, so `original` still bounds
// the distance of every original vertex after a run with undos in the middle.
TEST(SurfaceDecimation, OriginalKeepsItsBoundThroughUndos) {
    RawMesh raw = make_sheet(50, 50, 0.3);
    const double tol = 0.004, diag = diagonal(raw);
    SurfaceMesh m = build_surface(raw, "sheet");
    DecimateOptions o;
    o.criterion = "original";
    o.tolerance = tol;
    o.keep_history = true;
    SurfaceDecimator dec(m, o);
    step_and_undo(dec, 8, 200, 150);
    dec.run();
    EXPECT_GT(dec.stats().removed, 500);
    EXPECT_LE(max_distance_to(raw, m), tol * diag * (1 + 1e-9));
}

// A criterion that prices the star alone (plane) ranks the fills by shape and checks them
// best first; it must choose what checking every fill chooses. The reference is a criterion
// that says it prices the fill but gives every fill the same price, so the plan weighs
// each fill in turn.
TEST(SurfaceDecimation, ShapeRankedChoiceIsTheChoiceOfCheckingEveryFill) {
    int compared = 0, not_delaunay = 0;
    for (const RawMesh& raw : {make_wavy_sphere(4), make_bracket(6, 10)}) {
        SurfaceMesh m = coarsened_by_plane(raw, NAN); // where ranking has work to do
        auto plane = make_plane(kUnlimited);
        plan_against_same_price(m, 30, *plane,
                                [&](int v, const StepRecord& a, const StepRecord& b) {
                                    EXPECT_EQ(a.inserted, b.inserted) << "vertex " << v;
                                    EXPECT_EQ(a.path, b.path) << "vertex " << v;
                                    ++compared;
                                    not_delaunay += a.path != RemovalPath::Delaunay;
                                });
    }
    std::printf("%d plans compared, %d not the local Delaunay\n", compared, not_delaunay);
    EXPECT_GT(compared, 1000);
    EXPECT_GE(not_delaunay, 10); // fans and shape fills win too
}

// CGAL's octahedron.off to 20%: with both apexes removed the square between them would be
// covered twice, face on face, which `decimo check` calls inverted. A fill may not fold
// flat onto the face across a loop edge, so another vertex goes instead.
TEST(SurfaceDecimation, NoFillFoldsOntoTheFaceAcrossItsLoop) {
    RawMesh raw;
    raw.points = {{0, 0, 2}, {2, 0, 0}, {0, 2, 0}, {-2, 0, 0}, {0, -2, 0}, {0, 0, -2}};
    for (std::initializer_list<int> f : {std::initializer_list<int>{1, 0, 4},
                                         {4, 0, 3},
                                         {3, 0, 2},
                                         {2, 0, 1},
                                         {1, 5, 2},
                                         {2, 5, 3},
                                         {3, 5, 4},
                                         {4, 5, 1}}) {
        raw.indices.insert(raw.indices.end(), f);
        raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
    }
    for (const char* criterion : {"quadric", "plane", "original"}) {
        SurfaceMesh m = build_surface(raw, "octahedron");
        DecimateOptions o;
        o.criterion = criterion;
        o.order = Order::Priority; // as the CLI runs to a target
        o.target_ratio = 0.2;
        SurfaceDecimator dec(m, o);
        dec.run();
        EXPECT_EQ(dec.stats().removed, 2) << criterion;
        // Checked as `decimo check` reads the file: a flat result loads as planar.
        const std::string path = (std::filesystem::temp_directory_path() /
                                  ("decimo-octahedron-" + std::string(criterion) + ".off"))
                                     .string();
        save_surface(m, path);
        const CheckReport check = check_surface(load_surface(path));
        std::filesystem::remove(path);
        EXPECT_TRUE(check.valid) << criterion << ": "
                                 << (check.problems.empty() ? "" : check.problems[0]);
    }
}
