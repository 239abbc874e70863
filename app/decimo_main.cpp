// decimo: batch vertex-removal decimation from the command line (DESIGN.md section 4).
#include "cli_common.hpp"
#include "commands.hpp"
#include "io/input_error.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <vector>

int main(int argc, char** argv) {
    using namespace decimo::cli;
    CLI::App app{"decimo: vertex-removal decimation of planar, surface and volume meshes"};
    app.require_subcommand(1);
    std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
    auto add = [&](std::function<int()> (*f)(CLI::App&)) {
        size_t before = app.get_subcommands({}).size();
        auto run = f(app);
        commands.emplace_back(app.get_subcommands({})[before], run);
    };
    add(add_decimate);
    add(add_check);
    add(add_generate);
    add(add_info);
    add(add_snapshot);
    add(add_distance);
    add(add_figures);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        error_line(e.what());
        return kBadInput;
    }
    try {
        for (auto& [sub, run] : commands)
            if (sub->parsed()) return run();
    } catch (const decimo::InputError& e) {
        error_line(e.what());
        return kBadInput;
    } catch (const std::bad_alloc&) {
        error_line("out of memory");
        return kBadInput;
    } catch (const std::exception& e) {
        error_line(e.what());
        return kBadInput;
    }
    return kBadInput;
}
