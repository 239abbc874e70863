#include "geometry/delaunay_2d.hpp"

#include "geometry/curve_keys.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

namespace {

int next3(int i) {
    return i == 2 ? 0 : i + 1;
}
int prev3(int i) {
    return i == 0 ? 2 : i - 1;
}

bool same_point(const Vec2& a, const Vec2& b) {
    return a.x == b.x && a.y == b.y;
}

// Position of p along the segment a-b strictly between its ends (p known collinear).
bool strictly_between(const Vec2& a, const Vec2& b, const Vec2& p) {
    double t = (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y);
    double len = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    return t > 0 && t < len;
}

} // namespace

void Delaunay2D::reserve(size_t points) {
    // Each insertion replaces a cavity of c triangles by a fan of c + 2, so a build needs
    // 2n - 2 slots; the rest is headroom for cavities that are not disks (never expected).
    const size_t slots = 2 * points + 8;
    if (tris_.size() < slots) {
        tris_.resize(slots);
        free_.resize(slots);
        cavity_.resize(slots);
        fan_.resize(slots + 2);
    }
    if (start_at_.size() < points + 1) start_at_.resize(points + 1);
}

int Delaunay2D::new_triangle() {
    if (free_count_ > 0) return free_[--free_count_];
    if (used_ == tris_.size()) {
        tris_.resize(2 * used_);
        free_.resize(2 * used_);
        cavity_.resize(2 * used_);
        fan_.resize(2 * used_ + 2);
    }
    tris_[used_].mark = 0;
    return static_cast<int>(used_++);
}

bool Delaunay2D::conflicts(const Triangle& tr, int p) const {
    const Vec2& q = pts_[p];
    const int a = tr.v[0], b = tr.v[1], c = tr.v[2];
    if ((a | b | c) < 0) {
        // Ghost (inf, x, y) in some rotation: the outside of hull edge x -> y is its left.
        int x = a < 0 ? b : b < 0 ? c : a;
        int y = a < 0 ? c : b < 0 ? a : b;
        int o = in_range_ ? orient2d_in_range(pts_[x], pts_[y], q) : orient2d(pts_[x], pts_[y], q);
        if (o > 0) return true;
        return o == 0 && strictly_between(pts_[x], pts_[y], q);
    }
    return (in_range_ ? incircle_sos_in_range(pts_[a], pts_[b], pts_[c], q, ids_[a], ids_[b],
                                              ids_[c], ids_[p])
                      : incircle_sos(pts_[a], pts_[b], pts_[c], q, ids_[a], ids_[b], ids_[c],
                                     ids_[p])) > 0;
}

int Delaunay2D::locate_scan(int p) const {
    // Loop vertices arrive in angular order, so the next one's cavity usually touches the
    // fan the previous insertion made; try that first.
    for (size_t k = 0; k < fan_count_; ++k)
        if (conflicts(tris_[fan_[k].fresh], p)) return fan_[k].fresh;
    for (int t = static_cast<int>(used_) - 1; t >= 0; --t)
        if (tris_[t].alive && conflicts(tris_[t], p)) return t;
    return -1;
}

int Delaunay2D::locate_walk(int p) {
    int t = last_;
    if (t < 0 || t >= static_cast<int>(used_) || !tris_[t].alive) t = locate_scan(p);
    const Vec2& q = pts_[p];
    // Visibility walk with a random first edge, which rules out cycling.
    for (size_t guard = 0; guard < 4 * used_ + 16; ++guard) {
        const Triangle& tr = tris_[t];
        if ((tr.v[0] | tr.v[1] | tr.v[2]) < 0) return conflicts(tr, p) ? t : locate_scan(p);
        rng_ = rng_ * 1664525u + 1013904223u;
        int start = static_cast<int>((rng_ >> 16) % 3);
        int moved = -1;
        for (int j = 0; j < 3; ++j) {
            int i = (start + j) % 3;
            int a = tr.v[next3(i)], b = tr.v[prev3(i)];
            if (orient2d(pts_[a], pts_[b], q) < 0) {
                moved = tr.nb[i];
                break;
            }
        }
        if (moved < 0) return t; // q in the closed triangle: inside its circumcircle
        t = moved;
    }
    return locate_scan(p);
}

