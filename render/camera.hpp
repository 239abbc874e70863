// Cameras: orthographic top view for planar meshes, perspective for surfaces, fitted to
// the scene's bounding box or read from JSON:
//   {"eye": [x,y,z], "target": [x,y,z], "up": [x,y,z], "fov": 35, "ortho": false}
// (an orthographic camera uses "half_height" instead of "fov").
#pragma once

#include "scene.hpp"

#include <glm/glm.hpp>
#include <string>

namespace decimo::render {

struct Camera {
    bool ortho = false;
    glm::dvec3 eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
    double fov_degrees = 35;
    double half_height = 1; // orthographic
    bool operator==(const Camera&) const = default;
};

// Frames the scene's focus points, or else its mesh triangles (framing.hpp).
Camera fit_camera(const Scene& scene, double aspect);
// Throws InputError naming the file.
Camera load_camera(const std::string& path);

struct Matrices {
    glm::mat4 view, projection, view_projection;
    double near_plane = 0, far_plane = 1;
    bool ortho = false;
    // Distance along the view direction for a window depth in [0, 1] read back from GL.
    double distance_at_depth(double depth) const {
        return ortho ? near_plane + depth * (far_plane - near_plane)
                     : near_plane * far_plane / (far_plane - depth * (far_plane - near_plane));
    }
};
Matrices camera_matrices(const Camera& c, const Scene& scene, double aspect);

// The renderer uploads positions relative to the scene's box centre (float precision);
// these are the matrices for such positions.
glm::dvec3 scene_origin(const Scene& scene);
Matrices centred_matrices(const Camera& c, const Scene& scene, double aspect);

// Pixel (x right, y down from the top left) where a world point is drawn; for picking
// and tests.
glm::dvec2 to_pixel(const Camera& c, const Scene& scene, int width, int height, const Vec3d& p);

} // namespace decimo::render
