// Strict readers for OFF, OBJ, PLY (ascii, binary little/big endian) and STL (ascii and
// binary). They accept what the formats allow and reject everything else with a message;
// counts are checked against the file size before anything is allocated, so a corrupt
// header cannot ask for terabytes.
#include "io/input_error.hpp"
#include "io/text_reader.hpp"
#include "mesh/raw_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace decimo {

namespace {

void check_indices(const std::string& path, const RawMesh& m) {
    for (int i : m.indices)
        if (i < 0 || static_cast<size_t>(i) >= m.points.size())
            throw InputError(path, "vertex index " + std::to_string(i) + " out of range (" +
                                       std::to_string(m.points.size()) + " vertices)");
}

} // namespace

std::string lower_extension(const std::string& path) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& c : e)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

RawMesh read_off(const std::string& path) {
    std::string data = slurp(path);
    Tokens tk{data};
    std::string_view tok;
    if (!tk.next(tok) || (tok != "OFF" && tok != "COFF" && tok != "NOFF"))
        throw InputError(path, "not an OFF file (missing OFF header)");
    bool colours = tok == "COFF", normals = tok == "NOFF";
    long long nv, nf;
    if (!tk.next(tok)) throw InputError(path, "truncated header");
    nv = parse_int(path, tok, "header");
    if (!tk.next(tok)) throw InputError(path, "truncated header");
    nf = parse_int(path, tok, "header");
    if (!tk.next(tok)) throw InputError(path, "truncated header");
    parse_int(path, tok, "header");
    if (nv < 0 || nf < 0) throw InputError(path, "negative element count in header");
    // Each vertex takes at least 6 bytes of text, each face at least 8.
    if (static_cast<unsigned long long>(nv) * 6 + static_cast<unsigned long long>(nf) * 8 >
        data.size() + 16)
        throw InputError(path, "header counts (" + std::to_string(nv) + " vertices, " +
                                   std::to_string(nf) + " faces) exceed the file size; truncated?");
    RawMesh m;
    m.points.reserve(nv);
    std::vector<double> rgb;
    for (long long i = 0; i < nv; ++i) {
        double c[3];
        for (double& x : c) {
            if (!tk.next(tok)) throw InputError(path, "truncated at vertex " + std::to_string(i));
            x = parse_double(path, tok, "vertex");
        }
        m.points.push_back({c[0], c[1], c[2]});
        if (colours) { // r g b [a], integers 0-255 or floats 0-1
            for (int k = 0; k < 3; ++k) {
                if (!tk.next(tok))
                    throw InputError(path, "truncated at vertex " + std::to_string(i));
                rgb.push_back(parse_double(path, tok, "vertex colour"));
            }
        }
        // COFF/NOFF lines may carry more values (alpha, normals); skip to the end of the line.
        if (colours || normals) {
            while (tk.pos < data.size() && data[tk.pos] != '\n')
                ++tk.pos;
        }
    }
    for (long long f = 0; f < nf; ++f) {
        if (!tk.next(tok)) throw InputError(path, "truncated at face " + std::to_string(f));
        long long k = parse_int(path, tok, "face");
        if (k < 1 || k > 1000000)
            throw InputError(path, "face " + std::to_string(f) + " has bad vertex count " +
                                       std::to_string(k));
        for (long long j = 0; j < k; ++j) {
            if (!tk.next(tok)) throw InputError(path, "truncated at face " + std::to_string(f));
            long long idx = parse_int(path, tok, "face");
            if (idx < 0 || idx >= nv)
                throw InputError(path, "face " + std::to_string(f) + " has vertex index " +
                                           std::to_string(idx) + " out of range (" +
                                           std::to_string(nv) + " vertices)");
            m.indices.push_back(static_cast<int>(idx));
        }
        m.face_offsets.push_back(static_cast<int>(m.indices.size()));
        // Face colours may follow on the same line.
        while (tk.pos < data.size() && data[tk.pos] != '\n')
            ++tk.pos;
    }
    if (colours) {
        bool bytes = std::all_of(rgb.begin(), rgb.end(),
                                 [](double c) { return c == std::floor(c) && c >= 0 && c <= 255; });
        const char* names[3] = {"red", "green", "blue"};
        for (int k = 0; k < 3; ++k) {
            VertexAttribute a{names[k], bytes ? "uchar" : "float", std::vector<double>(nv)};
            for (long long v = 0; v < nv; ++v)
                a.values[v] = rgb[3 * v + k];
            m.attributes.push_back(std::move(a));
        }
    }
    return m;
}

