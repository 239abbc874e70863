// The cut-and-flip Delaunay of a star-shaped loop against Bowyer-Watson (Delaunay2D) on the
// same points and ids: where it accepts a loop it must make exactly the same triangles, since
// the perturbed Delaunay triangulation is unique; where it refuses, Delaunay2D takes over.
#include "decimate/classify.hpp"
#include "geometry/delaunay_2d.hpp"
#include "geometry/star_delaunay_2d.hpp"
#include "io/surface_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/star.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

using namespace decimo;

namespace {

using Tris = std::vector<std::array<int, 3>>;

Tris canonical(Tris t) {
    for (auto& x : t)
        std::rotate(x.begin(), std::min_element(x.begin(), x.end()), x.end());
    std::sort(t.begin(), t.end());
    return t;
}

// 1 if star_delaunay accepts the loop (and then must agree), 0 if it refuses.
int agrees_with_bowyer_watson(const std::vector<Vec2>& loop, const std::vector<int64_t>& ids,
                              const Vec2& kernel) {
    Tris star, bw;
    if (!star_delaunay(loop, ids, kernel, star)) return 0;
    Delaunay2D dt;
    EXPECT_TRUE(dt.build(loop, ids, Delaunay2D::Locate::Scan));
    dt.finite_triangles(bw);
    EXPECT_EQ(canonical(star), canonical(bw)) << loop.size() << " points";
    return 1;
}

// n points round the origin, their angles spread with no gap of half a turn and their radii
// from radius(): star-shaped about the origin and mostly not convex, with random ids.
struct RandomLoop {
    std::vector<Vec2> points;
    std::vector<int64_t> ids;
};
template <class Radius> RandomLoop random_star_loop(std::mt19937_64& rng, int n, Radius&& radius) {
    std::uniform_real_distribution<double> unit(0, 1);
    RandomLoop l{std::vector<Vec2>(n), std::vector<int64_t>(n)};
    for (int i = 0; i < n; ++i) {
        const double angle = 2 * M_PI * (i + 0.8 * unit(rng)) / n, r = radius();
        l.points[i] = {r * std::cos(angle), r * std::sin(angle)};
        l.ids[i] = static_cast<int64_t>(rng() % 1000000);
    }
    return l;
}

// f(star, its loop's ids) for every interior vertex's star.
template <class F> void for_each_interior_star(const SurfaceMesh& m, F&& f) {
    Star s;
    std::vector<int64_t> ids;
    for (auto v : m.mesh.vertices()) {
        if (gather_star(m, v, s) != StarStatus::Ok || s.boundary) continue;
        ids.clear();
        for (auto h : s.loop)
            ids.push_back(h.idx());
        f(s, ids);
    }
}

} // namespace

TEST(StarDelaunay, MatchesBowyerWatsonOnRandomStarShapedLoops) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    int accepted = 0, tried = 0;
    for (int k = 0; k < 20000; ++k) {
        const int n = 3 + static_cast<int>(rng() % 30);
        // Angles spread round the kernel with no gap of half a turn, radii at random: star-
        // shaped and mostly not convex, so the hull has pockets outside the loop.
        std::vector<double> angle(n);
        for (int i = 0; i < n; ++i)
            angle[i] = 2 * M_PI * (i + 0.8 * unit(rng)) / n;
        std::vector<Vec2> loop(n);
        std::vector<int64_t> ids(n);
        for (int i = 0; i < n; ++i) {
            const double r = 0.1 + unit(rng);
            loop[i] = {r * std::cos(angle[i]) + 3, r * std::sin(angle[i]) - 2};
            ids[i] = static_cast<int64_t>(rng() % 1000000);
        }
        ++tried;
        accepted += agrees_with_bowyer_watson(loop, ids, {3, -2});
    }
    std::printf("%d of %d random loops by cut and flip\n", accepted, tried);
    EXPECT_GT(accepted, tried * 95 / 100);
}

