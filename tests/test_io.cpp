#include "decimate/regions.hpp"
#include "decimate/surface_decimator.hpp"
#include "io/input_error.hpp"
#include "io/surface_io.hpp"
#include "test_meshes.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

using namespace decimo;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
    return (fs::temp_directory_path() / ("decimo_test_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

} // namespace

TEST(IO, RoundTripEveryFormatKeepsVerticesAndFaces) {
    SurfaceMesh m = build_surface(decimo::testing::make_torus(12, 8), "torus");
    for (const char* ext : {"off", "obj", "ply", "stl"}) {
        std::string p = temp_path(std::string("rt.") + ext);
        save_surface(m, p);
        SurfaceMesh r = load_surface(p);
        EXPECT_EQ(r.mesh.n_vertices(), m.mesh.n_vertices()) << ext;
        EXPECT_EQ(r.mesh.n_faces(), m.mesh.n_faces()) << ext;
        if (std::string(ext) != "stl") { // STL is float; the rest are exact
            for (auto v : m.mesh.vertices())
                EXPECT_EQ(r.mesh.point(v), m.mesh.point(v));
        }
        fs::remove(p);
    }
}

TEST(IO, MergesCoincidentVerticesOnlyWhenAskedAndDropsRepeatedIndices) {
    std::string p = temp_path("dup.off");
    std::ofstream(p)
        << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n1 1 0\n3 0 1 2\n3 3 4 2\n3 0 0 1\n";
    // An indexed format keeps its vertices: the seam at (1, 0, 0) stays two vertices.
    SurfaceMesh kept = load_surface(p);
    EXPECT_EQ(kept.mesh.n_vertices(), 5u);
    EXPECT_EQ(kept.mesh.n_faces(), 2u);
    // Unwelded, the two triangles meet only at vertex 2: a pinch, kept and reported.
    EXPECT_EQ(kept.topology.pinch_vertices, 1);
    EXPECT_TRUE(kept.frozen[2]);
    EXPECT_EQ(kept.notes.size(), 2u); // the dropped face, the pinch
    SurfaceMesh welded = load_surface(p, "", true);
    EXPECT_EQ(welded.mesh.n_vertices(), 4u);
    EXPECT_EQ(welded.mesh.n_faces(), 2u);
    EXPECT_EQ(welded.topology.pinch_vertices, 0);
    EXPECT_EQ(welded.notes.size(), 2u); // merged, dropped
    fs::remove(p);
}

TEST(IO, PointSetIsTriangulated) {
    std::string p = temp_path("pts.off");
    std::ofstream(p) << "OFF\n4 0 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    SurfaceMesh m = load_surface(p);
    EXPECT_EQ(m.mesh.n_faces(), 2u);
    fs::remove(p);
}

// A comment may follow a number with no space between, as in CGAL's mesh_with_colors.off;
// the colours before it are read.
TEST(IO, CommentsGluedToANumber) {
    std::string p = temp_path("glued.off");
    std::ofstream(p) << "COFF\n4 2 0\n0 0 0 0.9 0 0#red\n1 0 0 0 0 0.9#blue\n1 1 0 0.9 0 0\n"
                        "0 1 0 0 0.9 0\n3 0 1 2#first\n3 0 2 3\n";
    SurfaceMesh m = load_surface(p);
    EXPECT_EQ(m.mesh.n_faces(), 2u);
    RawMesh r = read_raw_surface(p);
    ASSERT_EQ(r.attributes.size(), 3u);
    EXPECT_DOUBLE_EQ(r.attributes[2].values[1], 0.9);
    fs::remove(p);
}

// A point set with a material (an OBJ of v lines and a usemtl, found by fuzzing) is
// triangulated; its face labels have no faces to follow and are not carried.
TEST(IO, PointSetWithAMaterialIsTriangulatedWithoutIt) {
    std::string p = temp_path("pts_mtl.obj");
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nusemtl steel\n";
    SurfaceMesh m = load_surface(p);
    EXPECT_EQ(m.mesh.n_faces(), 2u);
    EXPECT_TRUE(m.face_attributes.empty());
    EXPECT_TRUE(m.corner_attributes.empty());
    fs::remove(p);
}

TEST(IO, PlyScalarProperty) {
    std::string p = temp_path("s.ply");
    std::ofstream(p)
        << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nproperty float quality\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n0 0 0 0.5\n1 0 0 1.5\n0 1 0 2.5\n3 "
           "0 1 2\n";
    SurfaceMesh m = load_surface(p, "quality");
    ASSERT_EQ(m.scalar.size(), 3u);
    EXPECT_DOUBLE_EQ(m.scalar[2], 2.5);
    fs::remove(p);
}

TEST(IO, BadInputThrowsNamingTheFile) {
    struct Case {
        const char* name;
        const char* text;
    } cases[] = {
        {"empty.off", ""},
        {"trunc.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"},
        {"counts.off", "OFF\n99999999 1 0\n0 0 0\n"},
        {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
        {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"},
        {"inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"garbage.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float "
                        "x\nend_header\n\x01\x02"},
        {"unknown.xyz", "1 2 3\n"},
        {"garbage.stl", "\x7f\x45\x4c\x46 not an stl"},
    };
    for (const auto& c : cases) {
        std::string p = temp_path(c.name);
        std::ofstream(p, std::ios::binary) << c.text;
        try {
            load_surface(p);
            ADD_FAILURE() << c.name << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), p);
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
        fs::remove(p);
    }
}

TEST(IO, RegionsRoundTripThroughJson) {
    std::string text = R"({"regions": [
        {"name": "lid", "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "criterion": "plane", "tolerance": 0.002},
        {"sphere": {"center": [0, 0, 0], "radius": 0.5}, "frozen": true},
        {"vertices": [5, 3, 9], "criterion": "original", "tolerance": 0.001}]})";
    auto r = parse_regions(text, "r.json");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_TRUE(r[1].frozen);
    EXPECT_TRUE(r[2].contains(9, {}));
    EXPECT_FALSE(r[2].contains(4, {}));
    auto again = parse_regions(regions_to_json(r), "again.json");
    ASSERT_EQ(again.size(), 3u);
    EXPECT_EQ(again[0].name, "lid");
    EXPECT_EQ(*again[0].tolerance, 0.002);
    EXPECT_THROW(parse_regions("{\"regions\": [{\"box\": 3}]}", "bad.json"), InputError);
    EXPECT_THROW(parse_regions("not json", "bad.json"), InputError);
}

