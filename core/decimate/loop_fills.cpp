#include "decimate/loop_fills.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

void fan_fill(int n, int apex, std::vector<std::array<int, 3>>& out) {
    out.clear();
    for (int k = 1; k + 1 < n; ++k)
        out.push_back({apex, (apex + k) % n, (apex + k + 1) % n});
}

namespace {

// The smallest angle's cosine from the squared sides and the squared cross product of two
// of them: the smallest angle is opposite the shortest side, and the law of cosines gives
// it; a degenerate triangle counts as the worst.
double smallest_angle_cos(double ab, double bc, double ca, double cross2) {
    double opposite = ab, s1 = bc, s2 = ca;
    if (bc < opposite) opposite = bc, s1 = ab, s2 = ca;
    if (ca < opposite) opposite = ca, s1 = ab, s2 = bc;
    const double den = 2 * std::sqrt(s1 * s2);
    if (!(den > 0)) return 1;
    if (!(cross2 > 0)) return 1;
    return std::clamp((s1 + s2 - opposite) / den, -1.0, 1.0);
}

} // namespace

double smallest_angle_cos(const Vec3& a, const Vec3& b, const Vec3& c) {
    return smallest_angle_cos((b - a).sqrnorm(), (c - b).sqrnorm(), (a - c).sqrnorm(),
                              OpenMesh::cross(b - a, c - a).sqrnorm());
}

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
    return std::acos(smallest_angle_cos(a, b, c)) * (180.0 / M_PI);
}

namespace {

// best_shape_fill of polygon p, its triangles appended to out with each index i written
// as (from + i) % wrap: p may be an arc of a longer loop.
void append_best_shape(std::span<const Vec3> p, int from, int wrap,
                       std::vector<std::array<int, 3>>& out, std::vector<double>& scratch) {
    const int n = static_cast<int>(p.size());
    if (n < 3 || n > kMaxShapeLoop) return;
    if (n == 3) { // one way (the arcs fill_around leaves are mostly this)
        out.push_back({from % wrap, (from + 1) % wrap, (from + 2) % wrap});
        return;
    }
    // For the sub-polygon i..j (j > i + 1, closed by the chord i-j): the best smallest
    // angle, the sum that breaks ties, and the apex k of the triangle (i, k, j). Angles are
    // measured as minus their cosine (increasing with the angle): no arc cosine for the
    // n^3 / 6 triangles.
    // Every entry read below is written first: no need to clear what the last call left.
    if (scratch.size() < static_cast<size_t>(4) * n * n)
        scratch.resize(static_cast<size_t>(4) * n * n);
    auto worst = [&](int i, int j) -> double& { return scratch[(size_t(i) * n + j) * 3]; };
    auto total = [&](int i, int j) -> double& { return scratch[(size_t(i) * n + j) * 3 + 1]; };
    auto apex = [&](int i, int j) -> double& { return scratch[(size_t(i) * n + j) * 3 + 2]; };
    // The squared sides, once per pair instead of three per triangle (p_j - p_i is
    // p_i - p_j negated, so one square serves both ways and the angles come out the same).
    double* side2 = scratch.data() + size_t(3) * n * n;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            side2[i * n + j] = side2[j * n + i] = (p[j] - p[i]).sqrnorm();
    for (int i = 0; i + 1 < n; ++i)
        worst(i, i + 1) = 1, total(i, i + 1) = 0; // an edge: no angle, nothing to lose
    for (int len = 2; len < n; ++len)
        for (int i = 0; i + len < n; ++i) {
            const int j = i + len;
            double best_w = -INFINITY, best_s = -INFINITY;
            int best_k = i + 1;
            for (int k = i + 1; k < j; ++k) {
                const double q =
                    -smallest_angle_cos(side2[i * n + k], side2[k * n + j], side2[j * n + i],
                                        OpenMesh::cross(p[k] - p[i], p[j] - p[i]).sqrnorm());
                const double w = std::min({worst(i, k), worst(k, j), q});
                const double s = total(i, k) + total(k, j) + q;
                if (w > best_w || (w == best_w && s > best_s)) best_w = w, best_s = s, best_k = k;
            }
            worst(i, j) = best_w, total(i, j) = best_s, apex(i, j) = best_k;
        }
    // Unwind from the whole polygon 0..n-1; each sub-polygon pushes at most two.
    std::array<int, 2> todo[2 * kMaxShapeLoop];
    int top = 0;
    todo[top++] = {0, n - 1};
    while (top) {
        const auto [i, j] = todo[--top];
        if (j - i < 2) continue;
        const int k = static_cast<int>(apex(i, j));
        out.push_back({(from + i) % wrap, (from + k) % wrap, (from + j) % wrap});
        todo[top++] = {i, k};
        todo[top++] = {k, j};
    }
}

} // namespace

void best_shape_fill(std::span<const Vec3> p, std::vector<std::array<int, 3>>& out,
                     std::vector<double>& scratch) {
    out.clear();
    append_best_shape(p, 0, static_cast<int>(p.size()), out, scratch);
}

void fill_around(std::span<const Vec3> p, const std::array<int, 3>& t,
                 std::vector<std::array<int, 3>>& out, std::vector<double>& scratch) {
    const int n = static_cast<int>(p.size());
    out.clear();
    out.push_back(t);
    Vec3 arc[kMaxShapeLoop];
    for (int e = 0; e < 3; ++e) {
        const int from = t[e], to = t[(e + 1) % 3];
        const int len = (to - from + n) % n; // the arc's edges, closed by the chord to-from
        if (len < 2) continue;
        for (int k = 0; k <= len; ++k)
            arc[k] = p[(from + k) % n];
        append_best_shape(std::span<const Vec3>(arc, len + 1), from, n, out, scratch);
    }
}

} // namespace decimo