// All points on one circle: every in-circle test ties and the ids decide.
TEST(StarDelaunay, MatchesBowyerWatsonOnCocircularLoops) {
    std::mt19937_64 rng(8);
    int accepted = 0;
    for (int n = 4; n <= 32; ++n)
        for (int rep = 0; rep < 20; ++rep) {
            std::vector<Vec2> loop(n);
            std::vector<int64_t> ids(n);
            for (int i = 0; i < n; ++i) {
                // Integer points on x^2 + y^2 = 5^2 * 13^2 would be exact; the regular
                // polygon's rounded points are near-ties, which exercise the exact path too.
                loop[i] = {std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)};
                ids[i] = static_cast<int64_t>(rng() % 1000);
            }
            accepted += agrees_with_bowyer_watson(loop, ids, {0.01, -0.02});
        }
    EXPECT_GT(accepted, 29 * 20 * 9 / 10);
    // Exactly cocircular: the 12 integer points of x^2 + y^2 = 25.
    const std::vector<Vec2> exact = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                                     {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
    for (int rep = 0; rep < 50; ++rep) {
        std::vector<int64_t> ids(exact.size());
        for (auto& id : ids)
            id = static_cast<int64_t>(rng() % 100);
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        if (ids.size() != exact.size()) continue;
        std::shuffle(ids.begin(), ids.end(), rng);
        EXPECT_EQ(agrees_with_bowyer_watson(exact, ids, {0.5, 0.25}), 1);
    }
}

TEST(StarDelaunay, MatchesBowyerWatsonOnTheStarsOfADelaunayDiskAndAGrid) {
    for (bool grid : {false, true}) {
        RawMesh raw;
        if (grid) {
            for (int y = 0; y < 30; ++y)
                for (int x = 0; x < 30; ++x)
                    raw.points.push_back({double(x), double(y), 0});
        } else {
            raw.points = generate_disk(3000, 4);
        }
        const SurfaceMesh m = build_surface(raw, grid ? "grid" : "disk");
        int accepted = 0, stars = 0;
        for_each_interior_star(m, [&](const Star& s, const std::vector<int64_t>& ids) {
            ++stars;
            accepted += agrees_with_bowyer_watson(s.loop2d, ids, s.v2d);
        });
        std::printf("%s: %d of %d stars by cut and flip\n", grid ? "grid" : "disk", accepted,
                    stars);
        // A grid's stars have collinear loop points, where a cut may be refused.
        EXPECT_GT(accepted, grid ? stars / 4 : stars * 99 / 100) << (grid ? "grid" : "disk");
    }
}

TEST(StarDelaunay, RefusesLoopsThatAreNotStarShapedAroundTheKernel) {
    std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<int64_t> ids = {0, 1, 2, 3};
    Tris out;
    EXPECT_TRUE(star_delaunay(square, ids, {0.5, 0.4}, out));
    EXPECT_FALSE(star_delaunay(square, ids, {2, 0.5}, out)); // kernel outside
    std::reverse(square.begin(), square.end());
    EXPECT_FALSE(star_delaunay(square, ids, {0.5, 0.4}, out)); // clockwise
    // Twice round the kernel: every edge turns counter-clockwise, but the loop is not simple.
    std::vector<Vec2> twice;
    std::vector<int64_t> ids2;
    for (int i = 0; i < 10; ++i) {
        twice.push_back({std::cos(4 * M_PI * i / 10), std::sin(4 * M_PI * i / 10) + 0.001 * i});
        ids2.push_back(i);
    }
    EXPECT_FALSE(star_delaunay(twice, ids2, {0, 0}, out));
}

