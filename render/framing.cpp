#include "framing.hpp"

#include <algorithm>
#include <cmath>

namespace decimo::render {

int detect_up_axis(const Vec3d& lo, const Vec3d& hi) {
    const double ey = hi.y - lo.y, ez = hi.z - lo.z, ex = hi.x - lo.x;
    return ey > ez && ey >= ex ? 1 : 2;
}

glm::dvec3 up_vector(int up_axis) {
    return up_axis == 1 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
}

glm::dvec3 three_quarter_direction(int up_axis) {
    // Z-up models face -Y (CAD convention); Y-up models face +Z.
    return up_axis == 1 ? glm::normalize(glm::dvec3(0.55, 0.6, 0.75))
                        : glm::normalize(glm::dvec3(0.55, -0.75, 0.6));
}

Camera frame_points(std::span<const Vec3d> points, const Camera& view, double aspect,
                    double margin) {
    Camera c = view;
    if (points.empty()) return c;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const Vec3d& p : points) {
        lo = glm::min(lo, glm::dvec3(p.x, p.y, p.z));
        hi = glm::max(hi, glm::dvec3(p.x, p.y, p.z));
    }
    const glm::dvec3 centre = (lo + hi) * 0.5;
    const double size = std::max(glm::length(hi - lo), 1e-12);
    glm::dvec3 to_eye = view.eye - view.target;
    to_eye = glm::length(to_eye) > 0 ? glm::normalize(to_eye) : glm::dvec3(0, 0, 1);
    glm::dvec3 right = glm::cross(-to_eye, view.up);
    if (glm::length(right) < 1e-12) right = glm::cross(-to_eye, glm::dvec3(1, 0, 0));
    right = glm::normalize(right);
    const glm::dvec3 up = glm::cross(right, -to_eye);

    // The frame is centred on the points' extent across the view; the eye then backs off
    // until the most demanding point fits.
    double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
    for (const Vec3d& p : points) {
        const glm::dvec3 q = glm::dvec3(p.x, p.y, p.z) - centre;
        const double x = glm::dot(q, right), y = glm::dot(q, up);
        x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
        y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    }
    const double xc = (x_lo + x_hi) / 2, yc = (y_lo + y_hi) / 2;
    c.target = centre + right * xc + up * yc;
    const double keep = 1 - margin;
    if (view.ortho) {
        c.half_height =
            std::max(std::max((y_hi - y_lo) / 2, (x_hi - x_lo) / 2 / aspect) / keep, size * 1e-6);
        c.eye = c.target + to_eye * size * 2.0;
        return c;
    }
    const double ty = std::tan(glm::radians(view.fov_degrees) / 2) * keep;
    const double tx = ty * aspect;
    double dist = 0;
    for (const Vec3d& p : points) {
        const glm::dvec3 q = glm::dvec3(p.x, p.y, p.z) - c.target;
        const double x = glm::dot(q, right), y = glm::dot(q, up), z = glm::dot(q, to_eye);
        // A point at depth (dist - z) in front of the eye fits if its offsets are within
        // the frustum's half widths there.
        dist = std::max({dist, z + std::abs(x) / tx, z + std::abs(y) / ty});
    }
    c.eye = c.target + to_eye * std::max(dist, size * 1e-3);
    return c;
}

} // namespace decimo::render
