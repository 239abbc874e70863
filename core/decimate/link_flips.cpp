#include "decimate/link_flips.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

namespace {

// Rings longer than this are not flipped: the fan makes 2(m - 2) tets and has m - 3 new
// edges, each of which must be looked for in the mesh.
constexpr int kMaxRing = 8;

// Sorts v and keeps the first of each run of elements with the same key.
template <class T, class Key> void sort_unique_by(std::vector<T>& v, Key key) {
    std::sort(v.begin(), v.end());
    v.erase(
        std::unique(v.begin(), v.end(), [&](const T& x, const T& y) { return key(x) == key(y); }),
        v.end());
}

// Whether some tet round p also holds q and (if r >= 0) r: an edge or a face of the mesh.
bool has_simplex(const TetMesh& m, int p, int q, int r, LinkFlipScratch& s) {
    return any_tet_around(m, p, s.marks, s.stamp, s.around, [q, r](const std::array<int, 4>& t) {
        const bool hq = std::find(t.begin(), t.end(), q) != t.end();
        return hq && (r < 0 || std::find(t.begin(), t.end(), r) != t.end());
    });
}

} // namespace

std::vector<uint64_t> kept_edge_keys(const TetMesh& m) {
    std::vector<uint64_t> keys;
    for (const auto& k : m.kept_elements)
        for (int i = 0; i < k.size; ++i) {
            keys.push_back(edge_key(k.v[i], k.v[(i + 1) % k.size]));
            if (k.size == 2) break;
        }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
}

int link_edge_ring(const TetMesh& m, int t, int a, int b, const std::vector<uint64_t>& kept,
                   LinkFlipScratch& s) {
    s.ring.clear();
    s.tets.clear();
    // A kept face holding the edge would go with it; one that does not is left alone.
    if (std::binary_search(kept.begin(), kept.end(), edge_key(a, b))) return 0;
    for (int cur = t;;) {
        int x, y;
        if (!others_in_order(m.tets[cur], a, b, x, y)) return 0;
        const auto& c = m.tets[cur];
        // Zero-volume tets of the input stay as they are (their vertices are frozen).
        if (orient3d(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]) <= 0) return 0;
        s.tets.push_back(cur);
        s.ring.push_back(x);
        if (s.ring.size() > kMaxRing) return 0;
        // On to the tet across (a, b, y), the face opposite x.
        const auto& tv = m.tets[cur];
        const int n = m.nb[cur][std::find(tv.begin(), tv.end(), x) - tv.begin()];
        if (n < 0) return 0; // the edge lies on the boundary
        if (!m.tet_region.empty() && m.tet_region[n] != m.tet_region[t]) return 0;
        if (n == t) break;
        cur = n;
    }
    std::vector<int>& seen = s.around;
    seen = s.ring;
    std::sort(seen.begin(), seen.end());
    if (std::unique(seen.begin(), seen.end()) != seen.end()) return 0;
    return s.ring.size() >= 3 ? static_cast<int>(s.ring.size()) : 0;
}

