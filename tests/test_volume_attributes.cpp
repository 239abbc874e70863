// Volume attributes through a decimation: tet regions (Medit references, TetGen region
// attributes, Gmsh physical groups), vertex references and Medit's boundary Triangles
// with their references. Regions must keep their volume and their interfaces.
#include "decimate/volume_decimator.hpp"
#include "io/volume_io.hpp"
#include "mesh/tet_mesh.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>

using namespace decimo;

namespace {

std::string temp(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("decimo_vattr_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

// A cube of random points, Delaunay-tetrahedralized, split into two regions by the tets'
// centroids, with a reference on every vertex and the boundary triangles listed with a
// reference each.
TetMesh two_region_cube() {
    std::vector<Vec3d> pts = decimo::testing::make_cube_points(1500, 7);
    TetMesh m = tetrahedralize(pts, "cube");
    EXPECT_TRUE(finish_tet_mesh(m).empty());
    m.tet_region.resize(m.tets.size());
    for (size_t t = 0; t < m.tets.size(); ++t) {
        double x = 0;
        for (int v : m.tets[t])
            x += m.points[v].x / 4;
        m.tet_region[t] = x < 0.5 ? 1 : 2;
    }
    m.vertex_ref.resize(m.points.size());
    for (size_t v = 0; v < m.points.size(); ++v)
        m.vertex_ref[v] = static_cast<int>(v % 5);
    std::vector<std::array<int, 3>> tri;
    boundary_triangles(m, tri);
    for (size_t f = 0; f < tri.size(); ++f)
        m.kept_elements.push_back({tri[f], 3, static_cast<int>(10 + f % 3)});
    EXPECT_TRUE(finish_tet_mesh(m).empty()); // interfaces and kept faces frozen
    return m;
}

std::map<int, double> volume_by_region(const TetMesh& m) {
    std::map<int, double> v;
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t]) {
            const auto& q = m.tets[t];
            v[m.tet_region[t]] +=
                tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
        }
    return v;
}

using Key = std::array<double, 3>;
Key key(const Vec3d& p) {
    return {p.x, p.y, p.z};
}

} // namespace

TEST(VolumeAttributes, RegionsReferencesAndBoundaryTrianglesSurviveAMeditRoundTrip) {
    TetMesh src = two_region_cube();
    const std::string in = temp("in.mesh"), out = temp("out.mesh");
    save_volume(src, in);
    TetMesh m = load_volume(in);
    ASSERT_EQ(m.tet_region.size(), m.tets.size());
    const auto before = volume_by_region(m);
    ASSERT_EQ(before.size(), 2u);
    std::set<Key> interface;
    {
        std::map<int, int> first;
        for (size_t t = 0; t < m.tets.size(); ++t)
            for (int v : m.tets[t]) {
                auto [it, fresh] = first.emplace(v, m.tet_region[t]);
                if (!fresh && it->second != m.tet_region[t]) interface.insert(key(m.points[v]));
            }
    }
    ASSERT_GT(interface.size(), 20u);
    VolumeDecimator dec(m, {});
    dec.run();
    ASSERT_GT(dec.stats().removed, 500);
    // Interface vertices count with the boundary: none of the interior is left.
    EXPECT_EQ(dec.stats().removed_interior, dec.stats().interior_vertices_initial);
    save_volume(m, out);
    TetMesh r = load_volume(out);

    const auto after = volume_by_region(r);
    ASSERT_EQ(after.size(), 2u);
    for (const auto& [region, v] : before)
        EXPECT_NEAR(after.at(region), v, 1e-9) << "region " << region;
    std::set<Key> kept;
    for (size_t v = 0; v < r.points.size(); ++v)
        kept.insert(key(r.points[v]));
    for (const Key& k : interface)
        EXPECT_TRUE(kept.count(k)) << "an interface vertex was removed";
    // Vertex references follow their vertices.
    std::map<Key, int> ref_in;
    for (size_t v = 0; v < src.points.size(); ++v)
        ref_in[key(src.points[v])] = src.vertex_ref[v];
    ASSERT_EQ(r.vertex_ref.size(), r.points.size());
    for (size_t v = 0; v < r.points.size(); ++v)
        EXPECT_EQ(r.vertex_ref[v], ref_in.at(key(r.points[v])));
    // The boundary triangles come back with their references.
    auto tri_set = [](const TetMesh& t) {
        std::set<std::pair<std::array<Key, 3>, int>> s;
        for (const auto& e : t.kept_elements) {
            std::array<Key, 3> k = {key(t.points[e.v[0]]), key(t.points[e.v[1]]),
                                    key(t.points[e.v[2]])};
            std::sort(k.begin(), k.end());
            s.insert({k, e.ref});
        }
        return s;
    };
    EXPECT_EQ(tri_set(r), tri_set(src));
    std::filesystem::remove(in);
    std::filesystem::remove(out);
}

