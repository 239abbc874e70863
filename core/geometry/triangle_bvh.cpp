#include "geometry/triangle_bvh.hpp"

#include "geometry/vec3d_ops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace decimo {

namespace {

Vec3d axpy(const Vec3d& a, double s, const Vec3d& d) { // a + s d
    return {a.x + s * d.x, a.y + s * d.y, a.z + s * d.z};
}
double norm2(const Vec3d& a) {
    return dot(a, a);
}

constexpr int kLeafSize = 4;

} // namespace

double point_triangle_distance2(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    // Ericson, Real-Time Collision Detection 5.1.5: closest point by Voronoi regions.
    const Vec3d ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return norm2(ap);
    const Vec3d bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return norm2(bp);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm2(sub(p, axpy(a, d1 / (d1 - d3), ab)));
    const Vec3d cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return norm2(cp);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm2(sub(p, axpy(a, d2 / (d2 - d6), ac)));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return norm2(sub(p, axpy(b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), sub(c, b))));
    const double denom = 1.0 / (va + vb + vc);
    return norm2(sub(p, axpy(axpy(a, vb * denom, ab), vc * denom, ac)));
}

TriangleBvh::TriangleBvh(std::vector<Vec3d> points, std::vector<std::array<int, 3>> triangles)
    : points_(std::move(points)), triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
    // Built over indices, then the triangles put in the leaves' order, remembering where
    // each came from.
    input_.resize(triangles_.size());
    std::iota(input_.begin(), input_.end(), 0);
    std::vector<Vec3d> corner_sums(triangles_.size()); // each triangle's, to split by
    for (size_t t = 0; t < triangles_.size(); ++t) {
        const Vec3d &a = points_[triangles_[t][0]], &b = points_[triangles_[t][1]],
                    &c = points_[triangles_[t][2]];
        corner_sums[t] = {a.x + b.x + c.x, a.y + b.y + c.y, a.z + b.z + c.z};
    }
    build(0, static_cast<int>(triangles_.size()), corner_sums);
    std::vector<std::array<int, 3>> sorted(triangles_.size());
    for (size_t i = 0; i < sorted.size(); ++i)
        sorted[i] = triangles_[input_[i]];
    triangles_ = std::move(sorted);
}

int TriangleBvh::build(int first, int count, const std::vector<Vec3d>& corner_sums) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    Vec3d lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (int t = first; t < first + count; ++t)
        for (int v : triangles_[input_[t]]) {
            const Vec3d& p = points_[v];
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
    nodes_[id].lo = lo;
    nodes_[id].hi = hi;
    if (count <= kLeafSize) {
        nodes_[id].first = first;
        nodes_[id].count = count;
        return id;
    }
    // Median split of the centroids along the box's longest axis.
    const Vec3d ext = sub(hi, lo);
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    const double Vec3d::*along = axis == 0 ? &Vec3d::x : axis == 1 ? &Vec3d::y : &Vec3d::z;
    const int half = count / 2;
    std::nth_element(input_.begin() + first, input_.begin() + first + half,
                     input_.begin() + first + count,
                     [&](int a, int b) { return corner_sums[a].*along < corner_sums[b].*along; });
    const int left = build(first, half, corner_sums);
    const int right = build(first + half, count - half, corner_sums);
    nodes_[id].count = 0;
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
}

double TriangleBvh::nearest2(const Vec3d& p, double bound2, double enough2, int* hint) const {
    if (nodes_.empty()) return bound2;
    double best = bound2;
    int best_t = -1;
    auto visit = [&](int t) {
        const auto& q = triangles_[t];
        const double d2 = point_triangle_distance2(p, points_[q[0]], points_[q[1]], points_[q[2]]);
        if (d2 < best) best = d2, best_t = t;
    };
    int tried = -1; // the hint, visited already
    if (hint && *hint >= 0 && *hint < static_cast<int>(triangles_.size())) {
        visit(tried = *hint);
        if (best <= enough2) return best;
    }
    // Each entry keeps its box's distance, computed once when its parent ordered it.
    struct Pending {
        int node;
        double d2;
    };
    Pending stack[128];
    int top = 0;
    stack[top++] = {0, box_distance2(p, nodes_[0].lo, nodes_[0].hi)};
    while (top) {
        const Pending e = stack[--top];
        if (e.d2 >= best) continue;
        const Node& n = nodes_[e.node];
        if (n.count) {
            for (int t = n.first; t < n.first + n.count; ++t)
                if (t != tried) visit(t);
            if (best <= enough2) break;
            continue;
        }
        // Nearer child last, so it is popped first and tightens the bound sooner.
        const Node &l = nodes_[n.left], &r = nodes_[n.right];
        const double dl = box_distance2(p, l.lo, l.hi), dr = box_distance2(p, r.lo, r.hi);
        if (dl <= dr) {
            if (dr < best) stack[top++] = {n.right, dr};
            if (dl < best) stack[top++] = {n.left, dl};
        } else {
            if (dl < best) stack[top++] = {n.left, dl};
            if (dr < best) stack[top++] = {n.right, dr};
        }
    }
    if (hint && best_t >= 0) *hint = best_t;
    return best;
}

} // namespace decimo
