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

} // namespace decimo
