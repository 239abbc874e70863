// Volume decimation (chapter 6): random Delaunay tetrahedrizations, a co-spherical grid,
// the thesis's unit cube, a non-Delaunay (jittered) mesh that needs the fallback, and the
// file formats.
#include "decimate/regions.hpp"
#include "decimate/volume_decimator.hpp"
#include "decimate/volume_flips.hpp"
#include "geometry/delaunay_3d.hpp"
#include "io/input_error.hpp"
#include "io/volume_io.hpp"
#include "mesh/tet_quality.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace decimo;
namespace fs = std::filesystem;

namespace {

std::vector<Vec3d> cube_points(int n, uint64_t seed) {
    return decimo::testing::make_cube_points(n, seed);
}

TetMesh mesh_of(const std::vector<Vec3d>& p) {
    TetMesh m = tetrahedralize(p, "generated");
    EXPECT_EQ(finish_tet_mesh(m), "");
    return m;
}

struct Result {
    long long interior, removed;
};

Result decimate_and_check(TetMesh& m, const DecimateOptions& o, bool expect_delaunay,
                          int check_every = 0) {
    auto boundary0 = boundary_by_position(m);
    double v0 = total_volume(m);
    VolumeDecimator dec(m, o);
    long long k = 0;
    StepRecord r;
    while (dec.step(check_every ? &r : nullptr) != Outcome::Finished) {
        if (check_every && ++k % check_every == 0) {
            auto problems = check_volume(m);
            EXPECT_TRUE(problems.empty()) << "after step " << k << ": " << problems.front();
            if (!problems.empty()) break;
            if (expect_delaunay) {
                EXPECT_EQ(count_non_delaunay_faces(m), 0) << "after step " << k;
            }
        }
    }
    auto problems = check_volume(m);
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
    EXPECT_EQ(boundary_by_position(m), boundary0);
    EXPECT_NEAR(total_volume(m), v0, 1e-9 * v0);
    if (expect_delaunay) {
        EXPECT_EQ(count_non_delaunay_faces(m), 0);
    }
    return {dec.stats().interior_vertices_initial, dec.stats().removed};
}

} // namespace

TEST(Volume, DelaunayTetrahedralizationIsDelaunayAndValid) {
    TetMesh m = mesh_of(cube_points(2000, 1));
    EXPECT_TRUE(check_volume(m).empty());
    EXPECT_EQ(count_non_delaunay_faces(m), 0);
    EXPECT_NEAR(total_volume(m), 1.0, 1e-12);
}

TEST(Volume, Random1kPathologicalStaysDelaunayAfterEveryRemoval) {
    TetMesh m = mesh_of(cube_points(1000, 2));
    Result r = decimate_and_check(m, {}, true, 25);
    EXPECT_GE(r.removed * 1000, r.interior * 999);
}

TEST(Volume, Random6kRemovesNearlyAllInterior) {
    TetMesh m = mesh_of(cube_points(6000, 3));
    Result r = decimate_and_check(m, {}, true);
    EXPECT_GE(r.removed * 1000, r.interior * 999);
}

// --order shuffle takes the vertices in a seeded random order (it was once taken for the
// queue without a word): the seed decides the mesh, and it stays valid and Delaunay.
// There is no greedy order for tets, and asking for one is refused.
TEST(Volume, ShuffleOrderIsSeededAndPriorityIsRefused) {
    const TetMesh input = mesh_of(cube_points(2000, 4));
    auto run = [&](Order order, uint64_t seed) {
        TetMesh m = input;
        DecimateOptions o;
        o.order = order;
        o.seed = seed;
        o.target_ratio = 0.5;
        VolumeDecimator dec(m, o);
        dec.run();
        EXPECT_TRUE(check_volume(m).empty());
        EXPECT_EQ(count_non_delaunay_faces(m), 0);
        return m.tets;
    };
    const auto queue = run(Order::Queue, 1), a = run(Order::Shuffle, 1);
    EXPECT_NE(a, queue);
    EXPECT_EQ(run(Order::Shuffle, 1), a);
    EXPECT_NE(run(Order::Shuffle, 2), a);
    TetMesh m = input;
    DecimateOptions o;
    o.order = Order::Priority;
    EXPECT_THROW(VolumeDecimator(m, o), std::invalid_argument);
}

