#include "mesh/mesh_check.hpp"

#include "geometry/predicates.hpp"
#include "io/surface_io.hpp"

#include <algorithm>
#include <set>

namespace decimo {

long long count_non_delaunay_edges(const SurfaceMesh& m) {
    const TriMesh& mesh = m.mesh;
    long long bad = 0;
    auto p2 = [&](TriMesh::VertexHandle v) {
        const Vec3& p = mesh.point(v);
        return Vec2{p[0], m.planar_orientation * p[1]};
    };
    for (auto e : mesh.edges()) {
        if (mesh.status(e).deleted() || mesh.is_boundary(e)) continue;
        auto h = mesh.halfedge_handle(e, 0);
        auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
        auto c = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
        auto d = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h)));
        if (incircle_sos(p2(a), p2(b), p2(c), p2(d), a.idx(), b.idx(), c.idx(), d.idx()) > 0) ++bad;
    }
    return bad;
}

std::vector<std::array<double, 6>> boundary_edge_set(const SurfaceMesh& m) {
    const TriMesh& mesh = m.mesh;
    std::vector<std::array<double, 6>> out;
    for (auto e : mesh.edges()) {
        if (mesh.status(e).deleted() || !mesh.is_boundary(e)) continue;
        auto h = mesh.halfedge_handle(e, 0);
        Vec3 a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
        std::array<double, 6> k{a[0], a[1], a[2], b[0], b[1], b[2]};
        if (std::lexicographical_compare(k.begin() + 3, k.end(), k.begin(), k.begin() + 3))
            k = {b[0], b[1], b[2], a[0], a[1], a[2]};
        out.push_back(k);
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

using Position = std::array<double, 3>;

Position position(const std::vector<Vec3d>& pts, int i) {
    return {pts[i].x, pts[i].y, pts[i].z};
}

// Every face of the mesh (side faces too) as its sorted vertex positions.
std::vector<std::array<Position, 3>> faces_by_position(const SurfaceMesh& m) {
    std::vector<Vec3d> pts;
    std::vector<int> flat;
    compact_surface(m, pts, flat);
    std::vector<std::array<Position, 3>> out(flat.size() / 3);
    for (size_t f = 0; f < out.size(); ++f) {
        for (int k = 0; k < 3; ++k)
            out[f][k] = position(pts, flat[3 * f + k]);
        std::sort(out[f].begin(), out[f].end());
    }
    return out;
}

// Edges used by exactly one face, as sorted position pairs.
std::vector<std::array<Position, 2>>
boundary_by_position(const std::vector<std::array<Position, 3>>& faces) {
    std::vector<std::array<Position, 2>> edges;
    for (const auto& f : faces)
        for (int k = 0; k < 3; ++k) {
            std::array<Position, 2> e = {f[k], f[(k + 1) % 3]};
            if (e[1] < e[0]) std::swap(e[0], e[1]);
            edges.push_back(e);
        }
    std::sort(edges.begin(), edges.end());
    std::vector<std::array<Position, 2>> once;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i + 1;
        while (j < edges.size() && edges[j] == edges[i])
            ++j;
        if (j - i == 1) once.push_back(edges[i]);
        i = j;
    }
    return once;
}

} // namespace

std::vector<std::string> compare_with_reference(const SurfaceMesh& reference,
                                                const SurfaceMesh& result) {
    std::vector<std::string> problems;
    const auto ref_faces = faces_by_position(reference), out_faces = faces_by_position(result);
    const auto b0 = boundary_by_position(ref_faces), b1 = boundary_by_position(out_faces);
    if (b0 != b1)
        problems.push_back("boundary differs from the reference (" + std::to_string(b1.size()) +
                           " boundary edges, the reference has " + std::to_string(b0.size()) + ")");
    const SoupTopology &t0 = reference.topology, &t1 = result.topology;
    if (t0.non_manifold_edges != t1.non_manifold_edges)
        problems.push_back(std::to_string(t1.non_manifold_edges) +
                           " non-manifold edges, the reference has " +
                           std::to_string(t0.non_manifold_edges));
    if (t0.components != t1.components)
        problems.push_back(std::to_string(t1.components) + " components, the reference has " +
                           std::to_string(t0.components));
    std::vector<Position> kept;
    for (const auto& f : out_faces)
        kept.insert(kept.end(), f.begin(), f.end());
    std::sort(kept.begin(), kept.end());
    std::vector<std::array<Position, 3>> sorted_out = out_faces;
    std::sort(sorted_out.begin(), sorted_out.end());
    long long lost = 0;
    for (const auto& f : ref_faces) {
        bool untouched = true; // no vertex of it was removed, so nothing may have replaced it
        for (const auto& p : f)
            untouched = untouched && std::binary_search(kept.begin(), kept.end(), p);
        if (untouched && !std::binary_search(sorted_out.begin(), sorted_out.end(), f)) ++lost;
    }
    if (lost)
        problems.push_back(std::to_string(lost) +
                           " input faces whose vertices all survive are missing");
    return problems;
}

