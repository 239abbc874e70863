// The few operations on plain double vectors (Vec3d) that distance and quality code needs;
// OpenMesh's vectors have their own.
#pragma once

#include "geometry/predicates.hpp"

namespace decimo {

inline Vec3d sub(const Vec3d& a, const Vec3d& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(const Vec3d& a, const Vec3d& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
// Squared distance from p to the box [lo, hi]; 0 inside. A lower bound of the distance to
// anything inside the box, at a fraction of a triangle's cost.
inline double box_distance2(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
    auto axis = [](double x, double l, double h) { return x < l ? l - x : x > h ? x - h : 0.0; };
    const double dx = axis(p.x, lo.x, hi.x), dy = axis(p.y, lo.y, hi.y), dz = axis(p.z, lo.z, hi.z);
    return dx * dx + dy * dy + dz * dz;
}

} // namespace decimo
