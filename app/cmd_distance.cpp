// decimo distance A B: the two-sided distance between two surfaces (Metro's measure).
#include "cli_common.hpp"
#include "commands.hpp"
#include "geometry/surface_distance.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "workers_starting.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace decimo::cli {

namespace {

struct DistanceArgs {
    std::string a, b, colors;
    long long samples = 1000000;
    uint64_t seed = 1;
    bool json = false;
};

// Blue (0) through green to red (the largest distance), the usual error ramp.
void ramp(double t, double rgb[3]) {
    t = std::clamp(t, 0.0, 1.0);
    rgb[0] = std::clamp(2 * t - 0.5, 0.0, 1.0) * 255;
    rgb[1] = (1 - std::fabs(2 * t - 1)) * 255;
    rgb[2] = std::clamp(1.5 - 2 * t, 0.0, 1.0) * 255;
}

int run_distance(const DistanceArgs& a) {
    for (const auto& p : {a.a, a.b}) {
        require_input_file(p);
        if (is_volume_path(p)) throw InputError(p, "distance compares surfaces; this is a volume");
    }
    if (!a.colors.empty()) {
        require_output_path(a.colors);
        if (lower_extension(a.colors) != "ply")
            throw InputError(a.colors, "--colors writes a PLY file (.ply)");
        if (same_file(a.colors, a.a) || same_file(a.colors, a.b))
            throw InputError(a.colors, "--colors would overwrite an input");
    }
    const auto [ma, mb] = with_workers_starting([&] {
        SurfaceMesh first = load_surface(a.a); // A's errors before B's
        return std::pair(std::move(first), load_surface(a.b));
    });
    const TriangleSurface sa = triangle_surface(ma), sb = triangle_surface(mb);
    std::vector<double> per_vertex;
    const DistanceReport r =
        surface_distance(sa, sb, a.samples, a.seed, a.colors.empty() ? nullptr : &per_vertex);
    const double diag = r.diagonal_a > 0 ? r.diagonal_a : 1;
    if (a.json) {
        auto side = [&](const OneSidedDistance& s) {
            return nlohmann::json{{"max", s.max},
                                  {"mean", s.mean},
                                  {"rms", s.rms},
                                  {"samples", s.samples},
                                  {"max_pct", 100 * s.max / diag},
                                  {"mean_pct", 100 * s.mean / diag}};
        };
        nlohmann::json j{{"a", a.a},
                         {"b", a.b},
                         {"diagonal_a", r.diagonal_a},
                         {"a_to_b", side(r.a_to_b)},
                         {"b_to_a", side(r.b_to_a)},
                         {"hausdorff", r.hausdorff()},
                         {"hausdorff_pct", 100 * r.hausdorff() / diag},
                         {"mean", std::max(r.a_to_b.mean, r.b_to_a.mean)},
                         {"mean_pct", 100 * std::max(r.a_to_b.mean, r.b_to_a.mean) / diag}};
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        auto line = [&](const char* name, const OneSidedDistance& s) {
            std::printf("%s: max %.6g (%.4f%%)  mean %.6g (%.4f%%)  rms %.6g  samples %lld\n", name,
                        s.max, 100 * s.max / diag, s.mean, 100 * s.mean / diag, s.rms, s.samples);
        };
        std::printf("diagonal of A: %.6g\n", r.diagonal_a);
        line("A -> B", r.a_to_b);
        line("B -> A", r.b_to_a);
        std::printf("symmetric: max %.6g (%.4f%%)  mean %.6g (%.4f%%)\n", r.hausdorff(),
                    100 * r.hausdorff() / diag, std::max(r.a_to_b.mean, r.b_to_a.mean),
                    100 * std::max(r.a_to_b.mean, r.b_to_a.mean) / diag);
    }
    if (!a.colors.empty()) {
        // B with its vertices' distance to A: a `distance` property and a colour ramp.
        SurfaceMesh out = mb;
        std::vector<int> old_ids;
        std::vector<Vec3d> pts;
        std::vector<int> faces;
        compact_surface(mb, pts, faces, &old_ids);
        VertexAttribute dist{"distance", "float", std::vector<double>(mb.mesh.n_vertices(), 0)};
        VertexAttribute col[3] = {{"red", "uchar", dist.values},
                                  {"green", "uchar", dist.values},
                                  {"blue", "uchar", dist.values}};
        const double top = *std::max_element(per_vertex.begin(), per_vertex.end());
        for (size_t i = 0; i < old_ids.size(); ++i) {
            const double d = per_vertex[i];
            dist.values[old_ids[i]] = d;
            double rgb[3];
            ramp(top > 0 ? d / top : 0, rgb);
            for (int k = 0; k < 3; ++k)
                col[k].values[old_ids[i]] = std::round(rgb[k]);
        }
        out.attributes.erase(std::remove_if(out.attributes.begin(), out.attributes.end(),
                                            [](const VertexAttribute& v) {
                                                return v.name == "distance" || v.name == "red" ||
                                                       v.name == "green" || v.name == "blue";
                                            }),
                             out.attributes.end());
        out.attributes.push_back(std::move(dist));
        for (auto& c : col)
            out.attributes.push_back(std::move(c));
        save_surface(out, a.colors);
    }
    return kOk;
}

} // namespace

std::function<int()> add_distance(CLI::App& app) {
    auto a = std::make_shared<DistanceArgs>();
    CLI::App* c = app.add_subcommand(
        "distance", "two-sided distance between surfaces A and B (max, mean, RMS; Metro-like)");
    c->add_option("A", a->a, "first surface (percentages are of its bounding-box diagonal)")
        ->required();
    c->add_option("B", a->b, "second surface")->required();
    // At least one: the mean and RMS are over the area samples (vertices count for the max).
    c->add_option("--samples", a->samples,
                  "area samples per direction, at least 1 (vertices are added for the max)")
        ->check(CLI::Range(1LL, 1000000000LL));
    c->add_option("--seed", a->seed, "sampling seed");
    c->add_flag("--json", a->json, "print JSON");
    c->add_option("--colors", a->colors,
                  "write B as PLY with per-vertex `distance` to A and a colour ramp");
    return [a] { return run_distance(*a); };
}

} // namespace decimo::cli
