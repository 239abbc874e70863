// The data sections of a VTK legacy file (POINT_DATA, CELL_DATA): every array form the
// format has, read into PointField records so a reader can keep what can follow the
// decimation and name what cannot.
#pragma once

#include "io/text_reader.hpp"
#include "mesh/point_field.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace decimo {

// Reads the arrays of one data section of `tuples` tuples after its "POINT_DATA n" or
// "CELL_DATA n" line. Stops at the next section keyword, which is returned in `next`
// (empty at the end of the file).
std::vector<PointField> read_vtk_arrays(Tokens& tk, const std::string& path, long long tuples,
                                        std::string& next);

// Writes arrays as a data section body (the caller writes "POINT_DATA n"); `keep[i]` says
// which tuples go out (the surviving vertices, in order).
void write_vtk_arrays(std::ostringstream& o, const std::vector<PointField>& fields,
                      const std::vector<int>& keep);

} // namespace decimo
