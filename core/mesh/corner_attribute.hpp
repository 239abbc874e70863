// A per-corner value (OBJ texture coordinates `vt` and normals `vn`, `f v/vt/vn`): the
// file's table of entries, and per face corner the entry it uses. Where the two faces of
// an edge use different entries at one of its ends, the edge is a seam (a UV cut, a
// crease's split normals). Vertices on seam edges are kept like a boundary, so every star
// a removal sees has one entry per vertex, and the corners of its new faces take it.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace decimo {

struct CornerAttribute {
    std::string name;               // "texcoord" (vt) or "normal" (vn)
    std::vector<std::string> table; // the entries as written after the keyword, unparsed
    // RawMesh: per polygon corner (parallel to RawMesh::indices), -1 where none is given.
    std::vector<int> corner_entry;
    // SurfaceMesh: per halfedge, the entry of the corner at its to-vertex in its face.
    std::vector<int> halfedge_entry;
    std::vector<std::array<int, 3>> side_entries; // per side face, by corner
    // SurfaceMesh: per vertex off every seam, the one entry its corners use (for undo).
    std::vector<int> vertex_entry;
};

} // namespace decimo
