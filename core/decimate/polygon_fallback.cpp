#include "decimate/polygon_fallback.hpp"

#include "geometry/simple_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace decimo {

namespace {

// Vertices of the polygon bucketed in a uniform grid of about one vertex per cell, so
// that the ear test looks at the vertices near the ear, not at all of them.
struct VertexGrid {
    double x0 = 0, y0 = 0, inv = 1;
    int side = 1;
    std::vector<int> start, items; // cell c holds items[start[c] .. start[c + 1])

    VertexGrid(std::span<const Vec2> p) {
        const int n = static_cast<int>(p.size());
        double x1 = p[0].x, y1 = p[0].y;
        x0 = x1, y0 = y1;
        for (const Vec2& q : p) {
            x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
            x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
        side = std::max(1, static_cast<int>(std::sqrt(double(n))));
        const double extent = std::max(x1 - x0, y1 - y0);
        inv = extent > 0 ? side / extent : 1;
        start.assign(side * side + 1, 0);
        for (const Vec2& q : p)
            ++start[cell(q) + 1];
        for (size_t c = 1; c < start.size(); ++c)
            start[c] += start[c - 1];
        items.resize(n);
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (int i = 0; i < n; ++i)
            items[fill[cell(p[i])]++] = i;
    }
    int coord(double v, double origin) const {
        return std::clamp(static_cast<int>((v - origin) * inv), 0, side - 1);
    }
    int cell(const Vec2& q) const { return coord(q.y, y0) * side + coord(q.x, x0); }
    // Calls f(i) for every vertex in the cells that overlap the box; stops when f is true.
    template <class F> bool any_in_box(double xl, double yl, double xh, double yh, F&& f) const {
        const int cx0 = coord(xl, x0), cx1 = coord(xh, x0), cy0 = coord(yl, y0),
                  cy1 = coord(yh, y0);
        for (int cy = cy0; cy <= cy1; ++cy)
            for (int cx = cx0; cx <= cx1; ++cx) {
                const int c = cy * side + cx;
                for (int k = start[c]; k < start[c + 1]; ++k)
                    if (f(items[k])) return true;
            }
        return false;
    }
};

// Ear clipping in rounds: each round walks the ring once and clips every ear whose
// neighbours were not touched in that round, so ears grow evenly (a fan from one vertex
// would make every later ear span the whole polygon, and its test every vertex).
bool clip_ears(std::span<const Vec2> p, std::vector<std::array<int, 3>>& out) {
    const int n = static_cast<int>(p.size());
    std::vector<int> prev(n), next(n), touched(n, -1);
    std::vector<char> alive(n, 1);
    for (int i = 0; i < n; ++i)
        prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
    const VertexGrid grid(p);
    auto is_ear = [&](int b) {
        const int a = prev[b], c = next[b];
        if (orient2d(p[a], p[b], p[c]) <= 0) return false;
        const double xl = std::min({p[a].x, p[b].x, p[c].x}),
                     xh = std::max({p[a].x, p[b].x, p[c].x});
        const double yl = std::min({p[a].y, p[b].y, p[c].y}),
                     yh = std::max({p[a].y, p[b].y, p[c].y});
        // Blocked by any remaining vertex in the closed triangle.
        return !grid.any_in_box(xl, yl, xh, yh, [&](int q) {
            return alive[q] && q != a && q != b && q != c && orient2d(p[a], p[b], p[q]) >= 0 &&
                   orient2d(p[b], p[c], p[q]) >= 0 && orient2d(p[c], p[a], p[q]) >= 0;
        });
    };
    int remaining = n, start = 0;
    for (int round = 0; remaining > 3; ++round) {
        int clipped = 0, b = start, steps = remaining;
        for (int s = 0; s < steps && remaining > 3; ++s) {
            const int after = next[b];
            if (touched[b] != round && is_ear(b)) {
                const int a = prev[b], c = next[b];
                out.push_back({a, b, c});
                next[a] = c, prev[c] = a, alive[b] = 0;
                touched[a] = touched[c] = round;
                --remaining, ++clipped;
                start = c;
            }
            b = after;
        }
        if (clipped == 0) return false; // a simple polygon always has an ear; be safe anyway
    }
    const int a = start, b = next[a], c = next[b];
    if (orient2d(p[a], p[b], p[c]) <= 0) return false;
    out.push_back({a, b, c});
    return true;
}

// Directed polygon edge (a, b) -> the triangle that has it, for Lawson's flips. A dense
// table for the polygons a removal meets (a hash map's inserts and erases were most of the
// flips' time), a hash map beyond.
class EdgeOwners {
  public:
    explicit EdgeOwners(int n) : n_(n) {
        if (n <= kDense)
            dense_.assign(size_t(n) * n, -1);
        else
            sparse_.reserve(size_t(n) * 6);
    }
    void set(int a, int b, int t) {
        if (n_ <= kDense)
            dense_[size_t(a) * n_ + b] = t;
        else
            sparse_[key(a, b)] = t;
    }
    void erase(int a, int b) {
        if (n_ <= kDense)
            dense_[size_t(a) * n_ + b] = -1;
        else
            sparse_.erase(key(a, b));
    }
    int get(int a, int b) const { // -1: none
        if (n_ <= kDense) return dense_[size_t(a) * n_ + b];
        auto i = sparse_.find(key(a, b));
        return i == sparse_.end() ? -1 : i->second;
    }

