// A per-face value (an OBJ material or group, a PLY face property): a face made by a
// removal takes the value of the faces it replaces, and a vertex whose faces disagree is
// kept like a seam, so that every star a removal sees has one value.
#pragma once

#include <string>
#include <vector>

namespace decimo {

struct FaceAttribute {
    std::string name;     // "material", "group", or the PLY property's name
    std::string ply_type; // PLY type to write it as; empty for OBJ's named labels
    // OBJ labels: value i names labels[i]; -1 is "none given".
    std::vector<std::string> labels;
    std::vector<double> values;      // per face (per raw polygon in a RawMesh)
    std::vector<double> side_values; // per side face (SurfaceMesh only)
};

} // namespace decimo
