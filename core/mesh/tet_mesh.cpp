#include "mesh/tet_mesh.hpp"

#include "mesh/triangle_hash.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace decimo {

namespace {

struct FaceKey {
    int a, b, c;
    bool operator==(const FaceKey&) const = default;
};
struct FaceHash {
    size_t operator()(const FaceKey& k) const {
        return (size_t(k.a) * 73856093u) ^ (size_t(k.b) * 19349663u) ^ (size_t(k.c) * 83492791u);
    }
};
FaceKey key(int a, int b, int c) {
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    return {a, b, c};
}

} // namespace

double tet_volume(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    double bx = b.x - a.x, by = b.y - a.y, bz = b.z - a.z;
    double cx = c.x - a.x, cy = c.y - a.y, cz = c.z - a.z;
    double dx = d.x - a.x, dy = d.y - a.y, dz = d.z - a.z;
    return (bx * (cy * dz - cz * dy) - by * (cx * dz - cz * dx) + bz * (cx * dy - cy * dx)) / 6.0;
}

size_t TetMesh::vertex_count() const {
    size_t n = 0;
    for (int t : vertex_tet)
        n += t >= 0;
    return n;
}

int TetMesh::add_tet(const std::array<int, 4>& v) {
    int t;
    if (!free_slots.empty()) {
        t = free_slots.back();
        free_slots.pop_back();
        tets[t] = v;
        nb[t] = {-1, -1, -1, -1};
        alive[t] = 1;
    } else {
        t = static_cast<int>(tets.size());
        tets.push_back(v);
        nb.push_back({-1, -1, -1, -1});
        alive.push_back(1);
        if (!tet_region.empty()) tet_region.push_back(0);
    }
    return t;
}

void TetMesh::add_tet_at(int slot, const std::array<int, 4>& v) {
    // Recently freed slots sit at the back of the free list.
    for (size_t i = free_slots.size(); i-- > 0;)
        if (free_slots[i] == slot) {
            free_slots.erase(free_slots.begin() + static_cast<long>(i));
            break;
        }
    tets[slot] = v;
    nb[slot] = {-1, -1, -1, -1};
    alive[slot] = 1;
}

void TetMesh::remove_tet(int t) {
    alive[t] = 0;
    free_slots.push_back(t);
}

std::string finish_tet_mesh(TetMesh& m) {
    const size_t n = m.points.size();
    m.nb.assign(m.tets.size(), {-1, -1, -1, -1});
    m.alive.assign(m.tets.size(), 1);
    m.free_slots.clear();
    m.vertex_tet.assign(n, -1);
    m.boundary.assign(n, 0);
    m.frozen.assign(n, 0);
    m.interface.assign(n, 0);
    if (!m.tet_region.empty()) {
        // Interface vertices: their tets span two regions.
        std::vector<int> first(n, 0);
        std::vector<char> seen(n, 0);
        long long interface = 0;
        for (size_t t = 0; t < m.tets.size(); ++t)
            for (int v : m.tets[t]) {
                if (!seen[v])
                    seen[v] = 1, first[v] = m.tet_region[t];
                else if (first[v] != m.tet_region[t] && !m.interface[v])
                    m.frozen[v] = m.interface[v] = 1, ++interface;
            }
        if (interface)
            m.notes.push_back(std::to_string(interface) +
                              " vertices on region interfaces are kept like boundary vertices");
    }
    m.held.assign(n, 0);
    for (const auto& e : m.kept_elements)
        for (int k = 0; k < e.size; ++k)
            m.frozen[e.v[k]] = m.held[e.v[k]] = 1;
    for (const auto& c : m.other_cells)
        for (int v : c.v)
            m.frozen[v] = m.held[v] = 1;
    size_t inverted = 0, flat = 0;
    for (auto& t : m.tets) {
        int o = orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
        if (o < 0) {
            std::swap(t[0], t[1]);
            ++inverted;
        } else if (o == 0) {
            ++flat;
            for (int v : t)
                m.frozen[v] = 1;
        }
    }
    if (inverted)
        m.notes.push_back("reoriented " + std::to_string(inverted) + " inverted tetrahedra");
    if (flat)
        m.notes.push_back("kept " + std::to_string(flat) +
                          " zero-volume tetrahedra; their vertices are kept");
    std::unordered_map<FaceKey, std::pair<int, int>, FaceHash> open;
    open.reserve(m.tets.size() * 2);
    for (int t = 0; t < static_cast<int>(m.tets.size()); ++t) {
        const auto& v = m.tets[t];
        for (int i = 0; i < 4; ++i) {
            m.vertex_tet[v[i]] = t;
            FaceKey k = key(v[kTetFace[i][0]], v[kTetFace[i][1]], v[kTetFace[i][2]]);
            auto it = open.find(k);
            if (it == open.end()) {
                open.emplace(k, std::make_pair(t, i));
            } else {
                auto [u, j] = it->second;
                if (u < 0) return "face shared by more than two tetrahedra (not a manifold volume)";
                // Positive tets on both sides see their common face in opposite orders; the
                // same order means they overlap (a flat tet has no side).
                const auto& w = m.tets[u];
                const int a = v[kTetFace[i][0]], b = v[kTetFace[i][1]], c = v[kTetFace[i][2]];
                const int d = w[kTetFace[j][0]], e = w[kTetFace[j][1]], f = w[kTetFace[j][2]];
                const bool opposite = (a == d && b == f && c == e) ||
                                      (a == e && b == d && c == f) || (a == f && b == e && c == d);
                const bool flat = m.frozen[a] && m.frozen[b] && m.frozen[c];
                if (!opposite && !flat)
                    return "tetrahedra " + std::to_string(u) + " and " + std::to_string(t) +
                           " overlap: they lie on the same side of their common face";
                m.nb[t][i] = u;
                m.nb[u][j] = t;
                it->second = {-1, -1};
            }
        }
    }
    for (const auto& [k, tf] : open) {
        if (tf.first < 0) continue;
        m.boundary[k.a] = m.boundary[k.b] = m.boundary[k.c] = 1;
    }
    return "";
}

