#include "mesh/mesh_check.hpp"

#include "geometry/predicates.hpp"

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

void topology_summary(const SurfaceMesh& m, int& components, int& boundary_loops, int& genus) {
    const TriMesh& mesh = m.mesh;
    long long V = 0, E = 0, F = 0;
    std::vector<int> comp(mesh.n_vertices(), -1);
    components = 0;
    for (auto v : mesh.vertices()) {
        if (mesh.status(v).deleted() || mesh.is_isolated(v)) continue;
        ++V;
        if (comp[v.idx()] >= 0) continue;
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
    for (auto e : mesh.edges())
        if (!mesh.status(e).deleted()) ++E;
    for (auto f : mesh.faces())
        if (!mesh.status(f).deleted()) ++F;
    std::vector<char> seen(mesh.n_halfedges(), 0);
    boundary_loops = 0;
    for (auto h : mesh.halfedges()) {
        if (mesh.status(h).deleted() || !mesh.is_boundary(h) || seen[h.idx()]) continue;
        ++boundary_loops;
        auto g = h;
        do {
            seen[g.idx()] = 1;
            g = mesh.next_halfedge_handle(g);
        } while (g != h && !seen[g.idx()]);
    }
    // chi = V - E + F = 2C - 2g - b (summed over components)
    long long chi = V - E + F;
    genus = static_cast<int>((2 * components - boundary_loops - chi) / 2);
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
        if (!mesh.is_manifold(v)) r.fail("vertex " + std::to_string(v.idx()) + " is not manifold");
    }
    for (auto e : mesh.edges())
        if (!mesh.status(e).deleted() && mesh.is_boundary(e)) ++r.boundary_edges;
    topology_summary(m, r.components, r.boundary_loops, r.genus);
    return r;
}

} // namespace decimo
