// Tetrahedral mesh files: TetGen .node/.ele, Medit .mesh, VTK legacy .vtk (unstructured
// grid), Gmsh .msh 2.2 and 4.1 ASCII. A .node without .ele is a point set and is
// Delaunay-tetrahedralized. Readers throw InputError naming the file.
#pragma once

#include "mesh/tet_mesh.hpp"

#include <string>

namespace decimo {

bool is_volume_path(const std::string& path); // by extension
TetMesh load_volume(const std::string& path);
// OUT as X.ele or X.node writes both X.node and X.ele. Atomic per file.
// Returns what the format could not hold (one phrase each), so the caller can say so.
std::vector<std::string> save_volume(const TetMesh& m, const std::string& path);
// Delaunay tetrahedralization of a point set (Bowyer-Watson, Morton order).
TetMesh tetrahedralize(const std::vector<Vec3d>& points, const std::string& path);
// Surviving vertices in input order and alive tets, renumbered.
void compact_volume(const TetMesh& m, std::vector<Vec3d>& points,
                    std::vector<std::array<int, 4>>& tets);

} // namespace decimo
