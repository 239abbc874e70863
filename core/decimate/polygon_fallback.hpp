// The constrained fallback for a hole the local Delaunay tessellation cannot fill (a loop
// edge missing, typically on non-Delaunay input): if the projected loop is a simple
// polygon, ear-clip it and then flip interior edges until every one is locally Delaunay
// inside the hole (a constrained Delaunay triangulation of the polygon). Exact predicates
// throughout; ties broken by the same symbolic perturbation as the Delaunay path.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// True if the closed polygon (vertices in order) has no two non-adjacent edges touching
// and no repeated vertex.
bool is_simple_polygon(std::span<const Vec2> poly);

// Triangulates a simple counter-clockwise polygon; returns false if it is not simple or
// not counter-clockwise. Output triangles index into poly, counter-clockwise.
bool triangulate_polygon(std::span<const Vec2> poly, std::span<const int64_t> ids,
                         std::vector<std::array<int, 3>>& out);

} // namespace decimo
