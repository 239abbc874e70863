#include "cli_common.hpp"
#include "commands.hpp"
#include "io/input_error.hpp"
#include "io/path_checks.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "mesh/mesh_check.hpp"
#include "mesh/raw_mesh.hpp"
#include <algorithm>

namespace decimo::cli {

namespace {

int run_info_volume(const std::string& in, const std::string& boundary_out) {
    TetMesh m = load_volume(in);
    long long boundary = 0, frozen = 0;
    std::vector<int> incident(m.points.size(), 0);
    for (const auto& t : m.tets)
        for (int v : t)
            ++incident[v];
    for (size_t v = 0; v < m.points.size(); ++v)
        boundary += m.boundary[v], frozen += m.frozen[v];
    std::vector<std::array<int, 3>> tri;
    boundary_triangles(m, tri);
    std::printf(
        "file: %s\nkind: volume\nvertices: %zu\nboundary_vertices: %lld\ninterior_vertices: %lld\n"
        "tets: %zu\nboundary_faces: %zu\nfrozen_vertices: %lld\nmax_incident: %d\n",
        in.c_str(), m.points.size(), boundary, static_cast<long long>(m.points.size()) - boundary,
        m.tets.size(), tri.size(), frozen, *std::max_element(incident.begin(), incident.end()));
    for (const auto& n : m.notes)
        std::printf("note: %s\n", n.c_str());
    if (!boundary_out.empty()) {
        // The boundary surface, outward oriented, as a surface mesh (Volume Boundary Extraction).
        RawMesh raw;
        raw.points = m.points;
        for (const auto& t : tri) {
            raw.indices.insert(raw.indices.end(), t.begin(), t.end());
            raw.face_offsets.push_back(static_cast<int>(raw.indices.size()));
        }
        SurfaceMesh s = build_surface(raw, boundary_out);
        save_surface(s, boundary_out);
    }
    return kOk;
}

int run_info(const std::string& in, const std::string& boundary_out, bool weld) {
    require_input_file(in);
    if (!boundary_out.empty()) require_output_path(boundary_out);
    if (!is_volume_path(in) && !boundary_out.empty())
        throw InputError(in, "--boundary writes a tet mesh's boundary surface; this is a surface");
    if (is_volume_path(in) && weld)
        throw InputError(in, "--weld applies to surfaces (a tet mesh shares its vertices)");
    if (is_volume_path(in)) return run_info_volume(in, boundary_out);
    SurfaceMesh m = load_surface(in, "", weld);
    const TriMesh& t = m.mesh;
    long long boundary = 0, frozen = 0;
    int max_incident = 0;
    for (auto v : t.vertices()) {
        if (t.is_boundary(v)) ++boundary;
        if (m.frozen[v.idx()]) ++frozen;
        max_incident = std::max(max_incident, incident_faces(t, v));
    }
    int comps, loops, genus;
    topology_summary(m, comps, loops, genus);
    std::printf(
        "file: %s\nkind: %s\nvertices: %zu\nboundary_vertices: %lld\ninterior_vertices: %lld\n"
        "faces: %zu\nfrozen_vertices: %lld\nmax_incident: %d\ncomponents: %d\nboundary_loops: "
        "%d\ngenus: %d\n",
        in.c_str(), to_string(m.kind), t.n_vertices(), boundary,
        static_cast<long long>(t.n_vertices()) - boundary, t.n_faces() + m.side_faces.size(),
        frozen, max_incident, comps, loops, genus);
    const SoupTopology& st = m.topology;
    std::printf("non_manifold_edges: %lld\nnon_manifold_vertices: %lld\npinch_vertices: %lld\n"
                "duplicate_faces: %lld\nreoriented_faces: %lld\nunorientable_components: "
                "%lld\nside_faces: %zu\n",
                st.non_manifold_edges, st.non_manifold_vertices, st.pinch_vertices,
                st.duplicate_faces, m.reoriented.flipped, m.reoriented.unorientable_components,
                m.side_faces.size());
    if (!m.scalar_name.empty()) std::printf("scalar: %s\n", m.scalar_name.c_str());
    for (const auto& n : m.notes)
        std::printf("note: %s\n", n.c_str());
    return kOk;
}

} // namespace

std::function<int()> add_info(CLI::App& app) {
    auto in = std::make_shared<std::string>();
    auto boundary = std::make_shared<std::string>();
    CLI::App* c = app.add_subcommand("info", "Print what a mesh holds");
    c->add_option("IN", *in, "Mesh")->required();
    c->add_option("--boundary", *boundary,
                  "Volumes: write the outward-oriented boundary surface (off, obj, ply, stl)");
    auto weld = std::make_shared<bool>(false);
    c->add_flag("--weld", *weld, "Merge coincident vertices first (as decimate --weld)");
    return [in, boundary, weld] { return run_info(*in, *boundary, *weld); };
}

} // namespace decimo::cli
