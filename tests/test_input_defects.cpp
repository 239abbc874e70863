// Real-world input that is not a clean manifold: flipped faces, a third face on an edge,
// duplicate faces, pinches made by welding, a Moebius strip. Every input face must reach
// the output unless decimation replaced it, and no new boundary edge may appear.
#include "decimate/surface_decimator.hpp"
#include "io/surface_io.hpp"
#include "mesh/mesh_check.hpp"
#include "test_meshes.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace decimo;
using namespace decimo::testing;

namespace {

void add_face(RawMesh& r, std::initializer_list<int> f) {
    r.indices.insert(r.indices.end(), f);
    r.face_offsets.push_back(static_cast<int>(r.indices.size()));
}

// Decimates raw with the pathological criterion (every removable vertex goes), writes
// and re-reads the result as a user would, and checks it against the input as loaded.
struct RoundTrip {
    SurfaceMesh input, output;
    long long removed = 0;
};
RoundTrip decimate_and_reload(const RawMesh& raw, bool weld = false) {
    RoundTrip o;
    o.input = build_surface(raw, "input", weld);
    SurfaceMesh m = build_surface(raw, "input", weld);
    DecimateOptions opt;
    opt.criterion = "pathological";
    SurfaceDecimator dec(m, opt);
    dec.run();
    o.removed = dec.stats().removed;
    CheckReport rep = check_surface(m);
    EXPECT_TRUE(rep.valid) << (rep.problems.empty() ? "" : rep.problems.front());
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("decimo_defects_" + std::to_string(::getpid()) + ".off"))
                                 .string();
    save_surface(m, path);
    o.output = load_surface(path);
    std::filesystem::remove(path);
    return o;
}

void expect_nothing_lost(const RoundTrip& o) {
    for (const auto& p : compare_with_reference(o.input, o.output))
        ADD_FAILURE() << p;
    EXPECT_EQ(o.output.topology.non_manifold_edges, o.input.topology.non_manifold_edges);
    EXPECT_EQ(o.output.topology.duplicate_faces, o.input.topology.duplicate_faces);
}

