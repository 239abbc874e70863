// The ImGui panels of decimo-view: file, decimation controls, view, selection and
// regions, inspection, statistics. They only call Viewer actions.
#pragma once

#include "settings.hpp"
#include "viewer.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <thread>

namespace decimo::view {

struct ButtonRect {
    float x0, y0, x1, y1;
};

struct PanelState {
    char open_path[1024] = "";
    char save_path[1024] = "";
    char shot_path[1024] = "decimo-view.png";
    char regions_path[1024] = "regions.json";
    bool allow_overwrite = false;
    double target_ratio = 0.1; // of the loaded vertices; also edited as a vertex count
    float region_tolerance = 0.001f;
    SelectTool tool = SelectTool::None;
    float brush_radius = 20;
    int criterion = 0;        // index into kCriteria
    int volume_criterion = 0; // index into kVolumeCriteria
    bool use_min_dihedral = false;
    float min_dihedral = 15;
    int order = 0; // index into kOrders
    // Parallel orders: one core is left to drawing.
    int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
    float tolerance = 0.001f;
    bool use_tolerance = false;
    bool boundary = false;
    float boundary_tolerance = 0.0001f;
    bool features = true; // surfaces: feature lines and corners (--feature-angle)
    float feature_angle = 30;
    int fill = 1;                              // 0 delaunay (the thesis), 1 best
    std::map<std::string, ButtonRect> buttons; // for scripts and xdotool tests
    std::string request_screenshot;
};

void draw_panels(Viewer& v, PanelState& p, Settings& settings, int width, int height);

} // namespace decimo::view
