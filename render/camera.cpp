#include "camera.hpp"

#include "framing.hpp"

#include "io/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

namespace decimo::render {

Camera fit_camera(const Scene& s, double aspect) {
    std::span<const Vec3d> points = s.focus_points;
    double margin = s.focus_margin;
    if (points.empty()) {
        points = std::span<const Vec3d>(s.triangles.data(), 3 * s.overlay_triangles_begin);
        margin = 0.06;
    }
    Vec3d corners[8];
    for (int k = 0; k < 8; ++k)
        corners[k] = {k & 1 ? s.hi.x : s.lo.x, k & 2 ? s.hi.y : s.lo.y, k & 4 ? s.hi.z : s.lo.z};
    if (points.empty()) points = corners; // nothing to frame: the box
    Camera view;
    const bool has_normal = s.focus_normal.x != 0 || s.focus_normal.y != 0 || s.focus_normal.z != 0;
    if (s.planar) {
        view.ortho = true;
        view.eye = {0, 0, 1};
        view.up = {0, 1, 0};
    } else if (has_normal && !s.focus_points.empty()) {
        view.eye = {s.focus_normal.x, s.focus_normal.y, s.focus_normal.z};
        view.up = {s.focus_up.x, s.focus_up.y, s.focus_up.z};
    } else {
        const int up = s.up_axis ? s.up_axis : detect_up_axis(s.lo, s.hi);
        view.eye = three_quarter_direction(up);
        view.up = up_vector(up);
    }
    view.target = {0, 0, 0};
    return frame_points(points, view, aspect, margin);
}

Camera load_camera(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open camera file");
    std::stringstream ss;
    ss << in.rdbuf();
    try {
        auto j = nlohmann::json::parse(ss.str());
        Camera c;
        auto v3 = [&](const char* key, glm::dvec3 fallback) {
            if (!j.contains(key)) return fallback;
            const auto& a = j[key];
            if (!a.is_array() || a.size() != 3)
                throw InputError(path, std::string(key) + " must be [x, y, z]");
            return glm::dvec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
        };
        c.eye = v3("eye", c.eye);
        c.target = v3("target", c.target);
        c.up = v3("up", c.up);
        c.ortho = j.value("ortho", false);
        c.fov_degrees = j.value("fov", c.fov_degrees);
        c.half_height = j.value("half_height", c.half_height);
        if (glm::length(c.eye - c.target) == 0) throw InputError(path, "eye equals target");
        return c;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("invalid camera JSON: ") + e.what());
    }
}

Matrices camera_matrices(const Camera& c, const Scene& s, double aspect) {
    Matrices m;
    glm::dmat4 view = glm::lookAt(c.eye, c.target, c.up);
    double radius =
        std::max(glm::length(glm::dvec3(s.hi.x - s.lo.x, s.hi.y - s.lo.y, s.hi.z - s.lo.z)), 1e-9);
    double dist = glm::length(c.eye - c.target);
    double near_plane = std::max(dist - 2 * radius, dist * 1e-3), far_plane = dist + 2 * radius;
    glm::dmat4 proj =
        c.ortho ? glm::ortho(-c.half_height * aspect, c.half_height * aspect, -c.half_height,
                             c.half_height, near_plane, far_plane)
                : glm::perspective(glm::radians(c.fov_degrees), aspect, near_plane, far_plane);
    m.near_plane = near_plane;
    m.far_plane = far_plane;
    m.ortho = c.ortho;
    m.view = glm::mat4(view);
    m.projection = glm::mat4(proj);
    m.view_projection = glm::mat4(proj * view);
    return m;
}

} // namespace decimo::render

namespace decimo::render {

glm::dvec3 scene_origin(const Scene& s) {
    return {(s.lo.x + s.hi.x) / 2, (s.lo.y + s.hi.y) / 2, (s.lo.z + s.hi.z) / 2};
}

Matrices centred_matrices(const Camera& c, const Scene& s, double aspect) {
    Camera rel = c;
    rel.eye -= scene_origin(s);
    rel.target -= scene_origin(s);
    return camera_matrices(rel, s, aspect);
}

glm::dvec2 to_pixel(const Camera& c, const Scene& s, int width, int height, const Vec3d& p) {
    Matrices m = centred_matrices(c, s, double(width) / height);
    glm::dvec3 o = scene_origin(s);
    glm::dvec4 clip =
        glm::dmat4(m.view_projection) * glm::dvec4(p.x - o.x, p.y - o.y, p.z - o.z, 1.0);
    glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {(ndc.x + 1) * 0.5 * width, (1 - ndc.y) * 0.5 * height};
}

} // namespace decimo::render