// The ids the triangulation hands the classifier must classify as the thesis's keys do, on
// one Classifier used both ways in turn (its scratch must not leak from one call to the next).
TEST(StarDelaunay, ItsFaceIdsClassifyAsTheKeysDo) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> unit(0, 1);
    Classifier classifier;
    int compared = 0, pockets = 0;
    for (int k = 0; k < 5000; ++k) {
        const int n = 3 + static_cast<int>(rng() % 14);
        const auto [loop, ids] = random_star_loop(rng, n, [&] { return 0.2 + unit(rng); });
        Tris tris;
        std::vector<int> face_ids;
        if (!star_delaunay(loop, ids, {0, 0}, tris, &face_ids)) continue;
        std::vector<int> flat;
        for (const auto& t : tris)
            flat.insert(flat.end(), t.begin(), t.end());
        std::vector<uint64_t> keys;
        for (int i = 0; i < n; ++i) {
            const int e[2] = {i, (i + 1) % n};
            keys.push_back(face_key(e, 2));
        }
        Classification by_keys, by_ids;
        classifier.classify_by_ids(3, face_ids, n, by_ids); // after the last loop's keys
        classifier.classify(3, flat, keys, by_keys);
        EXPECT_EQ(by_ids.failure, by_keys.failure) << n << " points";
        EXPECT_EQ(by_ids.valid, by_keys.valid);
        EXPECT_EQ(by_ids.phase1, by_keys.phase1);
        EXPECT_EQ(by_ids.phase2, by_keys.phase2);
        ++compared;
        pockets += tris.size() > size_t(n - 2);
    }
    EXPECT_GT(compared, 4000);
    EXPECT_GT(pockets, compared / 2); // most loops are not convex: Exterior stacks are met
}

// star_delaunay_inside takes a loop only where every spoke is locally Delaunay; there the
// thesis's stacks on star_delaunay's whole tessellation must keep exactly its triangles.
// Random kernels inside random star-shaped loops meet the condition now and then, and
// where the stacks miss a loop face (a loop edge not Delaunay among the loop's points) it
// must refuse; the stars of a Delaunay disk meet it always.
TEST(StarDelaunay, InsideOnlyIsWhatTheStacksKeep) {
    std::mt19937_64 rng(10);
    std::uniform_real_distribution<double> unit(0, 1);
    Classifier classifier;
    int missing = 0; // loops whose stacks miss a loop face
    auto agrees = [&](const std::vector<Vec2>& loop, const std::vector<int64_t>& ids,
                      const Vec2& kernel, int64_t kernel_id) {
        Tris inside, whole;
        std::vector<int> face_ids;
        Classification c;
        if (star_delaunay(loop, ids, kernel, whole, &face_ids)) {
            classifier.classify_by_ids(3, face_ids, static_cast<int>(loop.size()), c);
            missing += c.failure == ClassifyFailure::LoopFaceMissing;
        }
        if (!star_delaunay_inside(loop, ids, kernel, kernel_id, inside)) return 0;
        EXPECT_FALSE(whole.empty());
        EXPECT_TRUE(c.ok()) << loop.size() << " points";
        Tris kept;
        for (int s : c.valid)
            kept.push_back(whole[s]);
        EXPECT_EQ(canonical(inside), canonical(kept)) << loop.size() << " points";
        return 1;
    };
    int accepted = 0, tried = 0;
    for (int k = 0; k < 20000; ++k) {
        const int n = 3 + static_cast<int>(rng() % 12);
        const auto [loop, ids] =
            random_star_loop(rng, n, [&] { return 0.05 + 2 * unit(rng) * unit(rng); });
        ++tried;
        accepted += agrees(loop, ids, {0.2 * unit(rng), 0.2 * unit(rng)}, 1000000);
    }
    std::printf("%d of %d random loops with locally Delaunay spokes\n", accepted, tried);
    std::printf("%d of all miss a loop face\n", missing);
    EXPECT_GT(accepted, tried / 20);
    EXPECT_GT(missing, tried / 100); // the refusals that matter were met
    const SurfaceMesh m = [] {
        RawMesh raw;
        raw.points = generate_disk(3000, 4);
        return build_surface(raw, "disk");
    }();
    int stars = 0, by_inside = 0;
    for_each_interior_star(m, [&](const Star& s, const std::vector<int64_t>& ids) {
        ++stars;
        by_inside += agrees(s.loop2d, ids, s.v2d, s.v.idx());
    });
    EXPECT_EQ(by_inside, stars);
}
