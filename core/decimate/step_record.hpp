// What one decimation step did, in enough detail to draw it like the thesis figures.
// The decimator fills it only when asked (the GUI, snapshots); batch runs skip it.
#pragma once

#include "decimate/classify.hpp"
#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace decimo {

enum class Outcome : uint8_t { Removed, Rejected, Finished };

// Why a candidate was not removed. Kept in one enum so stats can count by reason.
enum class Reason : uint8_t {
    None,
    Boundary,             // boundary vertex and no --boundary-tolerance (or not within it)
    Frozen,               // region freeze or a degenerate / non-manifold input element
    NonManifold,          // the star is not a disk (or half-disk for boundary vertices)
    Criterion,            // the decimation criterion says keep
    ProjectionDegenerate, // loop vertices coincide or are collinear after projection
    Classification,       // the thesis's classification failed (see ClassifyFailure)
    CountMismatch,        // valid simplices != degree - 2 (volumes: element increase)
    EdgeExists,           // a new edge (face) already exists outside the star
    Flipped,              // a new element is inverted against the projection plane
    MeasureChanged,       // area (volume) of the hole not conserved
    OriginalDistance,     // the `original` criterion: a removed point would be too far
    ElementIncrease,      // volumes: more tets than before, not allowed
    Feature, // a corner (one or 3+ feature edges), or a feature line that cannot be kept
    Quality, // no fill meets --min-angle / --max-normal-change
};
const char* to_string(Reason r);
constexpr int kReasonCount = 15;

// How the hole was filled: the thesis's local Delaunay + stacks, the constrained fallback
// (ear clipping + flips), a collapse (volumes), a fan from one loop vertex (a half-edge
// collapse onto it), the loop's best-shaped triangulation (dynamic programming) or edge
// removals inside the star (volumes, volume_flips.hpp), or one of those after a flip of a
// link edge (volumes, link_flips.hpp); for surfaces priced by one triangle (the quadric),
// the least-cost fill around that triangle (loop_fills.hpp).
enum class RemovalPath : uint8_t {
    None,
    Delaunay,
    Fallback,
    Collapse,
    Fan,
    Shape,
    Flips,
    LinkFlips,
    LeastCost
};
constexpr int kPathCount = 9;
const char* to_string(RemovalPath p);

struct Circle {
    Vec2 centre;
    double radius = 0;
    bool holds_vertex = false; // contains the candidate or a loop vertex strictly inside
};

struct Sphere {
    Vec3d centre;
    double radius = 0;
};

struct StepRecord {
    uint64_t step = 0;
    int candidate = -1;
    Vec3d candidate_position;
    Vec2 candidate_projected;
    std::vector<int> loop;             // global vertex ids, in loop order
    std::vector<Vec3d> loop_positions; // 3D positions of the loop vertices
    std::vector<Vec2> loop_projected;  // after projection to the average plane (2D)
    Vec3d plane_origin, plane_x, plane_y, plane_normal; // the projection frame
    // Local Delaunay tessellation in loop-local indices: triangles (2D) or tets (3D).
    int vertices_per_simplex = 3;
    std::vector<int> local_simplices;
    std::vector<Circle> circles;      // 2D: per local triangle, in projected coordinates
    std::vector<Sphere> spheres;      // 3D: per local tet
    std::vector<uint64_t> loop_faces; // face keys of the loop faces
    Classification classification;    // stacks after Phase 1 and Phase 2
    std::vector<int> inserted;        // loop-local simplices actually inserted
    Outcome outcome = Outcome::Finished;
    Reason reason = Reason::None;
    ClassifyFailure classify_failure = ClassifyFailure::None;
    RemovalPath path = RemovalPath::None;
    // A vertex on a feature line: the loop indices of its two feature neighbours (the new
    // edge between them is the feature line), which split the loop into two halves, each
    // filled on its own plane; -1 when the loop is not split.
    int feature_ends[2] = {-1, -1};
    double cost = 0; // the chosen fill's error by the criterion (0 without one)

    void clear() {
        loop.clear(), loop_positions.clear(), loop_projected.clear();
        local_simplices.clear(), circles.clear(), spheres.clear(), loop_faces.clear();
        classification = {};
        inserted.clear();
        candidate = -1;
        outcome = Outcome::Finished;
        reason = Reason::None;
        classify_failure = ClassifyFailure::None;
        path = RemovalPath::None;
        feature_ends[0] = feature_ends[1] = -1;
        cost = 0;
    }
};

} // namespace decimo
