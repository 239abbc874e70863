#include "geometry/curve_keys.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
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
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const Vec2& p : points) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    const double span = std::max(hi_x - lo_x, hi_y - lo_y);
    const double scale = span > 0 ? 65535.0 / span : 0.0;
    key.resize(points.size());
    tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
        key[i] = hilbert_index(static_cast<uint32_t>((points[i].x - lo_x) * scale),
                               static_cast<uint32_t>((points[i].y - lo_y) * scale));
    });
}

void morton_keys(std::span<const Vec3d> points, std::vector<uint32_t>& key) {
    Vec3d lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (const auto& p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const double span = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double scale = span > 0 ? 1023.0 / span : 0;
    key.resize(points.size());
    tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
        const Vec3d& p = points[i];
        key[i] = morton_index(static_cast<uint32_t>((p.x - lo.x) * scale),
                              static_cast<uint32_t>((p.y - lo.y) * scale),
                              static_cast<uint32_t>((p.z - lo.z) * scale));
    });
}

} // namespace decimo
