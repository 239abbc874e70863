// What a decimation run is asked to do; shared by the CLI, the GUI and the tests.
#pragma once

#include "decimate/regions.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace decimo {

enum class Order { Queue, Shuffle, Priority };

struct DecimateOptions {
    std::string criterion;           // empty: pathological (planar), plane (surface)
    double tolerance = NAN;          // fraction of the bounding-box diagonal; NaN: default
    double boundary_tolerance = NAN; // fraction of the diagonal; NaN: keep boundary
    long long target_vertices = -1;
    double target_ratio = -1; // fraction of the initial vertex count
    Order order = Order::Queue;
    uint64_t seed = 1;
    std::vector<Region> regions;
    bool fallback = true;
    bool allow_element_increase = false; // volumes
    double scalar_threshold = NAN;       // `scalar` criterion
    bool keep_history = false;           // undo/redo (the GUI)
};

} // namespace decimo
