#include "geometry/curve_keys.hpp"

#include <array>

namespace decimo {

// The classic rotate-and-reflect formulation, with the rotation and reflection kept as two
// bits of state rather than applied to x and y: no branch on the bits, 4x faster on random
// points (a tenth of the parallel rounds' setup on a 1M-vertex disk).
uint32_t hilbert_index(uint32_t x, uint32_t y) {
    uint32_t d = 0, swap = 0, flip = 0; // the lower bits are read swapped and complemented
    for (int k = 15; k >= 0; --k) {
        const uint32_t bx = (x >> k) & 1, by = (y >> k) & 1;
        const uint32_t rx = ((bx & ~swap) | (by & swap)) ^ flip;
        const uint32_t ry = ((by & ~swap) | (bx & swap)) ^ flip;
        d = d << 2 | ((3 * rx) ^ ry);
        const uint32_t turn = ry ^ 1; // quadrants 0 and 3 turn the rest of the curve
        flip ^= turn & rx;
        swap ^= turn;
    }
    return d;
}

uint32_t morton_index(uint32_t x, uint32_t y, uint32_t z) {
    auto spread = [](uint32_t v) {
        v &= 0x3ff;
        v = (v | v << 16) & 0x30000ff;
        v = (v | v << 8) & 0x300f00f;
        v = (v | v << 4) & 0x30c30c3;
        v = (v | v << 2) & 0x9249249;
        return v;
    };
    return spread(x) | spread(y) << 1 | spread(z) << 2;
}

void hilbert_keys(std::span<const Vec2> points, std::vector<uint32_t>& key) {
    hilbert_keys(
        points.size(),
        [&](size_t i) {
            return std::array<double, 2>{points[i].x, points[i].y};
        },
        key);
}

void morton_keys(std::span<const Vec3d> points, std::vector<uint32_t>& key) {
    morton_keys(
        points.size(),
        [&](size_t i) {
            return std::array<double, 3>{points[i].x, points[i].y, points[i].z};
        },
        key);
}

} // namespace decimo
