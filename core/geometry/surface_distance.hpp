// The distance between two triangle surfaces the way Metro and MeshLab's Hausdorff filter
// measure it: area-uniform random samples on each surface plus all of its vertices, each
// sample's distance to the nearest point of the other surface (a BVH query), reported as
// max, mean and RMS in both directions. Seeded and deterministic for any thread count.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace decimo {

struct TriangleSurface {
    std::vector<Vec3d> points;
    std::vector<std::array<int, 3>> triangles;
};

struct OneSidedDistance {
    double max = 0;
    double mean = 0; // over the area samples (area-weighted); vertices count for max only
    double rms = 0;
    long long samples = 0; // area samples + vertices
};

struct DistanceReport {
    OneSidedDistance a_to_b, b_to_a;
    double diagonal_a = 0; // of A's bounding box, for percentages
    double hausdorff() const { return a_to_b.max > b_to_a.max ? a_to_b.max : b_to_a.max; }
};

// `samples` area samples per direction. b_vertex_distance (optional) receives, per point
// of B, its distance to A (the colour map of `decimo distance --colors`).
DistanceReport surface_distance(const TriangleSurface& a, const TriangleSurface& b,
                                long long samples, uint64_t seed,
                                std::vector<double>* b_vertex_distance = nullptr);

double bounding_box_diagonal(const std::vector<Vec3d>& points);

class TriangleBvh;
// Per triangle of `from`, the largest distance to the surface in `to` over seven points
// spread on it: the centroid, the edge midpoints and the points halfway from the centroid
// to each corner. Not its corners: vertex removal keeps every remaining vertex where it
// was, so they are always on the original surface. What the error heat map colours.
std::vector<double> triangle_distances(const TriangleSurface& from, const TriangleBvh& to);

} // namespace decimo
