// Surfaces the tests (and the benchmark) generate: sphere, torus, an open wavy sheet and
// a bracket-like voxel part with holes and sharp edges; and a way to compare face lists.
#pragma once

#include "mesh/raw_mesh.hpp"
#include "mesh/star.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace decimo::testing {

RawMesh make_sphere(int subdivisions); // icosphere, genus 0, closed
// The icosphere with waves of a tenth of its radius: curved everywhere, detail to lose.
RawMesh make_wavy_sphere(int subdivisions);
RawMesh make_torus(int nu, int nv);              // genus 1, closed
RawMesh make_sheet(int nx, int ny, double wave); // one boundary loop
// A plate of voxels with square through-holes: genus = holes, sharp edges, flat faces.
// res subdivides every voxel face so flat regions hold removable vertices.
RawMesh make_bracket(int holes, int res);

// Triangles (three indices each) as a sorted list, each rotated to start at its smallest
// index: equal lists mean the same faces with the same orientation.
std::vector<std::array<int, 3>> canonical_triangles(const std::vector<int>& faces);

// The fan of s's loop from loop vertex `apex`, in global vertex ids (what a criterion's
// cost() takes).
std::vector<std::array<int, 3>> fan_of(const Star& s, int apex);

// raw loaded and decimated with `plane` to 30% of its vertices: the input's small stars are
// nearly always best filled by the local Delaunay; plane's slivers leave stars that fans and
// shape fills win. feature_angle as DecimateOptions takes it (NaN: the default).
SurfaceMesh coarsened_by_plane(const RawMesh& raw, double feature_angle);

// The unit cube's 8 corners plus uniform random points inside (volume tests and benchmark).
std::vector<Vec3d> make_cube_points(int n, uint64_t seed);

} // namespace decimo::testing