// A flat grid of (n+1)^2 vertices in z = 0, two triangles per cell, counter-clockwise.
RawMesh grid(int n, double x0 = 0, double y0 = 0) {
    RawMesh r;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            r.points.push_back({x0 + i, y0 + j, 0.01 * std::sin(i * 1.3 + j)});
    auto id = [&](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            add_face(r, {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            add_face(r, {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return r;
}

} // namespace

TEST(InputDefects, FlippedFacesOfASphereAreReorientedAndKept) {
    RawMesh raw = make_sphere(3);
    long long flipped = 0;
    for (size_t f = 0; f < raw.face_count(); f += 7, ++flipped)
        std::swap(raw.indices[raw.face_offsets[f] + 1], raw.indices[raw.face_offsets[f] + 2]);
    RoundTrip o = decimate_and_reload(raw);
    EXPECT_EQ(o.input.reoriented.flipped, flipped);
    EXPECT_EQ(o.input.mesh.n_faces(), raw.face_count()); // none lost at load
    EXPECT_TRUE(o.input.side_faces.empty());
    EXPECT_GT(o.removed, 0);
    expect_nothing_lost(o);
    int c, b, g;
    topology_summary(o.output, c, b, g);
    EXPECT_EQ(b, 0); // still closed
}

TEST(InputDefects, AThirdFaceOnAnEdgeIsKeptAndItsEdgeStaysNonManifold) {
    RawMesh raw = grid(6);
    const int fin = static_cast<int>(raw.points.size());
    raw.points.push_back({3, 3.5, 2}); // above the interior edge (3,3)-(3,4)... a fin on it
    add_face(raw, {3 * 7 + 3, 4 * 7 + 3, fin});
    RoundTrip o = decimate_and_reload(raw);
    EXPECT_EQ(o.input.topology.non_manifold_edges, 1);
    EXPECT_EQ(o.input.side_faces.size(), 1u);
    EXPECT_TRUE(o.input.frozen[3 * 7 + 3] && o.input.frozen[4 * 7 + 3]);
    EXPECT_GT(o.removed, 0);
    expect_nothing_lost(o);
    EXPECT_EQ(o.output.topology.non_manifold_edges, 1);
}

TEST(InputDefects, ThreeFacesOnOneEdgeAloneAllSurvive) {
    // The whole file: a fan of three faces on edge 0-1 and two more faces beside one.
    RawMesh raw;
    raw.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}, {1.5, 1, 0}};
    add_face(raw, {0, 1, 2});
    add_face(raw, {1, 0, 3});
    add_face(raw, {0, 1, 4});
    add_face(raw, {1, 5, 2});
    add_face(raw, {2, 5, 4});
    SurfaceMesh m = build_surface(raw, "fan");
    std::vector<Vec3d> p;
    std::vector<int> f;
    compact_surface(m, p, f);
    EXPECT_EQ(f.size() / 3, 5u);
    EXPECT_EQ(m.topology.non_manifold_edges, 1);
    RoundTrip o = decimate_and_reload(raw);
    expect_nothing_lost(o);
}

TEST(InputDefects, DuplicateFacesAreKept) {
    RawMesh raw = grid(6);
    add_face(raw, {8, 9, 16});   // the first triangle of cell (1, 1), again
    add_face(raw, {30, 31, 38}); // and of cell (2, 4)
    RoundTrip o = decimate_and_reload(raw);
    EXPECT_EQ(o.input.topology.duplicate_faces, 2);
    EXPECT_GT(o.removed, 0);
    expect_nothing_lost(o);
}

TEST(InputDefects, WeldingMakesAPinchThatStaysAndDecimationAroundItWorks) {
    // Two sheets that touch at one corner: the same position twice in the file.
    RawMesh raw = grid(5);
    RawMesh second = grid(5, 5, 5);
    const int offset = static_cast<int>(raw.points.size());
    raw.points.insert(raw.points.end(), second.points.begin(), second.points.end());
    for (size_t f = 0; f < second.face_count(); ++f) {
        std::vector<int> face;
        for (int k = second.face_offsets[f]; k < second.face_offsets[f + 1]; ++k)
            face.push_back(second.indices[k] + offset);
        add_face(raw, {face[0], face[1], face[2]});
    }
    raw.points[offset] = raw.points[35]; // the corner (5, 5) of the first sheet
    RoundTrip kept = decimate_and_reload(raw);
    EXPECT_EQ(kept.input.topology.pinch_vertices, 0); // unwelded: two separate corners
    expect_nothing_lost(kept);
    RoundTrip welded = decimate_and_reload(raw, true);
    EXPECT_EQ(welded.input.topology.pinch_vertices, 1);
    EXPECT_GT(welded.removed, 0);
    for (const auto& p : compare_with_reference(welded.input, welded.output))
        ADD_FAILURE() << p;
}

TEST(InputDefects, AMoebiusStripKeepsItsWinding) {
    RawMesh raw;
    const int n = 24;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * M_PI * i / n;
        for (int s : {-1, 1}) {
            const double w = 0.3 * s, r = 1 + w * std::cos(t / 2);
            raw.points.push_back({r * std::cos(t), r * std::sin(t), w * std::sin(t / 2)});
        }
    }
    for (int i = 0; i < n; ++i) {
        const int a = 2 * i, b = 2 * i + 1;
        // The last quad joins the strip with a half twist.
        const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
        add_face(raw, {a, c, b});
        add_face(raw, {b, c, d});
    }
    SurfaceMesh m = build_surface(raw, "moebius");
    EXPECT_EQ(m.reoriented.unorientable_components, 1);
    EXPECT_EQ(m.reoriented.flipped, 0);
    std::vector<Vec3d> p;
    std::vector<int> f;
    compact_surface(m, p, f);
    EXPECT_EQ(f.size() / 3, raw.face_count());
}

// Two fans of four triangles that touch at one vertex (a pinch, as in CGAL's pig.stl),
// their faces given in several orders: the boundary is two loops, one per sheet, whatever
// the order OpenMesh met the faces in. Following OpenMesh's boundary links through the
// pinch made one loop of the two here, and on pig.stl a count that changed with the order.
TEST(InputDefects, TopologyAtAPinchDoesNotDependOnFaceOrder) {
    RawMesh base;
    base.points = {{0, 0, 0},  {1, 0, 0},   {1, 1, 0},  {0, 1, 0}, {-1, 1, 0},
                   {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}};
    // Sheet A round the pinch 0 from 1 to 5 (upper half), sheet B from 5 to 1 (lower half)
    // through other vertices: 0 is shared, nothing else.
    base.points.push_back({-1, -1.2, 0}); // 9
    base.points.push_back({1, -1.2, 0});  // 10
    const std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4},  {0, 4, 5},
                                                   {0, 6, 9}, {0, 9, 7}, {0, 7, 10}, {0, 10, 8}};
    for (const std::vector<int>& order : {std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7},
                                          {4, 5, 6, 7, 0, 1, 2, 3},
                                          {0, 4, 1, 5, 2, 6, 3, 7},
                                          {7, 3, 6, 2, 5, 1, 4, 0}}) {
        RawMesh raw = base;
        for (int f : order)
            add_face(raw, {faces[f][0], faces[f][1], faces[f][2]});
        const SurfaceMesh m = build_surface(raw, "pinch");
        int c, b, g;
        topology_summary(m, c, b, g);
        EXPECT_EQ(c, 1);
        EXPECT_EQ(b, 2);
        EXPECT_EQ(g, 0);
    }
}
