#include "io/surface_io.hpp"

#include "geometry/delaunay_2d.hpp"
#include "geometry/planar_embedding.hpp"
#include "io/input_error.hpp"
#include "io/load_progress.hpp"
#include "mesh/mesh_check.hpp"
#include "mesh/soup_topology.hpp"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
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

namespace {

// Input ids of the distinct positions: the first occurrence of each keeps its id.
std::vector<int> weld_map(const std::vector<Vec3d>& points, std::vector<Vec3d>& welded) {
    std::unordered_map<Vec3d, int, PointHash, PointEq> first;
    first.reserve(points.size() * 2);
    std::vector<int> remap(points.size());
    welded.clear();
    for (size_t i = 0; i < points.size(); ++i) {
        auto [it, fresh] = first.emplace(points[i], static_cast<int>(welded.size()));
        remap[i] = it->second;
        if (fresh) welded.push_back(points[i]);
    }
    return remap;
}

std::string plural(long long n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// An edge is a seam of a corner attribute where its two faces use different entries at
// one of its ends; both ends are frozen. Off seams, a vertex's corners share one entry,
// which is recorded for undo. Returns the number of vertices newly frozen.
long long freeze_corner_seams(SurfaceMesh& out) {
    const TriMesh& mesh = out.mesh;
    long long frozen = 0;
    for (CornerAttribute& ca : out.corner_attributes) {
        ca.halfedge_entry.resize(mesh.n_halfedges(), -1);
        const std::vector<int>& e = ca.halfedge_entry;
        for (auto edge : mesh.edges()) {
            const auto h = mesh.halfedge_handle(edge, 0), g = mesh.halfedge_handle(edge, 1);
            if (mesh.is_boundary(h) || mesh.is_boundary(g)) continue;
            // h's face has the corner at to(h) on h and at from(h) on prev(h); g's likewise.
            if (e[h.idx()] == e[mesh.prev_halfedge_handle(g).idx()] &&
                e[g.idx()] == e[mesh.prev_halfedge_handle(h).idx()])
                continue;
            for (auto v : {mesh.to_vertex_handle(h), mesh.from_vertex_handle(h)})
                if (!out.frozen[v.idx()]) out.frozen[v.idx()] = 1, ++frozen;
        }
        ca.vertex_entry.assign(mesh.n_vertices(), -1);
        for (auto h : mesh.halfedges())
            if (!mesh.is_boundary(h)) ca.vertex_entry[mesh.to_vertex_handle(h).idx()] = e[h.idx()];
    }
    return frozen;
}

} // namespace

SurfaceMesh build_surface(const RawMesh& raw, const std::string& path, bool weld) {
    SurfaceMesh out;
    TriMesh& mesh = out.mesh;
    out.notes = raw.notes;
    // A point set has no faces to keep apart, and an STL file is a soup whose every
    // triangle has its own corners: both are welded. Indexed formats keep their vertices
    // (seams and their attributes survive) unless the user asks.
    // Readers fill these per element; a file that lists an element twice (or a reader's
    // slip) must not index past them.
    for (const VertexAttribute& a : raw.attributes)
        if (a.values.size() != raw.points.size())
            throw InputError(path, "vertex property '" + a.name + "' has " +
                                       std::to_string(a.values.size()) + " values for " +
                                       std::to_string(raw.points.size()) + " vertices");
    for (const FaceAttribute& a : raw.face_attributes)
        if (a.values.size() != raw.face_count())
            throw InputError(path, "face property '" + a.name + "' has " +
                                       std::to_string(a.values.size()) + " values for " +
                                       std::to_string(raw.face_count()) + " faces");
    if (!raw.scalar.empty() && raw.scalar.size() != raw.points.size())
        throw InputError(path, "the scalar field has " + std::to_string(raw.scalar.size()) +
                                   " values for " + std::to_string(raw.points.size()) +
                                   " vertices");
    const bool point_set = raw.face_count() == 0;
    weld = weld || point_set || lower_extension(path) == "stl";
    std::vector<Vec3d> pts;
    std::vector<int> remap;
    std::vector<double> scalar;
    if (weld) {
        remap = weld_map(raw.points, pts);
        // A merged vertex keeps the values of its first occurrence (the loops run backwards).
        if (!raw.scalar.empty()) {
            scalar.resize(pts.size());
            for (size_t i = raw.points.size(); i-- > 0;)
                scalar[remap[i]] = raw.scalar[i];
        }
        for (const VertexAttribute& a : raw.attributes) {
            VertexAttribute w{a.name, a.ply_type, std::vector<double>(pts.size())};
            for (size_t i = raw.points.size(); i-- > 0;)
                w.values[remap[i]] = a.values[i];
            out.attributes.push_back(std::move(w));
        }
        if (pts.size() < raw.points.size())
            out.notes.push_back("merged " + std::to_string(raw.points.size() - pts.size()) +
                                " coincident vertices");
    } else {
        pts = raw.points;
        out.attributes = raw.attributes;
        remap.resize(pts.size());
        for (size_t i = 0; i < remap.size(); ++i)
            remap[i] = static_cast<int>(i);
        scalar = raw.scalar;
    }
    bool planar = true;
    for (const auto& p : pts)
        planar = planar && p.z == pts[0].z;

    std::vector<Triangle> faces;
    std::vector<int> source;                 // the input polygon of each triangle
    std::vector<std::array<int, 3>> corners; // the raw corner of each triangle vertex
    if (point_set) {
        if (!planar) throw InputError(path, "point set is not planar; cannot triangulate it");
        std::vector<int> flat;
        delaunay_faces(pts, flat);
        if (flat.empty())
            throw InputError(path,
                             "point set is degenerate (fewer than 3 points or all collinear)");
        for (size_t f = 0; f < flat.size(); f += 3)
            faces.push_back({flat[f], flat[f + 1], flat[f + 2]});
        out.notes.push_back("triangulated " + std::to_string(pts.size()) + " points (Delaunay)");
    } else {
        long long dropped = 0, dropped_fans = 0;
        std::vector<int> poly, poly_corner;
        for (size_t f = 0; f < raw.face_count(); ++f) {
            poly.clear();
            poly_corner.clear();
            for (int k = raw.face_offsets[f]; k < raw.face_offsets[f + 1]; ++k) {
                int v = remap[raw.indices[k]];
                if (poly.empty() || (poly.back() != v)) poly.push_back(v), poly_corner.push_back(k);
            }
            while (poly.size() > 1 && poly.back() == poly.front())
                poly.pop_back(), poly_corner.pop_back();
            if (poly.size() < 3) {
                ++dropped;
                continue;
            }
            for (size_t k = 1; k + 1 < poly.size(); ++k) {
                // A polygon that visits a vertex twice has fan triangles without area.
                if (poly[0] == poly[k] || poly[k] == poly[k + 1] || poly[0] == poly[k + 1]) {
                    ++dropped_fans;
                    continue;
                }
                faces.push_back({poly[0], poly[k], poly[k + 1]});
                corners.push_back({poly_corner[0], poly_corner[k], poly_corner[k + 1]});
                source.push_back(static_cast<int>(f));
            }
        }
        if (dropped)
            out.notes.push_back("dropped " + plural(dropped, "face", "faces") +
                                " with fewer than 3 distinct vertices");
        if (dropped_fans)
            out.notes.push_back("dropped " + plural(dropped_fans, "triangle", "triangles") +
                                " of polygons that visit a vertex twice");
    }
    if (faces.empty()) throw InputError(path, "no usable faces");

    Reorientation turned;
    // Per-corner attributes follow the input's faces; a point set triangulated here has
    // no corners for them.
    const bool with_corners = !raw.corner_attributes.empty() && raw.face_count() > 0;
    if (!raw.corner_attributes.empty() && !with_corners)
        out.notes.push_back("dropped per-corner attributes: a point set has no face corners");
    const std::vector<Triangle> as_read = with_corners ? faces : std::vector<Triangle>{};
    const SoupTopology topo = orient_and_measure(pts.size(), faces, turned);
    // A turned triangle lists its vertices in another order; its corners follow them.
    for (size_t i = 0; i < as_read.size(); ++i)
        if (as_read[i] != faces[i]) {
            std::array<int, 3> c;
            for (int k = 0; k < 3; ++k)
                for (int j = 0; j < 3; ++j)
                    if (faces[i][k] == as_read[i][j]) c[k] = corners[i][j];
            corners[i] = c;
        }
    if (turned.flipped)
        out.notes.push_back("reoriented " + plural(turned.flipped, "face", "faces") +
                            " to agree with their neighbours");
    if (turned.unorientable_components)
        out.notes.push_back(
            plural(turned.unorientable_components, "component is", "components are") +
            " not orientable; their faces keep the input's winding");

    // Room for every element up front: OpenMesh grows its arrays one element at a time
    // otherwise (a closed triangle mesh has 3F/2 edges; boundaries add fewer than V).
    mesh.reserve(pts.size(), 3 * faces.size() / 2 + pts.size(), faces.size());
    for (const auto& p : pts)
        mesh.add_vertex(Vec3(p.x, p.y, p.z));
    out.frozen.assign(pts.size(), 0);
    out.mtllib = raw.mtllib;
    // A point set triangulated here has no faces to take face labels (an OBJ of vertices
    // and a usemtl, found by fuzzing).
    if (raw.face_count() > 0)
        for (const FaceAttribute& a : raw.face_attributes)
            out.face_attributes.push_back({a.name, a.ply_type, a.labels, {}, {}});
    if (with_corners)
        for (const CornerAttribute& a : raw.corner_attributes)
            out.corner_attributes.push_back({a.name, a.table, {}, {}, {}, {}});
    out.input_defect = topo.vertex_defect;
    out.kind = planar ? MeshKind::Planar : MeshKind::Surface;
    std::vector<TriMesh::VertexHandle> fv(3);
    size_t degenerate = 0;
    double signed_area = 0;
    // OpenMesh reports each face it cannot link on its error stream; those faces are kept
    // on the side instead, and the user's terminal is not ours to fill.
    omerr().disable();
    for (const Triangle& t : faces) {
        const int a = t[0], b = t[1], c = t[2];
        for (int i = 0; i < 3; ++i)
            fv[i] = TriMesh::VertexHandle(t[i]);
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
        const TriMesh::FaceHandle added = mesh.add_face(fv);
        const bool linked = added.is_valid();
        if (!linked) {
            out.side_faces.push_back(t);
            out.input_defect[a] = out.input_defect[b] = out.input_defect[c] = 1;
        }
        const size_t i = &t - faces.data();
        for (size_t k = 0; k < out.corner_attributes.size(); ++k) {
            const std::vector<int>& entry = raw.corner_attributes[k].corner_entry;
            CornerAttribute& ca = out.corner_attributes[k];
            if (!linked) {
                ca.side_entries.push_back(
                    {entry[corners[i][0]], entry[corners[i][1]], entry[corners[i][2]]});
                continue;
            }
            ca.halfedge_entry.resize(mesh.n_halfedges(), -1);
            for (auto h : mesh.fh_range(added)) {
                const int to = mesh.to_vertex_handle(h).idx();
                ca.halfedge_entry[h.idx()] = entry[corners[i][to == t[0] ? 0 : to == t[1] ? 1 : 2]];
            }
        }
        for (size_t k = 0; k < out.face_attributes.size(); ++k) {
            const double v = raw.face_attributes[k].values[source[&t - faces.data()]];
            (linked ? out.face_attributes[k].values : out.face_attributes[k].side_values)
                .push_back(v);
        }
    }
    omerr().enable();
    // A vertex whose faces disagree on a face attribute is a seam of it: kept, so that a
    // removal's star always has one value for its new faces to take.
    long long seams = 0;
    for (const FaceAttribute& fa : out.face_attributes) {
        std::vector<double> first(pts.size(), NAN);
        auto visit = [&](const Triangle& t, double v) {
            for (int x : t) {
                if (std::isnan(first[x]))
                    first[x] = v;
                else if (first[x] != v && !out.frozen[x])
                    out.frozen[x] = 1, ++seams;
            }
        };
        for (auto f : mesh.faces()) {
            Triangle t;
            int q = 0;
            for (auto v : mesh.fv_range(f))
                t[q++] = v.idx();
            visit(t, fa.values[f.idx()]);
        }
        for (size_t k = 0; k < out.side_faces.size(); ++k)
            visit(out.side_faces[k], fa.side_values[k]);
    }
    if (seams)
        out.notes.push_back(plural(seams, "vertex lies", "vertices lie") +
                            " on a seam of a face attribute (material, group); kept");
    const long long corner_seams = freeze_corner_seams(out);
    if (corner_seams)
        out.notes.push_back(plural(corner_seams, "vertex lies", "vertices lie") +
                            " on a seam of the texture coordinates or normals; kept");
    if (mesh.n_faces() == 0) throw InputError(path, "no face could be added (not a manifold mesh)");
    // Pinches OpenMesh did link are non-manifold vertices in its mesh too.
    for (auto v : mesh.vertices())
        if (!mesh.is_isolated(v) && !mesh.is_manifold(v)) out.input_defect[v.idx()] = 1;
    long long defects = 0;
    for (size_t v = 0; v < pts.size(); ++v)
        if (out.input_defect[v]) out.frozen[v] = 1, ++defects;
    for (const Triangle& t : out.side_faces)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            out.side_edges.push_back(a < b ? (uint64_t(a) << 32 | uint32_t(b))
                                           : (uint64_t(b) << 32 | uint32_t(a)));
        }
    std::sort(out.side_edges.begin(), out.side_edges.end());
    for (auto t : out.side_faces) {
        std::sort(t.begin(), t.end());
        out.side_triangles.push_back(t);
    }
    std::sort(out.side_triangles.begin(), out.side_triangles.end());
    if (topo.non_manifold_edges || topo.pinch_vertices || topo.duplicate_faces)
        out.notes.push_back(
            "non-manifold input kept as it is: " +
            plural(topo.non_manifold_edges, "non-manifold edge", "non-manifold edges") + ", " +
            plural(topo.pinch_vertices, "pinch vertex", "pinch vertices") + ", " +
            plural(topo.duplicate_faces, "duplicate face", "duplicate faces") + "; " +
            plural(defects, "vertex stays", "vertices stay"));
    if (!out.side_faces.empty())
        out.notes.push_back("kept " +
                            plural(static_cast<long long>(out.side_faces.size()), "face", "faces") +
                            " OpenMesh cannot link beside the mesh, unchanged");
    if (degenerate)
        out.notes.push_back("kept " + plural(degenerate, "degenerate face", "degenerate faces") +
                            "; their vertices are kept");
    out.topology = topo;
    out.reoriented = turned;
    out.topology.vertex_defect.clear(); // input_defect holds it, with the side faces' vertices
    // Vertices no face uses are not part of the tessellation; keep them frozen too.
    for (auto v : mesh.vertices())
        if (mesh.is_isolated(v)) out.frozen[v.idx()] = 1;
    out.planar_orientation = signed_area < 0 ? -1 : 1;
    out.planar_embedding = out.side_faces.empty() && is_planar_embedding(out);
    if (out.kind == MeshKind::Planar) {
        out.planar_delaunay.set(count_non_delaunay_edges(out) == 0);
        bool in_range = true;
        for (auto v : mesh.vertices()) {
            const Vec2 p[1] = {{mesh.point(v)[0], mesh.point(v)[1]}};
            in_range = in_range && in_filter_range(p);
        }
        out.planar_in_filter_range = in_range;
    }
    out.scalar = std::move(scalar);
    out.scalar_name = raw.scalar_name;
    return out;
}

