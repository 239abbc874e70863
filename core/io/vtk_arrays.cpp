#include "io/vtk_arrays.hpp"

#include "io/input_error.hpp"

#include <cctype>
#include <cstdio>

namespace decimo {

namespace {

void read_values(Tokens& tk, const std::string& path, PointField& f, long long tuples) {
    if (f.components < 1 || f.components > 64)
        throw InputError(path, "VTK array " + f.name + " has " + std::to_string(f.components) +
                                   " components");
    f.values.resize(static_cast<size_t>(tuples) * f.components);
    for (double& v : f.values)
        v = parse_double(path, next_token(tk, path, f.name.c_str()), f.name.c_str());
}

int parse_count(const std::string& path, const std::string& t, const char* what) {
    return static_cast<int>(parse_int(path, t, what));
}

// VTK's legacy files write a name's spaces and other special characters as %XX
// (vtkDataWriter::EncodeString); a name read back is decoded the same way.
std::string decode_name(std::string_view encoded) {
    std::string out;
    for (size_t i = 0; i < encoded.size(); ++i) {
        if (encoded[i] == '%' && i + 2 < encoded.size() && std::isxdigit(encoded[i + 1]) &&
            std::isxdigit(encoded[i + 2])) {
            out += static_cast<char>(std::stoi(std::string(encoded.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += encoded[i];
        }
    }
    return out;
}

std::string encode_name(const std::string& name) {
    std::string out;
    char buf[4];
    for (unsigned char c : name)
        if (c <= ' ' || c == '%' || c == '"' || c >= 127) {
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    return out;
}

} // namespace

std::vector<PointField> read_vtk_arrays(Tokens& tk, const std::string& path, long long tuples,
                                        std::string& next) {
    std::vector<PointField> out;
    next.clear();
    std::string_view t;
    while (tk.next(t)) {
        const std::string w(t);
        PointField f;
        f.kind = w;
        if (w == "SCALARS") {
            f.name = decode_name(next_token(tk, path, "SCALARS"));
            f.type = next_token(tk, path, "SCALARS");
            std::string look = next_token(tk, path, "SCALARS");
            if (look != "LOOKUP_TABLE") {
                f.components = parse_count(path, look, "SCALARS components");
                look = next_token(tk, path, "SCALARS");
            }
            if (look != "LOOKUP_TABLE")
                throw InputError(path, "SCALARS " + f.name + " without LOOKUP_TABLE");
            next_token(tk, path, "LOOKUP_TABLE");
            read_values(tk, path, f, tuples);
        } else if (w == "VECTORS" || w == "NORMALS" || w == "TENSORS") {
            f.name = decode_name(next_token(tk, path, w.c_str()));
            f.type = next_token(tk, path, w.c_str());
            f.components = w == "TENSORS" ? 9 : 3;
            read_values(tk, path, f, tuples);
        } else if (w == "TEXTURE_COORDINATES") {
            f.name = decode_name(next_token(tk, path, w.c_str()));
            f.components = parse_count(path, next_token(tk, path, w.c_str()), "dimension");
            f.type = next_token(tk, path, w.c_str());
            read_values(tk, path, f, tuples);
        } else if (w == "COLOR_SCALARS") {
            f.name = decode_name(next_token(tk, path, w.c_str()));
            f.type = "float";
            f.components = parse_count(path, next_token(tk, path, w.c_str()), "COLOR_SCALARS");
            read_values(tk, path, f, tuples);
        } else if (w == "LOOKUP_TABLE") {
            // A colour table of its own (size rows of RGBA): not per tuple, skip it.
            next_token(tk, path, w.c_str());
            const long long size = parse_int(path, next_token(tk, path, w.c_str()), "LOOKUP_TABLE");
            if (size < 0 || size > (1 << 24)) throw InputError(path, "bad LOOKUP_TABLE size");
            for (long long i = 0; i < 4 * size; ++i)
                next_token(tk, path, w.c_str());
            continue;
        } else if (w == "FIELD") {
            next_token(tk, path, "FIELD");
            const long long arrays = parse_int(path, next_token(tk, path, "FIELD"), "FIELD");
            if (arrays < 0 || arrays > 4096) throw InputError(path, "bad FIELD array count");
            for (long long a = 0; a < arrays; ++a) {
                PointField g;
                g.kind = "FIELD";
                g.name = decode_name(next_token(tk, path, "FIELD"));
                g.components = parse_count(path, next_token(tk, path, "FIELD"), "FIELD components");
                const long long n = parse_int(path, next_token(tk, path, "FIELD"), "FIELD tuples");
                g.type = next_token(tk, path, "FIELD");
                if (n != tuples)
                    throw InputError(path, "FIELD array " + g.name + " has " + std::to_string(n) +
                                               " tuples, expected " + std::to_string(tuples));
                read_values(tk, path, g, tuples);
                out.push_back(std::move(g));
            }
            continue;
        } else {
            next = w;
            return out;
        }
        out.push_back(std::move(f));
    }
    return out;
}

void write_vtk_arrays(std::ostringstream& o, const std::vector<PointField>& fields,
                      const std::vector<int>& keep) {
    auto values = [&](const PointField& f) {
        char b[32];
        for (int v : keep) {
            for (int c = 0; c < f.components; ++c) {
                std::snprintf(b, sizeof b, "%.17g",
                              f.values[static_cast<size_t>(v) * f.components + c]);
                o << (c ? " " : "") << b;
            }
            o << '\n';
        }
    };
    std::vector<const PointField*> plain;
    for (const PointField& f : fields) {
        if (f.kind == "SCALARS") {
            o << "SCALARS " << encode_name(f.name) << ' ' << f.type << ' ' << f.components
              << "\nLOOKUP_TABLE default\n";
            values(f);
        } else if ((f.kind == "VECTORS" || f.kind == "NORMALS") && f.components == 3) {
            o << f.kind << ' ' << encode_name(f.name) << ' ' << f.type << '\n';
            values(f);
        } else if (f.kind == "TENSORS" && f.components == 9) {
            o << "TENSORS " << encode_name(f.name) << ' ' << f.type << '\n';
            values(f);
        } else {
            plain.push_back(&f);
        }
    }
    if (plain.empty()) return;
    o << "FIELD FieldData " << plain.size() << '\n';
    for (const PointField* f : plain) {
        o << encode_name(f->name) << ' ' << f->components << ' ' << keep.size() << ' '
          << (f->type.empty() ? "double" : f->type) << '\n';
        values(*f);
    }
}

} // namespace decimo
