#include "decimate/volume_flips.hpp"

#include "mesh/tet_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

double tet_shape_quality(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    auto l2 = [](const Vec3d& p, const Vec3d& q) {
        return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z);
    };
    double s = l2(a, b) + l2(a, c) + l2(a, d) + l2(b, c) + l2(b, d) + l2(c, d);
    double rms = std::sqrt(s / 6);
    return tet_volume(a, b, c, d) / (rms * rms * rms) * 8.48528137423857; // 6 * sqrt(2)
}

namespace {

// Edge rings longer than this are not removed: 2(m - 2) new tets, m triangulations tried.
constexpr int kMaxRing = 12;
// How many different first removals are tried before the star is given up.
constexpr int kOpenings = 32;
constexpr size_t kOpeningsBudget = 4096; // star tets times openings
// Stars of more tets than this are not tried: each step of a sequence tests every
// neighbour against every tet, and a star of 1400 tets (left by earlier removals round a
// vertex that could not go) took seconds per attempt and was never removed.
constexpr size_t kMaxFlipStar = 1024;
// Stuck stars up to this many link vertices are searched exhaustively, within a budget of
// search nodes.
constexpr size_t kSearchedLink = 10;
constexpr int kSearchBudget = 20000;

bool holds(const std::array<int, 4>& t, int x) {
    return t[0] == x || t[1] == x || t[2] == x || t[3] == x;
}

// Collapses v onto u in `star` (tets holding u go, the others get u for v) into `out`
// after `kept`; the smallest quality of the collapsed tets, or -1 if one is not positive.
double collapse(const std::vector<Vec3d>& P, const std::vector<std::array<int, 4>>& star, int v,
                int u, const std::vector<std::array<int, 4>>& kept,
                std::vector<std::array<int, 4>>& out) {
    auto moved = [&](std::array<int, 4> t) {
        for (int& x : t)
            if (x == v) x = u;
        return t;
    };
    // Signs first: in a large star most collapses fail on some tet, and copying and
    // shaping the others would be wasted (this was most of the flips' time).
    for (const auto& t : star)
        if (!holds(t, u)) {
            const auto c = moved(t);
            if (orient3d(P[c[0]], P[c[1]], P[c[2]], P[c[3]]) <= 0) return -1;
        }
    out = kept;
    double worst = 1;
    for (const auto& t : star)
        if (!holds(t, u)) {
            const auto c = moved(t);
            worst = std::min(worst, tet_shape_quality(P[c[0]], P[c[1]], P[c[2]], P[c[3]]));
            out.push_back(c);
        }
    return worst;
}

// The ring of edge (v, a), in order round it, from the star's tets that hold a: each tet
// (v, a, x, y) in positive order contributes the step x -> y.
bool edge_ring(const std::vector<std::array<int, 4>>& star, int v, int a, FlipScratch& s) {
    s.ring_edges.clear();
    for (const auto& t : star) {
        int x, y;
        if (!others_in_order(t, v, a, x, y)) continue; // only the tets that hold a
        s.ring_edges.push_back({x, y});
    }
    const int m = static_cast<int>(s.ring_edges.size());
    if (m < 3 || m > kMaxRing) return false;
    s.ring.assign(1, s.ring_edges[0].first);
    for (int step = 0; step < m; ++step) {
        const int from = s.ring.back();
        auto it = std::find_if(s.ring_edges.begin(), s.ring_edges.end(),
                               [from](const auto& e) { return e.first == from; });
        if (it == s.ring_edges.end()) return false;
        s.ring.push_back(it->second);
    }
    // Closed after exactly m steps, through m distinct vertices.
    if (s.ring.back() != s.ring.front()) return false;
    s.ring.pop_back();
    std::vector<int>& seen = s.seen;
    seen = s.ring;
    std::sort(seen.begin(), seen.end());
    return std::unique(seen.begin(), seen.end()) == seen.end();
}

// The tets over the fan of the ring from `apex`, one with v and one with a per triangle,
// appended to `with_v` and `with_a`; the smallest quality, or -1 when v and a are not on
// opposite sides of every triangle, each on the same side of all of them (the edge
// cannot be removed that way).
double remove_edge(const std::vector<Vec3d>& P, const std::vector<int>& ring, int apex, int v,
                   int a, std::vector<std::array<int, 4>>& with_v,
                   std::vector<std::array<int, 4>>& with_a) {
    const int m = static_cast<int>(ring.size());
    const size_t v0 = with_v.size(), a0 = with_a.size();
    int v_side = 0;
    for (int j = 1; j + 1 < m; ++j) {
        const int p = ring[apex], q = ring[(apex + j) % m], r = ring[(apex + j + 1) % m];
        const int sv = orient3d(P[p], P[q], P[r], P[v]), sa = orient3d(P[p], P[q], P[r], P[a]);
        // v on one side of every triangle of the fan: a fan folded over itself would give
        // positive tets that overlap instead of tiling the edge's tets.
        if (j == 1) v_side = sv;
        if (sv == 0 || sa == 0 || sv == sa || sv != v_side) {
            with_v.resize(v0), with_a.resize(a0);
            return -1;
        }
        with_v.push_back(sv > 0 ? std::array{p, q, r, v} : std::array{q, p, r, v});
        with_a.push_back(sa > 0 ? std::array{p, q, r, a} : std::array{q, p, r, a});
    }
    // Shaped only once all signs hold.
    double worst = 1;
    for (size_t i = v0; i < with_v.size(); ++i)
        for (const auto& t : {with_v[i], with_a[a0 + i - v0]})
            worst = std::min(worst, tet_shape_quality(P[t[0]], P[t[1]], P[t[2]], P[t[3]]));
    return worst;
}

} // namespace

