#include "cli_common.hpp"
#include "commands.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/generate.hpp"

namespace decimo::cli {

namespace {

struct GenerateArgs {
    std::string shape, out;
    int n = 0, dense_circle = 0;
    uint64_t seed = 1;
};

// Volumes: the unit cube's corners plus uniform interior points, or points uniform in the
// unit ball (its hull is then a polytope inscribed in the sphere); Delaunay-tetrahedralized.
int generate_volume(const GenerateArgs& a) {
    if (!is_volume_path(a.out))
        throw InputError(a.out, "volume output needs .node/.ele, .mesh, .vtk or .msh");
    const std::vector<Vec3d> pts =
        a.shape == "cube" ? generate_cube_points(a.n, a.seed) : generate_ball_points(a.n, a.seed);
    TetMesh m = tetrahedralize(pts, a.out);
    std::string err = finish_tet_mesh(m);
    if (!err.empty()) throw InputError(a.out, err);
    save_volume(m, a.out);
    return kOk;
}

int run_generate(const GenerateArgs& a) {
    require_output_path(a.out);
    if (a.dense_circle > 0 && a.shape != "disk")
        throw InputError(a.out, "--dense-circle applies to the disk");
    if (a.dense_circle > a.n)
        throw InputError(a.out, "--dense-circle " + std::to_string(a.dense_circle) +
                                    " is more than the " + std::to_string(a.n) +
                                    " points (the circle would be cut short)");
    std::vector<Vec3d> pts;
    if (a.shape == "disk")
        pts = generate_disk(a.n, a.seed, a.dense_circle);
    else if (a.shape == "square")
        pts = generate_square(a.n, a.seed);
    else
        return generate_volume(a);
    RawMesh raw;
    raw.points = pts;
    SurfaceMesh m = build_surface(raw, a.out);
    save_surface(m, a.out);
    return kOk;
}

} // namespace

std::function<int()> add_generate(CLI::App& app) {
    auto a = std::make_shared<GenerateArgs>();
    CLI::App* c =
        app.add_subcommand("generate", "Make the thesis's test meshes (Delaunay triangulated)");
    c->add_option("SHAPE", a->shape, "disk | square | cube | ball")
        ->required()
        ->check(CLI::IsMember({"disk", "square", "cube", "ball"}));
    c->add_option("N", a->n, "Number of points")->required()->check(CLI::Range(3, 100000000));
    c->add_option("OUT", a->out, "Output mesh")->required();
    c->add_option("--seed", a->seed, "Random seed");
    c->add_option("--dense-circle", a->dense_circle,
                  "Points on an interior circle (Figure 3.12: 500 of 2000)")
        ->check(CLI::NonNegativeNumber);
    return [a] { return run_generate(*a); };
}

} // namespace decimo::cli
