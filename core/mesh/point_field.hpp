// Per-vertex data of a volume mesh (VTK POINT_DATA arrays, TetGen node attributes): a
// value per surviving vertex does not depend on the tets around it, so it follows the
// vertex to the output unchanged.
#pragma once

#include <string>
#include <vector>

namespace decimo {

struct PointField {
    std::string kind; // VTK attribute keyword it came as: SCALARS, VECTORS, NORMALS,
                      // TENSORS or FIELD (anything else is written as a FIELD array)
    std::string name;
    std::string type; // VTK data type name: "float", "double", "int", ...
    int components = 1;
    std::vector<double> values; // components per vertex, vertex-major
};

// The field called `name`, or with an empty name the first one-component field (what a
// scalar criterion or a colouring uses by default); null when there is none.
inline const PointField* find_point_field(const std::vector<PointField>& fields,
                                          const std::string& name) {
    for (const PointField& f : fields)
        if (name.empty() ? f.components == 1 : f.name == name) return &f;
    return nullptr;
}

} // namespace decimo