// Counted with every pinched vertex split into its fans, as if the sheets that touch there
// were apart: OpenMesh links the boundary halfedges at such a vertex in the order the faces
// came, so following its next pointers there gave counts that changed with face order
// (CGAL's pig.stl: 416 boundary loops as loaded, 414 after a removal that changed no fan).
void topology_summary(const SurfaceMesh& m, int& components, int& boundary_loops, int& genus) {
    const TriMesh& mesh = m.mesh;
    long long V = 0, E = 0, F = 0;
    // The next boundary halfedge after h (a -> b) in h's fan at b: round b from b -> a
    // through the faces until the boundary.
    auto next_in_fan = [&](TriMesh::HalfedgeHandle h) {
        auto g = mesh.opposite_halfedge_handle(h);
        // A fan that starts at a boundary edge ends at one; the bound guards a corrupt mesh.
        for (size_t k = 0; k < mesh.n_halfedges(); ++k) {
            g = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(g));
            if (mesh.is_boundary(g)) return g;
        }
        return h;
    };
    for (auto v : mesh.vertices()) {
        if (mesh.status(v).deleted() || mesh.is_isolated(v)) continue;
        int fans = 0; // one per outgoing boundary halfedge; an interior vertex has one
        for (auto h : mesh.voh_range(v))
            fans += mesh.is_boundary(h);
        V += std::max(fans, 1);
    }
    for (auto e : mesh.edges())
        if (!mesh.status(e).deleted()) ++E;
    // Components as the user sees them, through shared vertices; the genus counts sheets
    // that meet at a vertex alone apart (through faces that share an edge), as their split
    // vertices are.
    std::vector<int> comp(mesh.n_vertices(), -1);
    components = 0;
    for (auto v : mesh.vertices()) {
        if (mesh.status(v).deleted() || mesh.is_isolated(v) || comp[v.idx()] >= 0) continue;
        std::vector<TriMesh::VertexHandle> stack{v};
        comp[v.idx()] = components;
        while (!stack.empty()) {
            auto w = stack.back();
            stack.pop_back();
            for (auto u : mesh.vv_range(w))
                if (comp[u.idx()] < 0) comp[u.idx()] = components, stack.push_back(u);
        }
        ++components;
    }
    std::vector<int> sheet(mesh.n_faces(), -1);
    long long sheets = 0;
    for (auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        ++F;
        if (sheet[f.idx()] >= 0) continue;
        std::vector<TriMesh::FaceHandle> stack{f};
        sheet[f.idx()] = 1;
        while (!stack.empty()) {
            auto g = stack.back();
            stack.pop_back();
            for (auto u : mesh.ff_range(g))
                if (sheet[u.idx()] < 0) sheet[u.idx()] = 1, stack.push_back(u);
        }
        ++sheets;
    }
    std::vector<char> seen(mesh.n_halfedges(), 0);
    boundary_loops = 0;
    for (auto h : mesh.halfedges()) {
        if (mesh.status(h).deleted() || !mesh.is_boundary(h) || seen[h.idx()]) continue;
        ++boundary_loops;
        TriMesh::HalfedgeHandle g = h;
        do {
            seen[g.idx()] = 1;
            g = next_in_fan(g);
        } while (g != h && !seen[g.idx()]);
    }
    // chi = V - E + F = 2C - 2g - b (summed over the sheets)
    long long chi = V - E + F;
    genus = static_cast<int>((2 * sheets - boundary_loops - chi) / 2);
}

CheckReport check_surface(const SurfaceMesh& m) {
    CheckReport r;
    const TriMesh& mesh = m.mesh;
    std::set<std::array<int, 3>> seen;
    for (auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        std::array<int, 3> t;
        int k = 0;
        for (auto v : mesh.fv_range(f))
            t[k++] = v.idx();
        std::array<int, 3> s = t;
        std::sort(s.begin(), s.end());
        if (!seen.insert(s).second)
            r.fail("duplicate face " + std::to_string(s[0]) + " " + std::to_string(s[1]) + " " +
                   std::to_string(s[2]));
        if (m.kind == MeshKind::Planar) {
            auto p = [&](int i) {
                const Vec3& q = mesh.point(TriMesh::VertexHandle(i));
                return Vec2{q[0], m.planar_orientation * q[1]};
            };
            int o = orient2d(p(t[0]), p(t[1]), p(t[2]));
            Vec2 a = p(t[0]), b = p(t[1]), c = p(t[2]);
            r.area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
            bool frozen = !m.frozen.empty() && m.frozen[t[0]] && m.frozen[t[1]] && m.frozen[t[2]];
            if (o < 0 || (o == 0 && !frozen))
                r.fail("face " + std::to_string(f.idx()) + " is inverted or degenerate");
        }
    }
    for (auto v : mesh.vertices()) {
        if (mesh.status(v).deleted() || mesh.is_isolated(v)) continue;
        const bool as_loaded = !m.input_defect.empty() && m.input_defect[v.idx()];
        if (!mesh.is_manifold(v) && !as_loaded)
            r.fail("vertex " + std::to_string(v.idx()) + " is not manifold");
    }
    for (auto e : mesh.edges())
        if (!mesh.status(e).deleted() && mesh.is_boundary(e)) ++r.boundary_edges;
    topology_summary(m, r.components, r.boundary_loops, r.genus);
    return r;
}

} // namespace decimo
