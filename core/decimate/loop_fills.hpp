// Other ways to fill the hole a removal leaves, beside the thesis's local Delaunay: the
// fans (each is the half-edge collapse of the removed vertex onto one loop vertex, what
// meshoptimizer and OpenMesh's decimaters do) and the best-shaped triangulation of the
// loop. Triangles index the polygon's vertices 0..n-1, counter-clockwise.
#pragma once

#include "mesh/tri_mesh.hpp"

#include <array>
#include <span>
#include <vector>

namespace decimo {

// The fan of n - 2 triangles from vertex apex.
void fan_fill(int n, int apex, std::vector<std::array<int, 3>>& out);

// The longest loop best_shape_fill takes (the decimator uses it on loops up to 12).
constexpr int kMaxShapeLoop = 64;

// The triangulation whose smallest 3D angle is largest (ties: the largest sum of the
// triangles' smallest angles), by dynamic programming over the polygon's diagonals,
// O(n^3) time and O(n^2) memory. scratch is reused between calls.
void best_shape_fill(std::span<const Vec3> polygon, std::vector<std::array<int, 3>>& out,
                     std::vector<double>& scratch);

// A fill of the loop p holding triangle t (loop indices, increasing): t, and the
// best-shaped triangulation (best_shape_fill) of each of the three arcs t cuts off. For a
// criterion priced by one triangle (Criterion::cheapest_triangle) this is the least-cost
// fill the dynamic programming over the polygon would find, and the best-shaped of
// those, at the price of three small programs.
void fill_around(std::span<const Vec3> p, const std::array<int, 3>& t,
                 std::vector<std::array<int, 3>>& out, std::vector<double>& scratch);

// The smallest interior angle of triangle abc, in degrees (0 for a degenerate one), and
// its cosine (1 for a degenerate one), which orders angles without an arc cosine.
double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);
double smallest_angle_cos(const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace decimo