bool others_in_order(const std::array<int, 4>& t, int a, int b, int& x, int& y) {
    int ia = -1, ib = -1, other[2], n = 0;
    for (int i = 0; i < 4; ++i)
        if (t[i] == a)
            ia = i;
        else if (t[i] == b)
            ib = i;
        else if (n < 2)
            other[n++] = i;
    if (ia < 0 || ib < 0 || n != 2) return false;
    // Parity of the permutation (ia, ib, other[0], other[1]) of (0, 1, 2, 3).
    const int perm[4] = {ia, ib, other[0], other[1]};
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            inversions += perm[i] > perm[j];
    x = t[other[0]], y = t[other[1]];
    if (inversions % 2) std::swap(x, y);
    return true;
}

bool gather_tet_star(const TetMesh& m, int v, TetStar& s, std::vector<uint32_t>& marks,
                     uint32_t& stamp) {
    s.v = v;
    s.tets.clear();
    s.link.clear();
    s.link_faces.clear();
    s.link_outside.clear();
    int t0 = m.vertex_tet[v];
    if (t0 < 0) return false;
    if (marks.size() < m.tets.size()) marks.resize(m.tets.size(), 0);
    ++stamp;
    // Walk tets around v through the faces that contain v.
    s.tets.push_back(t0);
    marks[t0] = stamp;
    for (size_t k = 0; k < s.tets.size(); ++k) {
        int t = s.tets[k];
        const auto& tv = m.tets[t];
        for (int i = 0; i < 4; ++i) {
            if (tv[i] == v) continue; // the face opposite v is a link face, not a way round v
            int n = m.nb[t][i];
            if (n < 0) return false; // v touches the boundary
            if (marks[n] != stamp) {
                marks[n] = stamp;
                s.tets.push_back(n);
            }
        }
    }
    // Global vertex -> link index, through a scratch array that is reset after use, so that
    // a star of thousands of tets costs its size and not its size squared.
    thread_local std::vector<int> slot;
    if (slot.size() < m.points.size()) slot.resize(m.points.size(), -1);
    auto local = [&](int g) {
        if (slot[g] < 0) {
            slot[g] = static_cast<int>(s.link.size());
            s.link.push_back(g);
        }
        return slot[g];
    };
    for (int t : s.tets) {
        const auto& tv = m.tets[t];
        int iv = static_cast<int>(std::find(tv.begin(), tv.end(), v) - tv.begin());
        // Link face: the tet's face opposite v, which faces away from v.
        std::array<int, 3> f;
        for (int k = 0; k < 3; ++k)
            f[k] = local(tv[kTetFace[iv][k]]);
        s.link_faces.push_back(f);
        int out = m.nb[t][iv];
        int j = -1;
        if (out >= 0)
            for (int q = 0; q < 4; ++q)
                if (m.nb[out][q] == t) j = q;
        s.link_outside.push_back({out, j});
    }
    for (int g : s.link)
        slot[g] = -1;
    return true;
}

