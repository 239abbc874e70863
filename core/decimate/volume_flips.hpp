// Removing a vertex by flips inside its star, for the stars neither the thesis's local
// Delaunay nor a collapse can fill. Each step removes one edge (v, a) of the star: the m
// tets around it become the 2(m - 2) tets over a triangulation of the edge's ring, half
// with v and half with a (m = 3 is the 3-2 flip, m = 4 the 4-4 flip, larger m a 2-3 and
// 3-2 sequence). v loses the neighbour a each time, and when v can be collapsed onto a
// neighbour (at the latest with four neighbours: the 4-1 flip) the tets without v are the
// fill. A sequence that gets stuck in a small star (10 link vertices or fewer) finishes by
// an exhaustive search for its tetrahedralization. Only the star's own vertices are used
// and its link faces stay, so the boundary and everything outside the star are untouched;
// every new tet is decided positive exactly.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <functional>
#include <vector>

namespace decimo {

struct FlipScratch {
    std::vector<std::array<int, 4>> star, fill, candidate, with_v, with_a;
    std::vector<int> ring, seen, neighbours;
    std::vector<std::pair<int, int>> ring_edges;
    std::vector<std::pair<double, int>> collapses;
    struct Option {
        int m;
        double minus_quality;
        int a, apex;
        auto operator<=>(const Option&) const = default;
    };
    std::vector<Option> options;
};
using TetList = std::vector<std::array<int, 4>>;

// points: the link's points, then v's at index k = points.size() - 1. star: v's tets in
// those indices, positively oriented. On success `fill` holds positive tets without v that
// tile the star and that `accept` (the caller's checks against the mesh outside) took.
bool remove_by_flips(const std::vector<Vec3d>& points, const TetList& star, TetList& fill,
                     FlipScratch& scratch, const std::function<bool(const TetList&)>& accept);

// Tets on `verts` alone that tile the polyhedron bounded by `faces` (each ordered with the
// inside on its positive side), by depth-first search within `budget` search nodes; false
// when there are none (Schoenhardt's twisted prism has none) or the budget ran out.
bool tetrahedralize_polyhedron(const std::vector<Vec3d>& points,
                               std::vector<std::array<int, 3>> faces, const std::vector<int>& verts,
                               TetList& out, int budget);

// Shape quality in (0, 1]: 1 for the regular tet (volume over the cube of the RMS edge).
double tet_shape_quality(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);

} // namespace decimo
