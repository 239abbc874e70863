// A polygon soup as read from a file, before any cleaning: what the format readers
// produce and the mesh builders consume.
#pragma once

#include "geometry/predicates.hpp"
#include "mesh/corner_attribute.hpp"
#include "mesh/face_attribute.hpp"
#include "mesh/vertex_attribute.hpp"

#include <string>
#include <vector>

namespace decimo {

struct RawMesh {
    std::vector<Vec3d> points;
    std::vector<int> face_offsets{0}; // face i is indices[face_offsets[i] .. face_offsets[i+1])
    std::vector<int> indices;
    std::vector<VertexAttribute> attributes;        // every per-vertex value besides the position
    std::vector<FaceAttribute> face_attributes;     // per polygon
    std::vector<CornerAttribute> corner_attributes; // per polygon corner (OBJ vt, vn)
    std::string mtllib;                             // OBJ: the material library the materials name
    std::vector<double> scalar; // optional per-vertex scalar (first non-coordinate PLY property)
    std::string scalar_name;
    std::vector<std::string> notes; // what the reader read but cannot carry through
    size_t face_count() const { return face_offsets.size() - 1; }
};

// Readers throw InputError naming the file on anything malformed.
RawMesh read_off(const std::string& path);
RawMesh read_obj(const std::string& path);
RawMesh read_ply(const std::string& path, const std::string& scalar_property);
RawMesh read_stl(const std::string& path);

// Picks the reader from the extension (case-insensitive).
RawMesh read_raw_surface(const std::string& path, const std::string& scalar_property = "");

std::string lower_extension(const std::string& path);

} // namespace decimo
