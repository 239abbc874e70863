#include "figure_runs.hpp"

#include "decimate/surface_decimator.hpp"
#include "decimate/volume_decimator.hpp"
#include "geometry/delaunay_2d.hpp"
#include "geometry/delaunay_3d.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/tet_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace decimo::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

const render::Color kColors[] = {{0.10f, 0.30f, 0.80f, 1},
                                 {0.85f, 0.35f, 0.10f, 1},
                                 {0.15f, 0.60f, 0.25f, 1},
                                 {0.55f, 0.20f, 0.70f, 1},
                                 {0.40f, 0.40f, 0.40f, 1}};

std::string count_name(int n) {
    char buf[32];
    if (n >= 1000 && n % 1000 == 0)
        std::snprintf(buf, sizeof buf, "%dk", n / 1000);
    else
        std::snprintf(buf, sizeof buf, "%d", n);
    return buf;
}

SurfaceMesh disk_mesh(int n) {
    RawMesh raw;
    raw.points = generate_disk(n, 1);
    return build_surface(raw, "disk-" + count_name(n));
}

TetMesh ball_mesh(int n) {
    TetMesh m = tetrahedralize(generate_ball_points(n, 1), "ball-" + count_name(n));
    finish_tet_mesh(m);
    return m;
}

// The rate of some work per block of 500 items, as the thesis plots decimation: count()
// after each item adds a point (items done, items per second) to the series each 500.
struct BlockRate {
    int in_block = 0, done = 0;
    Clock::time_point t0 = Clock::now();
    void count(render::PlotSeries& ser) {
        ++done;
        if (++in_block < 500) return;
        ser.x.push_back(done);
        ser.y.push_back(500 / std::max(since(t0), 1e-9));
        in_block = 0;
        t0 = Clock::now();
    }
};

// Removals per second for each block of 500, against the removals done.
render::PlotSeries block_series(const DecimateStats& s, const std::string& name, int colour) {
    render::PlotSeries ser;
    ser.name = name;
    ser.color = kColors[colour % 5];
    for (size_t i = 0; i < s.block_rates.size(); ++i) {
        ser.x.push_back(500.0 * (i + 1));
        ser.y.push_back(s.block_rates[i]);
    }
    return ser;
}

double resident_mb() {
    std::ifstream in("/proc/self/statm");
    long pages = 0, resident = 0;
    in >> pages >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Figure 7.1: the global Delaunay triangulation of n uniform disk points.
Figure global_delaunay(const std::vector<int>& sizes) {
    Figure f{"figure-7-1", {}};
    render::PlotSeries measured{"measured", {}, {}, kColors[0], render::PlotSeries::Style::Points};
    double num = 0, den = 0;
    for (int n : sizes) {
        const std::vector<Vec3d> p3 = generate_disk(n, 1);
        std::vector<Vec2> pts(p3.size());
        std::vector<int64_t> ids(p3.size());
        std::vector<int> order(p3.size());
        for (size_t i = 0; i < p3.size(); ++i)
            pts[i] = {p3[i].x, p3[i].y}, ids[i] = static_cast<int64_t>(i),
            order[i] = static_cast<int>(i);
        // Small sets are repeated until the timing means something.
        Delaunay2D d;
        int reps = 0;
        const auto t0 = Clock::now();
        do {
            d.build_in_order(pts, ids, order, Delaunay2D::Locate::Walk);
            ++reps;
        } while (since(t0) < 0.05);
        const double t = since(t0) / reps;
        measured.x.push_back(n);
        measured.y.push_back(t);
        if (n >= 1000) {
            const double g = n * std::log2(double(n));
            num += t * g, den += g * g;
        }
    }
    const double c = den > 0 ? num / den : 0;
    render::PlotSeries fit{
        "fitted c n log2 n", {}, {}, kColors[1], render::PlotSeries::Style::Line};
    for (double n = sizes.front();; n = std::min(n * 1.25, double(sizes.back()))) {
        fit.x.push_back(n);
        fit.y.push_back(c * n * std::log2(n));
        if (n >= sizes.back()) break;
    }
    char cap[200];
    std::snprintf(cap, sizeof cap,
                  "Delaunay2D::build_in_order on uniform disks of %s to %s points (Hilbert "
                  "order, walk location); fit over n >= 1000: c = %.3g ns",
                  count_name(sizes.front()).c_str(), count_name(sizes.back()).c_str(), c * 1e9);
    f.plot = {"Figure 7.1: global planar Delaunay triangulation time",
              cap,
              "points",
              "seconds",
              true,
              true,
              {measured, fit}};
    return f;
}

} // namespace

