// Keys along space-filling curves: sorting by them gives coherent insertion and candidate
// orders, and a range of them is a compact patch (the spatial parts of parallel rounds).
#pragma once

#include "geometry/predicates.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// The lower corner of the points' bounding box and its largest side, over the first
// `dims` coordinates, in parallel.
struct Box {
    double lo[3];
    double span;
};
template <class Point> Box bounding_box(size_t n, int dims, Point&& point) {
    struct Range {
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    };
    const Range r = tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, n), Range{},
        [&](const tbb::blocked_range<size_t>& b, Range r) {
            for (size_t i = b.begin(); i < b.end(); ++i) {
                const auto& p = point(i);
                for (int k = 0; k < dims; ++k)
                    r.lo[k] = std::min(r.lo[k], double(p[k])),
                    r.hi[k] = std::max(r.hi[k], double(p[k]));
            }
            return r;
        },
        [&](Range a, const Range& b) {
            for (int k = 0; k < dims; ++k)
                a.lo[k] = std::min(a.lo[k], b.lo[k]), a.hi[k] = std::max(a.hi[k], b.hi[k]);
            return a;
        });
    Box box{{r.lo[0], r.lo[1], r.lo[2]}, 0};
    for (int k = 0; k < dims; ++k)
        box.span = std::max(box.span, r.hi[k] - r.lo[k]);
    return box;
}

// Hilbert index of (x, y) on a 2^16 grid.
uint32_t hilbert_index(uint32_t x, uint32_t y);
// Morton (Z-order) index of (x, y, z) on a 2^10 grid.
uint32_t morton_index(uint32_t x, uint32_t y, uint32_t z);

// Per point, its key on a grid over the points' bounding cube: Hilbert in the plane,
// Morton in space. `point(i)` gives point i of n (x, y[, z] by operator[]), so callers need
// not copy their positions. Computed in parallel (oneTBB); the keys do not depend on the
// threads.
// key[i] = index(grid coordinates of point i), the grid `cells` wide over the bounding
// cube of the points' first `dims` coordinates.
template <int dims, class Point, class Index>
void grid_keys(size_t n, Point&& point, double cells, Index&& index, std::vector<uint32_t>& key) {
    const Box box = bounding_box(n, dims, point);
    const double scale = box.span > 0 ? cells / box.span : 0.0;
    key.resize(n);
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
        const auto& p = point(i);
        uint32_t g[3] = {0, 0, 0};
        for (int k = 0; k < dims; ++k)
            g[k] = static_cast<uint32_t>((p[k] - box.lo[k]) * scale);
        key[i] = index(g[0], g[1], g[2]);
    });
}
template <class Point> void hilbert_keys(size_t n, Point&& point, std::vector<uint32_t>& key) {
    grid_keys<2>(
        n, point, 65535.0, [](uint32_t x, uint32_t y, uint32_t) { return hilbert_index(x, y); },
        key);
}
template <class Point> void morton_keys(size_t n, Point&& point, std::vector<uint32_t>& key) {
    grid_keys<3>(n, point, 1023.0, morton_index, key);
}
void hilbert_keys(std::span<const Vec2> points, std::vector<uint32_t>& key);
void morton_keys(std::span<const Vec3d> points, std::vector<uint32_t>& key);

} // namespace decimo
