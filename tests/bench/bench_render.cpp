// Renderer benchmark on OSMesa llvmpipe: an 800x600 frame of a 100k-triangle surface,
// first frame and the mean of the following ones, shaded and with edges; and the whole
// `decimo snapshot` process when its path is given.
//   bench_render [path/to/decimo]
#include "camera.hpp"
#include "io/surface_io.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include "test_meshes.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace decimo;
using clock_type = std::chrono::steady_clock;

namespace {

double ms_since(clock_type::time_point t) {
    return std::chrono::duration<double, std::milli>(clock_type::now() - t).count();
}

} // namespace

int main(int argc, char** argv) {
    decimo::render::tune_malloc_for_llvmpipe();
    const int w = 800, h = 600;
    RawMesh raw = testing::make_torus(250, 200);
    SurfaceMesh m = build_surface(raw, "torus");
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    compact_surface(m, pts, faces);
    render::OffscreenContext ctx;
    std::string err;
    if (!ctx.create(w, h, err)) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    std::printf("Render benchmark, %dx%d on OSMesa, %zu triangles\n", w, h, faces.size() / 3);
    std::printf("| view | build scene ms | upload ms | first frame ms | next frames ms (mean of "
                "10) |\n|---|---|---|---|---|\n");
    for (auto view : {render::View::Shaded, render::View::Both}) {
        render::SceneOptions o;
        o.view = view;
        auto t0 = clock_type::now();
        render::Scene s = render::build_scene(pts, faces, false, nullptr, o);
        double build = ms_since(t0);
        render::Renderer r;
        if (!r.init(err)) {
            std::fprintf(stderr, "%s\n", err.c_str());
            return 1;
        }
        render::Camera cam = render::fit_camera(s, double(w) / h);
        t0 = clock_type::now();
        r.upload(s);
        double up = ms_since(t0);
        std::vector<uint8_t> px;
        t0 = clock_type::now();
        r.draw_to_pixels(cam, w, h, px);
        double first = ms_since(t0);
        t0 = clock_type::now();
        for (int i = 0; i < 10; ++i)
            r.draw_to_pixels(cam, w, h, px);
        double next = ms_since(t0) / 10;
        std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n",
                    view == render::View::Shaded ? "shaded" : "both", build, up, first, next);
    }
    if (argc > 1) {
        save_surface(m, "/tmp/decimo_bench_torus.ply");
        std::string cmd = std::string(argv[1]) +
                          " snapshot /tmp/decimo_bench_torus.ply /tmp/decimo_bench.png --quiet";
        auto t0 = clock_type::now();
        int rc = std::system(cmd.c_str());
        std::printf("whole `decimo snapshot` process: %.0f ms (exit %d)\n", ms_since(t0), rc);
    }
    return 0;
}
