// Whether a planar mesh is a valid embedding: its triangles cover the plane at most once.
//
// The test is the degree argument: if every triangle is positively oriented, the number
// of triangles over a point equals the winding number of the boundary around it. With one
// boundary loop that is a simple counter-clockwise polygon the winding number is 0 or 1,
// so no two triangles overlap. Vertex removal keeps this property (the new triangles tile
// the old star), which lets the remover skip its searches for edges outside the star:
// in an embedding a diagonal inside the star cannot also be an edge elsewhere.
//
// Meshes with several boundary loops (holes) are reported as not verified; they keep the
// full checks.
#pragma once

#include "mesh/tri_mesh.hpp"

namespace decimo {

bool is_planar_embedding(const SurfaceMesh& m);

} // namespace decimo
