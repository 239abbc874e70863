// Mouse-driven camera: orbit / pan / zoom about a target for 3D, pan / zoom for planar
// meshes (top view, orthographic). Produces a render::Camera each frame.
#pragma once

#include "camera.hpp"

namespace decimo::view {

struct OrbitCamera {
    bool planar = false;
    glm::dvec3 target{0, 0, 0};
    double distance = 3, yaw = 0.9, pitch = 0.6; // radians; z is up
    double half_height = 1;                      // planar zoom
    double fov_degrees = 35;

    void fit(const render::Scene& scene, double aspect);
    void orbit(double dx_pixels, double dy_pixels);
    void pan(double dx_pixels, double dy_pixels, int viewport_height);
    void zoom(double factor);
    render::Camera camera() const;
};

} // namespace decimo::view
