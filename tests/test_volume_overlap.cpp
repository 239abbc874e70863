// The remover's searches for an edge or face outside the star. In an embedded mesh they
// never fire (the new tets tile the star, and a simplex inside it cannot also be one
// outside); they guard meshes whose parts overlap in space, where the fill of a star can
// recreate an edge or a face that a tet elsewhere already has.
#include "decimate/volume_decimator.hpp"
#include "decimate/volume_removal.hpp"
#include "geometry/predicates.hpp"
#include "io/volume_io.hpp"

#include <gtest/gtest.h>
#include <string>

using namespace decimo;

namespace {

// v = point 0 and its star: one tet per face of the hull `faces` (ids into points), plus
// the extra tets; each tet is turned to positive orientation.
TetMesh star_mesh(std::vector<Vec3d> points, const std::vector<std::array<int, 3>>& faces,
                  const std::vector<std::array<int, 4>>& extra) {
    TetMesh m;
    m.points = std::move(points);
    for (const auto& f : faces)
        m.tets.push_back({0, f[0], f[1], f[2]});
    m.tets.insert(m.tets.end(), extra.begin(), extra.end());
    for (auto& t : m.tets)
        if (orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
            std::swap(t[2], t[3]);
    EXPECT_EQ(finish_tet_mesh(m), "");
    return m;
}

Reason plan_thesis_path(const TetMesh& m) {
    VolumeRemover r;
    VolumeRemovalOptions opt;
    opt.fallback = false;
    return r.plan(m, 0, opt, nullptr);
}

// An octahedron squashed along z: its Delaunay fill is four tets round the edge from +z
// to -z, which is not an edge of the star.
const std::vector<Vec3d> kOctahedron = {{0, 0, 0},  {1, 0, 0},   {-1, 0, 0},  {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 0.5}, {0, 0, -0.5}};
const std::vector<std::array<int, 3>> kOctahedronFaces = {
    {1, 3, 5}, {3, 2, 5}, {2, 4, 5}, {4, 1, 5}, {3, 1, 6}, {2, 3, 6}, {4, 2, 6}, {1, 4, 6}};

// A triangular bipyramid, tall enough that its Delaunay fill is two tets on the equator
// abc: a face all of whose edges are link edges, but which is not a link face.
const std::vector<Vec3d> kBipyramid = {{0, 0, 0.1},       {1, 0, 0}, {-0.5, 0.866, 0},
                                       {-0.5, -0.866, 0}, {0, 0, 2}, {0, 0, -2}};
const std::vector<std::array<int, 3>> kBipyramidFaces = {{1, 2, 4}, {2, 3, 4}, {3, 1, 4},
                                                         {2, 1, 5}, {3, 2, 5}, {1, 3, 5}};

} // namespace

TEST(VolumeOverlap, TheFillsAreValidWithoutTheOverlappingTet) {
    EXPECT_EQ(plan_thesis_path(star_mesh(kOctahedron, kOctahedronFaces, {})), Reason::None);
    EXPECT_EQ(plan_thesis_path(star_mesh(kBipyramid, kBipyramidFaces, {})), Reason::None);
}

TEST(VolumeOverlap, AFillThatWouldDoubleAnEdgeIsRefused) {
    // A tet beside the octahedron, through it, on the edge from +z to -z.
    std::vector<Vec3d> p = kOctahedron;
    p.push_back({3, 0.5, 0});
    p.push_back({3, -0.5, 0});
    EXPECT_EQ(plan_thesis_path(star_mesh(p, kOctahedronFaces, {{5, 6, 7, 8}})), Reason::EdgeExists);
}

TEST(VolumeOverlap, AFillThatWouldTripleAFaceIsRefused) {
    // A tet on the bipyramid's equator, reaching through its upper half.
    std::vector<Vec3d> p = kBipyramid;
    p.push_back({0, 0, 3});
    EXPECT_EQ(plan_thesis_path(star_mesh(p, kBipyramidFaces, {{1, 2, 3, 6}})), Reason::EdgeExists);
}

// A star met while decimating TetGen's mesh of CGAL's fandisk (170 tets round vertex 1).
// The flips' edge removals once took a fan of the edge's ring that folded over itself:
// every tet positive and the volume right, but the tets overlapped and the mesh came out
// non-conforming. Whatever fill the fallbacks find now must leave a valid mesh.
TEST(VolumeOverlap, AFallbackFillOfAKnownHardStarLeavesAValidMesh) {
    TetMesh m = load_volume(std::string(DECIMO_SOURCE_DIR) + "/tests/data/flip-fold-star.node");
    ASSERT_FALSE(m.boundary[0]);
    VolumeRemover r;
    VolumeRemovalOptions opt;
    opt.allow_element_increase = true;
    if (r.plan(m, 0, opt, nullptr) == Reason::None) {
        r.apply(m);
        const auto problems = check_volume(m);
        EXPECT_TRUE(problems.empty())
            << problems.front() << " (path " << static_cast<int>(r.path()) << ")";
    }
}