namespace {

// The triple of the face of positive tet t opposite t[i], ordered so that the tet lies on
// its positive side: i moved last by an even permutation.
std::array<int, 3> inward_face(const std::array<int, 4>& t, int i) {
    switch (i) {
    case 0:
        return {t[1], t[3], t[2]};
    case 1:
        return {t[0], t[2], t[3]};
    case 2:
        return {t[1], t[0], t[3]};
    default:
        return {t[0], t[1], t[2]};
    }
}

// The same oriented triangle: equal up to a rotation of its vertices.
bool same_oriented(const std::array<int, 3>& f, const std::array<int, 3>& g) {
    for (int r = 0; r < 3; ++r)
        if (f[0] == g[r] && f[1] == g[(r + 1) % 3] && f[2] == g[(r + 2) % 3]) return true;
    return false;
}

// Tetrahedralizes the polyhedron bounded by `faces` (each with the inside on its positive
// side) with tets on `verts` alone, by depth-first search: the first face takes each vertex
// that makes a positive tet with it, and the rest of the polyhedron is searched on. A
// complete set whose volume is the polyhedron's tiles it. For the small stars greedy edge
// removals leave stuck (an octahedron round v, say); `budget` bounds the search.
bool fill_small_polyhedron(const std::vector<Vec3d>& P, std::vector<std::array<int, 3>>& faces,
                           const std::vector<int>& verts, double volume_left, TetList& out,
                           int& budget) {
    if (faces.empty()) return std::fabs(volume_left) <= 1e-9 * (1 + std::fabs(volume_left));
    if (--budget < 0 || volume_left <= 0) return false;
    const std::array<int, 3> f = faces.front();
    for (int p : verts) {
        if (p == f[0] || p == f[1] || p == f[2]) continue;
        const std::array<int, 4> t = {f[0], f[1], f[2], p};
        if (orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) <= 0) continue;
        const double vol = tet_volume(P[t[0]], P[t[1]], P[t[2]], P[t[3]]);
        // The rest, as a chain: a face of the tet on the boundary (the same orientation:
        // both have the inside on their positive side) goes; any other face joins it facing
        // the other way (the rest lies outside the tet), so overlapping tets never close it.
        std::vector<std::array<int, 3>> rest(faces.begin() + 1, faces.end());
        for (int i = 0; i < 3; ++i) {
            const std::array<int, 3> g = inward_face(t, i);
            auto it = std::find_if(rest.begin(), rest.end(),
                                   [&](const auto& h) { return same_oriented(h, g); });
            if (it != rest.end())
                rest.erase(it);
            else
                rest.push_back({g[0], g[2], g[1]});
        }
        out.push_back(t);
        if (fill_small_polyhedron(P, rest, verts, volume_left - vol, out, budget)) return true;
        out.pop_back();
    }
    return false;
}

} // namespace

bool tetrahedralize_polyhedron(const std::vector<Vec3d>& P, std::vector<std::array<int, 3>> faces,
                               const std::vector<int>& verts, TetList& out, int budget) {
    double volume = 0;
    for (const auto& f : faces) // divergence theorem: inside on each face's positive side
        volume += tet_volume(P[f[0]], P[f[1]], P[f[2]], P[faces[0][0]]);
    out.clear();
    return fill_small_polyhedron(P, faces, verts, volume, out, budget);
}

