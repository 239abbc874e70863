// The local tessellation and classification allocate nothing per call once warm (the
// brief's "scratch buffers reused across removals"). Counted by replacing operator new.
#include "decimate/classify.hpp"
#include "decimate/volume_removal.hpp"
#include "geometry/delaunay_2d.hpp"
#include "io/volume_io.hpp"
#include "test_meshes.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

using namespace decimo;

TEST(NoAllocation, LocalDelaunayAndClassificationOnceWarm) {
    Delaunay2D dt;
    Classifier cl;
    Classification c;
    std::vector<Vec2> loop;
    std::vector<int64_t> ids;
    std::vector<std::array<int, 3>> tris;
    std::vector<int> flat;
    std::vector<uint64_t> keys;
    auto run = [&](int d, double phase) {
        loop.clear(), ids.clear(), keys.clear(), flat.clear();
        for (int i = 0; i < d; ++i) {
            double t = phase + 2 * std::acos(-1.0) * i / d, r = 1 + 0.3 * std::sin(3.0 * i + phase);
            loop.push_back({r * std::cos(t), r * std::sin(t)});
            ids.push_back(100 + i);
            int e[2] = {i, (i + 1) % d};
            keys.push_back(face_key(e, 2));
        }
        ASSERT_TRUE(dt.build(loop, ids, Delaunay2D::Locate::Scan));
        dt.finite_triangles(tris);
        for (const auto& t : tris)
            flat.insert(flat.end(), t.begin(), t.end());
        cl.classify(3, flat, keys, c);
    };
    loop.reserve(64), ids.reserve(64), keys.reserve(64), flat.reserve(512), tris.reserve(128);
    // Warm: one pass over loops of these sizes and shapes grows every buffer it needs.
    for (int k = 0; k < 200; ++k)
        run(5 + k % 8, 0.37 * k);
    const long before = g_allocations.load();
    for (int k = 0; k < 200; ++k)
        run(5 + k % 8, 0.37 * k + 0.001);
    EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, VolumePlanOnceWarm) {
    // Planning removals (link, local 3D Delaunay, classification, checks, collapse) on a
    // random Delaunay cube: after two warm-up passes over the same vertices, planning
    // makes no C++ allocation. (The 3D exact predicates are expansions with per-thread
    // buffers made once; only coordinates beyond [1e-20, 1e20] reach GMP, which mallocs.)
    std::vector<Vec3d> pts = decimo::testing::make_cube_points(600, 9);
    TetMesh m = tetrahedralize(pts, "cube");
    ASSERT_TRUE(finish_tet_mesh(m).empty());
    VolumeRemover remover;
    VolumeRemovalOptions opt;
    std::vector<int> interior;
    for (int v = 0; v < static_cast<int>(m.points.size()); ++v)
        if (!m.boundary[v]) interior.push_back(v);
    for (int pass = 0; pass < 2; ++pass)
        for (int v : interior)
            remover.plan(m, v, opt, nullptr);
    const long before = g_allocations.load();
    for (int v : interior)
        remover.plan(m, v, opt, nullptr);
    EXPECT_EQ(g_allocations.load() - before, 0)
        << "allocations while planning " << interior.size() << " volume removals";
}
