#include "decimate/polygon_fallback.hpp"

#include <algorithm>

namespace decimo {

namespace {

bool same(const Vec2& a, const Vec2& b) {
    return a.x == b.x && a.y == b.y;
}

// Closed segments a-b and c-d share a point.
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
    int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) { // r on closed segment p-q
        return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&
               std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
    };
    return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) ||
           (o4 == 0 && on(c, d, b));
}

} // namespace

bool is_simple_polygon(std::span<const Vec2> p) {
    const int n = static_cast<int>(p.size());
    if (n < 3) return false;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (same(p[i], p[j])) return false;
    for (int i = 0; i < n; ++i) {
        int i1 = (i + 1) % n;
        for (int j = i + 1; j < n; ++j) {
            int j1 = (j + 1) % n;
            if (j == i1 || j1 == i) {
                // Adjacent edges share a vertex; they must not fold back onto each other.
                int shared = j == i1 ? i1 : i;
                int a = j == i1 ? i : j, b = j == i1 ? j1 : i1;
                if (orient2d(p[a], p[shared], p[b]) == 0) {
                    const Vec2 &s = p[shared], &u = p[a], &w = p[b];
                    double dot = (u.x - s.x) * (w.x - s.x) + (u.y - s.y) * (w.y - s.y);
                    if (dot > 0) return false;
                }
                continue;
            }
            if (segments_touch(p[i], p[i1], p[j], p[j1])) return false;
        }
    }
    return true;
}

bool triangulate_polygon(std::span<const Vec2> p, std::span<const int64_t> ids,
                         std::vector<std::array<int, 3>>& out) {
    out.clear();
    const int n = static_cast<int>(p.size());
    if (!is_simple_polygon(p)) return false;
    double area2 = 0;
    for (int i = 0; i < n; ++i) {
        const Vec2 &a = p[i], &b = p[(i + 1) % n];
        area2 += a.x * b.y - a.y * b.x;
    }
    if (area2 <= 0) return false;

    // Ear clipping: O(n^2) tests per ear, fine for holes of a few dozen vertices.
    std::vector<int> ring(n);
    for (int i = 0; i < n; ++i)
        ring[i] = i;
    while (ring.size() > 3) {
        const int m = static_cast<int>(ring.size());
        bool clipped = false;
        for (int k = 0; k < m && !clipped; ++k) {
            int a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
            if (orient2d(p[a], p[b], p[c]) <= 0) continue;
            bool empty = true;
            for (int q : ring) {
                if (q == a || q == b || q == c) continue;
                if (orient2d(p[a], p[b], p[q]) >= 0 && orient2d(p[b], p[c], p[q]) >= 0 &&
                    orient2d(p[c], p[a], p[q]) >= 0) {
                    empty = false;
                    break;
                }
            }
            if (!empty) continue;
            out.push_back({a, b, c});
            ring.erase(ring.begin() + k);
            clipped = true;
        }
        if (!clipped) return false; // cannot happen for a simple polygon; be safe anyway
    }
    if (orient2d(p[ring[0]], p[ring[1]], p[ring[2]]) <= 0) return false;
    out.push_back({ring[0], ring[1], ring[2]});

    // Lawson flips on interior edges (edges not on the polygon) until locally Delaunay.
    auto is_polygon_edge = [n](int a, int b) { return (b == (a + 1) % n) || (a == (b + 1) % n); };
    const int t = static_cast<int>(out.size());
    for (int round = 0; round < 4 * n * n; ++round) {
        bool flipped = false;
        for (int i = 0; i < t && !flipped; ++i) {
            for (int e = 0; e < 3 && !flipped; ++e) {
                int a = out[i][e], b = out[i][(e + 1) % 3], c = out[i][(e + 2) % 3];
                if (is_polygon_edge(a, b)) continue;
                for (int j = 0; j < t && !flipped; ++j) {
                    if (j == i) continue;
                    for (int f = 0; f < 3; ++f) {
                        if (out[j][f] != b || out[j][(f + 1) % 3] != a) continue;
                        int d = out[j][(f + 2) % 3];
                        if (incircle_sos(p[a], p[b], p[c], p[d], ids[a], ids[b], ids[c], ids[d]) >
                                0 &&
                            orient2d(p[c], p[a], p[d]) > 0 && orient2d(p[d], p[b], p[c]) > 0) {
                            out[i] = {c, a, d};
                            out[j] = {d, b, c};
                            flipped = true;
                        }
                        break;
                    }
                }
            }
        }
        if (!flipped) break;
    }
    return true;
}

} // namespace decimo
