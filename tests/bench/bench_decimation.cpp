// Decimation benchmark: prints tables like the thesis's Figures 7.2/7.3 (removals per
// second per block of 500) and 7.8-7.10 (local tessellation size), plus peak RSS per
// input vertex. Each case runs in a forked child so its peak RSS is its own.
// With CGAL (optional, detected at configure time) it times Delaunay_triangulation_2::remove
// on the same points in the same run and prints the ratio.
#include "bench_util.hpp"
#include "decimate/surface_decimator.hpp"
#include "io/surface_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/mesh_check.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#ifdef DECIMO_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

using namespace decimo;
using decimo::bench::in_child;
using decimo::bench::peak_rss_mb;

namespace {

void planar_case(int n) {
    in_child([n] {
        std::vector<Vec3d> pts = generate_disk(n, 2);
        RawMesh raw;
        raw.points = pts;
        SurfaceMesh m = build_surface(raw, "disk");
        SurfaceDecimator dec(m, {});
        dec.run();
        const DecimateStats& s = dec.stats();
        std::vector<double> b = s.block_rates;
        std::sort(b.begin(), b.end());
        auto q = [&](double f) {
            return b.empty() ? 0.0 : b[static_cast<size_t>(f * (b.size() - 1))];
        };
        std::printf(
            "| disk %7d | %8lld | %7.3f | %9.0f | %9.0f | %9.0f | %9.0f | %5.2f | %6.1f | %6.1f |",
            n, s.removed, s.seconds, s.removals_per_second(), q(0.0), q(0.5), q(1.0),
            s.plans.mean_local(), peak_rss_mb(), peak_rss_mb() * 1024 * 1024 / n);
#ifdef DECIMO_HAVE_CGAL
        using K = CGAL::Exact_predicates_inexact_constructions_kernel;
        using DT = CGAL::Delaunay_triangulation_2<K>;
        DT dt;
        std::vector<DT::Vertex_handle> vh;
        vh.reserve(pts.size());
        for (const auto& p : pts)
            vh.push_back(dt.insert(K::Point_2(p.x, p.y)));
        std::vector<DT::Vertex_handle> interior;
        for (auto v : vh) {
            bool hull = false;
            auto c = dt.incident_vertices(v), done = c;
            do {
                if (dt.is_infinite(c)) hull = true;
            } while (++c != done);
            if (!hull) interior.push_back(v);
        }
        auto t0 = std::chrono::steady_clock::now();
        for (auto v : interior)
            dt.remove(v);
        double cg = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf(" CGAL %zu in %.3f s, decimo/CGAL speed %.2fx\n", interior.size(), cg,
                    cg / s.seconds);
#else
        std::printf(" (CGAL not installed)\n");
#endif
    });
}

void surface_case() {
    in_child([] {
        RawMesh raw = testing::make_torus(250, 200); // 100,000 triangles
        SurfaceMesh m = build_surface(raw, "torus");
        DecimateOptions o;
        o.criterion = "original";
        o.order = Order::Priority;
        o.target_ratio = 0.15;
        SurfaceDecimator dec(m, o);
        dec.run();
        const DecimateStats& s = dec.stats();
        std::printf("| torus %zu tris -> 15%% (original, priority) | %lld removed | %.3f s | %.0f "
                    "/s | peak RSS %.1f MB, %.0f B/vertex |\n",
                    raw.face_count(), s.removed, s.seconds, s.removals_per_second(), peak_rss_mb(),
                    peak_rss_mb() * 1024 * 1024 / raw.points.size());
        std::printf("  vtkDecimatePro reference (DESIGN/issue): 0.38 s for a 97k-triangle mesh; "
                    "ratio %.2fx\n",
                    0.38 / s.seconds);
    });
}

// The viewer's run, without the window: 1 ms batches (as its worker thread takes them) and
// the changed faces taken every ~33 ms (once a frame), with undo history on, against the
// CLI's plain run() on the same disk. Alternated, so both see the same machine load.
void history_case(int n, int reps) {
    in_child([n, reps] {
        RawMesh raw;
        raw.points = generate_disk(n, 2);
        const SurfaceMesh loaded = build_surface(raw, "disk");
        std::vector<double> plain, viewer;
        for (int r = 0; r < reps; ++r) {
            {
                SurfaceMesh m = loaded;
                SurfaceDecimator dec(m, {});
                dec.run();
                plain.push_back(dec.stats().seconds);
            }
            {
                SurfaceMesh m = loaded;
                DecimateOptions o;
                o.keep_history = o.report_changes = true;
                SurfaceDecimator dec(m, o);
                auto t0 = std::chrono::steady_clock::now();
                bool structural = false;
                std::vector<int> changed;
                for (int batch = 1; !dec.run_for(0.001, 0); ++batch)
                    if (batch % 33 == 0) dec.take_changed_faces(changed, structural);
                viewer.push_back(
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }
        }
        std::sort(plain.begin(), plain.end());
        std::sort(viewer.begin(), viewer.end());
        std::printf("| disk %d | %.3f / %.3f | %.3f / %.3f | %.2fx / %.2fx |\n", n, plain[0],
                    plain[plain.size() / 2], viewer[0], viewer[viewer.size() / 2],
                    viewer[0] / plain[0], viewer[viewer.size() / 2] / plain[plain.size() / 2]);
    });
}

// A run's time and counts, and a digest of its faces to compare results.
decimo::bench::RoundsRun summary(const SurfaceMesh& m, const DecimateStats& st) {
    size_t digest = 0;
    for (auto f : m.mesh.faces())
        for (auto v : m.mesh.fv_range(f))
            digest = digest * 1000003u + static_cast<size_t>(v.idx()) +
                     (m.mesh.status(f).deleted() ? 7 : 0);
    return decimo::bench::RoundsRun{st.seconds, st.removed, st.parallel_removed, digest};
}

// --order rounds against the queue on the same mesh: `make` builds it in the child.
template <class Make> void rounds_case(const char* name, int reps, int threads, Make make) {
    in_child([=] {
        const SurfaceMesh input = make();
        decimo::bench::rounds_row(name, reps, threads, [&](bool rounds, int t) {
            SurfaceMesh m = input;
            DecimateOptions o;
            if (rounds) o.order = Order::Rounds, o.threads = t;
            SurfaceDecimator dec(m, o);
            dec.run();
            return summary(m, dec.stats());
        });
    });
}

// --order priority --threads N (greedy rounds) against one at a time, to 15% of the
// vertices with `criterion`.
template <class Make>
void greedy_case(const char* name, const char* criterion, int reps, int threads, Make make) {
    in_child([=] {
        const SurfaceMesh input = make();
        decimo::bench::rounds_row(name, reps, threads, [&](bool rounds, int t) {
            SurfaceMesh m = input;
            DecimateOptions o;
            o.criterion = criterion;
            o.order = Order::Priority;
            o.target_ratio = 0.15;
            if (rounds) o.threads = t;
            SurfaceDecimator dec(m, o);
            dec.run();
            return summary(m, dec.stats());
        });
    });
}

SurfaceMesh disk_mesh(int n) {
    RawMesh raw;
    raw.points = generate_disk(n, 2);
    return build_surface(raw, "disk");
}

} // namespace

int main(int argc, char** argv) {
    bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    if (argc > 2 && std::string(argv[1]) == "--write-torus") { // the surface case's mesh
        save_surface(build_surface(testing::make_torus(250, 200), "torus"), argv[2]);
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "--viewer-run") { // the last table alone
        history_case(200000, 5);
        return 0;
    }
    // --planar N[,N...]: only the planar table, at those sizes (for profiling the removal).
    std::vector<int> planar_sizes =
        quick ? std::vector<int>{10000} : std::vector<int>{10000, 100000, 200000, 1000000};
    const bool planar_only = argc > 2 && std::string(argv[1]) == "--planar";
    if (planar_only) {
        planar_sizes.clear();
        for (const char* s = argv[2]; *s;) {
            char* end = nullptr;
            const long n = std::strtol(s, &end, 10);
            if (end == s) break;
            planar_sizes.push_back(static_cast<int>(n));
            s = *end == ',' ? end + 1 : end;
        }
    }
    std::printf(
        "Planar pathological decimation of random disks (thesis Figures 7.2/7.3, 7.8-7.10)\n");
    std::printf("| case         | removed  | seconds | removals/s | block min | block med | block "
                "max | mean local tris | peak MB | B/vertex |\n");
    std::printf("|--------------|----------|---------|-----------|-----------|-----------|---------"
                "--|------|--------|--------|\n");
    for (int n : planar_sizes)
        planar_case(n);
    if (planar_only) return 0;
    std::printf("\nSurface decimation\n");
    surface_case();
    const int threads = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
    std::printf("\nParallel rounds (--order rounds) against the one-at-a-time queue, medians of "
                "%d alternated runs; same result: rounds on 1 and on %d threads give the same "
                "mesh\n",
                quick ? 1 : 3, threads);
    decimo::bench::rounds_header(threads, "queue");
    for (int n :
         quick ? std::vector<int>{10000} : std::vector<int>{10000, 100000, 200000, 1000000}) {
        const std::string name = "disk " + std::to_string(n) + " (pathological)";
        rounds_case(name.c_str(), quick ? 1 : 3, threads, [n] { return disk_mesh(n); });
    }
    rounds_case("torus 100k tris (plane 0.001, features)", quick ? 1 : 3, threads,
                [] { return build_surface(testing::make_torus(250, 200), "torus"); });
    std::printf("\nGreedy rounds (--order priority --threads N) against one vertex at a time, to "
                "15%% of the vertices, medians of %d alternated runs\n",
                quick ? 1 : 3);
    decimo::bench::rounds_header(threads, "one at a time");
    for (const char* criterion : {"quadric", "plane"}) {
        const std::string name = std::string("torus 100k tris (") + criterion + ")";
        greedy_case(name.c_str(), criterion, quick ? 1 : 3, threads,
                    [] { return build_surface(testing::make_torus(250, 200), "torus"); });
    }
    std::printf("\nViewer-style run (undo history, 1 ms batches) against run(), best / median\n");
    std::printf("| case | run() s | viewer-style s | ratio |\n|---|---|---|---|\n");
    history_case(quick ? 10000 : 200000, quick ? 1 : 5);
    return 0;
}
