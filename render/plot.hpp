// Line, point and bar charts drawn by the renderer (lines, points, legend boxes and
// captions of a Scene laid out in pixels), for `decimo figures`: the thesis's chapter 7
// plots redrawn from runs on this machine, with axes labelled in their units.
#pragma once

#include "camera.hpp"
#include "scene.hpp"

#include <string>
#include <vector>

namespace decimo::render {

struct PlotSeries {
    std::string name;
    std::vector<double> x, y;
    Color color = {0.1f, 0.3f, 0.8f, 1};
    enum class Style { Line, Points, Bars } style = Style::Line;
};

struct Plot {
    std::string title;   // above the plot
    std::string caption; // one line below it: what was run
    std::string x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<PlotSeries> series;
};

// The plot laid out in a width x height picture, and the camera that maps its world units
// to those pixels (y up, the origin at the bottom left).
Scene plot_scene(const Plot& plot, int width, int height);
Camera plot_camera(int width, int height);

// Ticks for an axis from lo to hi: 1, 2 or 5 times a power of ten, four to eight of them.
std::vector<double> nice_ticks(double lo, double hi);

} // namespace decimo::render
