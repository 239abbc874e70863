// decimo figures OUTDIR: the thesis's chapter 7 figures redrawn from fresh runs
// (figure_runs.cpp), each a PNG drawn by the renderer through OSMesa.
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_runs.hpp"
#include "io/input_error.hpp"
#include "offscreen.hpp"
#include "plot.hpp"
#include "renderer.hpp"

#include <chrono>
#include <filesystem>

namespace decimo::cli {

namespace {

struct FiguresArgs {
    std::string out_dir;
    bool quick = false, quiet = false;
    int width = 1000, height = 640;
};

bool g_quiet = false;
void note(const std::string& what) {
    if (!g_quiet) std::fprintf(stderr, "decimo: figures: %s\n", what.c_str());
}

int run_figures(const FiguresArgs& a) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(a.out_dir, ec) && !fs::is_directory(a.out_dir, ec))
        throw InputError(a.out_dir, "not a directory");
    fs::create_directories(a.out_dir, ec);
    if (ec) throw InputError(a.out_dir, "cannot create the directory: " + ec.message());
    render::tune_malloc_for_llvmpipe();
    const auto t0 = std::chrono::steady_clock::now();
    g_quiet = a.quiet;
    const std::vector<Figure> figures = chapter7_figures(a.quick, note);

    render::OffscreenContext ctx;
    std::string err;
    if (!ctx.create(a.width, a.height, err)) {
        error_line(err);
        return kFailed;
    }
    // One renderer for all of them: an upload replaces the last figure's scene.
    render::Renderer renderer;
    if (!renderer.init(err)) {
        error_line(err);
        return kFailed;
    }
    std::vector<uint8_t> rgba;
    for (const Figure& f : figures) {
        renderer.upload(render::plot_scene(f.plot, a.width, a.height));
        renderer.draw_to_pixels(render::plot_camera(a.width, a.height), a.width, a.height, rgba);
        const std::string path = (fs::path(a.out_dir) / (f.name + ".png")).string();
        render::write_png(path, a.width, a.height, rgba);
        note("wrote " + path);
    }
    if (!a.quiet)
        std::fprintf(stderr, "decimo: %zu figures in %s in %.1f s\n", figures.size(),
                     a.out_dir.c_str(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return kOk;
}

} // namespace

std::function<int()> add_figures(CLI::App& app) {
    auto a = std::make_shared<FiguresArgs>();
    CLI::App* c = app.add_subcommand(
        "figures", "Redraw the thesis's chapter 7 figures from runs on this machine (PNG files)");
    c->add_option("OUTDIR", a->out_dir, "Directory for figure-7-1.png ... figure-7-11.png")
        ->required();
    c->add_flag("--quick", a->quick, "Small meshes (seconds), as the test suite runs it");
    c->add_option("--width", a->width, "Image width")->check(CLI::Range(320, 8192));
    c->add_option("--height", a->height, "Image height")->check(CLI::Range(240, 8192));
    c->add_flag("--quiet", a->quiet, "No progress lines");
    return [a] { return run_figures(*a); };
}

} // namespace decimo::cli
