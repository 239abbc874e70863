// A hash of a triangle's three vertex ids, in the order given (sort them first for a key
// that ignores the order), for the small direct-mapped and open-addressed tables that find
// triangles by their ids. Take its high bits: the low ones mix less.
#pragma once

#include <array>
#include <cstdint>

namespace decimo {

inline uint64_t triangle_hash(const std::array<int, 3>& v) {
    return static_cast<uint64_t>(v[0]) * 0x9E3779B97F4A7C15ull ^
           static_cast<uint64_t>(v[1]) * 0xC2B2AE3D27D4EB4Full ^
           static_cast<uint64_t>(v[2]) * 0x165667B19E3779F9ull;
}

} // namespace decimo
