#include "io/surface_io.hpp"

#include "geometry/delaunay_2d.hpp"
#include "geometry/planar_embedding.hpp"
#include "io/input_error.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <unordered_map>

namespace decimo {

namespace {

struct PointHash {
    size_t operator()(const Vec3d& p) const {
        auto h = [](double d) { return std::hash<double>()(d == 0 ? 0.0 : d); };
        return h(p.x) * 73856093u ^ h(p.y) * 19349663u ^ h(p.z) * 83492791u;
    }
};
struct PointEq {
    bool operator()(const Vec3d& a, const Vec3d& b) const {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    }
};

} // namespace

void delaunay_faces(const std::vector<Vec3d>& points, std::vector<int>& faces) {
    std::vector<Vec2> p2(points.size());
    std::vector<int64_t> ids(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        p2[i] = {points[i].x, points[i].y};
        ids[i] = static_cast<int64_t>(i);
    }
    std::vector<int> order;
    hilbert_order(p2, order);
    Delaunay2D dt;
    faces.clear();
    if (!dt.build_in_order(p2, ids, order, Delaunay2D::Locate::Walk)) return;
    for (const auto& t : dt.raw_triangles())
        if (t.alive && t.v[0] >= 0 && t.v[1] >= 0 && t.v[2] >= 0)
            faces.insert(faces.end(), t.v.begin(), t.v.end());
}

SurfaceMesh build_surface(const RawMesh& raw, const std::string& path) {
    SurfaceMesh out;
    TriMesh& mesh = out.mesh;
    // Merge coincident vertices.
    std::unordered_map<Vec3d, int, PointHash, PointEq> first;
    first.reserve(raw.points.size() * 2);
    std::vector<int> remap(raw.points.size());
    std::vector<Vec3d> pts;
    std::vector<double> scalar;
    for (size_t i = 0; i < raw.points.size(); ++i) {
        auto [it, fresh] = first.emplace(raw.points[i], static_cast<int>(pts.size()));
        remap[i] = it->second;
        if (fresh) {
            pts.push_back(raw.points[i]);
            if (!raw.scalar.empty()) scalar.push_back(raw.scalar[i]);
        }
    }
    if (pts.size() < raw.points.size())
        out.notes.push_back("merged " + std::to_string(raw.points.size() - pts.size()) +
                            " coincident vertices");
    bool planar = true;
    for (const auto& p : pts)
        planar = planar && p.z == pts[0].z;

    std::vector<int> faces; // triangles, after remap
    if (raw.face_count() == 0) {
        if (!planar) throw InputError(path, "point set is not planar; cannot triangulate it");
        delaunay_faces(pts, faces);
        if (faces.empty())
            throw InputError(path,
                             "point set is degenerate (fewer than 3 points or all collinear)");
        out.notes.push_back("triangulated " + std::to_string(pts.size()) + " points (Delaunay)");
    } else {
        size_t dropped = 0;
        std::vector<int> poly;
        for (size_t f = 0; f < raw.face_count(); ++f) {
            poly.clear();
            for (int k = raw.face_offsets[f]; k < raw.face_offsets[f + 1]; ++k) {
                int v = remap[raw.indices[k]];
                if (poly.empty() || (poly.back() != v)) poly.push_back(v);
            }
            while (poly.size() > 1 && poly.back() == poly.front())
                poly.pop_back();
            if (poly.size() < 3) {
                ++dropped;
                continue;
            }
            for (size_t k = 1; k + 1 < poly.size(); ++k)
                faces.insert(faces.end(), {poly[0], poly[k], poly[k + 1]});
        }
        if (dropped)
            out.notes.push_back("dropped " + std::to_string(dropped) +
                                " faces with fewer than 3 distinct vertices");
    }
    if (faces.empty()) throw InputError(path, "no usable faces");

    for (const auto& p : pts)
        mesh.add_vertex(Vec3(p.x, p.y, p.z));
    out.frozen.assign(pts.size(), 0);
    out.kind = planar ? MeshKind::Planar : MeshKind::Surface;
    std::vector<TriMesh::VertexHandle> fv(3);
    size_t rejected = 0, degenerate = 0;
    double signed_area = 0;
    for (size_t f = 0; f < faces.size(); f += 3) {
        int a = faces[f], b = faces[f + 1], c = faces[f + 2];
        if (a == b || b == c || a == c) continue;
        for (int i = 0; i < 3; ++i)
            fv[i] = TriMesh::VertexHandle(faces[f + i]);
        const Vec3d &pa = pts[a], &pb = pts[b], &pc = pts[c];
        bool flat;
        if (planar) {
            int o = orient2d({pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y});
            flat = o == 0;
            signed_area += (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
        } else {
            Vec3 n = OpenMesh::cross(Vec3(pb.x - pa.x, pb.y - pa.y, pb.z - pa.z),
                                     Vec3(pc.x - pa.x, pc.y - pa.y, pc.z - pa.z));
            flat = n.sqrnorm() == 0;
        }
        if (flat) {
            ++degenerate;
            out.frozen[a] = out.frozen[b] = out.frozen[c] = 1;
        }
        if (!mesh.add_face(fv).is_valid()) {
            ++rejected;
            out.frozen[a] = out.frozen[b] = out.frozen[c] = 1;
        }
    }
    if (mesh.n_faces() == 0) throw InputError(path, "no face could be added (not a manifold mesh)");
    if (rejected)
        out.notes.push_back("skipped " + std::to_string(rejected) +
                            " non-manifold faces; their vertices are kept");
    if (degenerate)
        out.notes.push_back("kept " + std::to_string(degenerate) +
                            " degenerate faces; their vertices are kept");
    // Vertices no face uses are not part of the tessellation; keep them frozen too.
    for (auto v : mesh.vertices())
        if (mesh.is_isolated(v)) out.frozen[v.idx()] = 1;
    out.planar_orientation = signed_area < 0 ? -1 : 1;
    out.planar_embedding = is_planar_embedding(out);
    out.scalar = std::move(scalar);
    out.scalar_name = raw.scalar_name;
    return out;
}

SurfaceMesh load_surface(const std::string& path, const std::string& scalar_property) {
    RawMesh raw = read_raw_surface(path, scalar_property);
    return build_surface(raw, path);
}

void compact_surface(const SurfaceMesh& m, std::vector<Vec3d>& points, std::vector<int>& faces,
                     std::vector<int>* old_ids) {
    const TriMesh& mesh = m.mesh;
    std::vector<int> remap(mesh.n_vertices(), -1);
    points.clear();
    faces.clear();
    if (old_ids) old_ids->clear();
    for (size_t i = 0; i < mesh.n_vertices(); ++i) {
        TriMesh::VertexHandle v(static_cast<int>(i));
        if (mesh.status(v).deleted()) continue;
        remap[i] = static_cast<int>(points.size());
        const Vec3& p = mesh.point(v);
        points.push_back({p[0], p[1], p[2]});
        if (old_ids) old_ids->push_back(static_cast<int>(i));
    }
    for (auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        for (auto v : mesh.fv_range(f))
            faces.push_back(remap[v.idx()]);
    }
}

void write_atomically(const std::string& path, const std::string& contents) {
    std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path, "cannot write (directory missing or not writable)");
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw InputError(path, "write failed (disk full?)");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw InputError(path, "cannot rename temporary file into place");
    }
}

