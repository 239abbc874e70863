// What a decimation run is asked to do; shared by the CLI, the GUI and the tests.
#pragma once

#include "decimate/regions.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace decimo {

// rounds: the queue's order within spatial parts removed in parallel (parts.hpp), then the
// queue for what the parts' frontiers kept.
enum class Order { Queue, Shuffle, Priority, Rounds };
// delaunay: the thesis's fill only (then the fallback); best: also fans and the best-shaped
// triangulation, the one of least cost wins.
enum class Fill { Delaunay, Best };

struct DecimateOptions {
    std::string criterion;           // empty: pathological (planar), plane (surface)
    double tolerance = NAN;          // fraction of the bounding-box diagonal; NaN: default
    double boundary_tolerance = NAN; // fraction of the diagonal; NaN: keep boundary
    long long target_vertices = -1;
    double target_ratio = -1; // fraction of the initial vertex count
    Order order = Order::Queue;
    uint64_t seed = 1;
    int threads = 0; // --order rounds: worker threads; 0 all cores. The result is the same for any.
    std::vector<Region> regions;
    bool fallback = true;
    bool allow_element_increase = false; // volumes
    double scalar_threshold = NAN;       // `scalar` criterion on surfaces: which may go
    // Volumes: `criterion` is a comma list of pathological, quality and scalar (all must
    // hold). quality: see VolumeRemovalOptions. scalar: the point field `scalar_property`
    // (empty: the first one-component field) is interpolated within `scalar_tolerance`
    // (absolute), or within `tolerance` times the field's range.
    double min_dihedral = NAN;   // degrees
    double min_radius_ratio = 0; // 0: off
    std::string scalar_property;
    double scalar_tolerance = NAN;
    bool keep_history = false;   // undo/redo (the GUI)
    bool report_changes = false; // surfaces: the faces each removal changed (the GUI redraws them)
    // Surfaces: an edge whose faces' normals differ by more than this is a feature; 180
    // turns features off (the thesis). NaN: 30 for surfaces.
    double feature_angle = NAN;
    Fill fill = Fill::Best;
    double min_angle = 0;          // degrees; 0 off
    double max_normal_change = 90; // degrees
    // Surfaces: (vertex attribute name, weight); see RemovalOptions::attribute_weights.
    std::vector<std::pair<std::string, double>> attribute_weights;
};

} // namespace decimo