namespace {

// A wavy sheet as an ASCII PLY with colours (uchar), a float, a double and an int per
// vertex, each a function of the vertex id, so a survivor's values can be checked.
std::string attributed_sheet_ply(const RawMesh& sheet) {
    std::ostringstream o;
    o << "ply\nformat ascii 1.0\nelement vertex " << sheet.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
         "property uchar green\nproperty uchar blue\nproperty float quality\n"
         "property double confidence\nproperty int label\nelement face "
      << sheet.face_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    o.precision(17);
    for (size_t i = 0; i < sheet.points.size(); ++i)
        o << sheet.points[i].x << ' ' << sheet.points[i].y << ' ' << sheet.points[i].z << ' '
          << i % 256 << ' ' << (7 * i) % 256 << ' ' << (13 * i) % 256 << ' ' << 0.25 * i << ' '
          << 1.0 / (i + 1) << ' ' << -static_cast<long>(i) << '\n';
    for (size_t f = 0; f < sheet.face_count(); ++f) {
        o << sheet.face_offsets[f + 1] - sheet.face_offsets[f];
        for (int k = sheet.face_offsets[f]; k < sheet.face_offsets[f + 1]; ++k)
            o << ' ' << sheet.indices[k];
        o << '\n';
    }
    return o.str();
}

} // namespace

TEST(IO, VertexAttributesSurviveDecimationMatchedByPosition) {
    const RawMesh sheet = decimo::testing::make_sheet(30, 20, 0.2);
    const std::string in = temp_path("attr.ply"), out = temp_path("attr_out.ply"),
                      obj = temp_path("attr_out.obj"), off = temp_path("attr_out.off");
    std::ofstream(in) << attributed_sheet_ply(sheet);
    SurfaceMesh m = load_surface(in);
    ASSERT_EQ(m.attributes.size(), 6u);
    DecimateOptions opt;
    opt.tolerance = 0.01;
    SurfaceDecimator dec(m, opt);
    dec.run();
    ASSERT_GT(dec.stats().removed, 100);
    EXPECT_TRUE(save_surface(m, out).empty());
    // OBJ and COFF hold the colours only; the others are reported.
    EXPECT_EQ(save_surface(m, obj), (std::vector<std::string>{"quality", "confidence", "label"}));
    EXPECT_EQ(save_surface(m, off).size(), 3u);

    std::map<std::array<double, 3>, size_t> id_of;
    for (size_t i = 0; i < sheet.points.size(); ++i)
        id_of[{sheet.points[i].x, sheet.points[i].y, sheet.points[i].z}] = i;
    auto check = [&](const std::string& path, size_t attributes, double colour_scale) {
        RawMesh r = read_raw_surface(path);
        ASSERT_EQ(r.attributes.size(), attributes) << path;
        ASSERT_LT(r.points.size(), sheet.points.size());
        for (size_t v = 0; v < r.points.size(); ++v) {
            auto it = id_of.find({r.points[v].x, r.points[v].y, r.points[v].z});
            ASSERT_NE(it, id_of.end()) << "a vertex that is not an input vertex";
            const size_t i = it->second;
            const double want[6] = {double(i % 256), double((7 * i) % 256), double((13 * i) % 256),
                                    0.25 * i,        1.0 / (i + 1),         -double(i)};
            for (size_t a = 0; a < attributes; ++a) {
                const double scale = a < 3 ? colour_scale : 1.0;
                EXPECT_NEAR(r.attributes[a].values[v] * scale, want[a],
                            1e-6 * (1 + std::fabs(want[a])))
                    << path << ": " << r.attributes[a].name << " of input vertex " << i;
            }
        }
    };
    check(out, 6, 1.0);
    check(obj, 3, 255.0);
    check(off, 3, 1.0);
    for (const auto& p : {in, out, obj, off})
        fs::remove(p);
}

