// Bowyer-Watson Delaunay tetrahedralization with ghost tetrahedra on an infinite vertex.
// The same object triangulates a volume's point set (walk location, Morton order) and the
// link of a vertex being removed (3 to a few hundred points). Ties between co-spherical
// points are broken by insphere_sos on the callers' global ids, so the local tessellation
// agrees with the global one; buffers are kept between calls.
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

class Delaunay3D {
  public:
    static constexpr int kInfinite = -1;

    struct Tet {
        std::array<int, 4> v;  // positively oriented (orient3d > 0) when finite
        std::array<int, 4> nb; // neighbour across the face opposite v[i]
        bool alive;
    };

    // Triangulates the points in the given order (indices into points). Returns false if
    // all points are coplanar or two coincide.
    bool build(std::span<const Vec3d> points, std::span<const int64_t> ids,
               std::span<const int> order);

    // Finite tetrahedra as indices into the input points.
    void finite_tets(std::vector<std::array<int, 4>>& out) const;

  private:
    bool insert(int p);
    bool conflicts(int t, int p) const;
    int locate(int p);
    int new_tet(const std::array<int, 4>& v);

    std::span<const Vec3d> pts_;
    std::span<const int64_t> ids_;
    std::vector<Tet> tets_;
    std::vector<int> free_;
    std::vector<uint32_t> mark_;
    uint32_t stamp_ = 0;
    std::vector<int> cavity_, stack_, fresh_;
    struct EdgeSlot {
        int a, b, tet, face;
    };
    std::vector<EdgeSlot> edges_;
    int last_ = 0;
    uint32_t rng_ = 0; // set by build()
};

// Morton (Z-order) of the points, for coherent insertion and candidate order.
void morton_order(std::span<const Vec3d> points, std::vector<int>& order);

} // namespace decimo
