// A per-vertex value other than the position (a PLY property, an OBJ or COFF colour):
// read with the mesh, kept on the vertices that survive, and written where the output
// format can hold it.
#pragma once

#include <string>
#include <vector>

namespace decimo {

struct VertexAttribute {
    std::string name;           // "red", "quality", "confidence", ...
    std::string ply_type;       // PLY type to write it as: "uchar", "float", "double", ...
    std::vector<double> values; // one per vertex
};

// The colour channels, if the attributes hold all three (the text formats' colours).
struct ColourChannels {
    const VertexAttribute *r = nullptr, *g = nullptr, *b = nullptr;
    explicit operator bool() const { return r && g && b; }
};
ColourChannels colour_channels(const std::vector<VertexAttribute>& attributes);

} // namespace decimo
