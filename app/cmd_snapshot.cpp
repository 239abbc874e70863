#include "camera.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/volume_decimator.hpp"
#include "framing.hpp"
#include "geometry/surface_distance.hpp"
#include "geometry/triangle_bvh.hpp"
#include "heat_map.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include "volume_scene.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>

namespace decimo::cli {

namespace {

struct SnapshotArgs {
    std::string in, out, view = "both", overlay, camera, criterion, clip = "auto", color_by,
                         up = "auto";
    int width = 800, height = 600, steps = 0, phase = 0; // phase 0: not given (2)
    double tolerance = NAN, feature_angle = NAN;
    std::string fill;
    bool quiet = false, include_rejected = false, dark = false;
    std::string compare, error_map; // surfaces: the original mesh to compare with
};

// --steps K: the K-th removal, or with --include-rejected the K-th candidate tried.
template <class Decimator>
bool run_to_step(Decimator& dec, const SnapshotArgs& a, StepRecord& record) {
    StepRecord r;
    int counted = 0;
    while (counted < a.steps) {
        const Outcome out = dec.step(&r);
        if (out == Outcome::Finished) break;
        if (out == Outcome::Removed || a.include_rejected) ++counted, record = r;
    }
    return counted > 0;
}

int up_axis_of(const std::string& up) {
    return up == "y" ? 1 : up == "z" ? 2 : 0;
}

// Draws the scenes side by side, left to right, each in an equal share of the width and
// all through one camera (fitted to the first), and writes the PNG.
int render_and_write(const SnapshotArgs& a, const std::vector<render::Scene>& scenes,
                     render::Camera cam, bool have_camera,
                     std::chrono::steady_clock::time_point t0) {
    const int n = static_cast<int>(scenes.size());
    const int part = a.width / n;
    if (!have_camera) cam = render::fit_camera(scenes.front(), double(part) / a.height);

    render::OffscreenContext ctx;
    std::string err;
    if (!ctx.create(a.width, a.height, err)) {
        error_line(err);
        return kFailed;
    }
    std::vector<uint8_t> image(static_cast<size_t>(a.width) * a.height * 4, 255), rgba;
    for (int i = 0; i < n; ++i) {
        render::Renderer renderer;
        if (!renderer.init(err)) {
            error_line(err);
            return kFailed;
        }
        renderer.upload(scenes[i]);
        renderer.draw_to_pixels(cam, part, a.height, rgba);
        for (int y = 0; y < a.height; ++y)
            std::copy_n(&rgba[static_cast<size_t>(y) * part * 4], part * 4,
                        &image[(static_cast<size_t>(y) * a.width + i * part) * 4]);
    }
    render::write_png(a.out, a.width, a.height, image);
    if (!a.quiet)
        std::fprintf(stderr, "decimo: wrote %s (%dx%d) in %.3f s\n", a.out.c_str(), a.width,
                     a.height,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return kOk;
}

int render_and_write(const SnapshotArgs& a, const render::Scene& scene, render::Camera cam,
                     bool have_camera, std::chrono::steady_clock::time_point t0) {
    return render_and_write(a, std::vector<render::Scene>{scene}, cam, have_camera, t0);
}

// Options that would change nothing are refused, as decimate refuses them, before any
// reading: the removal's options without --steps, the surface ones on tets (their steps
// take every interior vertex), the volume ones on surfaces.
void refuse_idle_options(const SnapshotArgs& a) {
    auto refuse = [&](bool given, const std::string& what) {
        if (given) throw InputError(a.in, what);
    };
    const bool volume = is_volume_path(a.in);
    const bool surface_step_options = !a.criterion.empty() || !std::isnan(a.tolerance) ||
                                      !std::isnan(a.feature_angle) || !a.fill.empty();
    refuse(volume && surface_step_options,
           "--criterion, --tolerance, --feature-angle and --fill apply to surfaces (a tet "
           "mesh's --steps take any interior vertex)");
    refuse(!volume && a.clip != "auto", "--clip applies to tetrahedral meshes");
    refuse(!volume && !a.color_by.empty(), "--color-by applies to tetrahedral meshes");
    if (a.steps > 0) return;
    refuse(surface_step_options,
           "--criterion, --tolerance, --feature-angle and --fill need --steps");
    refuse(a.include_rejected, "--include-rejected needs --steps");
    refuse(!a.overlay.empty(), "--overlay draws a removal: it needs --steps");
    refuse(a.phase != 0, "--phase draws a removal: it needs --steps");
}

int run_snapshot(const SnapshotArgs& a) {
    require_input_file(a.in);
    require_output_path(a.out);
    refuse_idle_options(a);
    // llvmpipe allocates large buffers per frame; keeping them off mmap is ~3x faster.
    decimo::render::tune_malloc_for_llvmpipe();
    auto t0 = std::chrono::steady_clock::now();
    render::SceneOptions so;
    so.view = a.view == "shaded"      ? render::View::Shaded
              : a.view == "wireframe" ? render::View::Wireframe
                                      : render::View::Both;
    std::stringstream ss(a.overlay);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item == "loop")
            so.overlays.loop = true;
        else if (item == "circles")
            so.overlays.circles = true;
        else if (item == "stacks")
            so.overlays.stacks = true;
        else if (!item.empty())
            throw InputError(a.out, "unknown overlay '" + item + "' (loop, circles, stacks)");
    }
    so.overlays.phase = a.phase ? a.phase : 2;
    so.dark = a.dark;
    render::Camera cam;
    bool have_camera = !a.camera.empty();
    if (have_camera) cam = render::load_camera(a.camera);

