// One removal at a high-degree vertex: the centre of a fan of d triangles whose rim is a
// wavy (non-convex, star-shaped) loop, planar and on a bent surface, and the constrained
// fallback alone on the same loop. The time must grow no faster than d^2 from d = 1000
// to 10000 and stay under 0.5 s at d = 10000 (issue 11).
#include "decimate/polygon_fallback.hpp"
#include "decimate/surface_removal.hpp"
#include "decimate/volume_removal.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

using namespace decimo;

namespace {

double radius(int i) {
    return 1.0 + 0.03 * std::sin(7.0 * i) + 0.02 * (i % 2); // wavy, star-shaped from 0
}

RawMesh fan(int d, bool bent) {
    RawMesh r;
    r.points.push_back({0, 0, bent ? 0.2 : 0.0});
    for (int i = 0; i < d; ++i) {
        const double t = 2 * M_PI * i / d, x = radius(i) * std::cos(t), y = radius(i) * std::sin(t);
        r.points.push_back({x, y, bent ? 0.2 * (1 - x * x) : 0.0});
    }
    for (int i = 0; i < d; ++i) {
        r.indices.insert(r.indices.end(), {0, 1 + i, 1 + (i + 1) % d});
        r.face_offsets.push_back(static_cast<int>(r.indices.size()));
    }
    return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    std::printf("| d | planar removal s | path | surface removal s | path | fallback alone s |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (int d : {100, 1000, 10000}) {
        if (quick && d > 1000) break;
        double t[2];
        const char* path[2];
        for (int bent = 0; bent < 2; ++bent) {
            SurfaceMesh m = build_surface(fan(d, bent), "fan");
            SurfaceRemover remover;
            RemovalOptions opt;
            // The ear-clipped fill of the bent 10000-gon has slivers turned past 90 degrees
            // against their old faces, which the default check refuses; this times the
            // removal itself.
            opt.max_normal_change = 180;
            const auto t0 = std::chrono::steady_clock::now();
            Reason r = remover.plan(m, TriMesh::VertexHandle(0), opt, nullptr, nullptr);
            if (r == Reason::None) remover.apply(m, nullptr);
            t[bent] = seconds_since(t0);
            path[bent] = r == Reason::None ? to_string(remover.path()) : to_string(r);
        }
        std::vector<Vec2> loop(d);
        std::vector<int64_t> ids(d);
        for (int i = 0; i < d; ++i) {
            const double a = 2 * M_PI * i / d;
            loop[i] = {radius(i) * std::cos(a), radius(i) * std::sin(a)};
            ids[i] = i;
        }
        std::vector<std::array<int, 3>> tris;
        const auto t0 = std::chrono::steady_clock::now();
        const bool ok = triangulate_polygon(loop, ids, tris);
        const double tf = seconds_since(t0);
        std::printf("| %d | %.4f | %s | %.4f | %s | %.4f%s |\n", d, t[0], path[0], t[1], path[1],
                    tf, ok ? "" : " (failed)");
    }
    // Volumes: the centre of a ball whose other points lie on its sphere (Fibonacci), so
    // the centre's link is the whole sphere: d link vertices, about 2d tets.
    std::printf(
        "\n| link vertices | tets in star | volume removal s | outcome |\n|---|---|---|---|\n");
    for (int d : {100, 1000, 10000}) {
        if (quick && d > 1000) break;
        std::vector<Vec3d> pts = {{0.01, 0.02, 0.03}};
        for (int i = 0; i < d; ++i) {
            const double z = 1 - (2.0 * i + 1) / d, r = std::sqrt(1 - z * z), a = 2.399963 * i;
            pts.push_back({r * std::cos(a), r * std::sin(a), z});
        }
        TetMesh m = tetrahedralize(pts, "ball");
        finish_tet_mesh(m);
        long long star = 0;
        for (size_t t = 0; t < m.tets.size(); ++t)
            if (m.alive[t])
                for (int v : m.tets[t])
                    star += v == 0;
        VolumeRemover remover;
        VolumeRemovalOptions opt;
        const auto t0 = std::chrono::steady_clock::now();
        Reason r = remover.plan(m, 0, opt, nullptr);
        if (r == Reason::None) remover.apply(m);
        std::printf("| %d | %lld | %.4f | %s |\n", d, star, seconds_since(t0),
                    r == Reason::None ? "removed" : to_string(r));
    }
    return 0;
}