std::vector<Figure> chapter7_figures(bool quick, void (*progress)(const std::string&)) {
    std::vector<Figure> out;
    auto say = [&](const std::string& s) {
        if (progress) progress(s);
    };
    const std::vector<int> tri_sizes =
        quick ? std::vector<int>{25, 100, 1000, 5000, 20000}
              : std::vector<int>{25, 100, 1000, 10000, 50000, 100000, 200000};
    say("7.1 global Delaunay");
    out.push_back(global_delaunay(tri_sizes));

    // 7.2-7.5: planar disks decimated to their boundary.
    const std::vector<int> disks =
        quick ? std::vector<int>{2000, 5000} : std::vector<int>{10000, 50000, 100000, 200000};
    std::vector<render::PlotSeries> by_removed, by_fraction;
    DecimateStats largest;
    for (size_t k = 0; k < disks.size(); ++k) {
        say("7.2 planar decimation of a " + count_name(disks[k]) + " disk");
        SurfaceMesh m = disk_mesh(disks[k]);
        SurfaceDecimator dec(m, {});
        dec.run();
        const DecimateStats& s = dec.stats();
        by_removed.push_back(block_series(s, count_name(disks[k]) + " vertices", int(k)));
        render::PlotSeries frac = by_removed.back();
        for (double& x : frac.x)
            x = 100.0 * x / std::max<long long>(s.removed, 1);
        by_fraction.push_back(frac);
        if (k + 1 == disks.size()) largest = s;
    }
    const std::string sizes_text = count_name(disks.front()) + " to " + count_name(disks.back());
    out.push_back({"figure-7-2",
                   {"Figure 7.2: planar decimation velocity",
                    "every interior vertex of uniform disks of " + sizes_text +
                        " points removed (pathological criterion, queue order); blocks of 500",
                    "interior vertices removed", "removals per second", false, false, by_removed}});
    out.push_back(
        {"figure-7-3",
         {"Figure 7.3: planar decimation velocity to the boundary limit",
          "the runs of Figure 7.2 against the share of interior vertices removed: the "
          "velocity falls as only the boundary's triangulation is left",
          "interior vertices removed (%)", "removals per second", false, false, by_fraction}});

    // 7.4: memory in use during the largest run (Decimo has one allocation scheme).
    {
        say("7.4 memory during the " + count_name(disks.back()) + " run");
        SurfaceMesh m = disk_mesh(disks.back());
        render::PlotSeries rss{"resident set", {}, {}, kColors[0], render::PlotSeries::Style::Line};
        const double before = resident_mb();
        SurfaceDecimator dec(m, {});
        rss.x.push_back(0);
        rss.y.push_back(resident_mb());
        while (!dec.run_for(0.002, 0)) {
            rss.x.push_back(static_cast<double>(dec.stats().removed));
            rss.y.push_back(resident_mb());
        }
        char cap[240];
        std::snprintf(cap, sizeof cap,
                      "resident memory while a %s disk is decimated (%.0f MB before the "
                      "decimator); scratch is kept at peak size, so the thesis's dynamic "
                      "allocation is not rerun",
                      count_name(disks.back()).c_str(), before);
        out.push_back({"figure-7-4",
                       {"Figure 7.4: memory in use during planar decimation",
                        cap,
                        "interior vertices removed",
                        "MB",
                        false,
                        false,
                        {rss}}});
    }

    // 7.5: the local tessellation alone (no classification, no removal) against the run.
    {
        say("7.5 local tessellations of a " + count_name(disks.back()) + " disk");
        SurfaceMesh m = disk_mesh(disks.back());
        const TriMesh& tm = m.mesh;
        Delaunay2D d;
        std::vector<Vec2> loop;
        std::vector<int64_t> ids;
        render::PlotSeries sim{
            "local tessellation only", {}, {}, kColors[1], render::PlotSeries::Style::Line};
        BlockRate blocks;
        for (auto v : tm.vertices()) {
            if (tm.is_boundary(v)) continue;
            loop.clear(), ids.clear();
            for (auto w : tm.vv_range(v)) {
                const auto& p = tm.point(w);
                loop.push_back({p[0], p[1]});
                ids.push_back(w.idx());
            }
            d.build(loop, ids, Delaunay2D::Locate::Scan);
            blocks.count(sim);
        }
        render::PlotSeries full = block_series(largest, "decimation", 0);
        out.push_back({"figure-7-5",
                       {"Figure 7.5: local tessellation and decimation (planar)",
                        "the " + count_name(disks.back()) +
                            " disk: each interior vertex's loop triangulated on the initial mesh "
                            "(no removal) against the full removal rate of Figure 7.2",
                        "interior vertices",
                        "per second",
                        false,
                        false,
                        {full, sim}}});
    }

    // 7.6: the same points through the planar and the surface path.
    {
        const std::vector<int> sizes =
            quick ? std::vector<int>{5000} : std::vector<int>{100000, 200000};
        std::vector<render::PlotSeries> ser;
        int colour = 0;
        for (int n : sizes) {
            for (bool as_surface : {false, true}) {
                say("7.6 " + std::string(as_surface ? "surface" : "planar") + " path, " +
                    count_name(n) + " disk");
                SurfaceMesh m = disk_mesh(n);
                // The disk lies in z = 0; as a surface it takes the projection-plane path.
                if (as_surface) m.kind = MeshKind::Surface;
                DecimateOptions opt;
                opt.criterion = "pathological";
                opt.fill = Fill::Delaunay;
                SurfaceDecimator dec(m, opt);
                dec.run();
                ser.push_back(block_series(
                    dec.stats(), count_name(n) + (as_surface ? " surface" : " planar"), colour++));
            }
        }
        out.push_back({"figure-7-6",
                       {"Figure 7.6: surface against planar decimation velocity",
                        "the same disks decimated by the planar path and as a surface (average "
                        "plane, projection; the thesis's Delaunay fill, pathological criterion)",
                        "interior vertices removed", "removals per second", false, false, ser}});
    }

    // 7.7: volumes, the local tetrahedralization alone against the run.
    {
        const int n = quick ? 2000 : 20000;
        say("7.7 volume decimation of a " + count_name(n) + "-point ball");
        TetMesh m = ball_mesh(n);
        // The link of each interior vertex on the initial mesh, tetrahedralized alone.
        std::vector<std::vector<int>> link(m.points.size());
        for (size_t t = 0; t < m.tets.size(); ++t)
            for (int a : m.tets[t])
                for (int b : m.tets[t])
                    if (a != b) link[a].push_back(b);
        Delaunay3D d;
        std::vector<Vec3d> pts;
        std::vector<int64_t> ids;
        std::vector<int> order;
        render::PlotSeries sim{
            "local tetrahedralization only", {}, {}, kColors[1], render::PlotSeries::Style::Line};
        BlockRate blocks;
        for (size_t v = 0; v < m.points.size(); ++v) {
            if (m.boundary[v] || m.vertex_tet[v] < 0) continue;
            std::sort(link[v].begin(), link[v].end());
            link[v].erase(std::unique(link[v].begin(), link[v].end()), link[v].end());
            pts.clear(), ids.clear(), order.clear();
            for (int w : link[v])
                pts.push_back(m.points[w]), ids.push_back(w), order.push_back(int(order.size()));
            d.build(pts, ids, order);
            blocks.count(sim);
        }
        VolumeDecimator dec(m, {});
        dec.run();
        out.push_back({"figure-7-7",
                       {"Figure 7.7: local tessellation and decimation (volume)",
                        "a Delaunay ball of " + count_name(n) +
                            " random points: each interior vertex's link tetrahedralized on the "
                            "initial mesh, against the removal rate (blocks of 500)",
                        "interior vertices",
                        "per second",
                        false,
                        false,
                        {block_series(dec.stats(), "decimation", 0), sim}}});
    }

    // 7.8-7.11: the size of each candidate's star over a run.
    auto incident_triangles = [&](int n) {
        SurfaceMesh m = disk_mesh(n);
        SurfaceDecimator dec(m, {});
        StepRecord r;
        render::PlotSeries ser{
            count_name(n) + " vertices", {}, {}, kColors[0], render::PlotSeries::Style::Points};
        for (long long step = 0; dec.step(&r) != Outcome::Finished; ++step) {
            if (r.loop.empty()) continue; // refused before its star was looked at
            ser.x.push_back(double(step));
            ser.y.push_back(double(r.loop.size()));
        }
        return ser;
    };
    {
        const int n = quick ? 5000 : 100000;
        say("7.8-7.9 incident triangles, " + count_name(n) + " disk");
        render::PlotSeries per_step = incident_triangles(n);
        // The histogram of the nominal range.
        std::vector<double> counts(21, 0);
        for (double y : per_step.y)
            if (y < 21) counts[static_cast<size_t>(y)] += 1;
        render::PlotSeries hist{"candidates", {}, {}, kColors[0], render::PlotSeries::Style::Bars};
        for (int k = 3; k <= 20; ++k)
            hist.x.push_back(k), hist.y.push_back(counts[k]);
        double sum = 0;
        for (double y : per_step.y)
            sum += y;
        char cap[200];
        std::snprintf(cap, sizeof cap,
                      "every candidate of a %s-point disk decimated to its boundary; mean %.2f "
                      "incident triangles",
                      count_name(n).c_str(), per_step.y.empty() ? 0.0 : sum / per_step.y.size());
        out.push_back({"figure-7-8",
                       {"Figure 7.8: incident triangles per candidate (nominal range)",
                        cap,
                        "incident triangles",
                        "candidates",
                        false,
                        false,
                        {hist}}});
        out.push_back({"figure-7-9",
                       {"Figure 7.9: incident triangles per candidate (sample extremes)",
                        cap,
                        "decimation step",
                        "incident triangles",
                        false,
                        false,
                        {per_step}}});
    }
    {
        const std::vector<int> sizes =
            quick ? std::vector<int>{1000, 3000} : std::vector<int>{2000, 10000};
        std::vector<render::PlotSeries> ser;
        for (size_t k = 0; k < sizes.size(); ++k) {
            say("7.10 incident triangles, " + count_name(sizes[k]) + " disk");
            ser.push_back(incident_triangles(sizes[k]));
            ser.back().color = kColors[k];
        }
        out.push_back({"figure-7-10",
                       {"Figure 7.10: incident triangles per candidate (" + count_name(sizes[0]) +
                            " and " + count_name(sizes[1]) + " initial vertices)",
                        "every candidate of uniform disks decimated to their boundary",
                        "decimation step", "incident triangles", false, false, ser}});
    }
    {
        // The thesis's heat sink and curved channel had 7,938 and 23,255 vertices.
        const std::vector<int> sizes =
            quick ? std::vector<int>{800, 2000} : std::vector<int>{7938, 23255};
        std::vector<render::PlotSeries> ser;
        for (size_t k = 0; k < sizes.size(); ++k) {
            say("7.11 incident tets, " + count_name(sizes[k]) + "-point ball");
            TetMesh m = ball_mesh(sizes[k]);
            VolumeDecimator dec(m, {});
            StepRecord r;
            render::PlotSeries s{count_name(sizes[k]) + " vertices",
                                 {},
                                 {},
                                 kColors[k],
                                 render::PlotSeries::Style::Points};
            for (long long step = 0; dec.step(&r) != Outcome::Finished; ++step) {
                if (r.loop_faces.empty()) continue;
                s.x.push_back(double(step));
                s.y.push_back(double(r.loop_faces.size())); // one link face per incident tet
            }
            ser.push_back(s);
        }
        out.push_back({"figure-7-11",
                       {"Figure 7.11: incident tetrahedra per candidate",
                        "every candidate of Delaunay balls of " + count_name(sizes[0]) + " and " +
                            count_name(sizes[1]) + " random points decimated to their boundary",
                        "decimation step", "incident tetrahedra", false, false, ser}});
    }
    return out;
}

} // namespace decimo::cli