bool SurfaceMesh::side_edge(int a, int b) const {
    const uint64_t k =
        a < b ? (uint64_t(a) << 32 | uint32_t(b)) : (uint64_t(b) << 32 | uint32_t(a));
    return std::binary_search(side_edges.begin(), side_edges.end(), k);
}

bool SurfaceMesh::side_face(int a, int b, int c) const {
    std::array<int, 3> t = {a, b, c};
    std::sort(t.begin(), t.end());
    return std::binary_search(side_triangles.begin(), side_triangles.end(), t);
}

SurfaceMesh load_surface(const std::string& path, const std::string& scalar_property, bool weld) {
    RawMesh raw = read_raw_surface(path, scalar_property);
    note_stage(LoadProgress::Building);
    return build_surface(raw, path, weld);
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
    for (const auto& t : m.side_faces)
        for (int v : t)
            faces.push_back(remap[v]);
}

TriangleSurface triangle_surface(const SurfaceMesh& m) {
    TriangleSurface s;
    std::vector<int> faces;
    compact_surface(m, s.points, faces);
    for (size_t f = 0; f + 2 < faces.size(); f += 3)
        s.triangles.push_back({faces[f], faces[f + 1], faces[f + 2]});
    return s;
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

// Writes one value as the PLY type it was read as (little endian, as the header says).
void put_ply_value(std::ostringstream& o, const std::string& type, double v) {
    auto put = [&](auto x) { o.write(reinterpret_cast<const char*>(&x), sizeof x); };
    if (type == "char" || type == "int8")
        put(static_cast<int8_t>(v));
    else if (type == "uchar" || type == "uint8")
        put(static_cast<uint8_t>(v));
    else if (type == "short" || type == "int16")
        put(static_cast<int16_t>(v));
    else if (type == "ushort" || type == "uint16")
        put(static_cast<uint16_t>(v));
    else if (type == "int" || type == "int32")
        put(static_cast<int32_t>(v));
    else if (type == "uint" || type == "uint32")
        put(static_cast<uint32_t>(v));
    else if (type == "float" || type == "float32")
        put(static_cast<float>(v));
    else
        put(v);
}

// A colour channel as OBJ writes it, in [0, 1]: byte channels are scaled. COFF takes
// either, so it gets the values as read.
double obj_channel(const VertexAttribute& a, size_t i) {
    return a.ply_type == "uchar" ? a.values[i] / 255.0 : a.values[i];
}

// The surface as it is written: compacted vertices and faces with their attributes in
// output order, and what the format could not hold.
struct Encoded {
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    std::vector<VertexAttribute> attrs;
    std::vector<FaceAttribute> face_attrs; // values in output face order
    // Corner attributes: the tables, and per output face corner the entry (-1 none).
    std::vector<const CornerAttribute*> corner_attrs;
    std::vector<std::vector<int>> corner_entries;
    std::string mtllib;
};

std::string encode(const std::string& ext, const Encoded& in, std::vector<std::string>& dropped) {
    const std::vector<Vec3d>& pts = in.pts;
    const std::vector<int>& faces = in.faces;
    const std::vector<VertexAttribute>& attrs = in.attrs;
    std::ostringstream o;
    const size_t nf = faces.size() / 3;
    const ColourChannels rgb = colour_channels(attrs);
    // What this format keeps of the attributes; the rest is reported as dropped.
    for (const auto& a : attrs) {
        const bool colour = rgb && (&a == rgb.r || &a == rgb.g || &a == rgb.b);
        if (ext == "stl" || (ext != "ply" && !colour)) dropped.push_back(a.name);
    }
    // Face values: PLY holds numeric ones, OBJ named ones (materials, groups).
    std::vector<const FaceAttribute*> ply_faces, obj_faces;
    for (const auto& a : in.face_attrs) {
        const bool named = a.ply_type.empty();
        if (ext == "ply" && !named)
            ply_faces.push_back(&a);
        else if (ext == "obj" && named)
            obj_faces.push_back(&a);
        else
            dropped.push_back("face " + a.name);
    }
    if (ext != "obj")
        for (const CornerAttribute* a : in.corner_attrs)
            dropped.push_back(std::string("per-corner ") +
                              (a->name == "normal" ? "normals" : "texture coordinates") +
                              " (write .obj to keep them)");
    if (ext == "off") {
        o << (rgb ? "COFF\n" : "OFF\n") << pts.size() << ' ' << nf << " 0\n";
        for (size_t i = 0; i < pts.size(); ++i) {
            const Vec3d& p = pts[i];
            fmt(o, p.x), o << ' ', fmt(o, p.y), o << ' ', fmt(o, p.z);
            if (rgb)
                for (const VertexAttribute* c : {rgb.r, rgb.g, rgb.b})
                    o << ' ', fmt(o, c->values[i]);
            o << '\n';
        }
        for (size_t f = 0; f < nf; ++f)
            o << "3 " << faces[3 * f] << ' ' << faces[3 * f + 1] << ' ' << faces[3 * f + 2] << '\n';
    } else if (ext == "obj") {
        if (!in.mtllib.empty()) o << "mtllib " << in.mtllib << '\n';
        for (size_t i = 0; i < pts.size(); ++i) {
            const Vec3d& p = pts[i];
            o << "v ", fmt(o, p.x), o << ' ', fmt(o, p.y), o << ' ', fmt(o, p.z);
            if (rgb)
                for (const VertexAttribute* c : {rgb.r, rgb.g, rgb.b})
                    o << ' ', fmt(o, obj_channel(*c, i));
            o << '\n';
        }
        // The tables as read (entries no face uses any more stay, so indices hold).
        const CornerAttribute *vt = nullptr, *vn = nullptr;
        const std::vector<int>*vt_entry = nullptr, *vn_entry = nullptr;
        for (size_t k = 0; k < in.corner_attrs.size(); ++k) {
            const bool normal = in.corner_attrs[k]->name == "normal";
            (normal ? vn : vt) = in.corner_attrs[k];
            (normal ? vn_entry : vt_entry) = &in.corner_entries[k];
        }
        for (const CornerAttribute* a : {vt, vn})
            if (a)
                for (const std::string& row : a->table)
                    o << (a == vt ? "vt " : "vn ") << row << '\n';
        // A face names an attribute's entries only if all three of its corners have one.
        auto has_all = [&](const std::vector<int>* e, size_t f) {
            return e && (*e)[3 * f] >= 0 && (*e)[3 * f + 1] >= 0 && (*e)[3 * f + 2] >= 0;
        };
        std::vector<double> current(obj_faces.size(), -1);
        for (size_t f = 0; f < nf; ++f) {
            for (size_t k = 0; k < obj_faces.size(); ++k) {
                const FaceAttribute& a = *obj_faces[k];
                const double v = a.values[f];
                if (v == current[k] || v < 0) continue;
                current[k] = v;
                o << (a.name == "material" ? "usemtl " : "g ") << a.labels[size_t(v)] << '\n';
            }
            const bool t = has_all(vt_entry, f), n = has_all(vn_entry, f);
            o << 'f';
            for (int c = 0; c < 3; ++c) {
                o << ' ' << faces[3 * f + c] + 1;
                if (t || n) o << '/';
                if (t) o << (*vt_entry)[3 * f + c] + 1;
                if (n) o << '/' << (*vn_entry)[3 * f + c] + 1;
            }
            o << '\n';
        }
    } else if (ext == "ply") {
        o << "ply\nformat binary_little_endian 1.0\nelement vertex " << pts.size()
          << "\nproperty double x\nproperty double y\nproperty double z\n";
        for (const auto& a : attrs)
            o << "property " << a.ply_type << ' ' << a.name << '\n';
        o << "element face " << nf << "\nproperty list uchar int vertex_indices\n";
        for (const FaceAttribute* a : ply_faces)
            o << "property " << a->ply_type << ' ' << a->name << '\n';
        o << "end_header\n";
        for (size_t i = 0; i < pts.size(); ++i) {
            o.write(reinterpret_cast<const char*>(&pts[i]), sizeof(double) * 3);
            for (const auto& a : attrs)
                put_ply_value(o, a.ply_type, a.values[i]);
        }
        for (size_t f = 0; f < nf; ++f) {
            unsigned char three = 3;
            o.write(reinterpret_cast<const char*>(&three), 1);
            o.write(reinterpret_cast<const char*>(&faces[3 * f]), sizeof(int) * 3);
            for (const FaceAttribute* a : ply_faces)
                put_ply_value(o, a->ply_type, a->values[f]);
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

std::vector<std::string> save_surface(const SurfaceMesh& m, const std::string& path) {
    std::string ext = lower_extension(path);
    if (!is_surface_output_path(path))
        throw InputError(path,
                         "unknown output extension '." + ext + "' (expected off, obj, ply, stl)");
    Encoded e;
    std::vector<int> old_ids;
    compact_surface(m, e.pts, e.faces, &old_ids);
    // The surviving vertices' attributes, in output order.
    e.attrs = m.attributes;
    for (auto& a : e.attrs) {
        std::vector<double> kept(old_ids.size());
        for (size_t i = 0; i < old_ids.size(); ++i)
            kept[i] = a.values[old_ids[i]];
        a.values = std::move(kept);
    }
    // Face values in compact_surface's order: live faces by id, then the side faces.
    for (const FaceAttribute& a : m.face_attributes) {
        FaceAttribute w{a.name, a.ply_type, a.labels, {}, {}};
        for (auto f : m.mesh.faces())
            if (!m.mesh.status(f).deleted()) w.values.push_back(a.values[f.idx()]);
        w.values.insert(w.values.end(), a.side_values.begin(), a.side_values.end());
        e.face_attrs.push_back(std::move(w));
    }
    // Corner entries in compact_surface's order (its fv_range is to-vertices of fh_range).
    for (const CornerAttribute& a : m.corner_attributes) {
        std::vector<int> entries;
        for (auto f : m.mesh.faces())
            if (!m.mesh.status(f).deleted())
                for (auto h : m.mesh.fh_range(f))
                    entries.push_back(a.halfedge_entry[h.idx()]);
        for (const auto& t : a.side_entries)
            entries.insert(entries.end(), t.begin(), t.end());
        e.corner_attrs.push_back(&a);
        e.corner_entries.push_back(std::move(entries));
    }
    e.mtllib = m.mtllib;
    std::vector<std::string> dropped;
    write_atomically(path, encode(ext, e, dropped));
    return dropped;
}

} // namespace decimo
