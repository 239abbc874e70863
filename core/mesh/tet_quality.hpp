// Shape measures of tetrahedra that FEM and CFD users judge a mesh by: the dihedral angles
// and the radius ratio (3 x inradius / circumradius: 1 for the regular tet, 0 for a flat
// one), per tet and summarised over a mesh for `--stats`, `check` and the quality
// criterion.
#pragma once

#include "mesh/tet_mesh.hpp"

#include <array>

namespace decimo {

struct DihedralRange {
    double min_deg = 180, max_deg = 0;
};
DihedralRange dihedral_range(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);
double radius_ratio(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);

struct TetQuality {
    long long tets = 0;
    double min_dihedral_deg = 180, max_dihedral_deg = 0;
    double min_radius_ratio = 1, mean_radius_ratio = 0;
    std::array<long long, 10> radius_ratio_deciles{}; // [0, 0.1), ..., [0.9, 1]
};
TetQuality tet_quality(const TetMesh& m);

} // namespace decimo
