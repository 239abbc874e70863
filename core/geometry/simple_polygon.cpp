#include "geometry/simple_polygon.hpp"

#include <algorithm>
#include <vector>

namespace decimo {

namespace {

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
    // p collinear with a-b: inside the closed box of the segment.
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
    int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Consecutive edges a-b and b-c overlap beyond b only if they fold back on a line.
bool folds_back(const Vec2& a, const Vec2& b, const Vec2& c) {
    return orient2d(a, b, c) == 0 && (a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y) > 0;
}

} // namespace

bool is_simple_polygon(std::span<const Vec2> p) {
    const size_t n = p.size();
    if (n < 3) return false;
    for (size_t i = 0; i < n; ++i) {
        const Vec2 &a = p[(i + n - 1) % n], &b = p[i];
        if ((a.x == b.x && a.y == b.y) || folds_back(a, b, p[(i + 1) % n])) return false;
    }
    // Sweep in x: only edges whose x ranges overlap can meet.
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i)
        order[i] = i;
    auto lo = [&](size_t e) { return std::min(p[e].x, p[(e + 1) % n].x); };
    auto hi = [&](size_t e) { return std::max(p[e].x, p[(e + 1) % n].x); };
    std::sort(order.begin(), order.end(), [&](size_t l, size_t r) { return lo(l) < lo(r); });
    std::vector<size_t> active;
    for (size_t e : order) {
        size_t kept = 0;
        for (size_t f : active) {
            if (hi(f) < lo(e)) continue; // ended before this one starts
            active[kept++] = f;
            bool adjacent = (f + 1) % n == e || (e + 1) % n == f;
            if (!adjacent && segments_meet(p[e], p[(e + 1) % n], p[f], p[(f + 1) % n]))
                return false;
        }
        active.resize(kept);
        active.push_back(e);
    }
    return true;
}

} // namespace decimo