namespace {

// Links the inserted tets (now in slots `fresh`) to the tets outside the hole across its
// boundary faces and to each other across inner faces, and points their vertices at them.
// Each face of the hole appears exactly twice (an outside face and a new tet's, or two new
// tets'), so a small hash table of faces pairs them in one pass: a star has dozens of
// faces, and comparing every face with every other was an eighth of a tet removal.
void link_inserted(TetMesh& m, const std::vector<std::array<int, 4>>& insert,
                   const std::vector<OutsideFace>& outside, const std::vector<int>& fresh) {
    struct Slot {
        std::array<int, 3> face; // sorted; face[0] = -1 when empty
        int tet, index;          // an outside tet (or -1: the domain's boundary) or a new one
    };
    // Per thread: parts of a round link their stars at once.
    thread_local std::vector<Slot> table;
    const size_t faces = outside.size() + 4 * insert.size();
    size_t size = 16;
    while (size < 2 * faces)
        size *= 2;
    table.assign(size, {{-1, -1, -1}, 0, 0});
    auto slot_of = [&](const std::array<int, 3>& k) -> Slot& {
        for (size_t i = (triangle_hash(k) >> 32) & (size - 1);; i = (i + 1) & (size - 1))
            if (table[i].face[0] < 0 || table[i].face == k) return table[i];
    };
    for (const OutsideFace& o : outside)
        slot_of(o.face) = {o.face, o.tet, o.index};
    for (size_t n = 0; n < insert.size(); ++n) {
        const auto& t = insert[n];
        for (int f = 0; f < 4; ++f) {
            std::array<int, 3> k = {t[kTetFace[f][0]], t[kTetFace[f][1]], t[kTetFace[f][2]]};
            std::sort(k.begin(), k.end());
            Slot& e = slot_of(k);
            if (e.face[0] < 0) {
                e = {k, fresh[n], f};
                continue;
            }
            m.nb[fresh[n]][f] = e.tet;
            if (e.tet >= 0) m.nb[e.tet][e.index] = fresh[n];
        }
        for (int v : t)
            m.vertex_tet[v] = fresh[n];
    }
}

} // namespace

std::vector<int> replace_tets(TetMesh& m, const std::vector<int>& remove,
                              const std::vector<std::array<int, 4>>& insert,
                              const std::vector<OutsideFace>& outside,
                              const std::vector<int>* slots) {
    // The star's region: one, since interface vertices are never removed.
    const int region = !m.tet_region.empty() && !remove.empty() ? m.tet_region[remove[0]] : 0;
    for (int t : remove)
        m.remove_tet(t);
    std::vector<int> fresh;
    fresh.reserve(insert.size());
    for (size_t i = 0; i < insert.size(); ++i) {
        if (slots) {
            m.add_tet_at((*slots)[i], insert[i]);
            fresh.push_back((*slots)[i]);
        } else {
            fresh.push_back(m.add_tet(insert[i]));
        }
        if (!m.tet_region.empty()) m.tet_region[fresh.back()] = region;
    }
    link_inserted(m, insert, outside, fresh);
    return fresh;
}

void replace_tets_in_place(TetMesh& m, const std::vector<int>& remove,
                           const std::vector<std::array<int, 4>>& insert,
                           const std::vector<OutsideFace>& outside, std::vector<int>& freed,
                           std::vector<int>& fresh) {
    fresh.assign(remove.begin(), remove.begin() + static_cast<long>(insert.size()));
    for (size_t i = insert.size(); i < remove.size(); ++i) {
        m.alive[remove[i]] = 0;
        freed.push_back(remove[i]);
    }
    // The slots keep their region: the star lies in one.
    for (size_t i = 0; i < insert.size(); ++i) {
        m.tets[fresh[i]] = insert[i];
        m.nb[fresh[i]] = {-1, -1, -1, -1};
    }
    link_inserted(m, insert, outside, fresh);
}

void boundary_triangles(const TetMesh& m, std::vector<std::array<int, 3>>& out) {
    out.clear();
    for (size_t t = 0; t < m.tets.size(); ++t) {
        if (!m.alive[t]) continue;
        for (int i = 0; i < 4; ++i) {
            if (m.nb[t][i] >= 0) continue;
            const auto& v = m.tets[t];
            // kTetFace orders the face so that v[i] is on its negative side: outward normal.
            out.push_back({v[kTetFace[i][0]], v[kTetFace[i][1]], v[kTetFace[i][2]]});
        }
    }
}

} // namespace decimo
