// A heat map over a scene's mesh triangles: one value per triangle (a distance to the
// original surface), coloured on a continuous ramp from the value 0 to the largest, with a
// legend of five stops in the values' unit and in percent of a reference length.
#pragma once

#include "scene.hpp"

#include <string>
#include <vector>

namespace decimo::render {

// Colour on the ramp for u in [0, 1]: pale blue-grey (no error) through yellow and orange
// to dark red (the largest).
Color heat_color(double u);

// values: one per mesh triangle of s (s.overlay_triangles_begin of them). `reference` is
// what percentages are of (the original's bounding-box diagonal); `title` heads the legend.
void apply_heat_map(Scene& s, const std::vector<double>& values, double reference,
                    const std::string& title);

} // namespace decimo::render
