// The thesis's test point sets: uniform disks (r = U(0,1), theta = U(0, 2 pi), so points
// crowd the centre), squares, and Figure 3.12's disk with a dense circle of points.
#pragma once

#include "geometry/predicates.hpp"

#include <cstdint>
#include <vector>

namespace decimo {

// N points in total; dense_circle of them on a circle of radius 0.25 about the centre.
// The disk's boundary is the convex hull of the points. Points come out in Hilbert order
// so that queue-order decimation walks the mesh coherently.
std::vector<Vec3d> generate_disk(int n, uint64_t seed, int dense_circle = 0);
// N points in the unit square: its four corners plus uniform interior points.
std::vector<Vec3d> generate_square(int n, uint64_t seed);
// Volumes: N points, the unit cube's corners plus uniform interior points, or uniform in
// the unit ball; in Morton order, so queue-order decimation walks the mesh coherently.
std::vector<Vec3d> generate_cube_points(int n, uint64_t seed);
std::vector<Vec3d> generate_ball_points(int n, uint64_t seed);
// Integer grid of nx by ny points (every 4 neighbours co-circular).
std::vector<Vec3d> generate_grid(int nx, int ny);

} // namespace decimo
