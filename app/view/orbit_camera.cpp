#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace decimo::view {

namespace {

// The horizontal axes and the up axis: yaw 0 looks from +h1, yaw pi/2 from +h2.
struct Basis {
    glm::dvec3 h1, h2, up;
};
Basis basis(int up_axis) {
    if (up_axis == 1) return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
}

} // namespace

void OrbitCamera::set(const render::Camera& c) {
    planar = c.ortho;
    target = c.target;
    distance = glm::length(c.eye - c.target);
    half_height = c.half_height;
    fov_degrees = c.fov_degrees;
    if (!planar && distance > 0) {
        const Basis b = basis(up_axis);
        const glm::dvec3 d = (c.eye - c.target) / distance;
        // Straight down the up axis the view would have no up: stop just short, as orbit does.
        pitch = std::clamp(std::asin(std::clamp(glm::dot(d, b.up), -1.0, 1.0)), -1.55, 1.55);
        yaw = std::atan2(glm::dot(d, b.h2), glm::dot(d, b.h1));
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
        const Basis b = basis(up_axis);
        const glm::dvec3 d = std::cos(pitch) * std::cos(yaw) * b.h1 +
                             std::cos(pitch) * std::sin(yaw) * b.h2 + std::sin(pitch) * b.up;
        c.eye = target + d * distance;
        c.up = b.up;
    }
    return c;
}

} // namespace decimo::view