  private:
    static constexpr int kDense = 128;
    static uint64_t key(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }
    int n_;
    std::vector<int> dense_;
    std::unordered_map<uint64_t, int> sparse_;
};

// Lawson flips from a queue of suspect edges until every interior edge is locally
// Delaunay (a constrained Delaunay triangulation: polygon edges are never flipped).
// Returns false if the budget runs out.
bool flip_to_delaunay(std::span<const Vec2> p, std::span<const int64_t> ids,
                      std::vector<std::array<int, 3>>& tris) {
    const int n = static_cast<int>(p.size());
    EdgeOwners owner(n);
    std::vector<std::array<int, 2>> queue;
    for (size_t t = 0; t < tris.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = tris[t][k], b = tris[t][(k + 1) % 3];
            owner.set(a, b, static_cast<int>(t));
            if (a < b) queue.push_back({a, b});
        }
    auto is_polygon_edge = [n](int a, int b) { return b == (a + 1) % n || a == (b + 1) % n; };
    auto third = [&](int t, int a, int b) {
        for (int k = 0; k < 3; ++k)
            if (tris[t][k] != a && tris[t][k] != b) return tris[t][k];
        return -1;
    };
    // Lawson's flips number O(n^2) at worst but a few per edge in practice; past the
    // budget the polygon is declared unsolved rather than left half flipped as a success.
    long long budget = 32LL * n + 1024;
    while (!queue.empty()) {
        auto [a, b] = queue.back();
        queue.pop_back();
        if (is_polygon_edge(a, b)) continue;
        const int t1 = owner.get(a, b), t2 = owner.get(b, a);
        if (t1 < 0 || t2 < 0) continue; // flipped away meanwhile
        const int c = third(t1, a, b), d = third(t2, a, b);
        if (incircle_sos(p[a], p[b], p[c], p[d], ids[a], ids[b], ids[c], ids[d]) <= 0 ||
            orient2d(p[c], p[a], p[d]) <= 0 || orient2d(p[d], p[b], p[c]) <= 0)
            continue;
        if (--budget < 0) return false;
        // (a, b, c) and (b, a, d) become (c, a, d) and (d, b, c).
        tris[t1] = {c, a, d};
        tris[t2] = {d, b, c};
        owner.erase(a, b);
        owner.erase(b, a);
        owner.set(a, d, t1), owner.set(d, c, t1), owner.set(c, a, t1);
        owner.set(d, b, t2), owner.set(b, c, t2), owner.set(c, d, t2);
        queue.insert(queue.end(), {{a, d}, {d, b}, {b, c}, {c, a}});
    }
    return true;
}

} // namespace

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
    if (!clip_ears(p, out) || !flip_to_delaunay(p, ids, out)) {
        out.clear();
        return false;
    }
    return true;
}

} // namespace decimo