TEST(IO, FaceMaterialsAndPropertiesFollowTheFaces) {
    // A sheet whose left half (x < 15) has material "steel" and group "left", the right
    // half "glass"/"right"; as OBJ, and as PLY with an int and a float face property.
    const RawMesh sheet = decimo::testing::make_sheet(30, 20, 0.2);
    auto left = [&](size_t f) {
        double x = 0;
        for (int k = sheet.face_offsets[f]; k < sheet.face_offsets[f + 1]; ++k)
            x += sheet.points[sheet.indices[k]].x;
        return x / (sheet.face_offsets[f + 1] - sheet.face_offsets[f]) <
               0.5 * (sheet.points.front().x + sheet.points.back().x);
    };
    const std::string obj = temp_path("mat.obj"), ply = temp_path("mat.ply"),
                      obj_out = temp_path("mat_out.obj"), ply_out = temp_path("mat_out.ply");
    {
        std::ofstream o(obj);
        o.precision(17);
        o << "mtllib parts.mtl\n";
        for (const auto& p : sheet.points)
            o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
        for (size_t f = 0; f < sheet.face_count(); ++f) {
            o << (left(f) ? "usemtl steel\ng left\nf" : "usemtl glass\ng right\nf");
            for (int k = sheet.face_offsets[f]; k < sheet.face_offsets[f + 1]; ++k)
                o << ' ' << sheet.indices[k] + 1;
            o << '\n';
        }
        std::ofstream q(ply);
        q.precision(17);
        q << "ply\nformat ascii 1.0\nelement vertex " << sheet.points.size()
          << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
          << sheet.face_count()
          << "\nproperty list uchar int vertex_indices\nproperty int label\nproperty float weight\n"
             "end_header\n";
        for (const auto& p : sheet.points)
            q << p.x << ' ' << p.y << ' ' << p.z << '\n';
        for (size_t f = 0; f < sheet.face_count(); ++f) {
            q << sheet.face_offsets[f + 1] - sheet.face_offsets[f];
            for (int k = sheet.face_offsets[f]; k < sheet.face_offsets[f + 1]; ++k)
                q << ' ' << sheet.indices[k];
            q << ' ' << (left(f) ? 7 : 9) << ' ' << (left(f) ? 0.5 : 2.5) << '\n';
        }
    }
    for (const auto& [in, out] : {std::pair{obj, obj_out}, std::pair{ply, ply_out}}) {
        SurfaceMesh m = load_surface(in);
        ASSERT_EQ(m.face_attributes.size(), 2u) << in;
        DecimateOptions opt;
        opt.tolerance = 0.01;
        SurfaceDecimator dec(m, opt);
        dec.run();
        ASSERT_GT(dec.stats().removed, 100) << in;
        EXPECT_TRUE(save_surface(m, out).empty()) << out;
        RawMesh r = read_raw_surface(out);
        ASSERT_EQ(r.face_attributes.size(), 2u) << out;
        ASSERT_LT(r.face_count(), sheet.face_count());
        if (in == obj) {
            EXPECT_EQ(r.mtllib, "parts.mtl");
        }
        const double mid = 0.5 * (sheet.points.front().x + sheet.points.back().x);
        for (size_t f = 0; f < r.face_count(); ++f) {
            double x = 0;
            for (int k = r.face_offsets[f]; k < r.face_offsets[f + 1]; ++k)
                x += r.points[r.indices[k]].x / 3;
            const bool on_left = x < mid;
            const auto& a = r.face_attributes[0];
            if (in == obj) {
                EXPECT_EQ(a.labels[size_t(a.values[f])], on_left ? "steel" : "glass") << f;
                EXPECT_EQ(r.face_attributes[1].labels[size_t(r.face_attributes[1].values[f])],
                          on_left ? "left" : "right");
            } else {
                EXPECT_EQ(a.values[f], on_left ? 7 : 9) << f;
                EXPECT_EQ(r.face_attributes[1].values[f], on_left ? 0.5 : 2.5) << f;
            }
        }
    }
    for (const auto& p : {obj, ply, obj_out, ply_out})
        fs::remove(p);
}