TEST(Volume, RegularGridCosphericalEverywhere) {
    std::vector<Vec3d> p;
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                p.push_back({double(x), double(y), double(z)});
    TetMesh m = mesh_of(p);
    TetMesh again = m;
    EXPECT_EQ(count_non_delaunay_faces(m), 0);
    // The thesis's rule (no tet-count increase) leaves a few vertices whose removal would add
    // tets; allowing the increase removes all of them. Both stay Delaunay.
    Result r = decimate_and_check(m, {}, true);
    EXPECT_GE(r.removed * 100, r.interior * 95);
    DecimateOptions allow;
    allow.allow_element_increase = true;
    Result all = decimate_and_check(again, allow, true);
    EXPECT_EQ(all.removed, all.interior);
}

TEST(Volume, ThesisUnitCubeSucceeds) { // Figure 6.4: a unit cube with interior points
    TetMesh m = mesh_of(cube_points(41, 64));
    DecimateOptions thesis;
    thesis.fallback = false;
    Result r = decimate_and_check(m, thesis, true, 1);
    EXPECT_EQ(r.removed, r.interior);
}

TEST(Volume, JitteredNonDelaunayMeshNeedsTheFallback) {
    // Move interior vertices a little (keeping every tet positive): no longer Delaunay.
    auto make = [] {
        TetMesh m = mesh_of(cube_points(1500, 5));
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> u(-0.06, 0.06);
        for (size_t v = 0; v < m.points.size(); ++v) {
            if (m.boundary[v]) continue;
            Vec3d old = m.points[v];
            m.points[v] = {old.x + u(rng), old.y + u(rng), old.z + u(rng)};
            bool ok = true;
            for (const auto& t : m.tets) // cheap enough at this size
                if ((t[0] == int(v) || t[1] == int(v) || t[2] == int(v) || t[3] == int(v)) &&
                    orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) <= 0)
                    ok = false;
            if (!ok) m.points[v] = old;
        }
        return m;
    };
    TetMesh a = make(), b = make();
    ASSERT_GT(count_non_delaunay_faces(a), 0);
    DecimateOptions thesis;
    thesis.fallback = false;
    Result ra = decimate_and_check(a, thesis, false);
    Result rb = decimate_and_check(b, {}, false);
    EXPECT_GT(rb.removed, ra.removed);
    EXPECT_GE(rb.removed * 100, rb.interior * 99)
        << "fallback reached " << 100.0 * rb.removed / rb.interior << "%";
}

TEST(Volume, StepRecordHoldsTetsAndSpheres) {
    TetMesh m = mesh_of(cube_points(300, 7));
    VolumeDecimator dec(m, {});
    StepRecord r;
    int checked = 0;
    while (checked < 20 && dec.step(&r) != Outcome::Finished) {
        if (r.outcome != Outcome::Removed) continue;
        ++checked;
        EXPECT_EQ(r.vertices_per_simplex, 4);
        const size_t tets = r.local_simplices.size() / 4;
        ASSERT_EQ(r.spheres.size(), tets);
        ASSERT_EQ(r.classification.phase2.size(), tets);
        for (size_t t = 0; t < tets; ++t)
            for (int k = 0; k < 4; ++k) {
                const Vec3d& p = r.loop_positions[r.local_simplices[4 * t + k]];
                const Sphere& s = r.spheres[t];
                double d = std::sqrt((p.x - s.centre.x) * (p.x - s.centre.x) +
                                     (p.y - s.centre.y) * (p.y - s.centre.y) +
                                     (p.z - s.centre.z) * (p.z - s.centre.z));
                EXPECT_NEAR(d, s.radius, 1e-8 * (1 + s.radius));
            }
    }
    EXPECT_EQ(checked, 20);
}

