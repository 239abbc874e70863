#include "io/volume_io.hpp"

#include "geometry/delaunay_3d.hpp"
#include "io/input_error.hpp"
#include "io/load_progress.hpp"
#include "io/surface_io.hpp"
#include "io/text_reader.hpp"
#include "io/vtk_arrays.hpp"
#include "mesh/raw_mesh.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <unordered_map>

namespace decimo {

namespace {

std::string stem_of(const std::string& path) {
    return path.substr(0, path.find_last_of('.'));
}

void check_tets(const std::string& path, const TetMesh& m) {
    for (const auto& t : m.tets)
        for (int v : t)
            if (v < 0 || static_cast<size_t>(v) >= m.points.size())
                throw InputError(path, "tetrahedron vertex " + std::to_string(v) +
                                           " out of range (" + std::to_string(m.points.size()) +
                                           " vertices)");
    if (m.tets.empty()) throw InputError(path, "no tetrahedra");
}

void check_count(const std::string& path, long long n, size_t bytes, int min_bytes,
                 const char* what) {
    if (n < 0 || static_cast<unsigned long long>(n) * min_bytes > bytes + 16)
        throw InputError(path, std::string(what) + " count " + std::to_string(n) +
                                   " exceeds the file size; truncated?");
}

// The nodes, their ids, their attributes (one FIELD per attribute column) and their
// boundary markers (empty if the file has none).
std::vector<Vec3d> read_node_points(const std::string& path, std::vector<long long>& ids_out,
                                    std::vector<int>& markers_out,
                                    std::vector<PointField>& attributes_out) {
    std::string data = slurp(path);
    Tokens tk{data};
    long long n = parse_int(path, next_token(tk, path, "header"), "header");
    long long dim = parse_int(path, next_token(tk, path, "header"), "header");
    long long attrs = parse_int(path, next_token(tk, path, "header"), "header");
    long long markers = parse_int(path, next_token(tk, path, "header"), "header");
    if (dim != 3) throw InputError(path, "expected 3D nodes, got dimension " + std::to_string(dim));
    check_count(path, n, data.size(), 8, "node");
    if (attrs < 0 || attrs > 64) throw InputError(path, "bad attribute count");
    attributes_out.assign(attrs, PointField{});
    for (long long a = 0; a < attrs; ++a) {
        attributes_out[a].kind = "FIELD";
        attributes_out[a].name = "attribute_" + std::to_string(a + 1);
        attributes_out[a].type = "double";
        attributes_out[a].values.reserve(n);
    }
    std::vector<Vec3d> pts;
    pts.reserve(n);
    for (long long i = 0; i < n; ++i) {
        ids_out.push_back(parse_int(path, next_token(tk, path, "nodes"), "node id"));
        double c[3];
        for (double& x : c)
            x = parse_double(path, next_token(tk, path, "nodes"), "node");
        pts.push_back({c[0], c[1], c[2]});
        for (long long a = 0; a < attrs; ++a)
            attributes_out[a].values.push_back(
                parse_double(path, next_token(tk, path, "nodes"), "node attribute"));
        if (markers)
            markers_out.push_back(
                static_cast<int>(parse_int(path, next_token(tk, path, "nodes"), "node marker")));
    }
    return pts;
}

// TetGen's .face: "count markers" then "id a b c [marker] [adjacent tets]" per line.
// Faces with a nonzero marker are kept (boundary facets, internal facets) and their
// vertices frozen; marker 0 is what `tetgen -f` gives every interior face, which the
// tessellation rebuilds, so those are not kept and the note says how many.
void read_face_markers(const std::string& path, long long base, TetMesh& m) {
    const std::string data = slurp(path);
    size_t pos = 0;
    bool header = true;
    long long count = 0, with_markers = 0, unmarked = 0, seen = 0;
    while (pos < data.size() && (header || seen < count)) {
        size_t end = data.find('\n', pos);
        if (end == std::string::npos) end = data.size();
        std::string line = data.substr(pos, end - pos);
        pos = end + 1;
        line = line.substr(0, line.find('#'));
        Tokens tk{line};
        std::vector<std::string_view> f;
        std::string_view t;
        while (tk.next(t))
            f.push_back(t);
        if (f.empty()) continue;
        if (header) {
            count = parse_int(path, f[0], "header");
            with_markers = f.size() > 1 ? parse_int(path, f[1], "header") : 0;
            check_count(path, count, data.size(), 8, "face");
            header = false;
            continue;
        }
        ++seen;
        if (f.size() < 4) throw InputError(path, "face line " + std::to_string(seen) + " is short");
        std::array<int, 3> v;
        for (int k = 0; k < 3; ++k) {
            const long long id = parse_int(path, f[1 + k], "face") - base;
            if (id < 0 || id >= static_cast<long long>(m.points.size()))
                throw InputError(path,
                                 "face " + std::to_string(seen) + " has a vertex out of range");
            v[k] = static_cast<int>(id);
        }
        const int marker = with_markers && f.size() > 4
                               ? static_cast<int>(parse_int(path, f[4], "face marker"))
                               : 1;
        if (marker == 0) {
            ++unmarked;
            continue;
        }
        m.kept_elements.push_back({v, 3, marker});
    }
    if (seen < count)
        throw InputError(path, "truncated: " + std::to_string(seen) + " of " +
                                   std::to_string(count) + " faces");
    if (unmarked)
        m.notes.push_back("not kept: " + std::to_string(unmarked) +
                          " faces with marker 0 (interior faces; the tessellation rebuilds them)");
}

TetMesh read_tetgen(const std::string& path) {
    std::string stem = stem_of(path);
    std::vector<long long> node_ids;
    std::vector<int> markers;
    std::vector<PointField> attributes;
    std::vector<Vec3d> pts = read_node_points(stem + ".node", node_ids, markers, attributes);
    if (!std::filesystem::exists(stem + ".ele")) {
        TetMesh m = tetrahedralize(pts, stem + ".node");
        m.vertex_ref = std::move(markers);
        m.point_fields = std::move(attributes);
        return m;
    }
    long long base = node_ids.empty() ? 0 : node_ids.front(); // 0- or 1-based from the first id
    std::string ele = stem + ".ele";
    std::string data = slurp(ele);
    Tokens tk{data};
    long long n = parse_int(ele, next_token(tk, ele, "header"), "header");
    long long per = parse_int(ele, next_token(tk, ele, "header"), "header");
    long long attrs = parse_int(ele, next_token(tk, ele, "header"), "header");
    if (per != 4 && per != 10) throw InputError(ele, "expected 4 (or 10) nodes per tetrahedron");
    check_count(ele, n, data.size(), 8, "tetrahedron");
    TetMesh m;
    m.points = std::move(pts);
    m.vertex_ref = std::move(markers);
    m.point_fields = std::move(attributes);
    for (long long i = 0; i < n; ++i) {
        next_token(tk, ele, "tetrahedra");
        std::array<int, 4> t;
        for (int k = 0; k < per; ++k) {
            long long v = parse_int(ele, next_token(tk, ele, "tetrahedra"), "tetrahedron") - base;
            if (k < 4) t[k] = static_cast<int>(v);
        }
        for (long long a = 0; a < attrs; ++a) {
            const double value = parse_double(ele, next_token(tk, ele, "tetrahedra"), "attribute");
            if (a == 0) m.tet_region.push_back(static_cast<int>(std::lround(value)));
        }
        m.tets.push_back(t);
    }
    if (attrs > 1)
        m.notes.push_back("kept the first of " + std::to_string(attrs) +
                          " tetrahedron attributes as the region; dropped the others");
    check_tets(ele, m);
    if (std::filesystem::exists(stem + ".face")) read_face_markers(stem + ".face", base, m);
    return m;
}

// A Medit element section: a count, then rows of `size` 1-based vertex ids and a
// reference; calls row(0-based ids, reference) for each.
template <class Row>
void read_medit_rows(Tokens& tk, const std::string& path, const std::string& section, size_t bytes,
                     size_t points, int size, Row&& row) {
    const char* what = section.c_str();
    long long n = parse_int(path, next_token(tk, path, what), what);
    check_count(path, n, bytes, 2 * (size + 1), what);
    std::vector<int> v(size);
    for (long long i = 0; i < n; ++i) {
        for (int& id : v) {
            long long k = parse_int(path, next_token(tk, path, what), what) - 1;
            if (k < 0 || k >= static_cast<long long>(points))
                throw InputError(path, section + " " + std::to_string(i) +
                                           " has a vertex index out of range");
            id = static_cast<int>(k);
        }
        row(v, static_cast<int>(parse_int(path, next_token(tk, path, what), what)));
    }
}

TetMesh read_medit(const std::string& path) {
    std::string data = slurp(path);
    Tokens tk{data};
    TetMesh m;
    std::string_view t;
    bool saw_header = false;
    while (tk.next(t)) {
        std::string w(t);
        if (w == "MeshVersionFormatted") {
            saw_header = true;
            next_token(tk, path, "header");
        } else if (w == "Dimension") {
            if (parse_int(path, next_token(tk, path, "header"), "dimension") != 3)
                throw InputError(path, "only 3D Medit meshes are supported");
        } else if (w == "Vertices") {
            long long n = parse_int(path, next_token(tk, path, "Vertices"), "Vertices");
            check_count(path, n, data.size(), 8, "vertex");
            for (long long i = 0; i < n; ++i) {
                double c[3];
                for (double& x : c)
                    x = parse_double(path, next_token(tk, path, "Vertices"), "Vertices");
                m.vertex_ref.push_back(static_cast<int>(
                    parse_int(path, next_token(tk, path, "Vertices"), "vertex reference")));
                m.points.push_back({c[0], c[1], c[2]});
            }
        } else if (w == "Tetrahedra") {
            long long n = parse_int(path, next_token(tk, path, "Tetrahedra"), "Tetrahedra");
            check_count(path, n, data.size(), 10, "tetrahedron");
            for (long long i = 0; i < n; ++i) {
                std::array<int, 4> q;
                for (int& v : q)
                    v = static_cast<int>(
                        parse_int(path, next_token(tk, path, "Tetrahedra"), "Tetrahedra") - 1);
                m.tet_region.push_back(static_cast<int>(
                    parse_int(path, next_token(tk, path, "Tetrahedra"), "tetrahedron reference")));
                m.tets.push_back(q);
            }
        } else if (w == "Triangles" || w == "Edges") {
            const int size = w == "Triangles" ? 3 : 2;
            read_medit_rows(
                tk, path, w, data.size(), m.points.size(), size,
                [&](const std::vector<int>& v, int ref) {
                    m.kept_elements.push_back({{v[0], v[1], size == 3 ? v[2] : 0}, size, ref});
                });
        } else if (w == "Hexahedra" || w == "Prisms" || w == "Pyramids") {
            const int size = w == "Hexahedra" ? 8 : w == "Prisms" ? 6 : 5;
            const int type = w == "Hexahedra" ? 12 : w == "Prisms" ? 13 : 14;
            read_medit_rows(tk, path, w, data.size(), m.points.size(), size,
                            [&](const std::vector<int>& v, int ref) {
                                m.other_cells.push_back({type, v, ref});
                            });
        } else if (w == "End") {
            break;
        } else if (!saw_header) {
            throw InputError(path, "not a Medit mesh (missing MeshVersionFormatted)");
        } else {
            // Other sections (Triangles, Edges, Corners, ...): "Name count" then rows whose
            // width we know for the common ones; skip them.
            int width = w == "Quadrilaterals"                                          ? 5
                        : (w == "Corners" || w == "RequiredVertices" || w == "Ridges") ? 1
                                                                                       : -1;
            if (width < 0) continue; // a keyword without a count we know
            long long n = parse_int(path, next_token(tk, path, w.c_str()), w.c_str());
            check_count(path, n, data.size(), 2 * width, w.c_str());
            for (long long i = 0; i < n * width; ++i)
                next_token(tk, path, w.c_str());
            m.notes.push_back("ignored the " + w + " section");
        }
    }
    check_tets(path, m);
    return m;
}

// The .sol file beside a Medit mesh: X.mesh -> X.sol.
std::string sol_path(const std::string& mesh_path) {
    return mesh_path.substr(0, mesh_path.size() - 4) + "sol";
}

// Medit's solution file (SolAtVertices): each solution a scalar (type 1), a vector (2) or
// a symmetric tensor (3), one row per vertex. They become point fields sol1, sol2, ...
void read_medit_sol(const std::string& path, TetMesh& m) {
    std::string data = slurp(path);
    Tokens tk{data};
    std::string_view t;
    while (tk.next(t)) {
        if (t != "SolAtVertices") continue;
        const long long n = parse_int(path, next_token(tk, path, "SolAtVertices"), "count");
        if (n != static_cast<long long>(m.points.size()))
            throw InputError(path, "SolAtVertices holds " + std::to_string(n) +
                                       " rows; the mesh has " + std::to_string(m.points.size()) +
                                       " vertices");
        const long long k = parse_int(path, next_token(tk, path, "SolAtVertices"), "types");
        if (k < 1 || k > 16)
            throw InputError(path, "SolAtVertices: " + std::to_string(k) + " solutions");
        std::vector<PointField> fields(k);
        for (long long i = 0; i < k; ++i) {
            const long long type = parse_int(path, next_token(tk, path, "SolAtVertices"), "type");
            if (type < 1 || type > 3)
                throw InputError(path,
                                 "SolAtVertices: unknown solution type " + std::to_string(type));
            PointField& f = fields[i];
            f.components = type == 1 ? 1 : type == 2 ? 3 : 6;
            f.kind = type == 1 ? "SCALARS" : type == 2 ? "VECTORS" : "FIELD";
            f.name = k == 1 ? "sol" : "sol" + std::to_string(i + 1);
            f.type = "double";
        }
        for (long long v = 0; v < n; ++v)
            for (PointField& f : fields)
                for (int c = 0; c < f.components; ++c)
                    f.values.push_back(
                        parse_double(path, next_token(tk, path, "SolAtVertices"), "solution"));
        m.point_fields.insert(m.point_fields.end(), fields.begin(), fields.end());
        return;
    }
    throw InputError(path, "no SolAtVertices section");
}

TetMesh read_vtk(const std::string& path) {
    std::string data = slurp(path);
    if (data.compare(0, 23, "# vtk DataFile Version ") != 0)
        throw InputError(path, "not a VTK legacy file");
    size_t l1 = data.find('\n'), l2 = data.find('\n', l1 + 1);
    if (l2 == std::string::npos) throw InputError(path, "truncated header");
    std::string rest = data.substr(l2 + 1);
    Tokens tk{rest};
    if (next_token(tk, path, "header") != "ASCII")
        throw InputError(path, "only ASCII VTK files are supported");
    if (next_token(tk, path, "header") != "DATASET" ||
        next_token(tk, path, "header") != "UNSTRUCTURED_GRID")
        throw InputError(path, "expected DATASET UNSTRUCTURED_GRID");
    TetMesh m;
    std::vector<std::vector<int>> cells;
    std::vector<long long> tet_cell, other_cell; // the cell index of each tet, other cell
    std::string_view t;
    std::string pending; // a section keyword a data section read past
    while (!pending.empty() || tk.next(t)) {
        std::string w = pending.empty() ? std::string(t) : std::move(pending);
        pending.clear();
        if (w == "POINTS") {
            long long n = parse_int(path, next_token(tk, path, "POINTS"), "POINTS");
            next_token(tk, path, "POINTS");
            check_count(path, n, data.size(), 6, "point");
            for (long long i = 0; i < n; ++i) {
                double c[3];
                for (double& x : c)
                    x = parse_double(path, next_token(tk, path, "POINTS"), "POINTS");
                m.points.push_back({c[0], c[1], c[2]});
            }
        } else if (w == "CELLS") {
            long long n = parse_int(path, next_token(tk, path, "CELLS"), "CELLS");
            next_token(tk, path, "CELLS");
            check_count(path, n, data.size(), 4, "cell");
            for (long long i = 0; i < n; ++i) {
                long long k = parse_int(path, next_token(tk, path, "CELLS"), "CELLS");
                if (k < 1 || k > 64) throw InputError(path, "bad cell size " + std::to_string(k));
                std::vector<int> c(k);
                for (int& v : c)
                    v = static_cast<int>(parse_int(path, next_token(tk, path, "CELLS"), "CELLS"));
                cells.push_back(c);
            }
        } else if (w == "CELL_TYPES") {
            long long n = parse_int(path, next_token(tk, path, "CELL_TYPES"), "CELL_TYPES");
            if (n != static_cast<long long>(cells.size()))
                throw InputError(path, "CELL_TYPES count differs from CELLS");
            size_t other = 0;
            for (long long i = 0; i < n; ++i) {
                long long type = parse_int(path, next_token(tk, path, "CELL_TYPES"), "CELL_TYPES");
                const size_t want = type == 12 ? 8 : type == 13 ? 6 : type == 14 ? 5 : 0;
                if (type == 10 && cells[i].size() == 4) {
                    m.tets.push_back({cells[i][0], cells[i][1], cells[i][2], cells[i][3]});
                    tet_cell.push_back(i);
                } else if (want && cells[i].size() == want) {
                    for (int v : cells[i])
                        if (v < 0 || v >= static_cast<int>(m.points.size()))
                            throw InputError(path, "cell " + std::to_string(i) +
                                                       " has a point index out of range");
                    m.other_cells.push_back({static_cast<int>(type), cells[i], 0});
                    other_cell.push_back(i);
                } else {
                    ++other;
                }
            }
            if (other)
                m.notes.push_back("ignored " + std::to_string(other) +
                                  " cells that are neither tets, hexahedra, prisms nor pyramids");
        } else if (w == "CELL_DATA" || w == "POINT_DATA") {
            const bool cell = w == "CELL_DATA";
            const long long n = parse_int(path, next_token(tk, path, w.c_str()), w.c_str());
            const long long want = cell ? static_cast<long long>(cells.size())
                                        : static_cast<long long>(m.points.size());
            if (n != want)
                throw InputError(path, w + " count " + std::to_string(n) + " differs from " +
                                           (cell ? "CELLS" : "POINTS"));
            std::vector<PointField> arrays = read_vtk_arrays(tk, path, n, pending);
            if (!cell) {
                m.point_fields = std::move(arrays);
                continue;
            }
            // The first integer one-component array is the region; other cell arrays
            // cannot follow a retriangulation (a value per old tet means nothing on new ones).
            for (const PointField& f : arrays) {
                const std::string& type = f.type;
                const bool integral = type == "int" || type == "short" || type == "long" ||
                                      type == "char" || type == "unsigned_int" ||
                                      type == "unsigned_short" || type == "unsigned_char" ||
                                      type == "unsigned_long" || type == "vtkIdType";
                if (integral && f.components == 1 && m.tet_region.empty()) {
                    for (long long c : tet_cell)
                        m.tet_region.push_back(static_cast<int>(f.values[c]));
                    for (size_t k = 0; k < other_cell.size(); ++k)
                        m.other_cells[k].region = static_cast<int>(f.values[other_cell[k]]);
                } else {
                    m.notes.push_back("dropped cell data '" + f.name +
                                      "': it cannot follow the retriangulation");
                }
            }
        } else if (w == "FIELD") {
            // Dataset-level field data (TIME, CYCLE, ...): one tuple count per array of
            // its own, not per point or cell; not carried, and said so.
            next_token(tk, path, "FIELD");
            const long long arrays = parse_int(path, next_token(tk, path, "FIELD"), "FIELD");
            if (arrays < 0 || arrays > 4096) throw InputError(path, "bad FIELD array count");
            for (long long a = 0; a < arrays; ++a) {
                const std::string name = next_token(tk, path, "FIELD");
                const long long comps = parse_int(path, next_token(tk, path, "FIELD"), "FIELD");
                const long long tuples = parse_int(path, next_token(tk, path, "FIELD"), "FIELD");
                next_token(tk, path, "FIELD");
                if (comps < 0 || tuples < 0 || comps * tuples > static_cast<long long>(data.size()))
                    throw InputError(path, "bad FIELD array " + name);
                for (long long i = 0; i < comps * tuples; ++i)
                    next_token(tk, path, "FIELD");
                m.notes.push_back("not carried: dataset field data '" + name + "'");
            }
        } else {
            // METADATA and anything this reader does not know: not read, and said so.
            m.notes.push_back("not carried: the VTK " + w + " section and what follows it");
            break;
        }
    }
    check_tets(path, m);
    return m;
}

TetMesh read_gmsh(const std::string& path) {
    std::string data = slurp(path);
    Tokens tk{data};
    TetMesh m;
    std::string_view t;
    double version = 0;
    std::vector<long long> tags; // node tag per point
    std::vector<std::array<long long, 4>> raw_tets;
    std::vector<int> raw_regions; // per tet: physical group (2.2) or volume entity (4.1)
    struct RawElement {
        long long type;
        std::vector<long long> nodes;
        long long tag = -1; // physical group (2.2) or entity (4.1), set after the nodes
    };
    std::vector<RawElement> raw_others; // lines, triangles, hexahedra, prisms, pyramids
    size_t other = 0;
    struct RawNodeData {
        std::string name;
        int components;
        std::vector<std::pair<long long, std::vector<double>>> rows; // node tag, values
    };
    std::vector<RawNodeData> node_data;
    while (tk.next(t)) {
        std::string w(t);
        if (w == "$NodeData") {
            // Same layout in 2.2 and 4.1: string tags (the name first), real tags (time),
            // integer tags (time step, components, rows, ...), then "tag values..." rows.
            RawNodeData d;
            const long long strings = parse_int(path, next_token(tk, path, "$NodeData"), "tags");
            for (long long k = 0; k < strings; ++k) {
                std::string tag = next_token(tk, path, "$NodeData");
                while (tag.size() > 1 && tag.front() == '"' && tag.back() != '"')
                    tag.append(" ").append(next_token(tk, path, "$NodeData")); // spaces
                if (k == 0)
                    d.name =
                        tag.size() >= 2 && tag.front() == '"' ? tag.substr(1, tag.size() - 2) : tag;
            }
            const long long reals = parse_int(path, next_token(tk, path, "$NodeData"), "tags");
            for (long long k = 0; k < reals; ++k)
                next_token(tk, path, "$NodeData");
            const long long ints = parse_int(path, next_token(tk, path, "$NodeData"), "tags");
            long long int_tags[3] = {0, 1, 0};
            for (long long k = 0; k < ints; ++k) {
                const long long x = parse_int(path, next_token(tk, path, "$NodeData"), "tag");
                if (k < 3) int_tags[k] = x;
            }
            d.components = static_cast<int>(int_tags[1]);
            if (d.components < 1 || d.components > 9)
                throw InputError(path, "$NodeData '" + d.name +
                                           "': " + std::to_string(d.components) + " components");
            check_count(path, int_tags[2], data.size(), 4, "$NodeData row");
            for (long long r = 0; r < int_tags[2]; ++r) {
                const long long tag =
                    parse_int(path, next_token(tk, path, "$NodeData"), "node tag");
                std::vector<double> v(d.components);
                for (double& x : v)
                    x = parse_double(path, next_token(tk, path, "$NodeData"), "$NodeData value");
                d.rows.push_back({tag, std::move(v)});
            }
            node_data.push_back(std::move(d));
        } else if (w == "$MeshFormat") {
            version = parse_double(path, next_token(tk, path, "$MeshFormat"), "$MeshFormat");
            if (parse_int(path, next_token(tk, path, "$MeshFormat"), "file type") != 0)
                throw InputError(path, "only ASCII Gmsh files are supported");
            next_token(tk, path, "$MeshFormat");
        } else if (w == "$Nodes") {
            if (version >= 4) {
                long long blocks = parse_int(path, next_token(tk, path, "$Nodes"), "$Nodes");
                long long total = parse_int(path, next_token(tk, path, "$Nodes"), "$Nodes");
                check_count(path, total, data.size(), 8, "node");
                next_token(tk, path, "$Nodes");
                next_token(tk, path, "$Nodes");
                for (long long b = 0; b < blocks; ++b) {
                    next_token(tk, path, "$Nodes");
                    next_token(tk, path, "$Nodes");
                    long long parametric =
                        parse_int(path, next_token(tk, path, "$Nodes"), "$Nodes");
                    long long n = parse_int(path, next_token(tk, path, "$Nodes"), "$Nodes");
                    check_count(path, n, data.size(), 8, "node");
                    for (long long i = 0; i < n; ++i)
                        tags.push_back(parse_int(path, next_token(tk, path, "$Nodes"), "node tag"));
                    for (long long i = 0; i < n; ++i) {
                        double c[3];
                        for (double& x : c)
                            x = parse_double(path, next_token(tk, path, "$Nodes"), "node");
                        for (long long p = 0; p < parametric; ++p)
                            next_token(tk, path, "$Nodes");
                        m.points.push_back({c[0], c[1], c[2]});
                    }
                }
            } else {
                long long n = parse_int(path, next_token(tk, path, "$Nodes"), "$Nodes");
                check_count(path, n, data.size(), 8, "node");
                for (long long i = 0; i < n; ++i) {
                    tags.push_back(parse_int(path, next_token(tk, path, "$Nodes"), "node tag"));
                    double c[3];
                    for (double& x : c)
                        x = parse_double(path, next_token(tk, path, "$Nodes"), "node");
                    m.points.push_back({c[0], c[1], c[2]});
                }
            }
        } else if (w == "$Elements") {
            auto nodes_of = [](long long type) {
                switch (type) {
                case 1:
                    return 2;
                case 2:
                    return 3;
                case 3:
                    return 4;
                case 4:
                    return 4;
                case 5:
                    return 8;
                case 6:
                    return 6;
                case 7:
                    return 5;
                case 8:
                    return 3;
                case 9:
                    return 6;
                case 11:
                    return 10;
                case 15:
                    return 1;
                default:
                    return -1;
                }
            };
            // An element's node list (the same in 2.2 and 4.1): keep tets, count the rest.
            auto element_nodes = [&](long long type) {
                int k = nodes_of(type);
                if (k < 0)
                    throw InputError(path, "unsupported Gmsh element type " + std::to_string(type));
                std::vector<long long> q(k);
                for (int j = 0; j < k; ++j)
                    q[j] = parse_int(path, next_token(tk, path, "$Elements"), "element");
                if (type == 4 || type == 11)
                    raw_tets.push_back({q[0], q[1], q[2], q[3]});
                else if (type == 1 || type == 2 || type == 5 || type == 6 || type == 7)
                    raw_others.push_back({type, std::move(q)});
                else
                    ++other;
            };
            if (version >= 4) {
                long long blocks = parse_int(path, next_token(tk, path, "$Elements"), "$Elements");
                next_token(tk, path, "$Elements");
                next_token(tk, path, "$Elements");
                next_token(tk, path, "$Elements");
                for (long long b = 0; b < blocks; ++b) {
                    next_token(tk, path, "$Elements"); // entity dimension
                    // The volume entity: Gmsh's unit of a region (physical groups are sets
                    // of entities, named in $Entities, which is not read).
                    const long long entity =
                        parse_int(path, next_token(tk, path, "$Elements"), "entity tag");
                    long long type =
                        parse_int(path, next_token(tk, path, "$Elements"), "element type");
                    long long n = parse_int(path, next_token(tk, path, "$Elements"), "$Elements");
                    check_count(path, n, data.size(), 4, "element");
                    for (long long i = 0; i < n; ++i) {
                        next_token(tk, path, "$Elements");
                        element_nodes(type);
                        if (type == 4 || type == 11)
                            raw_regions.push_back(entity);
                        else if (!raw_others.empty() && raw_others.back().tag < 0)
                            raw_others.back().tag = entity;
                    }
                }
            } else {
                long long n = parse_int(path, next_token(tk, path, "$Elements"), "$Elements");
                check_count(path, n, data.size(), 8, "element");
                for (long long i = 0; i < n; ++i) {
                    next_token(tk, path, "$Elements");
                    long long type =
                        parse_int(path, next_token(tk, path, "$Elements"), "element type");
                    long long ntags =
                        parse_int(path, next_token(tk, path, "$Elements"), "element tags");
                    if (ntags < 0 || ntags > 64) throw InputError(path, "bad tag count");
                    long long physical = 0;
                    for (long long j = 0; j < ntags; ++j) {
                        long long tag = parse_int(path, next_token(tk, path, "$Elements"), "tag");
                        if (j == 0) physical = tag;
                    }
                    element_nodes(type);
                    if (type == 4 || type == 11)
                        raw_regions.push_back(physical);
                    else if (!raw_others.empty() && raw_others.back().tag < 0)
                        raw_others.back().tag = physical;
                }
            }
        }
    }
    if (version == 0) throw InputError(path, "not a Gmsh file (no $MeshFormat)");
    // Node tags to indices.
    std::unordered_map<long long, int> index;
    for (size_t i = 0; i < tags.size(); ++i)
        index[tags[i]] = static_cast<int>(i);
    for (const auto& q : raw_tets) {
        std::array<int, 4> tt;
        for (int j = 0; j < 4; ++j) {
            auto it = index.find(q[j]);
            if (it == index.end())
                throw InputError(path, "element refers to unknown node " + std::to_string(q[j]));
            tt[j] = it->second;
        }
        m.tets.push_back(tt);
    }
    for (const RawElement& e : raw_others) {
        std::vector<int> v;
        for (long long tag : e.nodes) {
            auto it = index.find(tag);
            if (it == index.end())
                throw InputError(path, "element refers to unknown node " + std::to_string(tag));
            v.push_back(it->second);
        }
        const int ref = static_cast<int>(std::max<long long>(e.tag, 0));
        if (e.type == 1 || e.type == 2)
            m.kept_elements.push_back({{v[0], v[1], e.type == 2 ? v[2] : 0}, int(e.type) + 1, ref});
        else
            m.other_cells.push_back({e.type == 5 ? 12 : e.type == 6 ? 13 : 14, v, ref});
    }
    // One region everywhere says nothing; keep labels only where they tell regions apart.
    if (std::adjacent_find(raw_regions.begin(), raw_regions.end(), std::not_equal_to<>()) !=
        raw_regions.end())
        m.tet_region = raw_regions;
    // Node data as point fields; of several blocks with one name (time steps), the last.
    for (size_t k = 0; k < node_data.size(); ++k) {
        const RawNodeData& d = node_data[k];
        bool later = false;
        for (size_t j = k + 1; j < node_data.size(); ++j)
            later |= node_data[j].name == d.name;
        if (later) continue;
        PointField f;
        f.kind = d.components == 1 ? "SCALARS" : d.components == 3 ? "VECTORS" : "FIELD";
        f.name = d.name;
        f.type = "double";
        f.components = d.components;
        f.values.assign(m.points.size() * d.components, 0.0);
        std::vector<char> seen(m.points.size(), 0);
        for (const auto& [tag, v] : d.rows) {
            auto it = index.find(tag);
            if (it == index.end())
                throw InputError(path, "$NodeData '" + d.name + "' refers to unknown node " +
                                           std::to_string(tag));
            std::copy(v.begin(), v.end(), f.values.begin() + it->second * d.components);
            seen[it->second] = 1;
        }
        if (std::find(seen.begin(), seen.end(), 0) != seen.end())
            throw InputError(path, "$NodeData '" + d.name + "' does not cover every node");
        m.point_fields.push_back(std::move(f));
    }
    if (node_data.size() > m.point_fields.size())
        m.notes.push_back("kept the last of " + std::to_string(node_data.size()) +
                          " $NodeData blocks per name (earlier time steps dropped)");
    if (other)
        m.notes.push_back("ignored " + std::to_string(other) +
                          " elements of other kinds (points, quadrangles, high order)");
    check_tets(path, m);
    return m;
}

} // namespace

bool is_volume_path(const std::string& path) {
    std::string e = lower_extension(path);
    return e == "node" || e == "ele" || e == "mesh" || e == "vtk" || e == "msh";
}

TetMesh tetrahedralize(const std::vector<Vec3d>& pts, const std::string& path) {
    std::vector<int64_t> ids(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        ids[i] = static_cast<int64_t>(i);
    std::vector<int> order;
    morton_order(pts, order);
    Delaunay3D dt;
    if (!dt.build(pts, ids, order))
        throw InputError(path, "point set is degenerate (coplanar or repeated points)");
    TetMesh m;
    m.points = pts;
    dt.finite_tets(m.tets);
    m.notes.push_back("tetrahedralized " + std::to_string(pts.size()) + " points (Delaunay)");
    return m;
}

TetMesh load_volume(const std::string& path) {
    std::string e = lower_extension(path);
    TetMesh m;
    if (e == "node" || e == "ele")
        m = read_tetgen(path);
    else if (e == "mesh") {
        m = read_medit(path);
        if (std::filesystem::exists(sol_path(path))) {
            read_medit_sol(sol_path(path), m);
            m.notes.push_back("read the point fields of " + sol_path(path));
        }
    } else if (e == "vtk")
        m = read_vtk(path);
    else if (e == "msh")
        m = read_gmsh(path);
    else
        throw InputError(path, "unknown volume extension '." + e + "'");
    note_stage(LoadProgress::Building);
    std::string err = finish_tet_mesh(m);
    if (!err.empty()) throw InputError(path, err);
    return m;
}

void compact_volume(const TetMesh& m, std::vector<Vec3d>& pts,
                    std::vector<std::array<int, 4>>& tets) {
    std::vector<int> remap(m.points.size(), -1);
    pts.clear();
    tets.clear();
    for (size_t i = 0; i < m.points.size(); ++i)
        if (m.survives(static_cast<int>(i)))
            remap[i] = static_cast<int>(pts.size()), pts.push_back(m.points[i]);
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t])
            tets.push_back({remap[m.tets[t][0]], remap[m.tets[t][1]], remap[m.tets[t][2]],
                            remap[m.tets[t][3]]});
}