bool flip_link_edge(TetMesh& m, int t, int a, int b, int apex, const std::vector<uint64_t>& kept,
                    LinkFlip& done, LinkFlipScratch& s) {
    const int k = link_edge_ring(m, t, a, b, kept, s);
    if (k < 3 || apex >= k) return false;
    const auto& P = m.points;
    auto at = [&](int j) { return s.ring[(apex + j) % k]; };
    done.new_tets.clear();
    int a_side = 0;
    for (int j = 1; j + 1 < k; ++j) {
        const int p = at(0), q = at(j), r = at(j + 1);
        const int sa = orient3d(P[p], P[q], P[r], P[a]), sb = orient3d(P[p], P[q], P[r], P[b]);
        // a on one side of every fan triangle and b on the other: a fan folded over itself
        // gives positive tets that overlap instead of tiling the edge's tets.
        if (j == 1) a_side = sa;
        if (sa == 0 || sb == 0 || sa == sb || sa != a_side) return false;
        done.new_tets.push_back(sa > 0 ? std::array{p, q, r, a} : std::array{q, p, r, a});
        done.new_tets.push_back(sb > 0 ? std::array{p, q, r, b} : std::array{q, p, r, b});
    }
    // The fan's diagonals are new edges; with three tets its one triangle is the new face.
    for (int j = 2; j + 1 < k; ++j)
        if (has_simplex(m, at(0), at(j), -1, s)) return false;
    if (k == 3 && has_simplex(m, at(0), at(1), at(2), s)) return false;
    double old_volume = 0, new_volume = 0;
    for (int e : s.tets) {
        const auto& v = m.tets[e];
        old_volume += tet_volume(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
    }
    for (const auto& v : done.new_tets)
        new_volume += tet_volume(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
    if (std::fabs(new_volume - old_volume) > 1e-9 * std::fabs(old_volume)) return false;

    done.old_ids = s.tets;
    done.old_tets.clear();
    done.outside.clear();
    for (int e : s.tets) {
        const auto& v = m.tets[e];
        done.old_tets.push_back(v);
        // The faces opposite a and b are the ones that stay.
        for (int i = 0; i < 4; ++i) {
            if (v[i] != a && v[i] != b) continue;
            std::array<int, 3> f = {v[kTetFace[i][0]], v[kTetFace[i][1]], v[kTetFace[i][2]]};
            std::sort(f.begin(), f.end());
            const int n = m.nb[e][i];
            int j = -1;
            if (n >= 0)
                for (int q = 0; q < 4; ++q)
                    if (m.nb[n][q] == e) j = q;
            done.outside.push_back({f, n, j});
        }
    }
    done.new_ids = replace_tets(m, done.old_ids, done.new_tets, done.outside);
    return true;
}

namespace {

// Link faces and tries per vertex: the leftovers of quality meshes have stars of 100-1000
// tets, a few link faces against the best vertex, and flips are cheap next to a plan.
constexpr int kTriedVertices = 64;
constexpr int kMaxAgainst = 48;
constexpr int kMaxMoves = 96;
// Flips tried (done and undone) per vertex, in all its searches: a search on a star of
// hundreds of tets tries thousands per move, and a vertex that cannot go would otherwise
// cost seconds.
constexpr int kTrials = 100000;
// Plans asked when a search gets stuck, and how close to a collapse it must have come.
constexpr int kStuckPlans = 8;
constexpr int kMaxStuckAgainst = 8;
// Edges (v, a) removed at most to shrink a star (each takes two tets from it).
constexpr int kMaxShrink = 512;

// Whether collapsing v onto u would flip the tet on link face f: u not strictly on v's side.
bool against(const TetMesh& m, const std::array<int, 3>& f, int v, int u) {
    if (f[0] == u || f[1] == u || f[2] == u) return false;
    const auto& P = m.points;
    const int su = orient3d(P[f[0]], P[f[1]], P[f[2]], P[u]);
    return su == 0 || su != orient3d(P[f[0]], P[f[1]], P[f[2]], P[v]);
}

// The link faces of v a flip took away and made: faces of its tets that hold v.
template <class Visit>
void link_faces_of(const std::vector<std::array<int, 4>>& tets, int v, Visit visit) {
    for (size_t i = 0; i < tets.size(); ++i) {
        const auto& c = tets[i];
        const int iv = static_cast<int>(std::find(c.begin(), c.end(), v) - c.begin());
        if (iv < 4)
            visit(std::array{c[kTetFace[iv][0]], c[kTetFace[iv][1]], c[kTetFace[iv][2]]}, i);
    }
}

// What a flip changes for u: how many link faces are against it, and by how much volume
// (the tets the collapse onto u would turn inside out), which guides the search across
// flips that leave the count as it was. Negative is better; compared in that order.
struct Gain {
    int count = 0;
    double depth = 0;
    bool operator<(const Gain& o) const {
        return count != o.count ? count < o.count : depth < o.depth;
    }
};

double depth(const TetMesh& m, const std::array<int, 3>& f, int v, int u) {
    if (!against(m, f, v, u)) return 0;
    const auto& P = m.points;
    const double su = tet_volume(P[f[0]], P[f[1]], P[f[2]], P[u]);
    return tet_volume(P[f[0]], P[f[1]], P[f[2]], P[v]) < 0 ? std::max(0.0, su) : std::max(0.0, -su);
}

Gain gain_of(const TetMesh& m, const LinkFlip& f, int v, int u) {
    Gain g;
    link_faces_of(f.old_tets, v, [&](const std::array<int, 3>& h, size_t) {
        g.count -= against(m, h, v, u);
        g.depth -= depth(m, h, v, u);
    });
    link_faces_of(f.new_tets, v, [&](const std::array<int, 3>& h, size_t) {
        g.count += against(m, h, v, u);
        g.depth += depth(m, h, v, u);
    });
    return g;
}

Gain operator+(Gain x, const Gain& y) {
    return {x.count + y.count, x.depth + y.depth};
}

struct Flip {
    int tet = -1, a = 0, b = 0, apex = 0;
};

// A move: one flip, or two when the first unblocks the second.
struct Move {
    Gain gain;
    Flip first, second;
};

bool holds_both(const std::array<int, 4>& c, int a, int b) {
    return std::find(c.begin(), c.end(), a) != c.end() &&
           std::find(c.begin(), c.end(), b) != c.end();
}

// A tet holding a and b after flip f: t if it is alive and holds them, else one f made.
int tet_on_edge(const TetMesh& m, const LinkFlip& f, int t, int a, int b) {
    if (m.alive[t] && holds_both(m.tets[t], a, b)) return t;
    for (size_t i = 0; i < f.new_tets.size(); ++i) {
        if (holds_both(f.new_tets[i], a, b)) return f.new_ids[i];
    }
    return -1;
}

// The best fan of edge (a, b) for u, on top of `before` (what a first flip gained).
void best_fan(TetMesh& m, int v, int u, int t, int a, int b, const std::vector<uint64_t>& kept,
              const Gain& before, const Flip& first, Move& best, LinkFlipScratch& s) {
    const int k = link_edge_ring(m, t, a, b, kept, s);
    for (int apex = 0; apex < k; ++apex) {
        if (s.trials <= 0) return;
        --s.trials;
        if (!flip_link_edge(m, t, a, b, apex, kept, s.trial, s)) continue;
        const Gain gain = before + gain_of(m, s.trial, v, u);
        undo_link_flip(m, s.trial);
        if (gain < best.gain) best = {gain, first, {t, a, b, apex}};
    }
}

// The edges of the tets round (a, b), other than (a, b): flipping one of them first may
// unblock it (TetGen's flipnm, one level down).
void blockers(const TetMesh& m, int t, int a, int b, const std::vector<uint64_t>& kept,
              LinkFlipScratch& s) {
    s.blockers.clear();
    link_edge_ring(m, t, a, b, kept, s); // its walk fills s.tets even where (a, b) is stuck
    for (int e : s.tets) {
        const auto& c = m.tets[e];
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                if (edge_key(c[i], c[j]) != edge_key(a, b))
                    s.blockers.push_back({edge_key(c[i], c[j]), e});
    }
    sort_unique_by(s.blockers, [](const auto& x) { return x.first; });
}

// The search of remove_by_link_flips on v's star as it is.
bool flip_link_to_collapse(TetMesh& m, int v, const std::vector<uint64_t>& kept,
                           std::vector<LinkFlip>& done, LinkFlipScratch& s,
                           const std::function<bool()>& removable) {
    done.clear();
    if (!gather_tet_star(m, v, s.star, s.marks, s.stamp)) return false;
    const TetStar star = s.star;
    auto face = [&](size_t i) {
        const auto& f = star.link_faces[i];
        return std::array{star.link[f[0]], star.link[f[1]], star.link[f[2]]};
    };
    // The link vertices by how many faces are against them; a face on the domain's boundary
    // can never be flipped away, so a vertex one of those is against is not tried.
    s.order.clear();
    for (int u : star.link) {
        int n = 0;
        bool hopeless = false;
        for (size_t i = 0; i < star.link_faces.size() && !hopeless && n <= kMaxAgainst; ++i)
            if (against(m, face(i), v, u)) ++n, hopeless = star.link_outside[i][0] < 0;
        if (!hopeless && n <= kMaxAgainst) s.order.push_back({n, u});
    }
    std::sort(s.order.begin(), s.order.end());
    if (s.order.size() > kTriedVertices) s.order.resize(kTriedVertices);
    const std::vector<std::pair<int, int>> order = s.order;
    // A move that keeps the count must take away at least a millionth of the star's volume
    // from the depth: the search must not creep on rounding.
    double min_progress = 0;
    for (int t : star.tets) {
        const auto& c = m.tets[t];
        min_progress += tet_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]);
    }
    min_progress *= 1e-6;
    // Does a flip the search tried and undid; false if it no longer applies (the slots a
    // flip gets depend on the free list, so tets are found again by their edge).
    auto commit = [&](const Flip& f) {
        done.emplace_back();
        if (f.tet < 0 || !flip_link_edge(m, f.tet, f.a, f.b, f.apex, kept, done.back(), s)) {
            done.pop_back();
            return false;
        }
        const LinkFlip& d = done.back();
        std::erase_if(s.faces, [&](const auto& g) {
            return std::find(d.old_ids.begin(), d.old_ids.end(), g.tet) != d.old_ids.end();
        });
        link_faces_of(d.new_tets, v, [&](const std::array<int, 3>& g, size_t i) {
            s.faces.push_back({g, d.new_ids[i]});
        });
        return true;
    };
    bool stuck = false;
    int stuck_plans = 0;
    for (const auto& [count, u] : order) {
        s.faces.clear();
        for (size_t i = 0; i < star.link_faces.size(); ++i)
            s.faces.push_back({face(i), star.tets[i]});
        for (int step = 0; step < kMaxMoves; ++step) {
            // The edges of the faces against u; none left: the collapse onto u is valid.
            s.edges.clear();
            for (const auto& f : s.faces)
                if (against(m, f.v, v, u))
                    for (int e = 0; e < 3; ++e)
                        s.edges.push_back({edge_key(f.v[e], f.v[(e + 1) % 3]), f.tet});
            if (s.edges.empty()) break;
            sort_unique_by(s.edges, [](const auto& x) { return x.first; });
            // Each fan of each of those edges, measured by doing and undoing it (a flip
            // costs microseconds); when none gains, each fan after one flip of an edge of
            // the edge's tets.
            Move best{{0, -min_progress}, {}, {}};
            for (const auto& [key, t] : s.edges)
                best_fan(m, v, u, t, int(key >> 32), int(key & 0xffffffffu), kept, {}, {}, best, s);
            for (size_t e = 0; e < s.edges.size() && best.second.tet < 0; ++e) {
                const auto [key, t] = s.edges[e];
                const int a = int(key >> 32), b = int(key & 0xffffffffu);
                blockers(m, t, a, b, kept, s);
                const auto firsts = s.blockers;
                for (const auto& [key2, t2] : firsts) {
                    const int c = int(key2 >> 32), d = int(key2 & 0xffffffffu);
                    const int k = link_edge_ring(m, t2, c, d, kept, s);
                    for (int apex = 0; apex < k; ++apex) {
                        if (s.trials <= 0) break;
                        --s.trials;
                        if (!flip_link_edge(m, t2, c, d, apex, kept, s.first, s)) continue;
                        const int t1 = tet_on_edge(m, s.first, t, a, b);
                        if (t1 >= 0)
                            best_fan(m, v, u, t1, a, b, kept, gain_of(m, s.first, v, u),
                                     {t2, c, d, apex}, best, s);
                        undo_link_flip(m, s.first);
                    }
                }
            }
            if (best.second.tet < 0) {
                stuck = true;
                break;
            }
            if (best.first.tet >= 0) {
                if (!commit(best.first)) {
                    stuck = true;
                    break;
                }
                best.second.tet =
                    tet_on_edge(m, done.back(), best.second.tet, best.second.a, best.second.b);
            }
            if (!commit(best.second)) {
                stuck = true;
                break;
            }
        }
        // Clear, the plan goes through by the collapse unless its checks refuse it. Stuck
        // close to a collapse, the plan may still go through on the reshaped link (the
        // thesis's fill, or flips inside the star), but it costs tens of collapses: on the
        // TetGen meshes of CGAL's models those plans succeeded with 3-8 faces against u.
        if (stuck) {
            int left = 0;
            for (const auto& f : s.faces)
                left += against(m, f.v, v, u);
            stuck = left > kMaxStuckAgainst || stuck_plans++ >= kStuckPlans;
        }
        if (!done.empty() && !stuck && removable()) return true;
        stuck = false;
        for (auto f = done.rbegin(); f != done.rend(); ++f)
            undo_link_flip(m, *f);
        done.clear();
    }
    return false;
}

// Removes edges (v, a) of v's star on the mesh, one after another, boundary vertices a
// first (their faces on the domain's boundary then leave v's link), until none can go.
void shrink_star(TetMesh& m, int v, const std::vector<uint64_t>& kept, std::vector<LinkFlip>& done,
                 LinkFlipScratch& s) {
    for (int step = 0; step < kMaxShrink; ++step) {
        if (!gather_tet_star(m, v, s.star, s.marks, s.stamp) || s.star.link.size() <= 4) return;
        s.ends.clear(); // (interior?, a, a star tet that holds a)
        for (size_t i = 0; i < s.star.tets.size(); ++i)
            for (int x : s.star.link_faces[i])
                s.ends.push_back({!m.boundary[s.star.link[x]], s.star.link[x], s.star.tets[i]});
        sort_unique_by(s.ends, [](const auto& x) { return x[1]; });
        bool flipped = false;
        for (size_t e = 0; e < s.ends.size() && !flipped; ++e) {
            const auto [interior, a, t] = s.ends[e];
            const int k = link_edge_ring(m, t, v, a, kept, s);
            for (int apex = 0; apex < k && !flipped; ++apex) {
                done.emplace_back();
                flipped = flip_link_edge(m, t, v, a, apex, kept, done.back(), s);
                if (!flipped) done.pop_back();
            }
        }
        if (!flipped) return;
    }
}

} // namespace

bool remove_by_link_flips(TetMesh& m, int v, const std::vector<uint64_t>& kept,
                          std::vector<LinkFlip>& done, LinkFlipScratch& s,
                          const std::function<bool()>& removable) {
    s.trials = kTrials;
    if (flip_link_to_collapse(m, v, kept, done, s, removable)) return true;
    std::vector<LinkFlip> shrink;
    shrink_star(m, v, kept, shrink, s);
    if (shrink.empty()) return false;
    if (removable() || flip_link_to_collapse(m, v, kept, done, s, removable)) {
        shrink.insert(shrink.end(), std::make_move_iterator(done.begin()),
                      std::make_move_iterator(done.end()));
        done = std::move(shrink);
        return true;
    }
    for (auto f = shrink.rbegin(); f != shrink.rend(); ++f)
        undo_link_flip(m, *f);
    return false;
}

void undo_link_flip(TetMesh& m, const LinkFlip& f) {
    replace_tets(m, f.new_ids, f.old_tets, f.outside, &f.old_ids);
}

void redo_link_flip(TetMesh& m, const LinkFlip& f) {
    replace_tets(m, f.old_ids, f.new_tets, f.outside, &f.new_ids);
}

} // namespace decimo
