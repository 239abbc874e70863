#include "mesh/vertex_attribute.hpp"

namespace decimo {

ColourChannels colour_channels(const std::vector<VertexAttribute>& attributes) {
    ColourChannels c;
    for (const auto& a : attributes) {
        if (a.name == "red" || a.name == "r") c.r = &a;
        if (a.name == "green" || a.name == "g") c.g = &a;
        if (a.name == "blue" || a.name == "b") c.b = &a;
    }
    return c;
}

} // namespace decimo