TEST(VolumeAttributes, TetgenGmshAndVtkKeepTheRegions) {
    TetMesh src = two_region_cube();
    for (const char* ext : {"node", "msh", "vtk"}) {
        const std::string in = temp(std::string("in.") + ext),
                          out = temp(std::string("out.") + ext);
        save_volume(src, in);
        TetMesh m = load_volume(in);
        ASSERT_EQ(m.tet_region.size(), m.tets.size()) << ext;
        const auto before = volume_by_region(m);
        VolumeDecimator dec(m, {});
        dec.run();
        save_volume(m, out);
        TetMesh r = load_volume(out);
        ASSERT_EQ(r.tet_region.size(), r.tets.size()) << ext;
        const auto after = volume_by_region(r);
        for (const auto& [region, v] : before)
            EXPECT_NEAR(after.at(region), v, 1e-9) << ext << " region " << region;
        if (std::string(ext) == "node") { // node markers follow their vertices
            std::map<Key, int> marker;
            for (size_t v = 0; v < src.points.size(); ++v)
                marker[key(src.points[v])] = src.vertex_ref[v];
            ASSERT_EQ(r.vertex_ref.size(), r.points.size());
            for (size_t v = 0; v < r.points.size(); ++v)
                EXPECT_EQ(r.vertex_ref[v], marker.at(key(r.points[v])));
        }
        for (const auto& p : {in, out})
            std::filesystem::remove(p);
        std::filesystem::remove(temp(std::string("in.ele")));
        std::filesystem::remove(temp(std::string("out.ele")));
    }
}

TEST(VolumeAttributes, HexahedraOfAMixedMeshAreKeptUnchanged) {
    // A tetrahedralized unit cube with a hexahedron and a pyramid on its x = 1 face.
    TetMesh m = tetrahedralize(decimo::testing::make_cube_points(800, 3), "cube");
    ASSERT_TRUE(finish_tet_mesh(m).empty());
    auto corner = [&](double y, double z) {
        for (size_t v = 0; v < m.points.size(); ++v)
            if (m.points[v].x == 1 && m.points[v].y == y && m.points[v].z == z)
                return static_cast<int>(v);
        return -1;
    };
    const int a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
    ASSERT_TRUE(a >= 0 && b >= 0 && c >= 0 && d >= 0);
    const int base = static_cast<int>(m.points.size());
    for (Vec3d p :
         {Vec3d{2, 0, 0}, Vec3d{2, 1, 0}, Vec3d{2, 1, 1}, Vec3d{2, 0, 1}, Vec3d{3, 0.5, 0.5}})
        m.points.push_back(p);
    m.other_cells.push_back({12, {a, b, c, d, base, base + 1, base + 2, base + 3}, 0});
    m.other_cells.push_back({14, {base, base + 1, base + 2, base + 3, base + 4}, 0});
    ASSERT_TRUE(finish_tet_mesh(m).empty());
    for (const char* ext : {"vtk", "msh", "mesh"}) {
        const std::string in = temp(std::string("mixed_in.") + ext),
                          out = temp(std::string("mixed_out.") + ext);
        save_volume(m, in);
        TetMesh r = load_volume(in);
        ASSERT_EQ(r.other_cells.size(), 2u) << ext;
        VolumeDecimator dec(r, {});
        dec.run();
        EXPECT_GT(dec.stats().removed, 100) << ext;
        save_volume(r, out);
        TetMesh back = load_volume(out);
        ASSERT_EQ(back.other_cells.size(), 2u) << ext;
        for (size_t k = 0; k < 2; ++k) {
            ASSERT_EQ(back.other_cells[k].vtk_type, m.other_cells[k].vtk_type);
            for (size_t j = 0; j < m.other_cells[k].v.size(); ++j) {
                const Vec3d &p = back.points[back.other_cells[k].v[j]],
                            &q = m.points[m.other_cells[k].v[j]];
                EXPECT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z) << ext << " cell " << k;
            }
        }
        std::filesystem::remove(in);
        std::filesystem::remove(out);
    }
}

