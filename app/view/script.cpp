#include "script.hpp"
#include "settings.hpp"

#include "viewer.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace decimo::view {

std::vector<ScriptLine> load_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open script");
    std::vector<ScriptLine> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        std::istringstream ls(line);
        ScriptLine sl{n, {}};
        std::string w;
        while (ls >> w) {
            if (w[0] == '#') break;
            sl.words.push_back(w);
        }
        if (!sl.words.empty()) out.push_back(sl);
    }
    return out;
}

namespace {

double number(const std::vector<std::string>& w, size_t i) {
    if (i >= w.size()) throw std::runtime_error("'" + w[0] + "' needs more arguments");
    size_t used = 0;
    double v = std::stod(w[i], &used);
    if (used != w[i].size()) throw std::runtime_error("bad number '" + w[i] + "'");
    return v;
}

int count_or_one(const std::vector<std::string>& w) {
    return w.size() > 1 ? static_cast<int>(number(w, 1)) : 1;
}

} // namespace

std::string run_script_line(const ScriptLine& line, ScriptContext& c) {
    const auto& w = line.words;
    const std::string& cmd = w[0];
    Viewer& v = c.viewer;
    std::string err;
    try {
        if (cmd == "open") {
            if (w.size() < 2 || !v.open(w[1], err)) return err.empty() ? "open needs a path" : err;
        } else if (cmd == "open-async") {
            // The next lines run while it loads (to look at the progress, or cancel it);
            // wait-load waits for the end.
            if (w.size() < 2) return "open-async needs a path";
            v.open_async(w[1]);
            c.run_while_loading = true;
        } else if (cmd == "cancel-load") {
            v.cancel_load();
        } else if (cmd == "wait-load") {
            c.run_while_loading = false;
        } else if (cmd == "step") {
            for (int k = count_or_one(w); k > 0 && v.step(); --k) {
            }
        } else if (cmd == "phase-step") {
            v.phase_step();
        } else if (cmd == "criterion") {
            // The Decimation panel's criterion and tolerance (of the diagonal), applied.
            if (w.size() < 2) return "criterion NAME [TOLERANCE]";
            v.options.criterion = w[1];
            v.options.tolerance = w.size() > 2 ? number(w, 2) : NAN;
            v.apply_options();
            if (v.options.criterion != w[1]) return "criterion " + w[1] + ": " + v.status;
        } else if (cmd == "order") {
            // The panel's order, applied: THREADS makes rounds and priority parallel.
            const std::string usage = "order queue|shuffle|priority|rounds [THREADS]";
            if (w.size() < 2) return usage;
            const int threads = w.size() > 2 ? static_cast<int>(number(w, 2)) : 0;
            if (threads < 0 || (w[1] != "rounds" && w[1] != "priority" && threads > 0))
                return usage;
            v.options.order = w[1] == "queue"      ? Order::Queue
                              : w[1] == "shuffle"  ? Order::Shuffle
                              : w[1] == "priority" ? Order::Priority
                              : w[1] == "rounds"   ? Order::Rounds
                                                   : throw std::runtime_error(usage);
            v.options.threads = threads;
            v.apply_options();
        } else if (cmd == "run") {
            long long target = 0;
            if (w.size() >= 3 && w[1] == "--target-ratio")
                target = std::llround(number(w, 2) * v.initial_vertices());
            else if (w.size() >= 3 && w[1] == "--target-vertices")
                target = static_cast<long long>(number(w, 2));
            else if (w.size() > 1)
                return "run takes --target-ratio R or --target-vertices N";
            v.start_run(target);
        } else if (cmd == "undo") {
            for (int k = count_or_one(w); k > 0 && v.undo(); --k) {
            }
        } else if (cmd == "redo") {
            for (int k = count_or_one(w); k > 0 && v.redo(); --k) {
            }
        } else if (cmd == "reset") {
            v.reset();
        } else if (cmd == "select-rect") {
            v.select_rect(number(w, 1), number(w, 2), number(w, 3), number(w, 4), true);
        } else if (cmd == "select-lasso") {
            std::vector<glm::dvec2> poly;
            for (size_t i = 1; i + 1 < w.size(); i += 2)
                poly.push_back({number(w, i), number(w, i + 1)});
            if (poly.size() < 3) return "select-lasso needs at least 3 points";
            v.select_polygon(poly, true);
        } else if (cmd == "select-brush") {
            v.select_brush(number(w, 1), number(w, 2), number(w, 3));
        } else if (cmd == "select-clear") {
            v.clear_selection();
        } else if (cmd == "region-shape") {
            if (w.size() < 2) return "region-shape vertices|box|sphere";
            v.region_shape = w[1] == "box"      ? Region::Shape::Box
                             : w[1] == "sphere" ? Region::Shape::Sphere
                                                : Region::Shape::Vertices;
        } else if (cmd == "region") {
            if (w.size() < 2) return "region freeze|plane TOL|original TOL|quadric TOL";
            bool ok = w[1] == "freeze" ? v.add_region("", 0, true)
                      : (w[1] == "plane" || w[1] == "original" || w[1] == "guided" ||
                         w[1] == "quadric" || w[1] == "pathological")
                          ? v.add_region(w[1], w[1] == "pathological" ? 0 : number(w, 2), false)
                          : false;
            if (!ok) return "region: " + v.status;
        } else if (cmd == "save-regions") {
            if (w.size() < 2 || !v.save_regions(w[1], err))
                return err.empty() ? "save-regions needs a path" : err;
        } else if (cmd == "load-regions") {
            if (w.size() < 2 || !v.load_regions(w[1], err))
                return err.empty() ? "load-regions needs a path" : err;
        } else if (cmd == "pick") {
            int id = v.pick(number(w, 1), number(w, 2), 12);
            if (id < 0) return "no vertex near " + w[1] + " " + w[2];
            v.preview(id);
        } else if (cmd == "commit") {
            v.commit_preview();
        } else if (cmd == "discard") {
            v.discard_preview();
        } else if (cmd == "color-by") {
            if (w.size() < 2) return "color-by none|quality|field";
            v.coloring.by = w[1] == "quality" ? render::TetColoring::By::Quality
                            : w[1] == "field" ? render::TetColoring::By::Field
                                              : render::TetColoring::By::Plain;
            v.mark_dirty();
        } else if (cmd == "view") {
            if (w.size() < 2) return "view shaded|wireframe|both";
            v.scene_options.view = w[1] == "shaded"      ? render::View::Shaded
                                   : w[1] == "wireframe" ? render::View::Wireframe
                                                         : render::View::Both;
            v.mark_dirty();
        } else if (cmd == "overlay") {
            auto& o = v.scene_options.overlays;
            o.loop = o.circles = o.stacks = false;
            std::string list = w.size() > 1 ? w[1] : "none";
            std::istringstream ss(list);
            std::string item;
            while (std::getline(ss, item, ',')) {
                if (item == "loop")
                    o.loop = true;
                else if (item == "circles")
                    o.circles = true;
                else if (item == "stacks")
                    o.stacks = true;
                else if (item != "none")
                    return "unknown overlay '" + item + "'";
            }
            v.mark_dirty();
        } else if (cmd == "camera") {
            if (w.size() < 2) return "camera fit|step|orbit DX DY|pan DX DY|zoom F";
            if (w[1] == "fit")
                v.fit_view(c.width, c.height);
            else if (w[1] == "step")
                v.zoom_to_step();
            else if (w[1] == "orbit")
                v.orbit.orbit(number(w, 2), number(w, 3));
            else if (w[1] == "pan")
                v.orbit.pan(number(w, 2), number(w, 3), c.height);
            else if (w[1] == "zoom")
                v.orbit.zoom(number(w, 2));
            else
                return "unknown camera command '" + w[1] + "'";
        } else if (cmd == "compare" || cmd == "error-map") {
            if (w.size() < 2 || (w[1] != "on" && w[1] != "off")) return cmd + " on|off";
            (cmd == "compare" ? v.compare : v.error_map) = w[1] == "on";
            v.mark_dirty();
        } else if (cmd == "hover") {
            v.hover(number(w, 1), number(w, 2));
        } else if (cmd == "theme") {
            if (w.size() < 2 || (w[1] != "light" && w[1] != "dark")) return "theme light|dark";
            c.settings.dark = w[1] == "dark";
        } else if (cmd == "help") {
            if (w.size() < 2 || (w[1] != "on" && w[1] != "off")) return "help on|off";
            c.settings.show_help = w[1] == "on";
        } else if (cmd == "up") {
            if (w.size() < 2 || (w[1] != "auto" && w[1] != "y" && w[1] != "z"))
                return "up auto|y|z";
            v.set_up_axis(w[1] == "y" ? 1 : w[1] == "z" ? 2 : 0);
        } else if (cmd == "save") {
            if (w.size() < 2 || !v.save(w[1], err)) return err.empty() ? "save needs a path" : err;
        } else if (cmd == "screenshot") {
            if (w.size() < 2) return "screenshot needs a path";
            c.pending_screenshot = w[1];
        } else if (cmd == "dump-buttons") {
            if (w.size() < 2) return "dump-buttons needs a path";
            c.pending_buttons = w[1];
        } else if (cmd == "wait") {
            c.wait_frames = count_or_one(w);
        } else if (cmd == "quit") {
            c.quit = true;
        } else {
            return "unknown command '" + cmd + "'";
        }
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

} // namespace decimo::view
