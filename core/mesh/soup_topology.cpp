#include "mesh/soup_topology.hpp"

#include <algorithm>
#include <numeric>

namespace decimo {

namespace {

// One face's side of an edge: the edge as a sorted vertex pair, the face, and whether the
// face runs the edge from the smaller id to the larger.
struct EdgeUse {
    uint64_t key;
    int face;
    bool forward;
};

uint64_t edge_key(int a, int b) {
    const uint32_t lo = static_cast<uint32_t>(std::min(a, b)),
                   hi = static_cast<uint32_t>(std::max(a, b));
    return (uint64_t(lo) << 32) | hi;
}

// Every edge use, sorted so that the uses of one edge are adjacent (a sort is faster and
// smaller than a hash map of vectors on millions of faces).
std::vector<EdgeUse> sorted_edge_uses(const std::vector<Triangle>& faces) {
    std::vector<EdgeUse> uses;
    uses.reserve(faces.size() * 3);
    for (size_t f = 0; f < faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = faces[f][k], b = faces[f][(k + 1) % 3];
            uses.push_back({edge_key(a, b), static_cast<int>(f), a < b});
        }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& l, const EdgeUse& r) {
        return l.key != r.key ? l.key < r.key : l.face < r.face;
    });
    return uses;
}

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x) {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int a, int b) { parent[find(a)] = find(b); }
};

// Calls f(begin, end) for each run of uses of one edge.
template <class F> void for_each_edge(const std::vector<EdgeUse>& uses, F&& f) {
    for (size_t i = 0; i < uses.size();) {
        size_t j = i + 1;
        while (j < uses.size() && uses[j].key == uses[i].key)
            ++j;
        f(i, j);
        i = j;
    }
}

int corner_of(const Triangle& t, int v) {
    return t[0] == v ? 0 : t[1] == v ? 1 : 2;
}

SoupTopology measure(size_t vertex_count, const std::vector<Triangle>& faces,
                     const std::vector<EdgeUse>& uses) {
    SoupTopology out;
    out.vertex_defect.assign(vertex_count, 0);
    // Corners (face, vertex) joined across the edges at that vertex: a vertex whose corners
    // fall into two or more sets has two or more fans.
    UnionFind corners(faces.size() * 3), comps(faces.size());
    for_each_edge(uses, [&](size_t i, size_t j) {
        if (j - i == 1) ++out.boundary_edges;
        if (j - i > 2) {
            ++out.non_manifold_edges;
            const uint64_t k = uses[i].key;
            out.vertex_defect[k >> 32] = out.vertex_defect[k & 0xffffffffu] = 1;
        }
        for (size_t u = i + 1; u < j; ++u) {
            const int f = uses[i].face, g = uses[u].face;
            comps.unite(f, g);
            for (int v : {int(uses[i].key >> 32), int(uses[i].key & 0xffffffffu)})
                corners.unite(3 * f + corner_of(faces[f], v), 3 * g + corner_of(faces[g], v));
        }
    });
    std::vector<int> first_fan(vertex_count, -1);
    std::vector<char> pinched(vertex_count, 0);
    for (size_t f = 0; f < faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int v = faces[f][k], root = corners.find(3 * static_cast<int>(f) + k);
            if (first_fan[v] < 0)
                first_fan[v] = root;
            else if (first_fan[v] != root)
                pinched[v] = 1;
        }
    for (size_t v = 0; v < vertex_count; ++v) {
        out.pinch_vertices += pinched[v];
        out.vertex_defect[v] |= pinched[v];
        out.non_manifold_vertices += out.vertex_defect[v];
    }
    for (size_t f = 0; f < faces.size(); ++f)
        out.components += comps.find(static_cast<int>(f)) == static_cast<int>(f);
    std::vector<Triangle> sorted = faces;
    for (auto& t : sorted)
        std::sort(t.begin(), t.end());
    std::sort(sorted.begin(), sorted.end());
    for (size_t f = 1; f < sorted.size(); ++f)
        out.duplicate_faces += sorted[f] == sorted[f - 1];
    return out;
}

Reorientation orient(const std::vector<EdgeUse>& uses, std::vector<Triangle>& faces) {
    Reorientation out;
    // Neighbours across edges with exactly two faces; `same` when both run the edge the
    // same way, i.e. when one of them must turn for the two to agree.
    struct Link {
        int face;
        bool same;
    };
    // At most one per edge of a face, so three slots a face in one array: a vector per
    // face cost an allocation for each of millions of faces.
    std::vector<Link> links(3 * faces.size());
    std::vector<uint8_t> link_count(faces.size(), 0);
    for_each_edge(uses, [&](size_t i, size_t j) {
        if (j - i != 2) return;
        const EdgeUse &a = uses[i], &b = uses[i + 1];
        if (a.face == b.face) return;
        links[3 * a.face + link_count[a.face]++] = {b.face, a.forward == b.forward};
        links[3 * b.face + link_count[b.face]++] = {a.face, a.forward == b.forward};
    });
    std::vector<signed char> flip(faces.size(), -1);
    std::vector<int> component, stack;
    for (size_t seed = 0; seed < faces.size(); ++seed) {
        if (flip[seed] >= 0) continue;
        component.clear();
        stack.assign(1, static_cast<int>(seed));
        flip[seed] = 0;
        bool orientable = true;
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            component.push_back(f);
            for (int k = 0; k < link_count[f]; ++k) {
                const Link& l = links[3 * f + k];
                const signed char want = static_cast<signed char>(flip[f] ^ l.same);
                if (flip[l.face] < 0) {
                    flip[l.face] = want;
                    stack.push_back(l.face);
                } else if (flip[l.face] != want) {
                    orientable = false;
                }
            }
        }
        if (!orientable) {
            ++out.unorientable_components;
            continue;
        }
        long long turned = 0;
        for (int f : component)
            turned += flip[f];
        const bool invert = 2 * turned > static_cast<long long>(component.size());
        for (int f : component)
            if (flip[f] != invert) {
                std::swap(faces[f][1], faces[f][2]);
                ++out.flipped;
            }
    }
    return out;
}

} // namespace

SoupTopology orient_and_measure(size_t vertex_count, std::vector<Triangle>& faces,
                                Reorientation& turned) {
    // One sort of the edge uses serves both: turning a face changes no edge's key, and
    // the orientation reads the directions from before any face turned.
    const std::vector<EdgeUse> uses = sorted_edge_uses(faces);
    turned = orient(uses, faces);
    return measure(vertex_count, faces, uses);
}

} // namespace decimo