TEST(VolumeIO, EveryFormatRoundTrips) {
    TetMesh m = mesh_of(cube_points(200, 11));
    std::string dir =
        (fs::temp_directory_path() / ("decimo_vol_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir);
    for (const char* name : {"a.ele", "b.mesh", "c.vtk", "d.msh"}) {
        std::string p = dir + "/" + name;
        save_volume(m, p);
        TetMesh r = load_volume(p);
        EXPECT_EQ(r.points.size(), m.points.size()) << name;
        EXPECT_EQ(r.tets.size(), m.tet_count()) << name;
        EXPECT_EQ(boundary_by_position(r), boundary_by_position(m)) << name;
    }
    // A .node alone is a point set: tetrahedralized.
    fs::remove(dir + "/a.ele");
    TetMesh pts = load_volume(dir + "/a.node");
    EXPECT_EQ(pts.tet_count(), m.tet_count());
    // Gmsh 4.1 as Gmsh writes it: entity blocks, separate tags and coordinates.
    std::ofstream(dir + "/g41.msh")
        << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 5 1 5\n3 1 0 5\n1\n2\n3\n4\n5\n"
           "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n$EndNodes\n$Elements\n2 3 1 3\n"
           "2 1 2 1\n1 1 2 3\n3 1 4 2\n2 1 2 3 4\n3 2 3 4 5\n$EndElements\n";
    TetMesh g = load_volume(dir + "/g41.msh");
    EXPECT_EQ(g.tet_count(), 2u);
    // The triangle is kept with its entity as reference, its vertices frozen.
    ASSERT_EQ(g.kept_elements.size(), 1u);
    EXPECT_EQ(g.kept_elements[0].ref, 1);
    EXPECT_TRUE(g.frozen[0] && g.frozen[1] && g.frozen[2]);
    fs::remove_all(dir);
}

TEST(VolumeIO, BadInputNamesTheFile) {
    std::string dir =
        (fs::temp_directory_path() / ("decimo_volbad_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir);
    struct Case {
        const char* name;
        const char* text;
    } cases[] = {
        {"t.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 "
                   "0 1 0\nTetrahedra\n1\n1 2 3 9 0\nEnd\n"},
        {"t.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\n"},
        {"t.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n99999999\n"},
        {"e.node", "4 3 0 0\n0 0 0 0\n1 1 1 1\n"},
        {"f.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 2 2 0\n"}, // coplanar point set
        // Two tets on the same side of their common face: conforming, but overlapping.
        {"o.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 "
                   "0\n0 0 1 0\n0.2 0.2 0.5 0\nTetrahedra\n2\n1 2 3 4 0\n1 2 3 5 0\nEnd\n"},
    };
    for (const auto& c : cases) {
        std::string p = dir + "/" + c.name;
        std::ofstream(p) << c.text;
        try {
            load_volume(p);
            ADD_FAILURE() << c.name << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
            if (std::string(c.name) == "o.mesh") {
                EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
            }
        }
    }
    fs::remove_all(dir);
}

namespace {

// Live tets as sorted vertex quadruples, for comparing two states of a mesh.
std::vector<std::array<int, 4>> canonical_tets(const TetMesh& mesh) {
    std::vector<std::array<int, 4>> t;
    for (size_t i = 0; i < mesh.tets.size(); ++i)
        if (mesh.alive[i]) {
            auto q = mesh.tets[i];
            std::sort(q.begin(), q.end());
            t.push_back(q);
        }
    std::sort(t.begin(), t.end());
    return t;
}

} // namespace

TEST(Volume, UndoRestoresTheTetsExactly) {
    TetMesh m = mesh_of(cube_points(400, 13));
    auto canon = canonical_tets;
    auto before = canon(m);
    DecimateOptions o;
    o.keep_history = true;
    VolumeDecimator dec(m, o);
    for (int i = 0; i < 60; ++i)
        dec.step();
    auto path_total = [&] {
        long long n = 0;
        for (long long c : dec.stats().paths)
            n += c;
        return n;
    };
    while (dec.undo()) {
        ASSERT_TRUE(check_volume(m).empty());
        ASSERT_EQ(path_total(), dec.stats().removed); // undo takes its path's count back
    }
    EXPECT_EQ(dec.stats().removed, 0);
    EXPECT_EQ(canon(m), before);
    EXPECT_EQ(count_non_delaunay_faces(m), 0);
    ASSERT_TRUE(dec.redo());
    EXPECT_TRUE(check_volume(m).empty());
    EXPECT_EQ(dec.vertex_count(), 399);
}

TEST(Volume, PreviewChangesNothingAndRemoveDoesWhatItShowed) {
    TetMesh m = mesh_of(cube_points(300, 21));
    DecimateOptions o;
    o.keep_history = true;
    VolumeDecimator dec(m, o);
    const auto before = canonical_tets(m);
    // The first interior vertex that can go.
    int v = -1;
    StepRecord rec;
    for (int w = 8; w < 300 && v < 0; ++w)
        if (dec.preview(w, rec) == Reason::None) v = w;
    ASSERT_GE(v, 0);
    EXPECT_EQ(canonical_tets(m), before); // previews leave the mesh alone
    EXPECT_EQ(rec.candidate, v);
    EXPECT_FALSE(rec.loop.empty());
    // The inserted tets as a set (the local tessellation may list them in another order).
    auto tet_set = [](const std::vector<int>& flat) {
        std::vector<std::array<int, 4>> t;
        for (size_t i = 0; i + 3 < flat.size(); i += 4) {
            std::array<int, 4> q{flat[i], flat[i + 1], flat[i + 2], flat[i + 3]};
            std::sort(q.begin(), q.end());
            t.push_back(q);
        }
        std::sort(t.begin(), t.end());
        return t;
    };
    const auto shown = tet_set(rec.inserted);
    ASSERT_FALSE(shown.empty());
    ASSERT_EQ(dec.remove(v, &rec), Reason::None);
    EXPECT_EQ(tet_set(rec.inserted), shown); // the removal inserted what the preview drew
    EXPECT_EQ(dec.vertex_count(), 299);
    EXPECT_TRUE(check_volume(m).empty());
    EXPECT_EQ(dec.preview(v, rec), Reason::Frozen);   // gone
    EXPECT_EQ(dec.preview(0, rec), Reason::Boundary); // a cube corner
    ASSERT_TRUE(dec.undo());
    EXPECT_EQ(canonical_tets(m), before);
}

TEST(Volume, RunForStopsAtTheVertexCount) {
    TetMesh m = mesh_of(cube_points(300, 5));
    VolumeDecimator dec(m, {});
    const long long stop_at = dec.vertex_count() - 100;
    bool over = false;
    for (int batches = 0; !over && batches < 100000; ++batches)
        over = dec.run_for(0.0005, stop_at);
    EXPECT_TRUE(over);
    EXPECT_EQ(dec.vertex_count(), stop_at);
    EXPECT_TRUE(check_volume(m).empty());
}

namespace {

TetMesh bracket_tets() { // a TetGen -pq quality mesh (not Delaunay: 619 faces)
    return load_volume(std::string(DECIMO_SOURCE_DIR) + "/assets/bracket-tets.node");
}

// The largest error, over the vertices `after` lost, of linear interpolation of `field`
// over the tet of `after` that holds the vertex (brute-force point location).
double worst_interpolation_error(const TetMesh& before, const TetMesh& after,
                                 const std::vector<double>& field) {
    double worst = 0;
    for (size_t v = 0; v < before.points.size(); ++v) {
        if (before.vertex_tet[v] < 0 || after.vertex_tet[v] >= 0) continue;
        const Vec3d& p = before.points[v];
        double best = -INFINITY, value = 0;
        for (size_t t = 0; t < after.tets.size(); ++t) {
            if (!after.alive[t]) continue;
            const auto& q = after.tets[t];
            const Vec3d &a = after.points[q[0]], &b = after.points[q[1]], &c = after.points[q[2]],
                        &d = after.points[q[3]];
            const double whole = tet_volume(a, b, c, d);
            const double w[4] = {tet_volume(p, b, c, d) / whole, tet_volume(a, p, c, d) / whole,
                                 tet_volume(a, b, p, d) / whole, tet_volume(a, b, c, p) / whole};
            const double inside = std::min({w[0], w[1], w[2], w[3]});
            if (inside > best)
                best = inside, value = w[0] * field[q[0]] + w[1] * field[q[1]] +
                                       w[2] * field[q[2]] + w[3] * field[q[3]];
        }
        worst = std::max(worst, std::fabs(value - field[v]));
    }
    return worst;
}

void add_field(TetMesh& m, const char* name, double (*f)(const Vec3d&)) {
    PointField pf;
    pf.kind = "SCALARS", pf.name = name, pf.type = "double";
    for (const Vec3d& p : m.points)
        pf.values.push_back(f(p));
    m.point_fields.push_back(pf);
}

double quadratic_field(const Vec3d& p) {
    return p.x * p.x + 4 * p.y * p.y + p.z * p.z;
}
double boundary_layer_field(const Vec3d& p) {
    return std::tanh(p.z / 0.3);
}
double vortex_field(const Vec3d& p) {
    return std::exp(-((p.x - 4) * (p.x - 4) + (p.y - 3) * (p.y - 3)) / 2.0);
}

// How many interior vertices go with no criterion at all.
long long probe_interior_removable(TetMesh m) {
    VolumeDecimator dec(m, {});
    dec.run();
    return dec.stats().removed_interior;
}

} // namespace

// Issue 13: the thesis's path first, then fallback passes (collapse, flips, fills with more
// tets than the star) only when it stalls. On a quality mesh that is not Delaunay the
// thesis alone removes almost nothing; with the fallbacks every interior vertex goes,
// and edge removals (flips) are needed for some.
TEST(Volume, QualityMeshLosesItsInteriorByFlipsWhenTheThesisStalls) {
    TetMesh thesis_mesh = bracket_tets(), mesh = bracket_tets();
    DecimateOptions thesis;
    thesis.fallback = false;
    const Result t = decimate_and_check(thesis_mesh, thesis, false);
    VolumeDecimator probe(mesh, {});
    probe.run();
    const DecimateStats& st = probe.stats();
    EXPECT_TRUE(check_volume(mesh).empty());
    EXPECT_LT(t.removed * 20, t.interior); // the thesis path alone: under 5%
    EXPECT_GE(st.removed_interior * 1000, st.interior_vertices_initial * 999)
        << st.removed_interior << " of " << st.interior_vertices_initial;
    EXPECT_GT(st.paths[static_cast<int>(RemovalPath::Flips)], 0);
    EXPECT_GT(st.fallback_passes, 0);
    TetMesh again = bracket_tets();
    decimate_and_check(again, {}, false); // boundary and volume kept
}

// On Delaunay input the thesis's path does it all: no fallback pass takes over.
TEST(Volume, DelaunayInputIsLeftToTheThesisPath) {
    TetMesh m = mesh_of(cube_points(1500, 3));
    VolumeDecimator dec(m, {});
    dec.run();
    const DecimateStats& st = dec.stats();
    EXPECT_EQ(st.paths[static_cast<int>(RemovalPath::Collapse)], 0);
    EXPECT_EQ(st.paths[static_cast<int>(RemovalPath::Flips)], 0);
    EXPECT_GT(st.paths[static_cast<int>(RemovalPath::Delaunay)], 0);
}

TEST(Volume, DihedralAnglesAndRadiusRatioOfKnownTets) {
    const Vec3d a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1}; // regular
    EXPECT_NEAR(dihedral_range(a, b, c, d).min_deg, 70.528779, 1e-5);
    EXPECT_NEAR(dihedral_range(b, a, c, d).max_deg, 70.528779, 1e-5);
    EXPECT_NEAR(radius_ratio(a, b, c, d), 1, 1e-12);
    const Vec3d o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}; // a cube's corner
    EXPECT_NEAR(dihedral_range(o, x, y, z).min_deg, 54.735610, 1e-5);
    EXPECT_NEAR(dihedral_range(o, x, y, z).max_deg, 90, 1e-9);
    const Vec3d flat{0.5, 0.3, 1e-7}; // nearly flat: angles near 0 and 180 whatever the order
    for (const auto& r : {dihedral_range(o, x, y, flat), dihedral_range(x, o, y, flat)}) {
        EXPECT_LT(r.min_deg, 1e-3);
        EXPECT_GT(r.max_deg, 179.99);
    }
}

// `--criterion quality`: the smallest dihedral angle never falls below the input's, and
// with --min-dihedral DEG never below min(DEG, the input's); the other fills still go.
TEST(Volume, QualityCriterionKeepsTheSmallestDihedralAngle) {
    const TetQuality input = tet_quality(bracket_tets());
    for (double deg : {double(NAN), 10.0}) {
        TetMesh m = bracket_tets();
        DecimateOptions o;
        o.criterion = "quality";
        o.min_dihedral = deg;
        const Result r = decimate_and_check(m, o, false);
        const double floor_deg =
            std::isnan(deg) ? input.min_dihedral_deg : std::min(deg, input.min_dihedral_deg);
        EXPECT_GE(tet_quality(m).min_dihedral_deg, floor_deg - 1e-9) << "DEG " << deg;
        EXPECT_GT(r.removed * 2, r.interior) << "DEG " << deg;
    }
    TetMesh plain = bracket_tets();
    decimate_and_check(plain, {}, false);
    EXPECT_LT(tet_quality(plain).min_dihedral_deg, input.min_dihedral_deg); // what it guards
}

// `--criterion scalar` on tets: a linear field is reproduced exactly, so every interior
// vertex may go; a quadratic one stays within the tolerance at every removed vertex,
// measured by point location in the result.
TEST(Volume, ScalarCriterionBoundsTheInterpolationError) {
    TetMesh linear = bracket_tets();
    add_field(linear, "linear", [](const Vec3d& p) { return 2 * p.x + 3 * p.y - p.z; });
    DecimateOptions o;
    o.criterion = "scalar";
    VolumeDecimator all(linear, o);
    all.run();
    EXPECT_EQ(all.stats().removed_interior, probe_interior_removable(bracket_tets()));

    // CFD-like fields on the bracket (about 8 x 6 x 1.5): a quadratic, a boundary layer
    // tanh(d / delta) off the bottom wall, and a vortex round a vertical axis.
    struct Field {
        const char* name;
        double (*f)(const Vec3d&);
    };
    const Field fields[] = {{"quadratic", quadratic_field},
                            {"boundary layer", boundary_layer_field},
                            {"vortex", vortex_field}};
    for (const Field& field : fields) {
        TetMesh before = bracket_tets(), m = bracket_tets();
        add_field(m, field.name, field.f);
        o.tolerance = 0.01; // of the field's range
        VolumeDecimator dec(m, o);
        dec.run();
        std::vector<double> f;
        for (const Vec3d& p : before.points)
            f.push_back(field.f(p));
        const double tol =
            0.01 * (*std::max_element(f.begin(), f.end()) - *std::min_element(f.begin(), f.end()));
        EXPECT_GT(dec.stats().removed, 10) << field.name;
        EXPECT_LT(dec.stats().removed_interior, dec.stats().interior_vertices_initial)
            << field.name;
        EXPECT_LE(worst_interpolation_error(before, m, f), tol * (1 + 1e-9)) << field.name;
        EXPECT_TRUE(check_volume(m).empty()) << field.name;
    }
}

// The search that finishes a small stuck star: a cube's surface is tiled by positive tets
// of the right volume; of the two ways to split a twisted prism's sides, one is
// Schoenhardt's polyhedron, which no set of tets on its vertices tiles, and the other is
// the convex hull of the six points.
TEST(Volume, SmallPolyhedraAreTetrahedralizedOrProvedImpossible) {
    // Orients the first face by a point inside, the others consistently with it (each edge
    // crossed in opposite directions by its two faces): a non-convex polyhedron's faces
    // cannot all be oriented by one inside point.
    auto orient_inwards = [](const std::vector<Vec3d>& P, std::vector<std::array<int, 3>> faces,
                             const Vec3d& inside) {
        auto& f0 = faces[0];
        if (orient3d(P[f0[0]], P[f0[1]], P[f0[2]], inside) < 0) std::swap(f0[1], f0[2]);
        std::vector<char> done(faces.size(), 0);
        done[0] = 1;
        for (bool changed = true; changed;) {
            changed = false;
            for (size_t i = 0; i < faces.size(); ++i)
                for (size_t j = 0; j < faces.size(); ++j) {
                    if (!done[i] || done[j]) continue;
                    for (int e = 0; e < 3; ++e)
                        for (int k = 0; k < 3; ++k) {
                            const int u = faces[i][e], v = faces[i][(e + 1) % 3];
                            auto& g = faces[j];
                            if (g[k] == u && g[(k + 1) % 3] == v) std::swap(g[0], g[1]);
                            if ((g[0] == v && g[1] == u) || (g[1] == v && g[2] == u) ||
                                (g[2] == v && g[0] == u))
                                done[j] = 1, changed = true;
                        }
                }
        }
        return faces;
    };
    auto volume_of = [](const std::vector<Vec3d>& P, const TetList& tets) {
        double v = 0;
        for (const auto& t : tets) {
            EXPECT_GT(orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]), 0);
            v += tet_volume(P[t[0]], P[t[1]], P[t[2]], P[t[3]]);
        }
        return v;
    };
    std::vector<Vec3d> cube;
    for (int i = 0; i < 8; ++i)
        cube.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    const std::vector<std::array<int, 3>> cube_faces = {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6},
                                                        {0, 1, 5}, {0, 5, 4}, {2, 3, 7}, {2, 7, 6},
                                                        {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}};
    TetList tets;
    ASSERT_TRUE(tetrahedralize_polyhedron(cube, orient_inwards(cube, cube_faces, {.5, .5, .5}),
                                          {0, 1, 2, 3, 4, 5, 6, 7}, tets, 100000));
    EXPECT_NEAR(volume_of(cube, tets), 1.0, 1e-12);

    std::vector<Vec3d> prism;
    for (int top = 0; top < 2; ++top)
        for (int i = 0; i < 3; ++i) {
            const double a = (120.0 * i + 30.0 * top) * std::numbers::pi / 180;
            prism.push_back({std::cos(a), std::sin(a), double(top)});
        }
    int tiled = 0;
    for (int split = 0; split < 2; ++split) {
        std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {3, 4, 5}};
        for (int i = 0; i < 3; ++i) {
            const int a0 = i, a1 = (i + 1) % 3, b0 = 3 + i, b1 = 3 + (i + 1) % 3;
            if (split) {
                faces.push_back({a0, a1, b1}), faces.push_back({a0, b1, b0});
            } else {
                faces.push_back({a0, a1, b0}), faces.push_back({a1, b1, b0});
            }
        }
        faces = orient_inwards(prism, faces, {0, 0, 0.5});
        double volume = 0; // by the divergence theorem, from the origin (inside)
        for (const auto& f : faces)
            volume += tet_volume(prism[f[0]], prism[f[1]], prism[f[2]], {0, 0, 0.5});
        if (tetrahedralize_polyhedron(prism, faces, {0, 1, 2, 3, 4, 5}, tets, 100000)) {
            ++tiled;
            EXPECT_NEAR(volume_of(prism, tets), volume, 1e-12);
        }
    }
    EXPECT_EQ(tiled, 1) << "one split is Schoenhardt's polyhedron, the other is convex";
}

