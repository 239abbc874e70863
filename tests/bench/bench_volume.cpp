// Volume decimation benchmark: removals per second per block of 500 for random Delaunay
// tetrahedrizations of 6k, 20k and 100k points, mean link size (Figure 7.11), memory per
// tet, and CGAL's Delaunay_triangulation_3::remove on the same points in the same run when
// CGAL is installed (optional).
#include "bench_util.hpp"
#include "decimate/volume_decimator.hpp"
#include "geometry/delaunay_3d.hpp"
#include "io/volume_io.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#ifdef DECIMO_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

using namespace decimo;
using decimo::bench::in_child;
using decimo::bench::peak_rss_mb;

namespace {

void run_case(int n) {
    std::vector<Vec3d> pts = testing::make_cube_points(n, 42);
    std::vector<int> order;
    morton_order(pts, order);
    std::vector<Vec3d> sorted(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        sorted[i] = pts[order[i]];
    auto t0 = std::chrono::steady_clock::now();
    TetMesh m = tetrahedralize(sorted, "bench");
    finish_tet_mesh(m);
    double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const size_t tets0 = m.tet_count();
    double rss_loaded = peak_rss_mb();
    VolumeDecimator dec(m, {});
    dec.run();
    const DecimateStats& s = dec.stats();
    std::vector<double> b = s.block_rates;
    std::sort(b.begin(), b.end());
    auto q = [&](double f) { return b.empty() ? 0.0 : b[static_cast<size_t>(f * (b.size() - 1))]; };
    std::printf("| %6d | %7zu | %.2f | %6lld | %6.2f%% | %.3f | %7.0f | %7.0f | %7.0f | %7.0f | "
                "%5.1f | %4.0f |",
                n, tets0, build, s.removed,
                100.0 * s.removed / std::max<long long>(1, s.interior_vertices_initial), s.seconds,
                s.removals_per_second(), q(0), q(0.5), q(1),
                s.attempts ? double(s.plans.loop_vertices) / s.attempts : 0.0,
                rss_loaded * 1024 * 1024 / tets0);
#ifdef DECIMO_HAVE_CGAL
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using DT = CGAL::Delaunay_triangulation_3<K>;
    DT dt;
    std::vector<DT::Vertex_handle> vh;
    for (const auto& p : sorted)
        vh.push_back(dt.insert(K::Point_3(p.x, p.y, p.z)));
    std::vector<DT::Vertex_handle> interior;
    for (auto v : vh) {
        DT::Cell_handle c;
        int i, j;
        if (!dt.is_edge(v, dt.infinite_vertex(), c, i, j)) interior.push_back(v);
    }
    auto c0 = std::chrono::steady_clock::now();
    for (auto v : interior)
        dt.remove(v);
    double cg = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    std::printf(" CGAL %zu in %.3f s = %.0f/s, decimo speed %.2fx |\n", interior.size(), cg,
                interior.size() / cg, (s.removed / s.seconds) / (interior.size() / cg));
#else
    std::printf(" (CGAL not installed) |\n");
#endif
}

void rounds_case(int n, int reps, int threads) {
    TetMesh input = tetrahedralize(testing::make_cube_points(n, 42), "bench");
    finish_tet_mesh(input);
    const std::string name = "cube " + std::to_string(n) + " points (pathological)";
    decimo::bench::rounds_row(name.c_str(), reps, threads, [&](bool rounds, int t) {
        TetMesh m = input;
        DecimateOptions o;
        if (rounds) o.order = Order::Rounds, o.threads = t;
        VolumeDecimator dec(m, o);
        dec.run();
        size_t digest = 0;
        for (size_t k = 0; k < m.tets.size(); ++k)
            for (int v : m.tets[k])
                digest = digest * 1000003u + static_cast<size_t>(m.alive[k] ? v : -1);
        const DecimateStats& st = dec.stats();
        return decimo::bench::RoundsRun{st.seconds, st.removed, st.parallel_removed, digest};
    });
}

} // namespace

int main(int argc, char** argv) {
    // --quick: one small case of each table; --sizes N,N...: only the CGAL table, at
    // those sizes (for comparing a change side by side).
    bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    std::vector<int> sizes = quick ? std::vector<int>{2000} : std::vector<int>{6000, 20000, 100000};
    const bool only_sizes = argc > 2 && std::string(argv[1]) == "--sizes";
    if (only_sizes) {
        sizes.clear();
        for (const char* p = argv[2]; *p;) {
            char* end = nullptr;
            sizes.push_back(static_cast<int>(std::strtol(p, &end, 10)));
            p = *end == ',' ? end + 1 : end;
            if (end == p && *p) break;
        }
    }
    std::printf("Volume pathological decimation of random Delaunay tetrahedrizations (Tables "
                "6.1/6.2, Figure 7.11)\n");
    std::printf("| points | tets | build s | removed | of interior | seconds | removals/s | block "
                "min | block med | "
                "block max | mean link | B/tet | CGAL "
                "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int n : sizes)
        in_child([n] { run_case(n); });
    if (only_sizes) return 0;
    const int threads = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
    std::printf("\nParallel rounds (--order rounds) against the one-at-a-time passes, medians of "
                "%d alternated runs\n",
                quick ? 1 : 3);
    decimo::bench::rounds_header(threads, "queue");
    for (int n : quick ? std::vector<int>{2000} : std::vector<int>{20000, 100000})
        in_child([=] { rounds_case(n, quick ? 1 : 3, threads); });
    return 0;
}
