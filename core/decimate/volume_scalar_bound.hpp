// The interpolation-error bound of `--criterion scalar` on tets: a removal is accepted only
// if linear interpolation over the new tets reproduces, within the tolerance, the field at
// the removed vertex and at every vertex removed before whose location the star's tets
// carried. Each tet carries the removed vertices inside it; on a removal they and v move
// to the new tet that holds them, so the bound holds for every removed vertex at the end
// (measured by point location in the result, as a test does).
#pragma once

#include "mesh/tet_mesh.hpp"

#include <array>
#include <limits>
#include <span>
#include <vector>

namespace decimo {

class VolumeScalarBound {
  public:
    explicit VolumeScalarBound(std::vector<double> field) : field_(std::move(field)) {}
    // The largest interpolation error of the fill `tets` (global vertex ids) replacing the
    // star of v (tets `star`); it remembers which new tet holds each point for removed().
    // It stops at the first point whose error exceeds `stop_above` and returns that error.
    double error(const TetMesh& m, int v, std::span<const int> star,
                 std::span<const std::array<int, 4>> tets,
                 double stop_above = std::numeric_limits<double>::infinity());
    bool accepts(const TetMesh& m, int v, std::span<const int> star,
                 std::span<const std::array<int, 4>> tets, double tolerance) {
        return error(m, v, star, tets, tolerance) <= tolerance;
    }
    // After the fill last priced was applied: `fresh` are its tets' ids, in order.
    void removed(std::span<const int> star, std::span<const int> fresh);
    // An undo put the star back: `star` ids again hold what they held (saved by carried()).
    std::vector<std::vector<int>> carried(std::span<const int> tets) const;
    void restore(std::span<const int> tets, std::span<const int> fresh,
                 const std::vector<std::vector<int>>& saved);

  private:
    std::vector<double> field_;
    std::vector<std::vector<int>> carried_; // per tet id: removed vertices inside it
    std::vector<int> points_, owner_;       // of the last error() call
};

} // namespace decimo
