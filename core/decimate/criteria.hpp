// Decimation criteria: small types behind one interface. A criterion ranks a candidate
// (value, smaller goes first in priority order), says whether it may go (accepts), and may
// veto the planned replacement (accepts_result) before the mesh changes.
#pragma once

#include "mesh/star.hpp"
#include "mesh/tri_mesh.hpp"

#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace decimo {

using NewTriangles = std::span<const std::array<int, 3>>;

class Criterion {
  public:
    virtual ~Criterion() = default;
    virtual std::string name() const = 0;
    virtual double value(const SurfaceMesh& m, const Star& s) const = 0;
    virtual bool accepts(const SurfaceMesh& m, const Star& s) const = 0;
    virtual bool accepts_result(const SurfaceMesh&, const Star&, NewTriangles) { return true; }
    // After a removal was applied: the new faces, in the order of the planned triangles.
    virtual void removed(const SurfaceMesh&, const Star&, std::span<const TriMesh::FaceHandle>) {}
};

constexpr double kUnlimited = std::numeric_limits<double>::infinity();

// Every interior vertex is a candidate [2, Pathological].
std::unique_ptr<Criterion> make_pathological();
// Distance to the average plane, eq. 5.2; tolerance absolute (already scaled by the caller).
std::unique_ptr<Criterion> make_plane(double tolerance);
// Every original vertex removed so far stays within tolerance of the current surface.
// Each face carries the original points it now stands for; they move to the new faces.
std::unique_ptr<Criterion> make_original(double tolerance, const SurfaceMesh& m);
// A per-vertex scalar from the input; vertices with field <= threshold may go, lowest first.
std::unique_ptr<Criterion> make_scalar(double threshold, std::vector<double> field);

// Squared distance from point p to triangle abc (closest point on the closed triangle).
double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace decimo