// Point data is a function of the vertex alone, so every surviving vertex must come out
// with its own values, through VTK (each array form), Gmsh $NodeData, Medit's .sol beside
// a .mesh and TetGen node attributes.
TEST(VolumeAttributes, PointDataFollowsTheSurvivingVertices) {
    // Shuffled, so the surviving (boundary) vertices are not a prefix of the input.
    std::vector<Vec3d> pts = decimo::testing::make_cube_points(900, 5);
    std::shuffle(pts.begin(), pts.end(), std::mt19937(3));
    TetMesh src = tetrahedralize(pts, "cube");
    ASSERT_TRUE(finish_tet_mesh(src).empty());
    const size_t n = src.points.size();
    auto field = [&](const char* kind, const char* name, const char* type, int comps) {
        PointField f{kind, name, type, comps, {}};
        for (size_t v = 0; v < n; ++v)
            for (int c = 0; c < comps; ++c)
                f.values.push_back(src.points[v].x * (c + 1) + 0.25 * src.points[v].z + c);
        return f;
    };
    src.point_fields = {field("SCALARS", "wall temperature", "double", 1),
                        field("VECTORS", "velocity", "double", 3),
                        field("FIELD", "stress6", "double", 6)};
    for (const char* ext : {"vtk", "msh", "mesh", "node"}) {
        const std::string in = temp(std::string("pd_in.") + ext),
                          out = temp(std::string("pd_out.") + ext);
        save_volume(src, in);
        TetMesh m = load_volume(in);
        ASSERT_FALSE(m.point_fields.empty()) << ext;
        VolumeDecimator dec(m, {});
        dec.run();
        ASSERT_GT(dec.stats().removed, 100) << ext;
        save_volume(m, out);
        TetMesh r = load_volume(out);
        std::map<Key, size_t> index;
        for (size_t v = 0; v < n; ++v)
            index[key(src.points[v])] = v;
        // VTK keeps the arrays by name; TetGen flattens them into 10 numbered attributes.
        std::vector<double> want_row, got_row;
        for (size_t v = 0; v < r.points.size(); ++v) {
            const size_t s = index.at(key(r.points[v]));
            want_row.clear(), got_row.clear();
            for (const auto& f : src.point_fields)
                for (int c = 0; c < f.components; ++c)
                    want_row.push_back(f.values[s * f.components + c]);
            for (const auto& f : r.point_fields)
                for (int c = 0; c < f.components; ++c)
                    got_row.push_back(f.values[v * f.components + c]);
            ASSERT_EQ(got_row, want_row) << ext << " vertex " << v;
        }
        if (std::string(ext) == "mesh") { // Medit's .sol beside it names them by position
            ASSERT_EQ(r.point_fields.size(), 3u);
            EXPECT_EQ(r.point_fields[2].name, "sol3");
        } else if (std::string(ext) != "node") {
            ASSERT_EQ(r.point_fields.size(), 3u);
            EXPECT_EQ(r.point_fields[0].name, "wall temperature");
            EXPECT_EQ(r.point_fields[1].kind, "VECTORS");
            EXPECT_EQ(r.point_fields[2].components, 6);
        }
        for (const auto& p : {in, out})
            std::filesystem::remove(p);
        for (const char* side : {"pd_in.ele", "pd_out.ele", "pd_in.sol", "pd_out.sol"})
            std::filesystem::remove(temp(side));
    }
}

// TetGen .face markers: the marked faces come back with their markers; the unmarked
// interior faces `tetgen -f` lists are not frozen (the interior still decimates).
TEST(VolumeAttributes, TetgenFaceMarkersAreKept) {
    TetMesh src = tetrahedralize(decimo::testing::make_cube_points(700, 9), "cube");
    ASSERT_TRUE(finish_tet_mesh(src).empty());
    std::vector<std::array<int, 3>> tri;
    boundary_triangles(src, tri);
    const std::string stem = temp("faces");
    save_volume(src, stem + ".ele");
    {
        std::ofstream f(stem + ".face");
        f << tri.size() + 1 << " 1\n";
        for (size_t k = 0; k < tri.size(); ++k)
            f << k + 1 << ' ' << tri[k][0] << ' ' << tri[k][1] << ' ' << tri[k][2] << ' '
              << 1 + k % 4 << '\n';
        const auto& q = src.tets[0]; // an interior-ish face, unmarked
        f << tri.size() + 1 << ' ' << q[0] << ' ' << q[1] << ' ' << q[2] << " 0\n";
    }
    TetMesh m = load_volume(stem + ".ele");
    ASSERT_EQ(m.kept_elements.size(), tri.size());
    VolumeDecimator dec(m, {});
    dec.run();
    EXPECT_GT(dec.stats().removed, 100);
    save_volume(m, stem + "_out.ele");
    TetMesh r = load_volume(stem + "_out.ele");
    std::map<std::array<Key, 3>, int> want, got;
    auto sorted_key = [](const TetMesh& mm, const std::array<int, 3>& v) {
        std::array<Key, 3> k{key(mm.points[v[0]]), key(mm.points[v[1]]), key(mm.points[v[2]])};
        std::sort(k.begin(), k.end());
        return k;
    };
    for (size_t k = 0; k < tri.size(); ++k)
        want[sorted_key(src, tri[k])] = 1 + static_cast<int>(k % 4);
    for (const auto& e : r.kept_elements)
        got[sorted_key(r, e.v)] = e.ref;
    EXPECT_EQ(got, want);
    for (const char* suffix : {".node", ".ele", ".face", "_out.node", "_out.ele", "_out.face"})
        std::filesystem::remove(stem + suffix);
}
