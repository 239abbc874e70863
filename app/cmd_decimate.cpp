#include "cli_common.hpp"
#include "commands.hpp"
#include "decimate/regions.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/volume_decimator.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/mesh_check.hpp"
#include "workers_starting.hpp"

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

namespace decimo::cli {

namespace {

struct DecimateArgs {
    std::string in, out, criterion, order, regions, stats,
        scalar_property; // order: empty if not given
    double tolerance = NAN, boundary_tolerance = NAN, target_ratio = -1, scalar_threshold = NAN;
    double feature_angle = NAN, min_angle = NAN, max_normal_change = NAN;
    double min_dihedral = NAN, min_radius_ratio = NAN, scalar_tolerance = NAN;
    std::string fill;
    std::vector<std::string> attribute_weights; // NAME=W
    long long target_vertices = -1;
    std::optional<uint64_t> seed; // --order shuffle only
    int threads = 0;
    bool allow_increase = false, no_fallback = false, quiet = false, overwrite = false;
    bool weld = false;
};

// One line after the run: counts, and where the removals came from.
std::string summary_tail(const DecimateStats& st, const std::vector<Region>& regions) {
    std::string s = "; paths:";
    for (int p = 1; p < kPathCount; ++p)
        if (st.paths[p] || p <= int(RemovalPath::Collapse))
            s += std::string(p == 1 ? " " : ", ") + to_string(RemovalPath(p)) + " " +
                 std::to_string(st.paths[p]);
    if (st.parallel_removed)
        s += "; " + std::to_string(st.parallel_removed) + " in parallel parts on " +
             std::to_string(st.threads) + (st.threads == 1 ? " thread" : " threads");
    if (st.features_relaxed_at >= 0)
        s += "; features let go at " + std::to_string(st.features_relaxed_at) +
             " vertices to reach the target";
    if (st.has_error) {
        char e[96];
        std::snprintf(e, sizeof e, "; error max %.4g%% mean %.4g%% of the diagonal",
                      100 * st.max_error, 100 * st.mean_error);
        s += e;
    }
    for (size_t r = 0; r < regions.size() && r < st.region_vertices.size(); ++r)
        s += (r == 0 ? "; regions: " : ", ") + regions[r].name + " " +
             std::to_string(st.region_vertices[r]) + " vertices";
    return s;
}

int run_volume(const DecimateArgs& a, const DecimateOptions& opt) {
    TetMesh mesh = with_workers_starting([&] { return load_volume(a.in); });
    if (!a.regions.empty()) validate_regions(opt.regions, mesh.points.size(), true, a.regions);
    if (!a.quiet)
        for (const auto& n : mesh.notes)
            std::fprintf(stderr, "decimo: %s: note: %s\n", a.in.c_str(), n.c_str());
    std::unique_ptr<VolumeDecimator> dec;
    try {
        dec = std::make_unique<VolumeDecimator>(mesh, opt);
    } catch (const std::invalid_argument& e) { // a criterion the mesh cannot serve
        throw InputError(a.in, e.what());
    }
    Progress bar(a.quiet);
    dec->run([&](long long done, long long total) { bar.update(done, total); });
    bar.finish();
    const DecimateStats& st = dec->stats();
    auto problems = check_volume(mesh);
    if (!problems.empty()) {
        error_line(a.in + ": decimation produced an invalid mesh: " + problems.front());
        return kFailed;
    }
    for (const auto& d : save_volume(mesh, a.out))
        if (!a.quiet)
            std::fprintf(stderr, "decimo: %s: note: not written: %s\n", a.out.c_str(), d.c_str());
    if (!a.stats.empty()) write_atomically(a.stats, st.to_json());
    if (!a.quiet)
        std::fprintf(
            stderr,
            "decimo: %lld -> %lld vertices (%.1f%% of interior), %lld -> %lld tets in %.3f s%s\n",
            st.vertices_initial, st.vertices_final,
            st.interior_vertices_initial
                ? 100.0 * st.removed_interior / st.interior_vertices_initial
                : 0.0,
            st.elements_initial, st.elements_final, st.seconds,
            summary_tail(st, opt.regions).c_str());
    return kOk;
}

DecimateOptions options_from(const DecimateArgs& a) {
    DecimateOptions opt;
    opt.criterion = a.criterion;
    opt.tolerance = a.tolerance;
    opt.boundary_tolerance = a.boundary_tolerance;
    opt.target_vertices = a.target_vertices;
    opt.target_ratio = a.target_ratio;
    opt.order = a.order == "shuffle"    ? Order::Shuffle
                : a.order == "priority" ? Order::Priority
                : a.order == "rounds"   ? Order::Rounds
                                        : Order::Queue;
    opt.threads = a.threads;
    opt.seed = a.seed.value_or(1);
    opt.fallback = !a.no_fallback;
    opt.allow_element_increase = a.allow_increase;
    opt.scalar_threshold = a.scalar_threshold;
    opt.min_dihedral = a.min_dihedral;
    if (!std::isnan(a.min_radius_ratio)) opt.min_radius_ratio = a.min_radius_ratio;
    opt.scalar_property = a.scalar_property;
    opt.scalar_tolerance = a.scalar_tolerance;
    opt.feature_angle = a.feature_angle;
    if (!a.fill.empty()) opt.fill = a.fill == "delaunay" ? Fill::Delaunay : Fill::Best;
    if (!std::isnan(a.min_angle)) opt.min_angle = a.min_angle;
    if (!std::isnan(a.max_normal_change)) opt.max_normal_change = a.max_normal_change;
    for (const std::string& aw : a.attribute_weights) {
        const size_t eq = aw.find('=');
        char* end = nullptr;
        const double w = eq == std::string::npos ? NAN : std::strtod(aw.c_str() + eq + 1, &end);
        if (eq == 0 || eq == std::string::npos || !end || *end || !(w >= 0) || !std::isfinite(w))
            throw InputError(a.in, "--attribute-weight '" + aw +
                                       "': expected NAME=W with W a number >= 0");
        opt.attribute_weights.push_back({aw.substr(0, eq), w});
    }
    if (!a.regions.empty()) opt.regions = load_regions(a.regions);
    return opt;
}

// Everything that can be refused without reading the mesh, refused before reading it: a
// 2M-triangle mesh takes seconds to load and decimate.
void check_before_work(const DecimateArgs& a) {
    require_input_file(a.in);
    require_output_path(a.out);
    if (!a.stats.empty()) require_output_path(a.stats);
    if (same_file(a.in, a.out) && !a.overwrite)
        throw InputError(a.out, "output is the input file; pass --overwrite-input to replace it");
    if (a.seed && a.order != "shuffle")
        throw InputError(a.in, "--seed needs --order shuffle (no other order is random)");
    const bool greedy_rounds = a.order == "priority" && a.threads > 0;
    if (a.order == "rounds" || greedy_rounds)
        for (const std::string& c : criterion_list(a.criterion))
            if (c == "original" || (c == "scalar" && is_volume_path(a.in)) ||
                (c == "guided" &&
                 (!std::isnan(a.tolerance) || (a.target_vertices < 0 && a.target_ratio < 0))))
                throw InputError(a.in, "--order " + a.order + (greedy_rounds ? " --threads" : "") +
                                           " does not work with --criterion " + c +
                                           ": it carries the removed points from removal to "
                                           "removal for the whole mesh" +
                                           (c == "guided" ? " (it does, to a target without "
                                                            "--tolerance, until it measures)"
                                                          : ""));
    if (a.threads > 0 && a.order != "rounds" && a.order != "priority")
        throw InputError(a.in, "--threads needs --order rounds or priority (the " +
                                   (a.order.empty() ? std::string("default") : a.order) +
                                   " order removes one vertex at a time)");
    if (greedy_rounds && is_volume_path(a.in))
        throw InputError(a.in, "--threads with --order priority applies to surface and planar "
                               "meshes (tets: --order rounds)");
    if (is_volume_path(a.in)) {
        if (!is_volume_path(a.out))
            throw InputError(a.out, "volume output needs .node/.ele, .mesh, .vtk or .msh");
        auto refuse = [&](const std::string& option) {
            throw InputError(a.in, option + " does not apply to a tetrahedral mesh");
        };
        bool quality = false, scalar = false;
        for (const std::string& c : criterion_list(a.criterion)) {
            if (c == "plane" || c == "original" || c == "guided" || c == "quadric")
                refuse("--criterion " + c);
            quality |= c == "quality", scalar |= c == "scalar";
        }
        if (!quality && !std::isnan(a.min_dihedral))
            throw InputError(a.in, "--min-dihedral needs --criterion quality");
        if (!quality && !std::isnan(a.min_radius_ratio))
            throw InputError(a.in, "--min-radius-ratio needs --criterion quality");
        if (!scalar && !std::isnan(a.tolerance))
            throw InputError(a.in, "--tolerance applies to tets with --criterion scalar only");
        if (!scalar && !std::isnan(a.scalar_tolerance))
            throw InputError(a.in, "--scalar-tolerance needs --criterion scalar");
        if (!scalar && !a.scalar_property.empty())
            throw InputError(a.in, "--scalar-property needs --criterion scalar");
        if (!std::isnan(a.boundary_tolerance)) refuse("--boundary-tolerance");
        if (!std::isnan(a.scalar_threshold)) refuse("--scalar-threshold");
        if (a.weld) refuse("--weld");
        if (!std::isnan(a.feature_angle)) refuse("--feature-angle");
        if (!a.fill.empty()) refuse("--fill");
        if (!std::isnan(a.min_angle)) refuse("--min-angle");
        if (!std::isnan(a.max_normal_change)) refuse("--max-normal-change");
        if (!a.attribute_weights.empty()) refuse("--attribute-weight");
    } else {
        if (!is_surface_output_path(a.out))
            throw InputError(a.out, "surface output needs .off, .obj, .ply or .stl");
        const auto criteria = criterion_list(a.criterion);
        if (criteria.size() > 1 || (criteria.size() == 1 && criteria[0] == "quality"))
            throw InputError(a.in,
                             "--criterion " + a.criterion +
                                 ": surfaces take one of pathological, plane, original, quadric, "
                                 "scalar");
        auto volume_only = [&](double value, const char* option) {
            if (!std::isnan(value))
                throw InputError(a.in, std::string(option) + " applies to tetrahedral meshes only");
        };
        volume_only(a.min_dihedral, "--min-dihedral");
        volume_only(a.min_radius_ratio, "--min-radius-ratio");
        volume_only(a.scalar_tolerance, "--scalar-tolerance");
        if (a.allow_increase)
            throw InputError(a.in, "--allow-element-increase applies to tetrahedral meshes only");
        if (a.criterion != "scalar" && !a.scalar_property.empty())
            throw InputError(a.in, "--scalar-property needs --criterion scalar");
        if (a.criterion != "scalar" && !std::isnan(a.scalar_threshold))
            throw InputError(a.in, "--scalar-threshold needs --criterion scalar");
        if (a.criterion == "pathological" && !std::isnan(a.tolerance))
            throw InputError(a.in, "--tolerance does not apply to --criterion pathological");
    }
}

int run_decimate(const DecimateArgs& a) {
    check_before_work(a);
    DecimateOptions opt = options_from(a); // the regions file's own errors, still before reading
    if (is_volume_path(a.in)) return run_volume(a, opt);
    SurfaceMesh mesh =
        with_workers_starting([&] { return load_surface(a.in, a.scalar_property, a.weld); });
    if (mesh.kind == MeshKind::Planar) {
        // These shape the fills of a 3D surface; planar input keeps the thesis's Delaunay
        // fill (so a Delaunay mesh stays Delaunay), and has no creases or normals to turn.
        auto surface_only = [&](bool given, const char* option) {
            if (given)
                throw InputError(a.in, std::string(option) +
                                           " applies to 3D surfaces: planar input keeps its "
                                           "Delaunay fill");
        };
        surface_only(!a.fill.empty(), "--fill");
        surface_only(!std::isnan(a.feature_angle), "--feature-angle");
        surface_only(!std::isnan(a.min_angle), "--min-angle");
        surface_only(!std::isnan(a.max_normal_change), "--max-normal-change");
    }
    // DESIGN section 4: with a target and no tolerance a surface's vertices go in criterion
    // order, cheapest first. The queue order would sweep the mesh in input order to the
    // target (a torus to 15%: 2% of the diagonal against 0.02%).
    const bool has_target = a.target_vertices >= 0 || a.target_ratio >= 0;
    if (a.order.empty() && has_target && std::isnan(a.tolerance) &&
        mesh.kind == MeshKind::Surface) {
        opt.order = Order::Priority;
        // In greedy rounds on every core: the same mesh for any thread count, and on four
        // CGAL meshes at 85% and 95% within 0.92-1.02x of the one-at-a-time order's
        // Hausdorff distance, 1.3-1.6x faster on two cores. `original` carries its points
        // for the whole mesh, so it keeps the one-at-a-time order; `guided` does only from
        // where it starts measuring, unless a region gives it a tolerance.
        bool original = a.criterion == "original";
        for (const Region& g : opt.regions)
            original |= g.criterion == "original" || (g.criterion == "guided" && g.tolerance);
        if (!original)
            opt.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    }
    if (!a.regions.empty()) validate_regions(opt.regions, mesh.mesh.n_vertices(), false, a.regions);
    if (!a.quiet)
        for (const auto& n : mesh.notes)
            std::fprintf(stderr, "decimo: %s: note: %s\n", a.in.c_str(), n.c_str());
    std::unique_ptr<SurfaceDecimator> dec;
    try {
        dec = std::make_unique<SurfaceDecimator>(mesh, opt);
    } catch (const std::invalid_argument& e) {
        throw InputError(a.in, e.what());
    }
    Progress bar(a.quiet);
    dec->run([&](long long done, long long total) { bar.update(done, total); });
    bar.finish();
    const DecimateStats& st = dec->stats();
    CheckReport rep = check_surface(mesh);
    if (!rep.valid) {
        error_line(a.in + ": decimation produced an invalid mesh: " + rep.problems.front());
        return kFailed;
    }
    const std::vector<std::string> dropped = save_surface(mesh, a.out);
    if (!a.quiet && !dropped.empty()) {
        std::string names;
        for (const auto& n : dropped)
            names += (names.empty() ? "" : ", ") + n;
        std::fprintf(stderr,
                     "decimo: %s: note: this format cannot hold the attributes %s; they "
                     "are not written (PLY keeps them)\n",
                     a.out.c_str(), names.c_str());
    }
    if (!a.stats.empty()) write_atomically(a.stats, st.to_json());
    if (!a.quiet)
        std::fprintf(
            stderr,
            "decimo: %lld -> %lld vertices (%lld removed, %.1f%% of interior) in %.3f s%s\n",
            st.vertices_initial, st.vertices_final, st.removed,
            st.interior_vertices_initial
                ? 100.0 * st.removed_interior / st.interior_vertices_initial
                : 0.0,
            st.seconds, summary_tail(st, opt.regions).c_str());
    return kOk;
}

} // namespace

std::function<int()> add_decimate(CLI::App& app) {
    auto a = std::make_shared<DecimateArgs>();
    CLI::App* c =
        app.add_subcommand("decimate", "Remove vertices from a mesh and write the result");
    c->add_option(
         "IN", a->in,
         "Input mesh (off, obj, ply, stl; node/ele, mesh, vtk, msh; a point set is triangulated)")
        ->required();
    c->add_option("OUT", a->out,
                  "Output mesh (off, obj, ply, stl; node/ele, mesh, vtk, msh for volumes)")
        ->required();
    c->add_option(
         "--criterion", a->criterion,
         "pathological | plane | original | guided | quadric | scalar; tets: pathological | "
         "quality | scalar, or a comma list (all must hold). Default: pathological for planar "
         "and tets, plane for surfaces, quadric for a surface run to a target without "
         "--tolerance")
        ->check(
            [](const std::string& list) -> std::string {
                const auto names = criterion_list(list);
                for (const std::string& n : names)
                    if (!is_criterion_name(n))
                        return "'" + n +
                               "' is not a criterion (pathological, plane, original, guided, "
                               "quadric, scalar, quality)";
                return names.empty() ? "empty criterion list" : "";
            },
            "CRITERIA");
    c->add_option("--tolerance", a->tolerance, "Tolerance, fraction of the bounding-box diagonal")
        ->check(CLI::NonNegativeNumber);
    c->add_option("--boundary-tolerance", a->boundary_tolerance,
                  "Remove boundary vertices within this distance of their boundary edge (fraction "
                  "of diagonal)")
        ->check(CLI::NonNegativeNumber);
    auto tv = c->add_option("--target-vertices", a->target_vertices, "Stop at this many vertices")
                  ->check(CLI::NonNegativeNumber);
    c->add_option("--target-ratio", a->target_ratio,
                  "Stop at this fraction of the initial vertices")
        ->check(CLI::Range(0.0, 1.0))
        ->excludes(tv);
    c->add_option("--order", a->order,
                  "queue (the thesis: one at a time; the default) | shuffle | priority (the "
                  "default for a surface run to a target without --tolerance, there in greedy "
                  "rounds on all cores) | rounds (spatial parts in parallel, then the queue; "
                  "same result for any --threads)")
        ->check(CLI::IsMember({"queue", "shuffle", "priority", "rounds"}));
    c->add_option("--threads", a->threads,
                  "--order rounds: worker threads (default: all cores); --order priority: greedy "
                  "rounds on N threads (default: one vertex at a time)")
        ->check(CLI::Range(1, 1024));
    c->add_option("--seed", a->seed, "Seed for --order shuffle");
    c->add_option("--regions", a->regions, "Regions JSON (see README)");
    c->add_flag("--allow-element-increase", a->allow_increase,
                "Volumes: accept removals that add tets");
    c->add_flag("--no-fallback", a->no_fallback, "Reproduce the thesis: no constrained fallback");
    c->add_option("--feature-angle", a->feature_angle,
                  "Surfaces: edges whose faces turn by more than this many degrees are features "
                  "(kept as lines; corners stay). Default 30; 180 turns features off")
        ->check(CLI::Range(0.0, 180.0));
    c->add_option("--fill", a->fill,
                  "delaunay (the thesis's fill only) | best (also fans and the best-shaped "
                  "fill; least error wins). Default best")
        ->check(CLI::IsMember({"delaunay", "best"}));
    c->add_option("--min-angle", a->min_angle,
                  "Surfaces: no new angle below min(DEG, the replaced star's smallest)")
        ->check(CLI::Range(0.0, 60.0));
    c->add_option("--attribute-weight", a->attribute_weights,
                  "Surfaces, repeatable: NAME=W adds W times the interpolation error of vertex "
                  "attribute NAME (a PLY property, red/green/blue, ...) at a removed vertex to "
                  "its cost");
    c->add_option("--max-normal-change", a->max_normal_change,
                  "Surfaces: no new face turns more than DEG against the face it replaces "
                  "(default 90)")
        ->check(CLI::Range(0.0, 180.0));
    c->add_option("--min-dihedral", a->min_dihedral,
                  "Tets, --criterion quality: no new dihedral angle below min(DEG, the replaced "
                  "star's smallest); without it quality never drops")
        ->check(CLI::Range(0.0, 70.6));
    c->add_option("--min-radius-ratio", a->min_radius_ratio,
                  "Tets, --criterion quality: no new radius ratio (3 inradius / circumradius) "
                  "below min(R, the star's smallest)")
        ->check(CLI::Range(0.0, 1.0));
    c->add_option("--scalar-tolerance", a->scalar_tolerance,
                  "Tets, --criterion scalar: absolute interpolation error allowed (default: "
                  "--tolerance, 0.001 unless given, times the field's range)")
        ->check(CLI::NonNegativeNumber);
    c->add_option("--stats", a->stats, "Write run statistics as JSON");
    c->add_option("--scalar-property", a->scalar_property,
                  "--criterion scalar: PLY vertex property; tets: the point field (VTK "
                  "POINT_DATA, TetGen node attribute) by name");
    c->add_option("--scalar-threshold", a->scalar_threshold, "Vertices with field <= this may go");
    c->add_flag("--weld", a->weld,
                "Merge coincident vertices (always done for STL); pinches it makes are kept");
    c->add_flag("--overwrite-input", a->overwrite, "Allow OUT to be the input file");
    c->add_flag("--quiet", a->quiet, "No progress bar or summary");
    return [a] { return run_decimate(*a); };
}

} // namespace decimo::cli
