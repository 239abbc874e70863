#include "geometry/delaunay_3d.hpp"

#include "geometry/curve_keys.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

namespace {

bool same_point(const Vec3d& a, const Vec3d& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

} // namespace

int Delaunay3D::new_tet(const std::array<int, 4>& v) {
    int t;
    if (!free_.empty()) {
        t = free_.back();
        free_.pop_back();
    } else {
        t = static_cast<int>(tets_.size());
        tets_.push_back({});
        mark_.push_back(0);
    }
    tets_[t].v = v;
    tets_[t].nb = {-1, -1, -1, -1};
    tets_[t].alive = true;
    mark_[t] = 0;
    return t;
}

bool Delaunay3D::conflicts(int t, int p) const {
    const Tet& T = tets_[t];
    const Vec3d& q = pts_[p];
    for (int k = 0; k < 4; ++k) {
        if (T.v[k] != kInfinite) continue;
        // Ghost: the tet with q in place of the infinite vertex, positive if q is strictly
        // outside the hull face; on the face's plane, inside its circumcircle.
        std::array<const Vec3d*, 4> w;
        for (int i = 0; i < 4; ++i)
            w[i] = i == k ? &q : &pts_[T.v[i]];
        int o = orient3d(*w[0], *w[1], *w[2], *w[3]);
        if (o != 0) return o > 0;
        // q on the plane of the hull face: it conflicts exactly when it conflicts with the
        // finite tet behind that face (their spheres meet the plane in the same circle), so
        // ask that tet, perturbation and all; this keeps the cavity consistent.
        return conflicts(T.nb[k], p);
    }
    return insphere_sos(pts_[T.v[0]], pts_[T.v[1]], pts_[T.v[2]], pts_[T.v[3]], q, ids_[T.v[0]],
                        ids_[T.v[1]], ids_[T.v[2]], ids_[T.v[3]], ids_[p]) > 0;
}

int Delaunay3D::locate(int p) {
    const Vec3d& q = pts_[p];
    int t = last_;
    if (t < 0 || t >= static_cast<int>(tets_.size()) || !tets_[t].alive) {
        for (t = 0; t < static_cast<int>(tets_.size()) && !tets_[t].alive; ++t) {
        }
    }
    for (size_t guard = 0; guard < 4 * tets_.size() + 16; ++guard) {
        const Tet& T = tets_[t];
        if (T.v[0] == kInfinite || T.v[1] == kInfinite || T.v[2] == kInfinite ||
            T.v[3] == kInfinite)
            break;
        rng_ ^= rng_ << 13, rng_ ^= rng_ >> 17, rng_ ^= rng_ << 5;
        int start = static_cast<int>(rng_ & 3), moved = -1;
        for (int j = 0; j < 4; ++j) {
            int i = (start + j) & 3;
            std::array<const Vec3d*, 4> w;
            for (int k = 0; k < 4; ++k)
                w[k] = k == i ? &q : &pts_[T.v[k]];
            if (orient3d(*w[0], *w[1], *w[2], *w[3]) < 0) {
                moved = T.nb[i];
                break;
            }
        }
        if (moved < 0) return t; // q in the closed tet: inside its circumsphere
        t = moved;
    }
    if (conflicts(t, p)) return t;
    for (int s = static_cast<int>(tets_.size()) - 1; s >= 0; --s)
        if (tets_[s].alive && conflicts(s, p)) return s;
    return -1;
}

bool Delaunay3D::insert(int p) {
    int seed = locate(p);
    if (seed < 0) return false;
    for (int k = 0; k < 4; ++k) {
        int v = tets_[seed].v[k];
        if (v != kInfinite && same_point(pts_[v], pts_[p])) return false;
    }
    ++stamp_;
    cavity_.clear();
    stack_.assign(1, seed);
    mark_[seed] = stamp_;
    while (!stack_.empty()) {
        int t = stack_.back();
        stack_.pop_back();
        cavity_.push_back(t);
        for (int i = 0; i < 4; ++i) {
            int n = tets_[t].nb[i];
            if (mark_[n] == stamp_) continue;
            if (conflicts(n, p)) {
                mark_[n] = stamp_;
                stack_.push_back(n);
            }
        }
    }
    // One new tet per boundary face: the cavity tet with p in place of the vertex opposite
    // that face keeps its orientation, because p sees the face from the same side.
    fresh_.clear();
    edges_.clear();
    for (int t : cavity_) {
        for (int i = 0; i < 4; ++i) {
            int n = tets_[t].nb[i];
            if (mark_[n] == stamp_) continue;
            std::array<int, 4> v = tets_[t].v;
            v[i] = p;
            int nt = new_tet(v);
            tets_[nt].nb[i] = n;
            for (int j = 0; j < 4; ++j)
                if (tets_[n].nb[j] == t) tets_[n].nb[j] = nt;
            fresh_.push_back(nt);
        }
    }
    // Link new tets to each other across the faces that contain p: two new tets share
    // such a face exactly when they share its edge opposite p.
    for (int nt : fresh_) {
        const auto& v = tets_[nt].v;
        int ip = static_cast<int>(std::find(v.begin(), v.end(), p) - v.begin());
        for (int j = 0; j < 4; ++j) {
            if (j == ip) continue;
            int e[2], n = 0;
            for (int k = 0; k < 4; ++k)
                if (k != ip && k != j) e[n++] = v[k];
            int a = std::min(e[0], e[1]), b = std::max(e[0], e[1]);
            bool linked = false;
            for (auto& s : edges_) {
                if (s.a == a && s.b == b) {
                    tets_[nt].nb[j] = s.tet;
                    tets_[s.tet].nb[s.face] = nt;
                    s = edges_.back();
                    edges_.pop_back();
                    linked = true;
                    break;
                }
            }
            if (!linked) edges_.push_back({a, b, nt, j});
        }
    }
    for (int t : cavity_) {
        tets_[t].alive = false;
        free_.push_back(t);
    }
    for (int nt : fresh_) {
        const auto& v = tets_[nt].v;
        if (v[0] != kInfinite && v[1] != kInfinite && v[2] != kInfinite && v[3] != kInfinite)
            last_ = nt;
    }
    return edges_.empty(); // every inner face found its partner
}

bool Delaunay3D::build(std::span<const Vec3d> points, std::span<const int64_t> ids,
                       std::span<const int> order) {
    pts_ = points;
    ids_ = ids;
    tets_.clear();
    free_.clear();
    mark_.clear();
    stamp_ = 0;
    // The walk's coin restarts too, so a tessellation does not depend on the builds before
    // it (parallel rounds build links on whichever thread is free).
    rng_ = 2463534242u;
    const int n = static_cast<int>(order.size());
    if (n < 4) return false;
    // First tet: four points in general position.
    int k[4] = {0, -1, -1, -1};
    for (int i = 1; i < n && k[1] < 0; ++i)
        if (!same_point(points[order[i]], points[order[0]])) k[1] = i;
    if (k[1] < 0) return false;
    for (int i = k[1] + 1; i < n && k[2] < 0; ++i) {
        const Vec3d &a = points[order[0]], &b = points[order[k[1]]], &c = points[order[i]];
        // Not collinear: some coordinate-plane projection has non-zero area.
        if (orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) ||
            orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) ||
            orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x}))
            k[2] = i;
    }
    if (k[2] < 0) return false;
    int o = 0;
    for (int i = k[2] + 1; i < n && k[3] < 0; ++i) {
        o = orient3d(points[order[0]], points[order[k[1]]], points[order[k[2]]], points[order[i]]);
        if (o != 0) k[3] = i;
    }
    if (k[3] < 0) return false;
    std::array<int, 4> v = {order[0], order[k[1]], order[k[2]], order[k[3]]};
    if (o < 0) std::swap(v[0], v[1]);
    int t0 = new_tet(v);
    // Ghosts: across face i, the face with reversed orientation plus the infinite vertex,
    // written as t0's vertices with v[i] replaced by infinity and two others swapped.
    int g[4];
    for (int i = 0; i < 4; ++i) {
        std::array<int, 4> w = v;
        w[i] = kInfinite;
        // Swapping two finite vertices reverses the face so the outside is positive.
        int a = (i + 1) & 3, b = (i + 2) & 3;
        std::swap(w[a], w[b]);
        g[i] = new_tet(w);
        tets_[t0].nb[i] = g[i];
        tets_[g[i]].nb[i] = t0; // the infinite vertex sits where v[i] was: opposite the finite face
    }
    // Ghost-ghost adjacency: ghosts i and j share the edge of t0 opposite both i and j
    // plus the infinite vertex; find each ghost's face by vertex sets.
    for (int i = 0; i < 4; ++i)
        for (int f = 0; f < 4; ++f) {
            if (tets_[g[i]].nb[f] >= 0) continue;
            // Face f of ghost i: its vertices except v[f].
            for (int j = 0; j < 4; ++j) {
                if (j == i) continue;
                for (int h = 0; h < 4; ++h) {
                    if (tets_[g[j]].nb[h] >= 0) continue;
                    int shared = 0;
                    for (int x = 0; x < 4; ++x) {
                        if (x == f) continue;
                        for (int y = 0; y < 4; ++y)
                            if (y != h && tets_[g[i]].v[x] == tets_[g[j]].v[y]) ++shared;
                    }
                    if (shared == 3) {
                        tets_[g[i]].nb[f] = g[j];
                        tets_[g[j]].nb[h] = g[i];
                    }
                }
            }
        }
    last_ = t0;
    for (int i = 1; i < n; ++i) {
        if (i == k[1] || i == k[2] || i == k[3]) continue;
        if (!insert(order[i])) {
            tets_.clear();
            return false;
        }
    }
    return true;
}

void Delaunay3D::finite_tets(std::vector<std::array<int, 4>>& out) const {
    out.clear();
    for (const Tet& t : tets_)
        if (t.alive && t.v[0] >= 0 && t.v[1] >= 0 && t.v[2] >= 0 && t.v[3] >= 0) out.push_back(t.v);
}

void morton_order(std::span<const Vec3d> points, std::vector<int>& order) {
    std::vector<uint32_t> key;
    morton_keys(points, key);
    std::vector<std::pair<uint32_t, int>> keyed(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        keyed[i] = {key[i], static_cast<int>(i)};
    std::sort(keyed.begin(), keyed.end());
    order.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        order[i] = keyed[i].second;
}

} // namespace decimo