namespace {

void fmt(std::ostringstream& o, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    o << buf;
}

std::string encode(const std::string& ext, const std::vector<Vec3d>& pts,
                   const std::vector<int>& faces) {
    std::ostringstream o;
    const size_t nf = faces.size() / 3;
    if (ext == "off") {
        o << "OFF\n" << pts.size() << ' ' << nf << " 0\n";
        for (const auto& p : pts) {
            fmt(o, p.x), o << ' ', fmt(o, p.y), o << ' ', fmt(o, p.z), o << '\n';
        }
        for (size_t f = 0; f < nf; ++f)
            o << "3 " << faces[3 * f] << ' ' << faces[3 * f + 1] << ' ' << faces[3 * f + 2] << '\n';
    } else if (ext == "obj") {
        for (const auto& p : pts) {
            o << "v ", fmt(o, p.x), o << ' ', fmt(o, p.y), o << ' ', fmt(o, p.z), o << '\n';
        }
        for (size_t f = 0; f < nf; ++f)
            o << "f " << faces[3 * f] + 1 << ' ' << faces[3 * f + 1] + 1 << ' '
              << faces[3 * f + 2] + 1 << '\n';
    } else if (ext == "ply") {
        o << "ply\nformat binary_little_endian 1.0\nelement vertex " << pts.size()
          << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << nf
          << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (const auto& p : pts)
            o.write(reinterpret_cast<const char*>(&p), sizeof(double) * 3);
        for (size_t f = 0; f < nf; ++f) {
            unsigned char three = 3;
            o.write(reinterpret_cast<const char*>(&three), 1);
            o.write(reinterpret_cast<const char*>(&faces[3 * f]), sizeof(int) * 3);
        }
    } else if (ext == "stl") {
        std::string header(80, ' ');
        header.replace(0, 17, "decimo binary STL");
        o.write(header.data(), 80);
        uint32_t n = static_cast<uint32_t>(nf);
        o.write(reinterpret_cast<const char*>(&n), 4);
        for (size_t f = 0; f < nf; ++f) {
            const Vec3d &a = pts[faces[3 * f]], &b = pts[faces[3 * f + 1]],
                        &c = pts[faces[3 * f + 2]];
            Vec3 nn = OpenMesh::cross(Vec3(b.x - a.x, b.y - a.y, b.z - a.z),
                                      Vec3(c.x - a.x, c.y - a.y, c.z - a.z));
            double l = nn.norm();
            if (l > 0) nn /= l;
            float rec[12] = {float(nn[0]), float(nn[1]), float(nn[2]), float(a.x),
                             float(a.y),   float(a.z),   float(b.x),   float(b.y),
                             float(b.z),   float(c.x),   float(c.y),   float(c.z)};
            o.write(reinterpret_cast<const char*>(rec), 48);
            o.write("\0\0", 2);
        }
    }
    return o.str();
}

} // namespace

bool is_surface_output_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl";
}

void save_surface(const SurfaceMesh& m, const std::string& path) {
    std::string ext = lower_extension(path);
    if (!is_surface_output_path(path))
        throw InputError(path,
                         "unknown output extension '." + ext + "' (expected off, obj, ply, stl)");
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    compact_surface(m, pts, faces);
    write_atomically(path, encode(ext, pts, faces));
}

} // namespace decimo
