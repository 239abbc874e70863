// The lowest triangle over a point: of the triangles of some plane points that hold the
// origin, the one whose linear interpolation of values given at the points is least
// there. Lifting each point to its value, that is the facet of the point set's lower
// convex envelope over the origin, and the minimum is a small linear program: weights
// l_i >= 0 with sum l_i r_i = 0 and sum l_i = 1, least sum l_i e_i, whose optimal basic
// solutions are exactly those triangles.
//
// Why a linear program: the quadric's least-cost fill (criteria) asks for this triangle
// twice per removal, and the d^3 / 6 triples of a loop were a tenth of a surface run. The
// simplex method walks from one triangle holding the origin to a lower one, replacing a
// corner by the point that lies furthest below the current triangle's plane, and stops
// when none lies below: O(d) per step, a step or two on the usual loops.
#pragma once

#include <array>

namespace decimo {

struct LowestTriangle {
    std::array<int, 3> corner;    // increasing indices
    std::array<double, 3> weight; // the origin's barycentric coordinates, summing to one
    double value = 0;             // sum of weight * e at the corners
};

// The longest point list lowest_triangle_at_origin() takes.
constexpr int kLowestTriangleMaxPoints = 16;

// r[0..d) and their values e[0..d), d <= kLowestTriangleMaxPoints, counter-clockwise
// round the origin (a removed vertex's projected loop, the vertex at the origin). On the
// triangle's edge counts as in it. Among equal values, which triangle comes out is
// unspecified. False when no triangle of positive area holds the origin.
bool lowest_triangle_at_origin(const double (*r)[2], const double* e, int d, LowestTriangle& out);

// What lowest_triangle_at_origin() gives when it comes out with these corners (as it gave
// them) on the same points, bit for bit: a triangle it found earlier priced again without
// the search. Reads r and e at the corners only.
void triangle_at_origin(const double (*r)[2], const double* e, const std::array<int, 3>& corner,
                        LowestTriangle& out);

} // namespace decimo
