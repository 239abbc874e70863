// Loading and saving triangle meshes: raw soup -> cleaned OpenMesh mesh and back.
#pragma once

#include "geometry/surface_distance.hpp"
#include "mesh/raw_mesh.hpp"
#include "mesh/tri_mesh.hpp"

#include <string>

namespace decimo {

// Reads any supported surface format. A file with vertices and no faces is a point set:
// it must be planar and is Delaunay-triangulated. Throws InputError.
SurfaceMesh load_surface(const std::string& path, const std::string& scalar_property = "",
                         bool weld = false);

// Builds the mesh from a soup. Coincident vertices are merged only with `weld` (always
// for STL and point sets; the first occurrence keeps its id). Polygons are fan-split;
// winding is made consistent per orientable component. Nothing of the input is lost:
// faces OpenMesh cannot link (a third face on an edge, a duplicate) are kept as
// side_faces, and the vertices of those, of pinches and of degenerate faces are frozen.
SurfaceMesh build_surface(const RawMesh& raw, const std::string& path, bool weld = false);

// Delaunay triangulation of planar points (z ignored); faces counter-clockwise.
void delaunay_faces(const std::vector<Vec3d>& points, std::vector<int>& faces);

// Writes the surviving vertices in input order, with every attribute the format can hold
// (PLY: all, in their types; OBJ and COFF: colours), and the live faces. The file appears
// atomically (temporary file, then rename). Returns the names of the attributes the
// format could not hold. Throws InputError on write failure.
std::vector<std::string> save_surface(const SurfaceMesh& m, const std::string& path);
// Whether save_surface can write this extension (off, obj, ply, stl).
bool is_surface_output_path(const std::string& path);

// The same compaction, as plain arrays (for tests, snapshots, the GUI).
void compact_surface(const SurfaceMesh& m, std::vector<Vec3d>& points, std::vector<int>& faces,
                     std::vector<int>* old_ids = nullptr);
// The same, as the triangle list `surface_distance` measures.
TriangleSurface triangle_surface(const SurfaceMesh& m);

// Writes to path via a temporary file in the same directory and renames it into place.
void write_atomically(const std::string& path, const std::string& contents);

} // namespace decimo
