// Shared pieces of the text-format readers: whole-file reads, a tokenizer that skips
// '#' comments, and number parsing that names the file on failure.
#include "io/text_reader.hpp"

#include "io/input_error.hpp"
#include "io/load_progress.hpp"
#include "io/path_checks.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace decimo {

std::string slurp(const std::string& path) {
    require_input_file(path);
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw InputError(path, "cannot open file");
    const long long size = static_cast<long long>(in.tellg());
    in.seekg(0);
    note_bytes(0, size);
    // In chunks, so a viewer loading on a worker can show the bytes read and cancel.
    std::string data(static_cast<size_t>(std::max(size, 0LL)), '\0');
    constexpr long long kChunk = 8 << 20;
    long long done = 0;
    while (done < size && in) {
        in.read(data.data() + done, std::min(kChunk, size - done));
        done += in.gcount();
        note_bytes(done, size);
    }
    data.resize(static_cast<size_t>(done));
    if (data.empty()) throw InputError(path, "file is empty");
    note_stage(LoadProgress::Parsing);
    return data;
}

std::string next_token(Tokens& tk, const std::string& path, const char* what) {
    std::string_view t;
    if (!tk.next(t)) throw InputError(path, std::string("truncated in ") + what);
    return std::string(t);
}

// A tokenizer over text that skips whitespace and '#' comments. A comment may follow a
// number with no space between (CGAL's mesh_with_colors.off has "0#red").
bool Tokens::next(std::string_view& tok) {
    for (;;) {
        while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos])))
            ++pos;
        if (pos < s.size() && s[pos] == '#') {
            while (pos < s.size() && s[pos] != '\n')
                ++pos;
            continue;
        }
        break;
    }
    if (pos >= s.size()) return false;
    size_t b = pos;
    while (pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos])) && s[pos] != '#')
        ++pos;
    tok = std::string_view(s).substr(b, pos - b);
    return true;
}

double parse_double(const std::string& path, std::string_view tok, const char* what) {
    std::string t(tok);
    char* end = nullptr;
    double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0')
        throw InputError(path, std::string("bad number '") + t + "' in " + what);
    if (!std::isfinite(v)) throw InputError(path, std::string("non-finite coordinate in ") + what);
    return v;
}

long long parse_int(const std::string& path, std::string_view tok, const char* what) {
    std::string t(tok);
    char* end = nullptr;
    errno = 0;
    long long v = std::strtoll(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE)
        throw InputError(path, std::string("bad integer '") + t.substr(0, 40) + "' in " + what);
    return v;
}

} // namespace decimo
