// The constrained fallback for a hole the local Delaunay tessellation cannot fill (a loop
// edge missing, typically on non-Delaunay input): if the projected loop is a simple
// polygon, ear-clip it and then flip interior edges until every one is locally Delaunay
// inside the hole (a constrained Delaunay triangulation of the polygon). Exact predicates
// throughout; ties broken by the same symbolic perturbation as the Delaunay path.
//
// Cost: about d log d for the loops of a mesh (ears are clipped in rounds so that they stay
// small, the ear test looks only at vertices in a grid around the ear, flips go through a
// queue of suspect edges); a vertex of degree 10000 takes milliseconds.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// Triangulates a simple counter-clockwise polygon; returns false if it is not simple, not
// counter-clockwise, or if the flips do not settle within their budget (then nothing is
// claimed). Output triangles index into poly, counter-clockwise.
bool triangulate_polygon(std::span<const Vec2> poly, std::span<const int64_t> ids,
                         std::vector<std::array<int, 3>>& out);

} // namespace decimo
