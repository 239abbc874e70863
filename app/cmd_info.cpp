#include "cli_common.hpp"
#include "commands.hpp"
#include "mesh_check.hpp"
#include "surface_io.hpp"

namespace decimo::cli {

namespace {

int run_info(const std::string& in) {
    SurfaceMesh m = load_surface(in);
    const TriMesh& t = m.mesh;
    long long boundary = 0, frozen = 0;
    int max_incident = 0;
    for (auto v : t.vertices()) {
        if (t.is_boundary(v)) ++boundary;
        if (m.frozen[v.idx()]) ++frozen;
        int k = 0;
        for (auto f : t.vf_range(v))
            (void)f, ++k;
        max_incident = std::max(max_incident, k);
    }
    int comps, loops, genus;
    topology_summary(m, comps, loops, genus);
    std::printf(
        "file: %s\nkind: %s\nvertices: %zu\nboundary_vertices: %lld\ninterior_vertices: %lld\n"
        "faces: %zu\nfrozen_vertices: %lld\nmax_incident: %d\ncomponents: %d\nboundary_loops: "
        "%d\ngenus: %d\n",
        in.c_str(), to_string(m.kind), t.n_vertices(), boundary,
        static_cast<long long>(t.n_vertices()) - boundary, t.n_faces(), frozen, max_incident, comps,
        loops, genus);
    if (!m.scalar_name.empty()) std::printf("scalar: %s\n", m.scalar_name.c_str());
    for (const auto& n : m.notes)
        std::printf("note: %s\n", n.c_str());
    return kOk;
}

} // namespace

std::function<int()> add_info(CLI::App& app) {
    auto in = std::make_shared<std::string>();
    CLI::App* c = app.add_subcommand("info", "Print what a mesh holds");
    c->add_option("IN", *in, "Mesh")->required();
    return [in] { return run_info(*in); };
}

} // namespace decimo::cli
