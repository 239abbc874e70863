// Checks on a command's paths, made before any reading or work, so that a bad path costs
// nothing and its message names the path (not whatever the C++ library says about it).
#pragma once

#include <string>

namespace decimo {

// The input exists, is a regular file (not a directory, FIFO or device) and is readable.
// Throws InputError naming the path.
void require_input_file(const std::string& path);

// The output can be written: not a directory, and its directory exists and is writable
// (outputs are written to a temporary file there and renamed). Throws InputError.
void require_output_path(const std::string& path);

} // namespace decimo
