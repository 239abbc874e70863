#include "delaunay_2d.hpp"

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

int Delaunay2D::new_triangle(int a, int b, int c) {
    int t;
    if (!free_.empty()) {
        t = free_.back();
        free_.pop_back();
    } else {
        t = static_cast<int>(tris_.size());
        tris_.push_back({});
        mark_.push_back(0);
    }
    tris_[t] = {{a, b, c}, {-1, -1, -1}, true};
    mark_[t] = 0;
    return t;
}

bool Delaunay2D::conflicts(int t, int p) const {
    const Triangle& tr = tris_[t];
    const Vec2& q = pts_[p];
    for (int k = 0; k < 3; ++k) {
        if (tr.v[k] != kInfinite) continue;
        // Ghost (inf, a, b): the outside of hull edge a->b is on its left.
        int a = tr.v[next3(k)], b = tr.v[prev3(k)];
        int o = orient2d(pts_[a], pts_[b], q);
        if (o > 0) return true;
        return o == 0 && strictly_between(pts_[a], pts_[b], q);
    }
    int a = tr.v[0], b = tr.v[1], c = tr.v[2];
    return incircle_sos(pts_[a], pts_[b], pts_[c], q, ids_[a], ids_[b], ids_[c], ids_[p]) > 0;
}

int Delaunay2D::locate_scan(int p) const {
    // Loop vertices arrive in angular order, so the next one's cavity usually touches the
    // fan the previous insertion made; try that first.
    for (const Edge& e : fan_)
        if (conflicts(e.fresh, p)) return e.fresh;
    for (int t = static_cast<int>(tris_.size()) - 1; t >= 0; --t)
        if (tris_[t].alive && conflicts(t, p)) return t;
    return -1;
}

int Delaunay2D::locate_walk(int p) {
    int t = last_;
    if (t < 0 || t >= static_cast<int>(tris_.size()) || !tris_[t].alive) t = locate_scan(p);
    const Vec2& q = pts_[p];
    // Visibility walk with a random first edge, which rules out cycling.
    for (size_t guard = 0; guard < 4 * tris_.size() + 16; ++guard) {
        const Triangle& tr = tris_[t];
        if (tr.v[0] == kInfinite || tr.v[1] == kInfinite || tr.v[2] == kInfinite)
            return conflicts(t, p) ? t : locate_scan(p);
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
    for (int k = 0; k < 3; ++k) {
        int v = tris_[seed].v[k];
        if (v != kInfinite && same_point(pts_[v], pts_[p])) return false;
    }
    // Grow the cavity breadth first: every triangle in conflict with p, connected to the
    // seed. cavity_ is both the queue and the result.
    ++stamp_;
    cavity_.clear();
    cavity_.push_back(seed);
    mark_[seed] = stamp_;
    for (size_t i = 0; i < cavity_.size(); ++i) {
        const Triangle& tr = tris_[cavity_[i]];
        for (int k = 0; k < 3; ++k) {
            int n = tr.nb[k];
            if (mark_[n] == stamp_) continue;
            if (conflicts(n, p)) {
                mark_[n] = stamp_;
                cavity_.push_back(n);
            }
        }
    }
    // The cavity's boundary edges, read before any cavity slot is overwritten.
    fan_.clear();
    for (int t : cavity_) {
        const Triangle& tr = tris_[t];
        for (int i = 0; i < 3; ++i) {
            int n = tr.nb[i];
            if (mark_[n] == stamp_) continue;
            int a = tr.v[next3(i)], b = tr.v[prev3(i)];
            if (a != kInfinite && same_point(pts_[a], pts_[p])) return false;
            const Triangle& nn = tris_[n];
            int back = nn.nb[0] == t ? 0 : nn.nb[1] == t ? 1 : 2;
            fan_.push_back({a, b, n, back, -1});
        }
    }
    // A disk of c triangles has c + 2 boundary edges: the fan reuses the cavity's slots
    // and takes two more.
    for (size_t k = 0; k < fan_.size(); ++k) {
        Edge& e = fan_[k];
        int nt;
        if (k < cavity_.size()) {
            nt = cavity_[k];
            tris_[nt] = {{e.a, e.b, p}, {-1, -1, e.outside}, true};
        } else {
            nt = new_triangle(e.a, e.b, p);
            tris_[nt].nb[2] = e.outside;
        }
        tris_[e.outside].nb[e.back] = nt;
        e.fresh = nt;
        start_at_[e.a + 1] = nt;
    }
    for (size_t k = fan_.size(); k < cavity_.size(); ++k) {
        tris_[cavity_[k]].alive = false;
        free_.push_back(cavity_[k]);
    }
    // Around p: the fan triangle (a, b, p) meets (b, c, p) across b-p.
    last_ = -1;
    for (const Edge& e : fan_) {
        int next = start_at_[e.b + 1];
        tris_[e.fresh].nb[0] = next;
        tris_[next].nb[1] = e.fresh;
        if (e.a != kInfinite && e.b != kInfinite) last_ = e.fresh;
    }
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
    pts_ = points;
    ids_ = ids;
    tris_.clear();
    free_.clear();
    mark_.clear();
    fan_.clear();
    stamp_ = 0;
    const int n = static_cast<int>(order.size());
    start_at_.resize(points.size() + 1);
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
    int t0 = new_triangle(a, b, c);
    int g0 = new_triangle(c, b, kInfinite); // across b-c
    int g1 = new_triangle(a, c, kInfinite); // across c-a
    int g2 = new_triangle(b, a, kInfinite); // across a-b
    tris_[t0].nb = {g0, g1, g2};
    // Ghost (x, y, inf): nb[2] is the finite side; nb[0] across y-inf, nb[1] across inf-x.
    tris_[g0].nb = {g2, g1, t0};
    tris_[g1].nb = {g0, g2, t0};
    tris_[g2].nb = {g1, g0, t0};
    last_ = t0;

    for (int k = 1; k < n; ++k) {
        if (k == k1 || k == k2) continue;
        if (!insert(order[k], locate)) {
            tris_.clear();
            return false;
        }
    }
    return true;
}

void Delaunay2D::finite_triangles(std::vector<std::array<int, 3>>& out) const {
    out.clear();
    for (const Triangle& t : tris_)
        if (t.alive && t.v[0] != kInfinite && t.v[1] != kInfinite && t.v[2] != kInfinite)
            out.push_back(t.v);
}

namespace {

// Hilbert index of (x, y) on a 2^16 grid (the classic rotate-and-reflect formulation).
uint32_t hilbert_index(uint32_t x, uint32_t y) {
    uint32_t d = 0;
    for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
        uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
        d += s * s * ((3 * rx) ^ ry);
        if (ry == 0) {
            if (rx == 1) {
                x = s - 1 - x;
                y = s - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

} // namespace

void hilbert_order(std::span<const Vec2> points, std::vector<int>& order) {
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const Vec2& p : points) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    double span = std::max(hi_x - lo_x, hi_y - lo_y);
    double scale = span > 0 ? 65535.0 / span : 0.0;
    std::vector<std::pair<uint32_t, int>> keyed(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        auto gx = static_cast<uint32_t>((points[i].x - lo_x) * scale);
        auto gy = static_cast<uint32_t>((points[i].y - lo_y) * scale);
        keyed[i] = {hilbert_index(gx, gy), static_cast<int>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    order.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        order[i] = keyed[i].second;
}

} // namespace decimo