bool Delaunay2D::insert(int p, Locate locate) {
    int seed = locate == Locate::Walk ? locate_walk(p) : locate_scan(p);
    if (seed < 0) return false;
    Triangle* T = tris_.data();
    if (locate == Locate::Walk) { // Scan builds ruled out coincident points up front
        for (int k = 0; k < 3; ++k) {
            int v = T[seed].v[k];
            if (v != kInfinite && same_point(pts_[v], pts_[p])) return false;
        }
    }
    if (++stamp_ == 0) { // wrapped: no stale mark may match
        for (size_t t = 0; t < tris_.size(); ++t)
            tris_[t].mark = 0;
        stamp_ = 1;
    }
    // Grow the cavity breadth first: every triangle in conflict with p, connected to the
    // seed. cavity_ is both the queue and the result; it cannot outgrow the live slots.
    int* cav = cavity_.data();
    size_t nc = 0;
    cav[nc++] = seed;
    T[seed].mark = stamp_;
    for (size_t i = 0; i < nc; ++i) {
        const Triangle& tr = T[cav[i]];
        for (int k = 0; k < 3; ++k) {
            int n = tr.nb[k];
            if (T[n].mark == stamp_) continue;
            if (conflicts(T[n], p)) {
                T[n].mark = stamp_;
                cav[nc++] = n;
            }
        }
    }
    // The cavity's boundary edges, read before any cavity slot is overwritten.
    Edge* fan = fan_.data();
    size_t nf = 0;
    for (size_t i = 0; i < nc; ++i) {
        const int t = cav[i];
        const Triangle& tr = T[t];
        for (int k = 0; k < 3; ++k) {
            int n = tr.nb[k];
            if (T[n].mark == stamp_) continue;
            int a = tr.v[next3(k)], b = tr.v[prev3(k)];
            if (locate == Locate::Walk && a != kInfinite && same_point(pts_[a], pts_[p]))
                return false;
            const Triangle& nn = T[n];
            int back = nn.nb[0] == t ? 0 : nn.nb[1] == t ? 1 : 2;
            fan[nf++] = {a, b, n, back, -1};
        }
    }
    // A disk of c triangles has c + 2 boundary edges: the fan reuses the cavity's slots
    // and takes two more (new_triangle may grow the pool, so T is refreshed after).
    for (size_t k = nc; k < nf; ++k)
        fan[k].fresh = new_triangle();
    for (size_t k = nf; k < nc; ++k) {
        tris_[cav[k]].alive = false;
        free_[free_count_++] = cav[k];
    }
    T = tris_.data();
    fan = fan_.data();
    for (size_t k = 0; k < nf; ++k) {
        Edge& e = fan[k];
        if (k < nc) e.fresh = cavity_[k];
        Triangle& nt = T[e.fresh];
        nt.v = {e.a, e.b, p};
        nt.nb[2] = e.outside;
        nt.alive = true;
        T[e.outside].nb[e.back] = e.fresh;
        start_at_[e.a + 1] = e.fresh;
    }
    // Around p: the fan triangle (a, b, p) meets (b, c, p) across b-p.
    last_ = -1;
    for (size_t k = 0; k < nf; ++k) {
        const Edge& e = fan[k];
        int next = start_at_[e.b + 1];
        T[e.fresh].nb[0] = next;
        T[next].nb[1] = e.fresh;
        if (e.a != kInfinite && e.b != kInfinite) last_ = e.fresh;
    }
    fan_count_ = nf;
    return true;
}

bool Delaunay2D::build(std::span<const Vec2> points, std::span<const int64_t> ids, Locate locate) {
    thread_local std::vector<int> identity;
    identity.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        identity[i] = static_cast<int>(i);
    return build_in_order(points, ids, identity, locate);
}

bool Delaunay2D::build_in_order(std::span<const Vec2> points, std::span<const int64_t> ids,
                                std::span<const int> order, Locate locate) {
    pts_ = points.data();
    ids_ = ids.data();
    used_ = 0;
    free_count_ = 0;
    fan_count_ = 0;
    // The walk's coin restarts too, so a triangulation does not depend on the builds before
    // it (parallel rounds build loops on whichever thread is free).
    rng_ = 12345;
    in_range_ = in_filter_range(points);
    const int n = static_cast<int>(order.size());
    reserve(points.size());
    if (n < 3) return false;
    if (locate == Locate::Scan) {
        // Small inputs: rule out coincident points up front (the walk checks as it goes).
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                if (same_point(points[order[i]], points[order[j]])) return false;
    }

    // First triangle: the first point, the next distinct one, the first not collinear.
    int i0 = order[0], k1 = -1, k2 = -1;
    for (int k = 1; k < n && k1 < 0; ++k)
        if (!same_point(points[order[k]], points[i0])) k1 = k;
    if (k1 < 0) return false;
    int o = 0;
    for (int k = k1 + 1; k < n && k2 < 0; ++k) {
        o = orient2d(points[i0], points[order[k1]], points[order[k]]);
        if (o != 0) k2 = k;
    }
    if (k2 < 0) return false;
    int a = i0, b = order[k1], c = order[k2];
    if (o < 0) std::swap(b, c);
    int t0 = new_triangle(), g0 = new_triangle(), g1 = new_triangle(), g2 = new_triangle();
    tris_[t0].v = {a, b, c};
    tris_[g0].v = {c, b, kInfinite}; // across b-c
    tris_[g1].v = {a, c, kInfinite}; // across c-a
    tris_[g2].v = {b, a, kInfinite}; // across a-b
    for (int t : {t0, g0, g1, g2})
        tris_[t].alive = true;
    tris_[t0].nb = {g0, g1, g2};
    // Ghost (x, y, inf): nb[2] is the finite side; nb[0] across y-inf, nb[1] across inf-x.
    tris_[g0].nb = {g2, g1, t0};
    tris_[g1].nb = {g0, g2, t0};
    tris_[g2].nb = {g1, g0, t0};
    last_ = t0;

    for (int k = 1; k < n; ++k) {
        if (k == k1 || k == k2) continue;
        if (!insert(order[k], locate)) {
            used_ = 0;
            return false;
        }
    }
    return true;
}

void Delaunay2D::finite_triangles(std::vector<std::array<int, 3>>& out) const {
    out.clear();
    for (const Triangle& t : raw_triangles())
        if (t.alive && t.v[0] != kInfinite && t.v[1] != kInfinite && t.v[2] != kInfinite)
            out.push_back(t.v);
}

void hilbert_order(std::span<const Vec2> points, std::vector<int>& order) {
    std::vector<uint32_t> key;
    hilbert_keys(points, key);
    std::vector<std::pair<uint32_t, int>> keyed(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        keyed[i] = {key[i], static_cast<int>(i)};
    std::sort(keyed.begin(), keyed.end());
    order.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        order[i] = keyed[i].second;
}

} // namespace decimo