namespace {

// One greedy sequence of edge removals and a collapse at the end; `first` picks which
// removal, in the order of preference, opens the sequence.
bool greedy_flips(const std::vector<Vec3d>& P, const TetList& star, TetList& fill, FlipScratch& s,
                  const std::function<bool(const TetList&)>& accept, int first, size_t& openings) {
    const int v = static_cast<int>(P.size()) - 1;
    s.star = star;
    s.fill.clear();
    std::vector<int>& neighbours = s.neighbours;
    for (int step = 0;; ++step) {
        neighbours.clear();
        for (const auto& t : s.star)
            for (int x : t)
                if (x != v) neighbours.push_back(x);
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
        // A collapse now, onto the neighbour that leaves the best tets.
        auto& collapses = s.collapses;
        collapses.clear();
        if (step > 0 || first == 0) {
            for (int u : neighbours) {
                const double q = collapse(P, s.star, v, u, s.fill, s.candidate);
                if (q > 0) collapses.push_back({-q, u});
            }
            std::sort(collapses.begin(), collapses.end());
            for (const auto& [q, u] : collapses) {
                collapse(P, s.star, v, u, s.fill, fill);
                if (accept(fill)) return true;
            }
        }
        if (neighbours.size() <= 4) return false;
        // Otherwise remove an edge (v, a) of the shortest ring, whose new tets are best
        // shaped: the fill ends with sum(m - 4) more tets than the star, less the tets the
        // final collapse drops, so 3-2 flips come first and long rings last.
        auto& options = s.options;
        options.clear();
        for (int a : neighbours) {
            if (!edge_ring(s.star, v, a, s)) continue;
            const int m = static_cast<int>(s.ring.size());
            for (int apex = 0; apex < m; ++apex) {
                s.with_v.clear();
                s.with_a.clear();
                const double q = remove_edge(P, s.ring, apex, v, a, s.with_v, s.with_a);
                if (q > 0) options.push_back({m, -q, a, apex});
            }
        }
        std::sort(options.begin(), options.end());
        if (step == 0) openings = options.size();
        const size_t pick = step == 0 ? static_cast<size_t>(first) : 0;
        if (pick >= options.size()) {
            // Stuck; a small star may still be tetrahedralized without v by search.
            if (neighbours.size() > kSearchedLink) return false;
            std::vector<std::array<int, 3>> faces;
            for (const auto& t : s.star) {
                const int i = static_cast<int>(std::find(t.begin(), t.end(), v) - t.begin());
                faces.push_back(inward_face(t, i)); // the link face, the star on its positive side
            }
            if (!tetrahedralize_polyhedron(P, faces, neighbours, s.candidate, kSearchBudget))
                return false;
            fill = s.fill;
            fill.insert(fill.end(), s.candidate.begin(), s.candidate.end());
            return accept(fill);
        }
        const int a = options[pick].a;
        edge_ring(s.star, v, a, s);
        s.with_v.clear();
        s.with_a.clear();
        remove_edge(P, s.ring, options[pick].apex, v, a, s.with_v, s.with_a);
        std::erase_if(s.star, [&](const auto& t) { return holds(t, a); });
        s.star.insert(s.star.end(), s.with_v.begin(), s.with_v.end());
        s.fill.insert(s.fill.end(), s.with_a.begin(), s.with_a.end());
    }
}

} // namespace

bool remove_by_flips(const std::vector<Vec3d>& P, const TetList& star, TetList& fill,
                     FlipScratch& s, const std::function<bool(const TetList&)>& accept) {
    // A greedy sequence can run into a star where no edge can go; opening it with another
    // of the first removals avoids some of that. Measured on assets/bracket-tets: one
    // sequence left 2 of 108 interior vertices, 8 openings 1, 32 none; on five Gmsh
    // tutorial meshes 32 openings for stars of up to 1024 tets took 15-21 s where the
    // budget takes 1-5 s, both removing every interior vertex.
    if (star.size() > kMaxFlipStar) return false;
    // Fewer openings for larger stars: a sequence's cost grows with the square of its star.
    const int tries = std::clamp(static_cast<int>(kOpeningsBudget / star.size()), 1, kOpenings);
    size_t openings = kOpenings;
    for (int first = 0; first < tries && static_cast<size_t>(first) < openings; ++first)
        if (greedy_flips(P, star, fill, s, accept, first, openings)) return true;
    return false;
}

} // namespace decimo