    StepRecord record;
    bool have_record = false;
    render::Scene scene;
    if (is_volume_path(a.in)) {
        if (!a.compare.empty() || !a.error_map.empty())
            throw InputError(a.in, "--compare and --error-map draw surfaces, not tet meshes");
        TetMesh vol = load_volume(a.in);
        if (a.steps > 0) {
            DecimateOptions opt;
            VolumeDecimator dec(vol, opt);
            have_record = run_to_step(dec, a, record);
        }
        Vec3d lo, hi;
        render::used_box(vol, lo, hi);
        const int up = up_axis_of(a.up) ? up_axis_of(a.up) : render::detect_up_axis(lo, hi);
        const glm::dvec3 d =
            have_camera ? cam.eye - cam.target : render::three_quarter_direction(up);
        const Vec3d to_eye{d.x, d.y, d.z};
        render::ClipPlane clip = render::default_clip(lo, hi, to_eye);
        if (a.clip != "auto") {
            clip.axis = a.clip == "x" ? 0 : a.clip == "y" ? 1 : a.clip == "z" ? 2 : -1;
            render::face_cut_to(clip, to_eye);
        }
        render::TetColoring coloring;
        if (a.color_by == "quality") coloring.by = render::TetColoring::By::Quality;
        if (!a.color_by.empty() && a.color_by != "quality") {
            coloring.by = render::TetColoring::By::Field;
            coloring.field = a.color_by;
            const PointField* f = find_point_field(vol.point_fields, a.color_by);
            if (!f || f->components != 1)
                throw InputError(a.in, "--color-by " + a.color_by +
                                           ": no one-component point field of that name");
        }
        so.view_direction = to_eye;
        scene =
            render::build_volume_scene(vol, have_record ? &record : nullptr, so, clip, coloring);
        scene.up_axis = up;
        return render_and_write(a, scene, cam, have_camera, t0);
    }
    SurfaceMesh mesh = load_surface(a.in);
    if (a.steps > 0) {
        DecimateOptions opt;
        opt.criterion = a.criterion;
        opt.tolerance = a.tolerance;
        opt.feature_angle = a.feature_angle;
        if (!a.fill.empty()) opt.fill = a.fill == "delaunay" ? Fill::Delaunay : Fill::Best;
        SurfaceDecimator dec(mesh, opt);
        have_record = run_to_step(dec, a, record);
    }
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    compact_surface(mesh, pts, faces);
    const bool planar = mesh.kind == MeshKind::Planar;
    if (!a.compare.empty()) so.title = "after:";
    scene = render::build_scene(pts, faces, planar, have_record ? &record : nullptr, so);
    scene.up_axis = up_axis_of(a.up);
    if (!a.error_map.empty()) {
        // The distance of each triangle to the original surface, as a heat map.
        const TriangleSurface original = triangle_surface(load_surface(a.error_map));
        const TriangleBvh bvh(original.points, original.triangles);
        const TriangleSurface now = triangle_surface(mesh);
        render::apply_heat_map(
            scene, triangle_distances(now, bvh), bounding_box_diagonal(original.points),
            "distance to " + std::filesystem::path(a.error_map).filename().string());
    }
    if (a.compare.empty()) return render_and_write(a, scene, cam, have_camera, t0);
    // Before | after, through one camera framed on the original (it covers the result).
    const SurfaceMesh before = load_surface(a.compare);
    std::vector<Vec3d> before_pts;
    std::vector<int> before_faces;
    compact_surface(before, before_pts, before_faces);
    so.title = "before:";
    render::Scene left =
        render::build_scene(before_pts, before_faces, before.kind == MeshKind::Planar, nullptr, so);
    left.up_axis = scene.up_axis;
    // Both halves share the box, so the depth range and the scene origin agree.
    scene.lo = left.lo = {std::min(scene.lo.x, left.lo.x), std::min(scene.lo.y, left.lo.y),
                          std::min(scene.lo.z, left.lo.z)};
    scene.hi = left.hi = {std::max(scene.hi.x, left.hi.x), std::max(scene.hi.y, left.hi.y),
                          std::max(scene.hi.z, left.hi.z)};
    return render_and_write(a, std::vector<render::Scene>{left, scene}, cam, have_camera, t0);
}

} // namespace

