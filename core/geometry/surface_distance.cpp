#include "geometry/surface_distance.hpp"

#include "geometry/triangle_bvh.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace decimo {

namespace {

double triangle_area(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

// Sums of one block of work, combined in block order so the result does not depend on
// how the blocks were spread over threads.
struct Partial {
    double max = 0, sum = 0, sum2 = 0;
    long long area_samples = 0, vertices = 0;
};

// Triangles are sampled in fixed blocks, each with its own generator seeded by the block
// index: the same samples for any number of threads.
constexpr size_t kBlock = 4096;

OneSidedDistance one_side(const TriangleSurface& from, const TriangleBvh& to, long long samples,
                          uint64_t seed) {
    const size_t nt = from.triangles.size();
    std::vector<double> area(nt);
    double total = 0;
    for (size_t t = 0; t < nt; ++t) {
        const auto& q = from.triangles[t];
        area[t] = triangle_area(from.points[q[0]], from.points[q[1]], from.points[q[2]]);
        total += area[t];
    }
    const double per_area = total > 0 ? static_cast<double>(samples) / total : 0;
    const size_t tri_blocks = (nt + kBlock - 1) / kBlock;
    const size_t vert_blocks = (from.points.size() + kBlock - 1) / kBlock;
    std::vector<Partial> parts(tri_blocks + vert_blocks);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, parts.size()), [&](const auto& r) {
        for (size_t b = r.begin(); b != r.end(); ++b) {
            Partial& p = parts[b];
            auto add = [&](const Vec3d& x, bool vertex) {
                const double d = std::sqrt(to.nearest2(x, INFINITY));
                p.max = std::max(p.max, d);
                if (vertex) {
                    ++p.vertices;
                    return;
                }
                p.sum += d, p.sum2 += d * d, ++p.area_samples;
            };
            if (b >= tri_blocks) {
                const size_t first = (b - tri_blocks) * kBlock;
                for (size_t v = first; v < std::min(first + kBlock, from.points.size()); ++v)
                    add(from.points[v], true);
                continue;
            }
            std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + b);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            for (size_t t = b * kBlock; t < std::min((b + 1) * kBlock, nt); ++t) {
                // Expected count area * per_area, rounded at random so that the total is
                // right on average and small triangles still get their share.
                const double want = area[t] * per_area;
                long long k = static_cast<long long>(want);
                if (u(rng) < want - static_cast<double>(k)) ++k;
                const auto& q = from.triangles[t];
                const Vec3d &a = from.points[q[0]], &bb = from.points[q[1]], &c = from.points[q[2]];
                for (long long i = 0; i < k; ++i) {
                    double s = u(rng), w = u(rng);
                    if (s + w > 1) s = 1 - s, w = 1 - w;
                    add({a.x + s * (bb.x - a.x) + w * (c.x - a.x),
                         a.y + s * (bb.y - a.y) + w * (c.y - a.y),
                         a.z + s * (bb.z - a.z) + w * (c.z - a.z)},
                        false);
                }
            }
        }
    });
    OneSidedDistance out;
    double sum = 0, sum2 = 0;
    long long n = 0;
    for (const Partial& p : parts) {
        out.max = std::max(out.max, p.max);
        sum += p.sum, sum2 += p.sum2, n += p.area_samples;
        out.samples += p.area_samples + p.vertices;
    }
    out.mean = n ? sum / static_cast<double>(n) : 0;
    out.rms = n ? std::sqrt(sum2 / static_cast<double>(n)) : 0;
    return out;
}

} // namespace

double bounding_box_diagonal(const std::vector<Vec3d>& points) {
    if (points.empty()) return 0;
    Vec3d lo = points[0], hi = points[0];
    for (const Vec3d& p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                     (hi.z - lo.z) * (hi.z - lo.z));
}

DistanceReport surface_distance(const TriangleSurface& a, const TriangleSurface& b,
                                long long samples, uint64_t seed,
                                std::vector<double>* b_vertex_distance) {
    const TriangleBvh bvh_a(a.points, a.triangles), bvh_b(b.points, b.triangles);
    DistanceReport r;
    r.diagonal_a = bounding_box_diagonal(a.points);
    r.a_to_b = one_side(a, bvh_b, samples, seed);
    r.b_to_a = one_side(b, bvh_a, samples, seed + 1);
    if (b_vertex_distance) {
        b_vertex_distance->resize(b.points.size());
        tbb::parallel_for(size_t(0), b.points.size(), [&](size_t v) {
            (*b_vertex_distance)[v] = std::sqrt(bvh_a.nearest2(b.points[v], INFINITY));
        });
    }
    return r;
}

std::vector<double> triangle_distances(const TriangleSurface& from, const TriangleBvh& to) {
    std::vector<double> out(from.triangles.size(), 0);
    tbb::parallel_for(size_t(0), from.triangles.size(), [&](size_t t) {
        const auto& tri = from.triangles[t];
        const Vec3d& a = from.points[tri[0]];
        const Vec3d& b = from.points[tri[1]];
        const Vec3d& c = from.points[tri[2]];
        auto mix = [](const Vec3d& p, const Vec3d& q, double u) {
            return Vec3d{p.x + (q.x - p.x) * u, p.y + (q.y - p.y) * u, p.z + (q.z - p.z) * u};
        };
        const Vec3d g{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
        const Vec3d samples[7] = {g,
                                  mix(a, b, 0.5),
                                  mix(b, c, 0.5),
                                  mix(c, a, 0.5),
                                  mix(g, a, 0.5),
                                  mix(g, b, 0.5),
                                  mix(g, c, 0.5)};
        double worst2 = 0;
        int hint = -1;
        for (const Vec3d& p : samples)
            worst2 = std::max(worst2, to.nearest2(p, INFINITY, -1, &hint));
        out[t] = std::sqrt(worst2);
    });
    return out;
}

} // namespace decimo
