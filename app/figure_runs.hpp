// The runs behind `decimo figures`: each of the thesis's chapter 7 figures measured afresh
// on this machine and returned as a plot with a caption saying what was run.
#pragma once

#include "plot.hpp"

#include <string>
#include <vector>

namespace decimo::cli {

struct Figure {
    std::string name; // figure-7-1 ...
    render::Plot plot;
};

// quick: small meshes, for the test suite (seconds); otherwise the thesis's sizes.
// progress(line) is called as each run starts.
std::vector<Figure> chapter7_figures(bool quick, void (*progress)(const std::string&));

} // namespace decimo::cli
