// Loading and saving triangle meshes: raw soup -> cleaned OpenMesh mesh and back.
#pragma once

#include "mesh/raw_mesh.hpp"
#include "mesh/tri_mesh.hpp"

#include <string>

namespace decimo {

// Reads any supported surface format. A file with vertices and no faces is a point set:
// it must be planar and is Delaunay-triangulated. Throws InputError.
SurfaceMesh load_surface(const std::string& path, const std::string& scalar_property = "");

// Builds the mesh from a soup: merges coincident vertices (first occurrence wins, so ids
// keep input order), drops repeated indices, fan-splits polygons, freezes the vertices of
// degenerate elements and of faces OpenMesh cannot add without breaking manifoldness.
SurfaceMesh build_surface(const RawMesh& raw, const std::string& path);

// Delaunay triangulation of planar points (z ignored); faces counter-clockwise.
void delaunay_faces(const std::vector<Vec3d>& points, std::vector<int>& faces);

// Writes the surviving vertices in input order and the live faces. The file appears
// atomically (temporary file, then rename). Throws InputError on write failure.
void save_surface(const SurfaceMesh& m, const std::string& path);
// Whether save_surface can write this extension (off, obj, ply, stl).
bool is_surface_output_path(const std::string& path);

// The same compaction, as plain arrays (for tests, snapshots, the GUI).
void compact_surface(const SurfaceMesh& m, std::vector<Vec3d>& points, std::vector<int>& faces,
                     std::vector<int>* old_ids = nullptr);

// Writes to path via a temporary file in the same directory and renames it into place.
void write_atomically(const std::string& path, const std::string& contents);

} // namespace decimo
