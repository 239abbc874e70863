#include "geometry/lowest_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace decimo {

namespace {

double cross(const double* a, const double* b) {
    return a[0] * b[1] - a[1] * b[0];
}

// The answer for triangle t (counter-clockwise, holding the origin): corners sorted, the
// origin's barycentrics from the three sub-triangles, clamped where rounding took one
// below zero on an edge.
void set_answer(const double (*r)[2], const double* e, const int* t, LowestTriangle& out) {
    int c[3] = {t[0], t[1], t[2]};
    double l[3] = {std::max(0.0, cross(r[t[1]], r[t[2]])), std::max(0.0, cross(r[t[2]], r[t[0]])),
                   std::max(0.0, cross(r[t[0]], r[t[1]]))};
    auto order = [&](int a, int b) {
        if (c[a] > c[b]) std::swap(c[a], c[b]), std::swap(l[a], l[b]);
    };
    order(0, 1), order(1, 2), order(0, 1);
    const double sum = l[0] + l[1] + l[2];
    out.value = 0;
    for (int k = 0; k < 3; ++k) {
        out.corner[k] = c[k];
        out.weight[k] = l[k] / sum;
        out.value += out.weight[k] * e[c[k]];
    }
}

// Every triple i < j < k in turn: for point lists that do not wind once round the
// origin, where the simplex has no triangle to start from, and for the rare walk that
// stalls on an edge.
bool every_triangle(const double (*r)[2], const double* e, int d, LowestTriangle& out) {
    double c[kLowestTriangleMaxPoints][kLowestTriangleMaxPoints];
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j < d; ++j)
            c[i][j] = cross(r[i], r[j]);
    // v is in (i, j, k) when C(i, j), C(j, k) and C(k, i) = -C(i, k) are all >= 0;
    // compared as cross multiplications, the weighted sum over W against the best so far.
    double best_num = 0, best_w = 0;
    int best[3] = {-1, -1, -1};
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j < d; ++j) {
            const double cij = c[i][j];
            if (cij < 0) continue;
            for (int k = j + 1; k < d; ++k) {
                const double cjk = c[j][k], cki = -c[i][k];
                if (cjk < 0 || cki < 0) continue;
                const double w = cij + cjk + cki;
                if (!(w > 0)) continue;
                const double num = cjk * e[i] + cki * e[j] + cij * e[k];
                if (best[0] < 0 || num * best_w < best_num * w)
                    best_num = num, best_w = w, best[0] = i, best[1] = j, best[2] = k;
            }
        }
    if (best[0] < 0) return false;
    set_answer(r, e, best, out);
    return true;
}

} // namespace

bool lowest_triangle_at_origin(const double (*r)[2], const double* e, int d, LowestTriangle& out) {
    if (d < 3 || d > kLowestTriangleMaxPoints) return false;
    // The walk starts from a triangle found by the points' angular order, so they must
    // wind exactly once round the origin, each step turning counter-clockwise by less than
    // half a turn: then each such step that crosses the positive x axis counts one turn.
    int turns = 0, low = 0;
    double top = e[0];
    for (int i = 0; i < d; ++i) {
        const int n = i + 1 == d ? 0 : i + 1;
        if (!(cross(r[i], r[n]) > 0)) return every_triangle(r, e, d, out);
        turns += r[i][1] < 0 && r[n][1] >= 0;
        if (e[i] < e[low]) low = i;
        top = std::max(top, e[i]);
    }
    if (turns != 1) return every_triangle(r, e, d, out);
    // Start: the lowest point a and the step (j, j + 1) that the ray from a through the
    // origin crosses. Then (a, j, j + 1) turns counter-clockwise and holds the origin.
    int j = low + 1 == d ? 0 : low + 1;
    for (int k = 0; k + 2 < d; ++k) {
        const int n = j + 1 == d ? 0 : j + 1;
        if (cross(r[low], r[n]) < 0) break;
        j = n;
    }
    int t[3] = {low, j, j + 1 == d ? 0 : j + 1};
    // A point below the plane by less than this is not below: rounding, or a tie. The
    // corners themselves lie on it within that, so they need no test of their own.
    const double tolerance = 1e-13 * top;
    for (int step = 0; step < 4 * d; ++step) {
        const double *p0 = r[t[0]], *p1 = r[t[1]], *p2 = r[t[2]];
        const double ux = p1[0] - p0[0], uy = p1[1] - p0[1];
        const double wx = p2[0] - p0[0], wy = p2[1] - p0[1];
        const double area = ux * wy - uy * wx;
        if (!(area > 0)) break;
        // The triangle's plane over the origin, e0 + g . (x - p0).
        const double de1 = e[t[1]] - e[t[0]], de2 = e[t[2]] - e[t[0]];
        const double gx = (de1 * wy - de2 * uy) / area, gy = (de2 * ux - de1 * wx) / area;
        const double base = e[t[0]] - gx * p0[0] - gy * p0[1];
        int enter = -1;
        double deepest = -tolerance;
        for (int m = 0; m < d; ++m) {
            const double below = e[m] - base - gx * r[m][0] - gy * r[m][1];
            if (below < deepest) deepest = below, enter = m;
        }
        if (enter < 0) {
            set_answer(r, e, t, out);
            return true;
        }
        // The ratio test: the corner whose weight reaches zero first as weight moves to
        // the entering point. It has a positive coordinate there, so the new triangle
        // keeps the orientation and holds the origin.
        const double* q = r[enter];
        const double a0[2] = {p0[0] - q[0], p0[1] - q[1]}, a1[2] = {p1[0] - q[0], p1[1] - q[1]},
                     a2[2] = {p2[0] - q[0], p2[1] - q[1]};
        const double beta[3] = {cross(a1, a2), cross(a2, a0), cross(a0, a1)};
        const double lambda[3] = {cross(p1, p2), cross(p2, p0), cross(p0, p1)};
        int leave = -1;
        double ratio = INFINITY;
        for (int k = 0; k < 3; ++k) // a coordinate <= 0 never passes: lambda >= 0
            if (std::max(0.0, lambda[k]) < ratio * beta[k])
                ratio = std::max(0.0, lambda[k]) / beta[k], leave = k;
        if (leave < 0) break;
        t[leave] = enter;
    }
    return every_triangle(r, e, d, out);
}

void triangle_at_origin(const double (*r)[2], const double* e, const std::array<int, 3>& corner,
                        LowestTriangle& out) {
    // The search's triangle is counter-clockwise and its corners, sorted, a rotation of it
    // (the points wind once round the origin in index order), so set_answer() takes the
    // same products in the same order.
    set_answer(r, e, corner.data(), out);
}

} // namespace decimo
