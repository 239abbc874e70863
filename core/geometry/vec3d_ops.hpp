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

} // namespace decimo