std::vector<std::string> save_volume(const TetMesh& m, const std::string& path) {
    std::string e = lower_extension(path);
    std::vector<std::string> dropped;
    if ((e == "node" || e == "ele") && !m.other_cells.empty())
        dropped.push_back(std::to_string(m.other_cells.size()) +
                          " hexahedra, prisms and pyramids (TetGen holds tets only)");
    const bool tetgen = e == "node" || e == "ele";
    size_t kept_edges = 0;
    for (const auto& k : m.kept_elements)
        kept_edges += k.size == 2;
    if (e == "vtk" && !m.kept_elements.empty())
        dropped.push_back(std::to_string(m.kept_elements.size()) +
                          " referenced triangles and edges (write .mesh or .msh to keep them)");
    if (tetgen && kept_edges)
        dropped.push_back(std::to_string(kept_edges) +
                          " referenced edges (write .mesh or .msh to keep them)");
    size_t sol_fields = 0; // Medit's .sol holds scalars, 3-vectors and 6-tensors only
    for (const auto& f : m.point_fields)
        sol_fields += f.components == 1 || f.components == 3 || f.components == 6;
    if (e == "mesh" && sol_fields < m.point_fields.size())
        dropped.push_back(std::to_string(m.point_fields.size() - sol_fields) +
                          " point data arrays of other sizes than 1, 3 or 6 components (write "
                          ".vtk, .msh or .node to keep them)");
    std::vector<Vec3d> pts;
    std::vector<std::array<int, 4>> tets;
    compact_volume(m, pts, tets);
    // Regions and references in output order (compact_volume keeps both orders).
    std::vector<int> region, vref, remap(m.points.size(), -1), kept_ids;
    for (size_t i = 0, k = 0; i < m.points.size(); ++i)
        if (m.survives(static_cast<int>(i))) {
            kept_ids.push_back(static_cast<int>(i));
            remap[i] = static_cast<int>(k++);
            if (!m.vertex_ref.empty()) vref.push_back(m.vertex_ref[i]);
        }
    if (!m.tet_region.empty())
        for (size_t t = 0; t < m.tets.size(); ++t)
            if (m.alive[t]) region.push_back(m.tet_region[t]);
    auto region_of = [&](size_t t) { return region.empty() ? 0 : region[t]; };
    auto ref_of = [&](size_t v) { return vref.empty() ? 0 : vref[v]; };
    auto num = [](std::ostringstream& o, double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", v);
        o << b;
    };
    if (e == "node" || e == "ele") {
        std::ostringstream n, t;
        // Node attributes are plain numbers: every component of every point array, in order.
        size_t attributes = 0;
        for (const auto& f : m.point_fields)
            attributes += f.components;
        n << pts.size() << " 3 " << attributes << ' ' << (vref.empty() ? 0 : 1) << "\n";
        for (size_t i = 0; i < pts.size(); ++i) {
            n << i << ' ', num(n, pts[i].x), n << ' ', num(n, pts[i].y), n << ' ', num(n, pts[i].z);
            for (const auto& f : m.point_fields)
                for (int c = 0; c < f.components; ++c)
                    n << ' ', num(n, f.values[static_cast<size_t>(kept_ids[i]) * f.components + c]);
            if (!vref.empty()) n << ' ' << vref[i];
            n << '\n';
        }
        t << tets.size() << " 4 " << (region.empty() ? 0 : 1) << "\n";
        for (size_t i = 0; i < tets.size(); ++i) {
            t << i << ' ' << tets[i][0] << ' ' << tets[i][1] << ' ' << tets[i][2] << ' '
              << tets[i][3];
            if (!region.empty()) t << ' ' << region[i];
            t << '\n';
        }
        std::string stem = stem_of(path);
        write_atomically(stem + ".node", n.str());
        write_atomically(stem + ".ele", t.str());
        if (m.kept_elements.size() > kept_edges) {
            std::ostringstream f;
            f << m.kept_elements.size() - kept_edges << " 1\n";
            size_t id = 0;
            for (const auto& k : m.kept_elements)
                if (k.size == 3)
                    f << id++ << ' ' << remap[k.v[0]] << ' ' << remap[k.v[1]] << ' '
                      << remap[k.v[2]] << ' ' << k.ref << '\n';
            write_atomically(stem + ".face", f.str());
        }
    } else if (e == "mesh") {
        std::ostringstream o;
        o << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << pts.size() << '\n';
        for (size_t i = 0; i < pts.size(); ++i)
            num(o, pts[i].x), o << ' ', num(o, pts[i].y), o << ' ', num(o, pts[i].z),
                o << ' ' << ref_of(i) << '\n';
        for (int size : {3, 2}) {
            long long count = 0;
            for (const auto& k : m.kept_elements)
                count += k.size == size;
            if (!count) continue;
            o << (size == 3 ? "Triangles\n" : "Edges\n") << count << '\n';
            for (const auto& k : m.kept_elements) {
                if (k.size != size) continue;
                for (int j = 0; j < size; ++j)
                    o << remap[k.v[j]] + 1 << ' ';
                o << k.ref << '\n';
            }
        }
        // Medit's names for the other cells, with the same vertex order as VTK's.
        for (int type : {12, 13, 14}) {
            long long count = 0;
            for (const auto& c : m.other_cells)
                count += c.vtk_type == type;
            if (!count) continue;
            o << (type == 12   ? "Hexahedra\n"
                  : type == 13 ? "Prisms\n"
                               : "Pyramids\n")
              << count << '\n';
            for (const auto& c : m.other_cells) {
                if (c.vtk_type != type) continue;
                for (int v : c.v)
                    o << remap[v] + 1 << ' ';
                o << c.region << '\n';
            }
        }
        o << "Tetrahedra\n" << tets.size() << '\n';
        for (size_t i = 0; i < tets.size(); ++i) {
            const auto& q = tets[i];
            o << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << ' '
              << region_of(i) << '\n';
        }
        o << "End\n";
        write_atomically(path, o.str());
        if (sol_fields) { // beside it, as Medit reads it: X.mesh -> X.sol
            std::ostringstream so;
            so << "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n"
               << kept_ids.size() << '\n'
               << sol_fields;
            std::vector<const PointField*> sol;
            for (const auto& f : m.point_fields)
                if (f.components == 1 || f.components == 3 || f.components == 6) {
                    sol.push_back(&f);
                    so << ' ' << (f.components == 1 ? 1 : f.components == 3 ? 2 : 3);
                }
            so << '\n';
            for (int v : kept_ids) {
                const char* sep = "";
                for (const PointField* f : sol)
                    for (int c = 0; c < f->components; ++c)
                        so << sep, num(so, f->values[size_t(v) * f->components + c]), sep = " ";
                so << '\n';
            }
            so << "End\n";
            write_atomically(sol_path(path), so.str());
        }
    } else if (e == "vtk") {
        std::ostringstream o;
        o << "# vtk DataFile Version 3.0\ndecimo\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS "
          << pts.size() << " double\n";
        for (const auto& p : pts)
            num(o, p.x), o << ' ', num(o, p.y), o << ' ', num(o, p.z), o << '\n';
        // Tets first, then the other cells of a mixed mesh, unchanged.
        const size_t cells = tets.size() + m.other_cells.size();
        size_t ints = tets.size() * 5;
        for (const auto& c : m.other_cells)
            ints += c.v.size() + 1;
        o << "CELLS " << cells << ' ' << ints << '\n';
        for (const auto& q : tets)
            o << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
        for (const auto& c : m.other_cells) {
            o << c.v.size();
            for (int v : c.v)
                o << ' ' << remap[v];
            o << '\n';
        }
        o << "CELL_TYPES " << cells << '\n';
        for (size_t i = 0; i < tets.size(); ++i)
            o << "10\n";
        for (const auto& c : m.other_cells)
            o << c.vtk_type << '\n';
        if (!region.empty()) {
            o << "CELL_DATA " << cells << "\nSCALARS region int 1\nLOOKUP_TABLE default\n";
            for (int r : region)
                o << r << '\n';
            for (const auto& c : m.other_cells)
                o << c.region << '\n';
        }
        if (!m.point_fields.empty()) {
            o << "POINT_DATA " << pts.size() << '\n';
            write_vtk_arrays(o, m.point_fields, kept_ids);
        }
        write_atomically(path, o.str());
    } else if (e == "msh") {
        std::ostringstream o;
        o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << pts.size() << '\n';
        for (size_t i = 0; i < pts.size(); ++i) {
            o << i + 1 << ' ', num(o, pts[i].x), o << ' ', num(o, pts[i].y), o << ' ',
                num(o, pts[i].z), o << '\n';
        }
        o << "$EndNodes\n$Elements\n"
          << m.kept_elements.size() + m.other_cells.size() + tets.size() << '\n';
        size_t id = 0;
        // Lines and triangles with their physical groups, the other cells, then the tets.
        for (const auto& k : m.kept_elements) {
            o << ++id << (k.size == 3 ? " 2 2 " : " 1 2 ") << k.ref << ' ' << k.ref;
            for (int j = 0; j < k.size; ++j)
                o << ' ' << remap[k.v[j]] + 1;
            o << '\n';
        }
        for (const auto& c : m.other_cells) {
            o << ++id << ' '
              << (c.vtk_type == 12   ? 5
                  : c.vtk_type == 13 ? 6
                                     : 7)
              << " 2 " << c.region << ' ' << c.region;
            for (int v : c.v)
                o << ' ' << remap[v] + 1;
            o << '\n';
        }
        for (size_t i = 0; i < tets.size(); ++i)
            o << ++id << " 4 2 " << region_of(i) << ' ' << region_of(i) << ' ' << tets[i][0] + 1
              << ' ' << tets[i][1] + 1 << ' ' << tets[i][2] + 1 << ' ' << tets[i][3] + 1 << '\n';
        o << "$EndElements\n";
        for (const PointField& f : m.point_fields) {
            o << "$NodeData\n1\n\"" << f.name << "\"\n1\n0.0\n3\n0\n"
              << f.components << '\n'
              << kept_ids.size() << '\n';
            for (size_t i = 0; i < kept_ids.size(); ++i) {
                o << i + 1;
                for (int c = 0; c < f.components; ++c)
                    o << ' ', num(o, f.values[size_t(kept_ids[i]) * f.components + c]);
                o << '\n';
            }
            o << "$EndNodeData\n";
        }
        write_atomically(path, o.str());
    } else {
        throw InputError(path, "unknown volume output extension '." + e +
                                   "' (node, ele, mesh, vtk, msh)");
    }
    return dropped;
}

} // namespace decimo
