// What decimo-view remembers between sessions, in an ini file beside ImGui's own
// ($XDG_CONFIG_HOME/decimo or ~/.config/decimo): window size, view, last directory and
// recent files.
#pragma once

#include <string>
#include <vector>

namespace decimo::view {

struct Settings {
    int width = 1280, height = 800;
    int view = 2;           // render::View
    bool dark = false;      // the dark theme
    bool show_help = false; // the keys overlay (F1), not saved
    std::string last_dir;
    std::vector<std::string> recent;

    void add_recent(const std::string& path);
};

std::string config_dir(); // created if missing
Settings load_settings();
void save_settings(const Settings& s);

} // namespace decimo::view