RawMesh read_obj(const std::string& path) {
    std::string data = slurp(path);
    RawMesh m;
    std::vector<double> colours; // r, g, b per vertex; NaN where a vertex had none
    std::map<std::string, long long> ignored;
    FaceAttribute material{"material", "", {}, {}, {}}, group{"group", "", {}, {}, {}};
    CornerAttribute texcoord{"texcoord", {}, {}, {}, {}, {}}, normal{"normal", {}, {}, {}, {}, {}};
    double current_material = -1, current_group = -1;
    std::istringstream in(data);
    std::string line;
    size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        std::istringstream ls(line);
        std::string tag;
        if (!(ls >> tag) || tag[0] == '#') continue;
        if (tag == "v") {
            std::string a, b, c;
            if (!(ls >> a >> b >> c))
                throw InputError(path,
                                 "line " + std::to_string(lineno) + ": vertex needs 3 coordinates");
            m.points.push_back({parse_double(path, a, "vertex"), parse_double(path, b, "vertex"),
                                parse_double(path, c, "vertex")});
            // "v x y z r g b": a vertex colour (the common extension, channels in [0, 1]).
            std::string r, g, bl;
            if (ls >> r >> g >> bl) {
                colours.resize(3 * m.points.size(), NAN);
                colours[colours.size() - 3] = parse_double(path, r, "vertex colour");
                colours[colours.size() - 2] = parse_double(path, g, "vertex colour");
                colours[colours.size() - 1] = parse_double(path, bl, "vertex colour");
            }
        } else if (tag == "f") {
            std::string w;
            int k = 0;
            // "v", "v/vt", "v//vn" or "v/vt/vn"; OBJ is 1-based, negatives count back.
            auto index = [&](const std::string& text, size_t n, const char* what) {
                long long idx = parse_int(path, text, what);
                idx = idx < 0 ? static_cast<long long>(n) + idx : idx - 1;
                if (idx < 0 || idx >= static_cast<long long>(n))
                    throw InputError(path, "line " + std::to_string(lineno) + ": " + what +
                                               " index out of range");
                return static_cast<int>(idx);
            };
            while (ls >> w) {
                const size_t s1 = w.find('/');
                m.indices.push_back(index(w.substr(0, s1), m.points.size(), "vertex"));
                const size_t s2 = s1 == std::string::npos ? s1 : w.find('/', s1 + 1);
                const std::string vt = s1 == std::string::npos ? "" : w.substr(s1 + 1, s2 - s1 - 1);
                const std::string vn = s2 == std::string::npos ? "" : w.substr(s2 + 1);
                texcoord.corner_entry.push_back(
                    vt.empty() ? -1 : index(vt, texcoord.table.size(), "texture coordinate"));
                normal.corner_entry.push_back(
                    vn.empty() ? -1 : index(vn, normal.table.size(), "normal"));
                ++k;
            }
            if (k < 3)
                throw InputError(path, "line " + std::to_string(lineno) +
                                           ": face with fewer than 3 vertices");
            m.face_offsets.push_back(static_cast<int>(m.indices.size()));
            material.values.push_back(current_material);
            group.values.push_back(current_group);
        } else if (tag == "usemtl" || tag == "g") {
            // A label for the faces that follow: an index into the names seen so far.
            std::string name;
            std::getline(ls >> std::ws, name);
            FaceAttribute& a = tag == "usemtl" ? material : group;
            auto it = std::find(a.labels.begin(), a.labels.end(), name);
            if (it == a.labels.end()) it = a.labels.insert(a.labels.end(), name);
            (tag == "usemtl" ? current_material : current_group) = double(it - a.labels.begin());
        } else if (tag == "mtllib") {
            std::getline(ls >> std::ws, m.mtllib);
        } else if (tag == "vt" || tag == "vn") {
            std::string rest;
            std::getline(ls >> std::ws, rest);
            (tag == "vt" ? texcoord : normal).table.push_back(rest);
        } else if (tag == "vp" || tag == "o" || tag == "s" || tag == "l") {
            ++ignored[tag];
            continue;
        } else {
            bool printable = std::all_of(tag.begin(), tag.end(),
                                         [](unsigned char c) { return std::isprint(c); });
            if (!printable)
                throw InputError(path, "line " + std::to_string(lineno) +
                                           ": not an OBJ file (binary data)");
            throw InputError(path, "line " + std::to_string(lineno) + ": unknown OBJ statement '" +
                                       tag.substr(0, 20) + "'");
        }
    }
    for (FaceAttribute* a : {&material, &group})
        if (!a->labels.empty()) m.face_attributes.push_back(std::move(*a));
    for (CornerAttribute* a : {&texcoord, &normal})
        if (std::any_of(a->corner_entry.begin(), a->corner_entry.end(),
                        [](int e) { return e >= 0; }))
            m.corner_attributes.push_back(std::move(*a));
    // Said, not silently lost: what OBJ statements this reader does not carry.
    std::string skipped;
    for (const auto& [tag, n] : ignored)
        if (tag != "s" && tag != "o")
            skipped += (skipped.empty() ? "" : ", ") + std::to_string(n) + " '" + tag + "'";
    if (!skipped.empty())
        m.notes.push_back("not carried to the output: " + skipped + " statements");
    colours.resize(3 * m.points.size(), NAN);
    if (!colours.empty() &&
        std::none_of(colours.begin(), colours.end(), [](double c) { return std::isnan(c); })) {
        const char* names[3] = {"red", "green", "blue"};
        for (int k = 0; k < 3; ++k) {
            VertexAttribute a{names[k], "float", std::vector<double>(m.points.size())};
            for (size_t i = 0; i < m.points.size(); ++i)
                a.values[i] = colours[3 * i + k];
            m.attributes.push_back(std::move(a));
        }
    }
    if (m.points.empty()) throw InputError(path, "no vertices");
    return m;
}

