// Whether a closed polygon is simple: no two non-adjacent edges meet (not even at a
// point), no vertex repeats, no two consecutive edges fold back onto each other. Exact
// predicates; an x-sweep so that only edges whose x ranges overlap are compared (about
// n log n for the loops of a mesh, n^2 only for pathological zig-zags).
#pragma once

#include "geometry/predicates.hpp"

#include <span>

namespace decimo {

bool is_simple_polygon(std::span<const Vec2> polygon);

} // namespace decimo
