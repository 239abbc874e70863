#include "cli_common.hpp"
#include "commands.hpp"
#include "decimate/volume_decimator.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/mesh_check.hpp"
#include "mesh/tet_quality.hpp"

#include <cmath>

namespace decimo::cli {

namespace {

struct CheckArgs {
    std::string in, reference;
    bool delaunay = false, quiet = false, weld = false;
};

int run_check_volume(const CheckArgs& a) {
    TetMesh m = load_volume(a.in);
    std::vector<std::string> problems = check_volume(m);
    if (!a.reference.empty()) {
        TetMesh ref = load_volume(a.reference);
        if (boundary_by_position(ref) != boundary_by_position(m))
            problems.push_back("boundary differs from the reference");
        double v0 = total_volume(ref), v1 = total_volume(m);
        if (std::fabs(v0 - v1) > 1e-9 * std::fabs(v0))
            problems.push_back("volume " + std::to_string(v1) + " differs from the reference's " +
                               std::to_string(v0));
    }
    const long long non_delaunay = count_non_delaunay_faces(m);
    if (a.delaunay && non_delaunay)
        problems.push_back(std::to_string(non_delaunay) + " faces are not locally Delaunay");
    if (!a.quiet) {
        std::printf("%s: volume, %zu vertices, %zu tets\n", a.in.c_str(), m.vertex_count(),
                    m.tet_count());
        if (non_delaunay)
            std::printf("  delaunay: no (%lld faces not locally Delaunay)\n", non_delaunay);
        else
            std::printf("  delaunay: yes\n");
        const TetQuality q = tet_quality(m);
        std::printf("  dihedral angles: min %.4g, max %.4g degrees; radius ratio: min %.4g, "
                    "mean %.4g\n  radius ratio deciles (0-0.1 ... 0.9-1):",
                    q.min_dihedral_deg, q.max_dihedral_deg, q.min_radius_ratio,
                    q.mean_radius_ratio);
        for (long long c : q.radius_ratio_deciles)
            std::printf(" %lld", c);
        std::printf("\n");
        for (const auto& p : problems)
            std::printf("  problem: %s\n", p.c_str());
        std::printf("%s\n", problems.empty() ? "valid" : "INVALID");
    }
    return problems.empty() ? kOk : kFailed;
}

int run_check(const CheckArgs& a) {
    require_input_file(a.in);
    if (!a.reference.empty()) require_input_file(a.reference);
    if (!a.reference.empty() && is_volume_path(a.in) != is_volume_path(a.reference))
        throw InputError(a.reference, std::string("the reference must be a ") +
                                          (is_volume_path(a.in) ? "tet mesh" : "surface") +
                                          " like the mesh checked");
    if (is_volume_path(a.in) && a.weld)
        throw InputError(a.in, "--weld applies to surfaces (a tet mesh shares its vertices)");
    if (is_volume_path(a.in)) return run_check_volume(a);
    SurfaceMesh m = load_surface(a.in, "", a.weld);
    if (a.delaunay && m.kind != MeshKind::Planar)
        throw InputError(a.in, "--delaunay applies to planar and tetrahedral meshes; this is a " +
                                   std::string(to_string(m.kind)) + " mesh");
    CheckReport r = check_surface(m);
    std::vector<std::string> problems = r.problems;
    if (!a.reference.empty()) {
        SurfaceMesh ref = load_surface(a.reference, "", a.weld);
        for (auto& p : compare_with_reference(ref, m))
            problems.push_back(std::move(p));
        if (m.kind == MeshKind::Planar) {
            CheckReport rr = check_surface(ref);
            if (std::fabs(rr.area - r.area) > 1e-9 * std::fabs(rr.area))
                problems.push_back("area " + std::to_string(r.area) +
                                   " differs from the reference's " + std::to_string(rr.area));
        }
        int c0, b0, g0, c1, b1, g1;
        topology_summary(ref, c0, b0, g0);
        topology_summary(m, c1, b1, g1);
        if (c0 != c1 || b0 != b1 || g0 != g1)
            problems.push_back("topology (components, boundary loops, genus) differs");
    }
    if (a.delaunay)
        if (long long bad = count_non_delaunay_edges(m))
            problems.push_back(std::to_string(bad) + " edges are not locally Delaunay");
    if (!a.quiet) {
        std::printf("%s: %s, %zu vertices, %zu faces, %d components, %d boundary loops, genus %d\n",
                    a.in.c_str(), to_string(m.kind), m.mesh.n_vertices(), m.mesh.n_faces(),
                    r.components, r.boundary_loops, r.genus);
        for (const auto& p : problems)
            std::printf("  problem: %s\n", p.c_str());
        std::printf("%s\n", problems.empty() ? "valid" : "INVALID");
    }
    return problems.empty() ? kOk : kFailed;
}

} // namespace

std::function<int()> add_check(CLI::App& app) {
    auto a = std::make_shared<CheckArgs>();
    CLI::App* c = app.add_subcommand("check", "Verify that a mesh is a valid tessellation");
    c->add_option("IN", a->in, "Mesh to check")->required();
    c->add_option("--reference", a->reference,
                  "Original mesh: same boundary, non-manifold edges, components, area and "
                  "topology; no face lost whose vertices all survive");
    c->add_flag("--delaunay", a->delaunay,
                "Also require every edge to be locally Delaunay (planar)");
    c->add_flag("--weld", a->weld, "Merge coincident vertices of both meshes (as decimate --weld)");
    c->add_flag("--quiet", a->quiet, "Exit code only");
    return [a] { return run_check(*a); };
}

} // namespace decimo::cli
