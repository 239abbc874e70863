// Where a camera stands to show a set of points: which axis is up, the three-quarter view
// a mesh person expects, and the tightest eye distance (or orthographic height) that keeps
// every point inside the frame with a margin, at any aspect and field of view.
#pragma once

#include "camera.hpp"

#include <glm/glm.hpp>
#include <span>

namespace decimo::render {

// 1 for +Y up, 2 for +Z up. Scans and game assets are usually Y-up and taller in Y than in
// Z; CAD parts and terrain are Z-up. So: +Y when Y is the largest extent and Z is not.
int detect_up_axis(const Vec3d& lo, const Vec3d& hi);
glm::dvec3 up_vector(int up_axis);
// From the target towards the eye: in front, to the right and above, for that up axis.
glm::dvec3 three_quarter_direction(int up_axis);

// `view` gives the orientation (eye - target direction, up, fov or ortho); the result
// keeps it and moves the target and eye (or sets half_height) so that every point lies
// inside the frame, with `margin` (a fraction of the frame's half size) left free.
Camera frame_points(std::span<const Vec3d> points, const Camera& view, double aspect,
                    double margin = 0.06);

} // namespace decimo::render
