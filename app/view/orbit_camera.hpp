// Mouse-driven camera: orbit / pan / zoom about a target for 3D, pan / zoom for planar
// meshes (top view, orthographic). Produces a render::Camera each frame.
#pragma once

#include "camera.hpp"

namespace decimo::view {

struct OrbitCamera {
    bool planar = false;
    int up_axis = 2; // 1 +Y, 2 +Z (framing.hpp); yaw turns about it, pitch tilts towards it
    glm::dvec3 target{0, 0, 0};
    double distance = 3, yaw = 0.9, pitch = 0.6; // radians
    double half_height = 1;                      // planar zoom
    double fov_degrees = 35;

    // Takes a fitted camera's target, distance and direction (render::fit_camera,
    // render::frame_points).
    void set(const render::Camera& c);
    void orbit(double dx_pixels, double dy_pixels);
    void pan(double dx_pixels, double dy_pixels, int viewport_height);
    void zoom(double factor);
    render::Camera camera() const;
    bool operator==(const OrbitCamera&) const = default;
};

} // namespace decimo::view
