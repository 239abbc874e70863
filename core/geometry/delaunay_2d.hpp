// Bowyer-Watson Delaunay triangulation of a planar point set.
//
// One implementation serves both uses in Decimo: the global triangulation of a point set
// (thousands to millions of points, located by walking in Hilbert order) and the local
// tessellation of a vertex's boundary loop (3 to a few hundred points, located by a scan).
// Ties are broken by incircle_sos on the callers' global ids, so the local tessellation
// agrees with the global one. The hull is closed by "ghost" triangles on an infinite
// vertex, which handles collinear hull points without a bounding super-triangle.
//
// A Delaunay2D object keeps its buffers between calls: once warm, triangulating a loop
// of a size seen before allocates nothing.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

class Delaunay2D {
  public:
    static constexpr int kInfinite = -1;

    struct Triangle {
        std::array<int, 3> v;  // counter-clockwise; kInfinite for the ghost vertex
        std::array<int, 3> nb; // neighbour across the edge opposite v[i]
        uint32_t mark;         // stamp of the insertion whose cavity holds it
        bool alive;
    };

    enum class Locate { Scan, Walk };

    // Triangulates points[i] (perturbation id ids[i]) for all i. Returns false if the
    // points are all collinear or two of them coincide; triangles() is then empty.
    bool build(std::span<const Vec2> points, std::span<const int64_t> ids, Locate locate);

    // Triangulates points in the given insertion order (a permutation of indices); used by
    // the global build after a spatial sort.
    bool build_in_order(std::span<const Vec2> points, std::span<const int64_t> ids,
                        std::span<const int> order, Locate locate);

    // Finite triangles, counter-clockwise, as indices into the input points.
    void finite_triangles(std::vector<std::array<int, 3>>& out) const;

    // Every slot in use, dead ones included (alive == false).
    std::span<const Triangle> raw_triangles() const { return {tris_.data(), used_}; }

  private:
    bool insert(int p, Locate locate);
    bool conflicts(const Triangle& t, int p) const;
    int locate_scan(int p) const;
    int locate_walk(int p);
    int new_triangle();
    void reserve(size_t points);

    const Vec2* pts_ = nullptr;
    const int64_t* ids_ = nullptr;
    // A pool: slots 0 .. used_-1 are this build's; the vectors keep their size between
    // builds so that a warm object never allocates.
    std::vector<Triangle> tris_;
    size_t used_ = 0;
    std::vector<int> free_;
    size_t free_count_ = 0;
    uint32_t stamp_ = 0;
    std::vector<int> cavity_;
    struct Edge {          // a cavity boundary edge a -> b and the fan triangle (a, b, p) on it
        int a, b;          // counter-clockwise around the cavity
        int outside, back; // the triangle beyond the edge and its slot pointing back
        int fresh;
    };
    std::vector<Edge> fan_; // of the latest insertion
    size_t fan_count_ = 0;
    std::vector<int> start_at_; // per vertex+1: the fan triangle whose edge starts there
    int last_ = 0;
    uint32_t rng_ = 0;      // set by build_in_order()
    bool in_range_ = false; // the points pass in_filter_range: the predicates skip the check
};

// Hilbert-curve order of the points, for cache-friendly insertion and for candidate order.
void hilbert_order(std::span<const Vec2> points, std::vector<int>& order);

} // namespace decimo
