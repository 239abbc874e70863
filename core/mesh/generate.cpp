#include "mesh/generate.hpp"

#include "geometry/delaunay_2d.hpp"
#include "geometry/delaunay_3d.hpp"

#include <cmath>
#include <random>

namespace decimo {

namespace {

std::vector<Vec3d> hilbert_sorted(const std::vector<Vec3d>& pts) {
    std::vector<Vec2> p2(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        p2[i] = {pts[i].x, pts[i].y};
    std::vector<int> order;
    hilbert_order(p2, order);
    std::vector<Vec3d> out(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        out[i] = pts[order[i]];
    return out;
}

} // namespace

std::vector<Vec3d> generate_disk(int n, uint64_t seed, int dense_circle) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3d> pts;
    const double two_pi = 2.0 * std::acos(-1.0);
    for (int i = 0; i < dense_circle && i < n; ++i) {
        double t = two_pi * i / dense_circle;
        pts.push_back({0.25 * std::cos(t), 0.25 * std::sin(t), 0.0});
    }
    while (static_cast<int>(pts.size()) < n) {
        double r = u(rng), t = two_pi * u(rng);
        pts.push_back({r * std::cos(t), r * std::sin(t), 0.0});
    }
    return hilbert_sorted(pts);
}

std::vector<Vec3d> generate_square(int n, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3d> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    while (static_cast<int>(pts.size()) < n)
        pts.push_back({u(rng), u(rng), 0.0});
    return hilbert_sorted(pts);
}

std::vector<Vec3d> generate_grid(int nx, int ny) {
    std::vector<Vec3d> pts;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            pts.push_back({double(i), double(j), 0.0});
    return pts;
}

namespace {

std::vector<Vec3d> volume_points(int n, uint64_t seed, bool ball) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3d> pts;
    if (!ball)
        for (int c = 0; c < 8; ++c)
            pts.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
    while (static_cast<int>(pts.size()) < n) {
        Vec3d p{u(rng), u(rng), u(rng)};
        if (ball) {
            p = {2 * p.x - 1, 2 * p.y - 1, 2 * p.z - 1};
            if (p.x * p.x + p.y * p.y + p.z * p.z > 1) continue;
        }
        pts.push_back(p);
    }
    std::vector<int> order;
    morton_order(pts, order);
    std::vector<Vec3d> sorted(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        sorted[i] = pts[order[i]];
    return sorted;
}

} // namespace

std::vector<Vec3d> generate_cube_points(int n, uint64_t seed) {
    return volume_points(n, seed, false);
}

std::vector<Vec3d> generate_ball_points(int n, uint64_t seed) {
    return volume_points(n, seed, true);
}

} // namespace decimo