// Regions carry their own criteria on tets: a box over the whole mesh with "quality" and
// min_dihedral decimates exactly as the run-wide options would, and a region's fields
// fall back to the run's.
TEST(Volume, RegionCriteriaOnTets) {
    TetMesh by_run = bracket_tets(), by_region = bracket_tets();
    DecimateOptions run;
    run.criterion = "quality";
    run.min_dihedral = 12;
    decimate_and_check(by_run, run, false);
    DecimateOptions regional;
    regional.regions = parse_regions(
        R"({"regions": [{"box": {"min": [-1e9, -1e9, -1e9], "max": [1e9, 1e9, 1e9]},
                          "criterion": "quality", "min_dihedral": 12}]})",
        "r.json");
    validate_regions(regional.regions, by_region.points.size(), true, "r.json");
    decimate_and_check(by_region, regional, false);
    EXPECT_EQ(by_region.tets, by_run.tets);
    EXPECT_EQ(by_region.alive, by_run.alive);
    TetMesh plain = bracket_tets();
    decimate_and_check(plain, {}, false);
    EXPECT_NE(plain.tet_count(), by_region.tet_count()); // the region's criterion acted
    for (const char* bad : {R"({"regions": [{"vertices": [1], "min_dihedral": 12}]})",
                            R"({"regions": [{"vertices": [1], "criterion": "plane"}]})",
                            R"({"regions": [{"vertices": [1], "tolerance": 0.1}]})"}) {
        EXPECT_THROW(validate_regions(parse_regions(bad, "r.json"), 10, true, "r.json"), InputError)
            << bad;
    }
}