std::function<int()> add_snapshot(CLI::App& app) {
    auto a = std::make_shared<SnapshotArgs>();
    CLI::App* c =
        app.add_subcommand("snapshot", "Render a mesh (and a decimation step) to PNG, headless");
    c->add_option("IN", a->in, "Input mesh")->required();
    c->add_option("OUT", a->out, "Output PNG")->required();
    c->add_option("--width", a->width, "Image width")->check(CLI::Range(16, 8192));
    c->add_option("--height", a->height, "Image height")->check(CLI::Range(16, 8192));
    c->add_option("--view", a->view, "shaded | wireframe | both")
        ->check(CLI::IsMember({"shaded", "wireframe", "both"}));
    c->add_option("--steps", a->steps, "Decimate until the K-th removal and draw it")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--include-rejected", a->include_rejected,
                "--steps counts every candidate tried, rejected ones too");
    c->add_option("--up", a->up, "Which axis is up in 3D: y, z, or auto (from the extents)")
        ->check(CLI::IsMember({"auto", "y", "z"}));
    c->add_option("--overlay", a->overlay, "Comma list of loop, circles, stacks");
    c->add_option("--phase", a->phase, "Stack contents after Phase 1 or Phase 2")
        ->check(CLI::Range(1, 2));
    c->add_option("--camera", a->camera, "Camera JSON (eye, target, up, fov | ortho, half_height)");
    c->add_option("--criterion", a->criterion, "Criterion for --steps")
        ->check(CLI::IsMember({"pathological", "plane", "original", "guided", "quadric"}));
    c->add_option("--tolerance", a->tolerance, "Tolerance for --steps");
    c->add_option("--feature-angle", a->feature_angle, "Feature angle for --steps (see decimate)")
        ->check(CLI::Range(0.0, 180.0));
    c->add_option("--fill", a->fill, "delaunay | best, for --steps (see decimate)")
        ->check(CLI::IsMember({"delaunay", "best"}));
    c->add_option("--clip", a->clip,
                  "Volumes: cut open across x, y or z at the middle, none, or auto (across the "
                  "thinnest extent)")
        ->check(CLI::IsMember({"auto", "x", "y", "z", "none"}));
    c->add_option("--color-by", a->color_by,
                  "Volumes: colour the cut by 'quality' (smallest dihedral angle) or by the "
                  "point field of this name, with a legend");
    c->add_option("--compare", a->compare,
                  "Surfaces: draw this mesh (the original) on the left and IN on the right, "
                  "through one camera");
    c->add_option("--error-map", a->error_map,
                  "Surfaces: colour IN by each triangle's distance to this mesh (the original), "
                  "with a legend in its units and in % of its diagonal");
    c->add_flag("--dark", a->dark, "The dark theme: a dark background, light captions");
    c->add_flag("--quiet", a->quiet, "No summary line");
    return [a] { return run_snapshot(*a); };
}

} // namespace decimo::cli
