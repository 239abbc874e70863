// Scenes for tetrahedral meshes: the boundary surface shaded, cut open by an axis-aligned
// clip plane so the tets it cuts show, and a step's local tets and link on top (Figure 6.4).
#pragma once

#include "mesh/tet_mesh.hpp"
#include "scene.hpp"

namespace decimo::render {

struct ClipPlane {
    int axis = 0;            // 0 x, 1 y, 2 z; -1: no clip
    double fraction = 0.5;   // position across the bounding box
    bool keep_above = false; // keep the tets above the cut, so its face looks down the axis
};

// The cut that shows most of a mesh: across its thinnest extent (a heat sink cut across
// its fins, not along one), at the middle, its face turned to an eye in direction to_eye.
ClipPlane default_clip(const Vec3d& lo, const Vec3d& hi, const Vec3d& to_eye);
// Turns the kept side so the cut faces an eye in direction to_eye; true if it changed.
bool face_cut_to(ClipPlane& clip, const Vec3d& to_eye);

// What the cut faces show: plain sand, each tet's smallest dihedral angle, or a point field
// (its mean over the face's vertices), with a legend of the colour bins.
struct TetColoring {
    enum class By { Plain, Quality, Field } by = By::Plain;
    std::string field; // By::Field: a one-component point field's name (empty: the first)
};

// The box of the vertices in use, across which a cut's fraction is measured.
void used_box(const TetMesh& m, Vec3d& lo, Vec3d& hi);
// The vertices of the tets a cut view keeps (every vertex in use without a cut): what a
// camera must frame.
std::vector<Vec3d> points_shown(const TetMesh& m, const ClipPlane& clip);

Scene build_volume_scene(const TetMesh& mesh, const StepRecord* record, const SceneOptions& options,
                         const ClipPlane& clip, const TetColoring& coloring = {});

} // namespace decimo::render
