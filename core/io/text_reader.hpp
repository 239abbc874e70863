// Shared pieces of the text-format readers (surfaces and volumes).
#pragma once

#include <string>
#include <string_view>

namespace decimo {

// The whole file; throws InputError if it cannot be read or is empty.
std::string slurp(const std::string& path);

// Whitespace-separated tokens, skipping '#' comments to the end of the line.
struct Tokens {
    const std::string& s;
    size_t pos = 0;
    bool next(std::string_view& tok);
};

// The next token, or InputError "truncated in <what>" naming the file.
std::string next_token(Tokens& tk, const std::string& path, const char* what);

// Throw InputError naming the file and `what` on malformed or non-finite numbers.
double parse_double(const std::string& path, std::string_view tok, const char* what);
long long parse_int(const std::string& path, std::string_view tok, const char* what);

} // namespace decimo