namespace {

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

// Each type's name as written, and the sized alias some writers use.
struct PlyTypeName {
    PlyType type;
    const char *name, *alias;
};
constexpr PlyTypeName kPlyTypes[] = {
    {PlyType::I8, "char", "int8"},      {PlyType::U8, "uchar", "uint8"},
    {PlyType::I16, "short", "int16"},   {PlyType::U16, "ushort", "uint16"},
    {PlyType::I32, "int", "int32"},     {PlyType::U32, "uint", "uint32"},
    {PlyType::F32, "float", "float32"}, {PlyType::F64, "double", "float64"}};

bool ply_type(const std::string& s, PlyType& t) {
    for (const auto& e : kPlyTypes)
        if (s == e.name || s == e.alias) {
            t = e.type;
            return true;
        }
    return false;
}

int ply_size(PlyType t) {
    switch (t) {
    case PlyType::I8:
    case PlyType::U8:
        return 1;
    case PlyType::I16:
    case PlyType::U16:
        return 2;
    case PlyType::I32:
    case PlyType::U32:
    case PlyType::F32:
        return 4;
    case PlyType::F64:
        return 8;
    }
    return 1;
}

const char* ply_type_name(PlyType t) {
    for (const auto& e : kPlyTypes)
        if (e.type == t) return e.name;
    return "double";
}

struct PlyProperty {
    std::string name;
    PlyType type;
    bool list = false;
    PlyType count_type = PlyType::U8;
};

struct PlyElement {
    std::string name;
    long long count = 0;
    std::vector<PlyProperty> props;
};

// Reads PLY values from either text tokens or binary bytes.
struct PlyReader {
    const std::string& path;
    const std::string& data;
    size_t pos;
    int format; // 0 ascii, 1 little endian, 2 big endian
    Tokens tokens;

