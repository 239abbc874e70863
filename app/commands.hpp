// The decimo subcommands: each registers its options on the CLI11 app and runs.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace decimo::cli {

// Each returns the function to call if its subcommand was chosen; it returns the exit code.
std::function<int()> add_decimate(CLI::App& app);
std::function<int()> add_check(CLI::App& app);
std::function<int()> add_generate(CLI::App& app);
std::function<int()> add_info(CLI::App& app);
std::function<int()> add_snapshot(CLI::App& app);
std::function<int()> add_distance(CLI::App& app);
std::function<int()> add_figures(CLI::App& app);

} // namespace decimo::cli
