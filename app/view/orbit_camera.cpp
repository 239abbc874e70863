#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace decimo::view {

void OrbitCamera::fit(const render::Scene& s, double aspect) {
    render::Camera c = render::fit_camera(s, aspect);
    planar = s.planar;
    target = c.target;
    distance = glm::length(c.eye - c.target);
    half_height = c.half_height;
    if (!planar) {
        glm::dvec3 d = (c.eye - c.target) / distance;
        pitch = std::asin(std::clamp(d.z, -1.0, 1.0));
        yaw = std::atan2(d.y, d.x);
    }
}

void OrbitCamera::orbit(double dx, double dy) {
    if (planar) return;
    yaw -= dx * 0.008;
    pitch = std::clamp(pitch + dy * 0.008, -1.55, 1.55);
}

void OrbitCamera::pan(double dx, double dy, int viewport_height) {
    // World units per pixel at the target.
    double unit = planar ? 2 * half_height / viewport_height
                         : 2 * distance * std::tan(glm::radians(fov_degrees) / 2) / viewport_height;
    render::Camera c = camera();
    glm::dvec3 forward = glm::normalize(c.target - c.eye);
    glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
    glm::dvec3 up = glm::cross(right, forward);
    target += (-dx * right + dy * up) * unit;
}

void OrbitCamera::zoom(double factor) {
    if (planar)
        half_height *= factor;
    else
        distance *= factor;
}

render::Camera OrbitCamera::camera() const {
    render::Camera c;
    c.target = target;
    c.fov_degrees = fov_degrees;
    if (planar) {
        c.ortho = true;
        c.half_height = half_height;
        c.eye = target + glm::dvec3(0, 0, std::max(distance, 1e-9));
        c.up = {0, 1, 0};
    } else {
        glm::dvec3 d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                     std::sin(pitch));
        c.eye = target + d * distance;
        c.up = {0, 0, 1};
    }
    return c;
}

} // namespace decimo::view