TEST(IO, TextureCoordinatesAndNormalsFollowTheCornersAndTheSeamStays) {
    // A 31 x 21 sheet with two UV charts cut along the column x = 0.5: a vertex's
    // texture coordinate is (x, y) in the left chart and (x + 100, y) in the right one, so
    // the seam's vertices have two. Normals are one per vertex ("x y 7"), no seam.
    const int nx = 31, ny = 21;
    const RawMesh sheet = decimo::testing::make_sheet(nx, ny, 0.2);
    const size_t n = sheet.points.size();
    const std::string obj = temp_path("uv.obj"), out = temp_path("uv_out.obj");
    {
        std::ofstream o(obj);
        o.precision(17);
        for (const auto& p : sheet.points)
            o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
        for (int chart = 0; chart < 2; ++chart)
            for (const auto& p : sheet.points)
                o << "vt " << p.x + 100 * chart << ' ' << p.y << '\n';
        for (const auto& p : sheet.points)
            o << "vn " << p.x << ' ' << p.y << " 7\n";
        for (size_t f = 0; f < sheet.face_count(); ++f) {
            const int k0 = sheet.face_offsets[f];
            int column = nx;
            for (int k = k0; k < k0 + 3; ++k)
                column = std::min(column, sheet.indices[k] % nx);
            const size_t chart = column < 15 ? 0 : 1;
            o << 'f';
            for (int k = k0; k < k0 + 3; ++k) {
                const int v = sheet.indices[k];
                o << ' ' << v + 1 << '/' << chart * n + v + 1 << '/' << v + 1;
            }
            o << '\n';
        }
    }
    SurfaceMesh m = load_surface(obj);
    ASSERT_EQ(m.corner_attributes.size(), 2u);
    DecimateOptions opt;
    opt.criterion = "pathological";
    opt.keep_history = true;
    SurfaceDecimator dec(m, opt);
    dec.run();
    ASSERT_GT(dec.stats().removed, 300);
    for (int i = 0; i < 60; ++i) // the restored faces must get their corners back too
        ASSERT_TRUE(dec.undo());
    EXPECT_TRUE(save_surface(m, out).empty());
    // Read the output's corners back as text: every corner names its own vertex's values
    // in the chart of its face, and every seam vertex is still there.
    std::ifstream in(out);
    std::vector<Vec3d> v;
    std::vector<std::array<double, 2>> vt, vn;
    std::string line;
    size_t seam_left = 0, faces = 0;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "v") {
            Vec3d p;
            ls >> p.x >> p.y >> p.z;
            v.push_back(p);
            seam_left += p.x == 0.5;
        } else if (tag == "vt" || tag == "vn") {
            double a, b;
            ls >> a >> b;
            (tag == "vt" ? vt : vn).push_back({a, b});
        } else if (tag == "f") {
            ++faces;
            std::string w;
            std::vector<std::array<int, 3>> c;
            while (ls >> w) {
                int a, b, d;
                ASSERT_EQ(std::sscanf(w.c_str(), "%d/%d/%d", &a, &b, &d), 3) << w;
                c.push_back({a - 1, b - 1, d - 1});
            }
            ASSERT_EQ(c.size(), 3u);
            double cx = 0;
            for (const auto& k : c)
                cx += v[k[0]].x / 3;
            const double shift = cx < 0.5 ? 0 : 100;
            for (const auto& k : c) {
                EXPECT_EQ(vt[k[1]][0], v[k[0]].x + shift) << line;
                EXPECT_EQ(vt[k[1]][1], v[k[0]].y) << line;
                EXPECT_EQ(vn[k[2]][0], v[k[0]].x) << line;
                EXPECT_EQ(vn[k[2]][1], v[k[0]].y) << line;
            }
        }
    }
    EXPECT_EQ(seam_left, static_cast<size_t>(ny));
    EXPECT_GT(faces, 0u);
    fs::remove(obj);
    fs::remove(out);
}
