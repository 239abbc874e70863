#include "geometry/curve_keys.hpp"

#include <array>
#include <utility>

namespace decimo {

// The classic rotate-and-reflect formulation.
uint32_t hilbert_index(uint32_t x, uint32_t y) {
    uint32_t d = 0;
    for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
        uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
        d += s * s * ((3 * rx) ^ ry);
        if (ry == 0) {
            if (rx == 1) {
                x = s - 1 - x;
                y = s - 1 - y;
            }
            std::swap(x, y);
        }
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
