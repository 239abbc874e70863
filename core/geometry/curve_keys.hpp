// Keys along space-filling curves: sorting by them gives coherent insertion and candidate
// orders, and a range of them is a compact patch (the spatial parts of parallel rounds).
#pragma once

#include "geometry/predicates.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// Hilbert index of (x, y) on a 2^16 grid.
uint32_t hilbert_index(uint32_t x, uint32_t y);
// Morton (Z-order) index of (x, y, z) on a 2^10 grid.
uint32_t morton_index(uint32_t x, uint32_t y, uint32_t z);

// Per point, its key on a grid over the points' bounding cube: Hilbert in the plane,
// Morton in space. Computed in parallel (oneTBB); the keys do not depend on the threads.
void hilbert_keys(std::span<const Vec2> points, std::vector<uint32_t>& key);
void morton_keys(std::span<const Vec3d> points, std::vector<uint32_t>& key);

} // namespace decimo
