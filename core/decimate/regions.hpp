// Regions that constrain decimation: boxes, spheres and explicit vertex lists, each with
// its own criterion and tolerance, or frozen. The same JSON is read by `decimo decimate
// --regions` and written by the viewer. Schema (README, "Regions"):
//   {"regions": [{"name": "lid", "box": {"min": [x,y,z], "max": [x,y,z]},
//                 "criterion": "plane", "tolerance": 0.002},
//                {"sphere": {"center": [x,y,z], "radius": r}, "frozen": true},
//                {"vertices": [12, 13, 40], "criterion": "original", "tolerance": 0.001}]}
// Tets: "criterion": "quality,scalar", "min_dihedral": 15, "scalar_tolerance": 0.01.
#pragma once

#include "geometry/predicates.hpp"

#include <optional>
#include <string>
#include <vector>

namespace decimo {

struct Region {
    enum class Shape { Box, Sphere, Vertices } shape = Shape::Box;
    std::string name;
    Vec3d lo, hi;      // box
    Vec3d centre;      // sphere
    double radius = 0; // sphere
    std::vector<int> vertices;
    bool frozen = false;
    std::string criterion;           // empty: the run's criterion; tets: a comma list
    std::optional<double> tolerance; // fraction of the diagonal (tets, scalar: of the range)
    std::optional<double> min_dihedral, scalar_tolerance; // tets: quality and scalar
    bool hidden = false;                                  // viewer only

    bool contains(int id, const Vec3d& p) const;
};

// Throws InputError naming the file.
std::vector<Region> load_regions(const std::string& path);
std::vector<Region> parse_regions(const std::string& json_text, const std::string& path);
// What can be checked only against the mesh: vertex ids in range, and criteria and keys
// that fit the mesh's kind (tets: pathological, quality, scalar; min_dihedral and
// scalar_tolerance only on tets). Throws InputError naming the regions file and the region.
void validate_regions(const std::vector<Region>& regions, size_t vertex_count, bool volume,
                      const std::string& path);
std::string regions_to_json(const std::vector<Region>& regions);
// "quality,scalar" -> {"quality", "scalar"}; "" -> {}.
std::vector<std::string> criterion_list(const std::string& list);
// pathological, plane, original (surfaces), quality (tets) or scalar (both).
bool is_criterion_name(const std::string& name);

} // namespace decimo
