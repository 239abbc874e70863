// A static bounding-volume hierarchy over triangles for nearest-point queries: the
// original surface that the two-sided error bound measures against, and both surfaces of
// `decimo distance`. Built once (median splits on the longest axis), queried from any
// number of threads (queries only read).
#pragma once

#include "geometry/predicates.hpp"

#include <array>
#include <vector>

namespace decimo {

class TriangleBvh {
  public:
    TriangleBvh() = default;
    TriangleBvh(std::vector<Vec3d> points, std::vector<std::array<int, 3>> triangles);

    bool empty() const { return triangles_.empty(); }
    // Squared distance from p to the nearest triangle, or `bound2` if none is nearer than
    // that (a bound lets a query stop early; pass infinity for the exact nearest). Stops
    // as soon as a triangle within `enough2` is found and returns its distance: a caller
    // taking the largest of many nearest distances needs no more for that point.
    // `hint` (optional) holds the triangle a previous, nearby query found; it is tried
    // first (often it answers at once) and updated.
    double nearest2(const Vec3d& p, double bound2, double enough2 = -1, int* hint = nullptr) const;

    // Where triangle t (in the order hints use) was in the constructor's list.
    int input_index(int t) const { return input_[t]; }

  private:
    struct Node {
        Vec3d lo, hi;
        int first, count; // leaf: triangles [first, first + count); inner: count = 0
        int left, right;
    };
    int build(int first, int count, const std::vector<Vec3d>& corner_sums);
    std::vector<Vec3d> points_;
    std::vector<std::array<int, 3>> triangles_;
    std::vector<Node> nodes_;
    std::vector<int> input_;
};

// Squared distance from p to triangle abc (closest point on the closed triangle).
double point_triangle_distance2(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

} // namespace decimo
