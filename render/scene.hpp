// What the renderer draws: flat triangles, thick lines, round points and screen text, all
// as plain arrays. A Scene is built from a mesh and, optionally, a StepRecord; the
// renderer knows nothing else about decimation.
#pragma once

#include "decimate/step_record.hpp"
#include "geometry/predicates.hpp"

#include <array>
#include <string>
#include <vector>

namespace decimo::render {

using Color = std::array<float, 4>;

struct SceneLine {
    Vec3d from, to;
    Color color;
    float width; // pixels
};

struct ScenePoint {
    Vec3d centre;
    Color color;
    float size; // radius in pixels
};

struct SceneLabel {
    std::string text;
    float x, y; // pixels from the top left
    Color color;
    float scale = 2.0f;               // the text is 8 * scale pixels high
    Color backing = {1, 1, 1, 0.82f}; // a box behind it, so it reads over wireframes
};

struct SceneSwatch { // a legend box in pixels
    float x, y, w, h;
    Color color;
};

struct LegendEntry { // what a colour in the scene means, for a window's own legend
    Color color;
    std::string text;
};

enum class View { Shaded, Wireframe, Both };

struct Overlays {
    bool loop = false, circles = false, stacks = false;
    int phase = 2; // which classification state the stacks show: 1 or 2
};

struct Scene {
    // Triangles, three vertices each (not indexed: flat shading needs no sharing).
    std::vector<Vec3d> triangles;
    std::vector<Color> triangle_colors; // one per triangle
    std::vector<SceneLine> lines;
    std::vector<ScenePoint> points;
    std::vector<SceneLabel> labels;
    std::vector<SceneSwatch> swatches;
    std::string legend_title; // the colouring of the mesh, if any, and its entries
    std::vector<LegendEntry> legend;
    // Triangles from this index on are overlays, drawn over the mesh; lines are all overlays.
    size_t overlay_triangles_begin = 0;
    bool mesh_edges = false; // draw the mesh's edges (in the triangle pass)
    bool planar = false;     // orthographic top view
    bool shade = true;       // light the triangles (3D)
    Color background = {1, 1, 1, 1};
    Vec3d lo{0, 0, 0}, hi{0, 0, 0}; // bounding box of the mesh
    // What a fitted camera frames: the step's neighbourhood when overlays are drawn (like
    // the thesis's close-ups), seen along focus_normal (zero: the three-quarter view) with
    // focus_up up; else the whole mesh.
    std::vector<Vec3d> focus_points;
    Vec3d focus_normal{0, 0, 0}, focus_up{0, 0, 0};
    double focus_margin = 0.06; // of the frame's half size left free around them
    int up_axis = 0;            // 1 +Y, 2 +Z; 0: detected from the box (framing.hpp)
};

struct SceneOptions {
    View view = View::Both;
    Overlays overlays;
    bool legend = true;
    bool focus = true;        // fit the camera to the step's neighbourhood
    std::string title;        // drawn top left with vertex / element counts
    bool dark = false;        // the dark theme: a dark background, light captions
    int hovered_simplex = -1; // a step's local triangle under the cursor: outlined, with its circle
    // From the scene towards the eye, where known: a circumsphere is then drawn as its
    // outline seen from there instead of three great circles.
    Vec3d view_direction{0, 0, 0};
};

// The thesis's stack colours (Figure 3.4): Interior light, Exterior dark; Valid, which the
// thesis leaves unshaded, is tinted green and outlined so it shows on a white mesh.
Color stack_color(Stack s);
// "step 12: vertex 40 removed, loop of 6, delaunay fill", or for a rejected step the check
// that refused it, in words.
std::string step_caption(const StepRecord& r);
// The dark theme's background and light captions on dark backings (build_scene and
// build_volume_scene call it when options.dark is set).
void apply_dark_theme(Scene& s);
// The background of either theme, for what a window draws around or without a scene.
Color background_color(bool dark);

// points / faces as compact arrays (surface_io's compact_surface). The record carries its
// own positions, so it needs no id mapping.
Scene build_scene(const std::vector<Vec3d>& points, const std::vector<int>& faces, bool planar,
                  const StepRecord* record, const SceneOptions& options);

} // namespace decimo::render