    double read(PlyType t) {
        if (format == 0) {
            std::string_view tok;
            if (!tokens.next(tok)) throw InputError(path, "truncated data");
            return parse_double(path, tok, "data");
        }
        int n = ply_size(t);
        if (pos + n > data.size()) throw InputError(path, "truncated binary data");
        unsigned char b[8];
        std::memcpy(b, data.data() + pos, n);
        pos += n;
        bool swap = (format == 2) == (std::endian::native == std::endian::little);
        if (swap) std::reverse(b, b + n);
        switch (t) {
        case PlyType::I8: {
            int8_t v;
            std::memcpy(&v, b, 1);
            return v;
        }
        case PlyType::U8:
            return b[0];
        case PlyType::I16: {
            int16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case PlyType::U16: {
            uint16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case PlyType::I32: {
            int32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case PlyType::U32: {
            uint32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case PlyType::F32: {
            float v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case PlyType::F64: {
            double v;
            std::memcpy(&v, b, 8);
            return v;
        }
        }
        return 0;
    }
};

} // namespace

RawMesh read_ply(const std::string& path, const std::string& scalar_property) {
    std::string data = slurp(path);
    if (data.compare(0, 3, "ply") != 0)
        throw InputError(path, "not a PLY file (missing 'ply' magic)");
    size_t end = data.find("end_header");
    if (end == std::string::npos) throw InputError(path, "PLY header has no end_header");
    size_t body = data.find('\n', end);
    if (body == std::string::npos) throw InputError(path, "truncated after end_header");
    ++body;
    std::istringstream hs(data.substr(0, end));
    std::string line;
    int format = -1;
    std::vector<PlyElement> elements;
    while (std::getline(hs, line)) {
        std::istringstream ls(line);
        std::string w;
        ls >> w;
        if (w == "format") {
            std::string f;
            ls >> f;
            format = f == "ascii"                  ? 0
                     : f == "binary_little_endian" ? 1
                     : f == "binary_big_endian"    ? 2
                                                   : -1;
            if (format < 0) throw InputError(path, "unknown PLY format '" + f + "'");
        } else if (w == "element") {
            PlyElement e;
            std::string cnt;
            ls >> e.name >> cnt;
            e.count = parse_int(path, cnt, "header");
            if (e.count < 0) throw InputError(path, "negative element count");
            elements.push_back(e);
        } else if (w == "property") {
            if (elements.empty()) throw InputError(path, "property before any element");
            PlyProperty p;
            std::string t;
            ls >> t;
            if (t == "list") {
                std::string ct, it;
                ls >> ct >> it >> p.name;
                p.list = true;
                if (!ply_type(ct, p.count_type) || !ply_type(it, p.type))
                    throw InputError(path, "bad PLY list type");
            } else {
                ls >> p.name;
                if (!ply_type(t, p.type))
                    throw InputError(path, "bad PLY property type '" + t + "'");
            }
            elements.back().props.push_back(p);
        }
    }
    if (format < 0) throw InputError(path, "PLY header has no format line");
    for (const auto& e : elements)
        if (static_cast<unsigned long long>(e.count) > data.size())
            throw InputError(path,
                             "element '" + e.name + "' count exceeds the file size; truncated?");

    RawMesh m;
    PlyReader r{path, data, body, format, Tokens{data, body}};
    for (const auto& e : elements) {
        if (e.name == "vertex") {
            if (!m.points.empty()) throw InputError(path, "more than one 'vertex' element");
            int ix = -1, iy = -1, iz = -1, is = -1;
            for (size_t i = 0; i < e.props.size(); ++i) {
                const auto& n = e.props[i].name;
                if (n == "x")
                    ix = static_cast<int>(i);
                else if (n == "y")
                    iy = static_cast<int>(i);
                else if (n == "z")
                    iz = static_cast<int>(i);
                else if (!e.props[i].list && !scalar_property.empty() && n == scalar_property)
                    is = static_cast<int>(i);
            }
            if (ix < 0 || iy < 0) throw InputError(path, "vertex element lacks x/y properties");
            if (is >= 0)
                m.scalar_name = e.props[is].name;
            else if (!scalar_property.empty())
                throw InputError(path, "no vertex property '" + scalar_property + "'");
            m.points.reserve(e.count);
            std::vector<int> attribute_of(e.props.size(), -1); // property -> attribute
            for (size_t i = 0; i < e.props.size(); ++i) {
                const auto& pr = e.props[i];
                if (pr.list || int(i) == ix || int(i) == iy || int(i) == iz) continue;
                attribute_of[i] = static_cast<int>(m.attributes.size());
                m.attributes.push_back({pr.name, ply_type_name(pr.type), {}});
                m.attributes.back().values.reserve(e.count);
            }
            std::vector<double> vals(e.props.size());
            for (long long k = 0; k < e.count; ++k) {
                for (size_t i = 0; i < e.props.size(); ++i) {
                    if (e.props[i].list) {
                        long long c = static_cast<long long>(r.read(e.props[i].count_type));
                        for (long long j = 0; j < c; ++j)
                            r.read(e.props[i].type);
                        vals[i] = 0;
                    } else {
                        vals[i] = r.read(e.props[i].type);
                    }
                }
                Vec3d p{vals[ix], vals[iy], iz >= 0 ? vals[iz] : 0.0};
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                    throw InputError(path, "non-finite coordinate at vertex " + std::to_string(k));
                m.points.push_back(p);
                if (is >= 0) m.scalar.push_back(vals[is]);
                for (size_t i = 0; i < e.props.size(); ++i)
                    if (attribute_of[i] >= 0)
                        m.attributes[attribute_of[i]].values.push_back(vals[i]);
            }
        } else if (e.name == "face") {
            if (m.face_count() > 0) throw InputError(path, "more than one 'face' element");
            int il = -1;
            for (size_t i = 0; i < e.props.size(); ++i)
                if (e.props[i].list &&
                    (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
                    il = static_cast<int>(i);
            if (il < 0) throw InputError(path, "face element lacks a vertex_indices list");
            std::vector<int> attribute_of(e.props.size(), -1);
            for (size_t i = 0; i < e.props.size(); ++i)
                if (!e.props[i].list) {
                    attribute_of[i] = static_cast<int>(m.face_attributes.size());
                    m.face_attributes.push_back(
                        {e.props[i].name, ply_type_name(e.props[i].type), {}, {}, {}});
                }
            for (long long k = 0; k < e.count; ++k) {
                for (size_t i = 0; i < e.props.size(); ++i) {
                    if (e.props[i].list) {
                        double cd = r.read(e.props[i].count_type);
                        if (cd < 0 || cd > 1000000)
                            throw InputError(path, "bad list length in face " + std::to_string(k));
                        long long c = static_cast<long long>(cd);
                        for (long long j = 0; j < c; ++j) {
                            double v = r.read(e.props[i].type);
                            if (static_cast<int>(i) == il) {
                                if (v < 0 || v >= static_cast<double>(m.points.size()) ||
                                    v != std::floor(v))
                                    throw InputError(path, "face " + std::to_string(k) +
                                                               " has vertex index out of range");
                                m.indices.push_back(static_cast<int>(v));
                            }
                        }
                        if (static_cast<int>(i) == il) {
                            if (c < 3)
                                throw InputError(path, "face " + std::to_string(k) +
                                                           " has fewer than 3 vertices");
                            m.face_offsets.push_back(static_cast<int>(m.indices.size()));
                        }
                    } else {
                        const double v = r.read(e.props[i].type);
                        m.face_attributes[attribute_of[i]].values.push_back(v);
                    }
                }
            }
        } else {
            for (long long k = 0; k < e.count; ++k)
                for (const auto& p : e.props) {
                    if (p.list) {
                        long long c = static_cast<long long>(r.read(p.count_type));
                        if (c < 0 || c > 1000000) throw InputError(path, "bad list length");
                        for (long long j = 0; j < c; ++j)
                            r.read(p.type);
                    } else {
                        r.read(p.type);
                    }
                }
        }
    }
    if (m.points.empty()) throw InputError(path, "no vertices");
    return m;
}

RawMesh read_stl(const std::string& path) {
    std::string data = slurp(path);
    RawMesh m;
    bool binary = false;
    if (data.size() >= 84) {
        uint32_t n;
        std::memcpy(&n, data.data() + 80, 4);
        binary = 84 + 50ull * n == data.size();
    }
    if (binary) {
        uint32_t n;
        std::memcpy(&n, data.data() + 80, 4);
        for (uint32_t t = 0; t < n; ++t) {
            const char* rec = data.data() + 84 + 50ull * t;
            for (int k = 0; k < 3; ++k) {
                float c[3];
                std::memcpy(c, rec + 12 + 12 * k, 12);
                if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
                    throw InputError(path, "non-finite coordinate in facet " + std::to_string(t));
                m.indices.push_back(static_cast<int>(m.points.size()));
                m.points.push_back({c[0], c[1], c[2]});
            }
            m.face_offsets.push_back(static_cast<int>(m.indices.size()));
        }
        return m;
    }
    if (data.compare(0, 5, "solid") != 0)
        throw InputError(path, "not an STL file (neither binary nor 'solid')");
    Tokens tk{data};
    std::string_view tok;
    int in_facet = 0;
    while (tk.next(tok)) {
        if (tok == "vertex") {
            double c[3];
            for (double& x : c) {
                if (!tk.next(tok)) throw InputError(path, "truncated vertex");
                x = parse_double(path, tok, "vertex");
            }
            m.indices.push_back(static_cast<int>(m.points.size()));
            m.points.push_back({c[0], c[1], c[2]});
            ++in_facet;
        } else if (tok == "endfacet") {
            if (in_facet != 3) throw InputError(path, "facet without exactly 3 vertices");
            m.face_offsets.push_back(static_cast<int>(m.indices.size()));
            in_facet = 0;
        }
    }
    if (in_facet != 0) throw InputError(path, "truncated facet");
    if (m.points.empty()) throw InputError(path, "no facets");
    return m;
}

RawMesh read_raw_surface(const std::string& path, const std::string& scalar_property) {
    std::string ext = lower_extension(path);
    RawMesh m;
    if (ext == "off")
        m = read_off(path);
    else if (ext == "obj")
        m = read_obj(path);
    else if (ext == "ply")
        m = read_ply(path, scalar_property);
    else if (ext == "stl")
        m = read_stl(path);
    else
        throw InputError(path, "unknown extension '." + ext + "' (expected off, obj, ply, stl)");
    check_indices(path, m);
    return m;
}

} // namespace decimo
