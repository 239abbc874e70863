#include "settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace decimo::view {

std::string config_dir() {
    namespace fs = std::filesystem;
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    fs::path dir = xdg && *xdg ? fs::path(xdg) / "decimo"
                               : fs::path(home ? home : "/tmp") / ".config" / "decimo";
    std::error_code ec;
    fs::create_directories(dir, ec);
    return dir.string();
}

void Settings::add_recent(const std::string& path) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > 10) recent.resize(10);
    last_dir = std::filesystem::path(path).parent_path().string();
}

Settings load_settings() {
    Settings s;
    std::ifstream in(config_dir() + "/decimo-view.ini");
    std::string line;
    while (std::getline(in, line)) {
        auto eq = line.find('=');
        if (eq == std::string::npos) continue;
        std::string k = line.substr(0, eq), v = line.substr(eq + 1);
        try {
            if (k == "width")
                s.width = std::clamp(std::stoi(v), 320, 8192);
            else if (k == "height")
                s.height = std::clamp(std::stoi(v), 240, 8192);
            else if (k == "view")
                s.view = std::clamp(std::stoi(v), 0, 2);
            else if (k == "dark")
                s.dark = v == "1";
            else if (k == "last_dir")
                s.last_dir = v;
            else if (k == "recent")
                s.recent.push_back(v);
        } catch (const std::exception&) {
            // A damaged ini line is ignored; the defaults stand.
        }
    }
    return s;
}

void save_settings(const Settings& s) {
    std::string path = config_dir() + "/decimo-view.ini", tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << "width=" << s.width << "\nheight=" << s.height << "\nview=" << s.view
            << "\ndark=" << (s.dark ? 1 : 0) << "\nlast_dir=" << s.last_dir << "\n";
        for (const auto& r : s.recent)
            out << "recent=" << r << "\n";
    }
    std::rename(tmp.c_str(), path.c_str());
}

} // namespace decimo::view
