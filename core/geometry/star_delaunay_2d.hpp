// Delaunay triangulation of the vertices of a star-shaped polygon: a removed vertex's loop,
// with the vertex in its kernel. The unconstrained triangulation, exactly the one
// Delaunay2D::build makes of those points (the Delaunay triangulation under the ids'
// symbolic perturbation is unique), pockets outside the loop included, so the stacks
// classify it as the thesis says.
//
// Why a second construction: the removal's loops have six or seven points, and there the
// cut-and-flip below needs about a fifth of Bowyer-Watson's in-circle tests. The kernel
// point makes the polygon easy to cut: an ear whose chord passes the kernel on its far side
// is always a proper ear, and a reflex vertex always closes a pocket of the hull. Then
// Lawson flips make the triangulation Delaunay, on fixed arrays.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// Loops above this size take Delaunay2D.
constexpr int kStarDelaunayMaxPoints = 32;

// Triangulates loop[i] (perturbation id ids[i]), given counter-clockwise around `kernel`.
// Returns false, with `out` unspecified, when the loop is not strictly star-shaped around
// the kernel (every loop edge turning counter-clockwise about it, once round), when it has
// more than kStarDelaunayMaxPoints points, or when a cut or flip meets three collinear
// points; the caller then uses Delaunay2D, which handles every case. On success `out`
// holds the finite triangles, counter-clockwise, as indices into loop, and `face_ids` (if
// given) their edges' ids as Classifier::classify_by_ids takes them: three per triangle,
// edge f opposite vertex f, loop edge i -> i+1 being id i.
bool star_delaunay(std::span<const Vec2> loop, std::span<const int64_t> ids, const Vec2& kernel,
                   std::vector<std::array<int, 3>>& out, std::vector<int>* face_ids = nullptr);

// What a caller may know of every star of its mesh (a verified Delaunay planar mesh).
struct StarFacts {
    bool spokes_delaunay = false; // every spoke is locally Delaunay
    bool in_filter_range = false; // every coordinate is in the predicates' filter range
};

// The triangles of star_delaunay's result that lie inside the loop, made without the
// pockets, where that is provably all the thesis's stacks would keep: when every spoke from
// the kernel (the removed vertex, perturbation id kernel_id) is locally Delaunay in the
// star, i.e. loop[i-1] lies strictly outside the circle through kernel, loop[i], loop[i+1].
//
// Why that suffices: lift the points to the paraboloid (perturbed by the ids). Locally
// Delaunay spokes make the lifted star convex around the kernel, so the plane of each
// lifted star triangle (kernel, loop[i], loop[i+1]) passes below every other lifted loop
// point: the circle through the kernel, loop[i] and loop[i+1] holds no loop point, so loop
// edge i is an edge of the loop's Delaunay triangulation. With every loop edge there, no
// loop face is missing, the stacks keep exactly the triangles inside the loop, and those
// are the loop's constrained Delaunay triangulation, which cutting ears and flipping
// inside the loop makes. A mesh whose interior edges are all locally Delaunay (a Delaunay
// planar mesh) meets the condition at every interior vertex.
//
// Returns false, with `out` unspecified, where the condition fails or star_delaunay would
// (not star-shaped, too long, three collinear points): the caller then takes the thesis's
// path. On success `out` holds the n - 2 triangles, counter-clockwise, as indices into loop.
// `known` says what the caller knows of every star of its mesh, so that no star tests it.
bool star_delaunay_inside(std::span<const Vec2> loop, std::span<const int64_t> ids,
                          const Vec2& kernel, int64_t kernel_id,
                          std::vector<std::array<int, 3>>& out, const StarFacts& known = {});

} // namespace decimo
