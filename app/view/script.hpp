// decimo-view scripts: one command per line, run one per frame in the real window so a
// test sees what a user sees. Errors stop the viewer with the line number.
//   open PATH | open-async PATH | cancel-load | wait-load | criterion NAME [TOL] | order NAME
//   [THREADS] | step [N] | phase-step | run [--target-ratio R | --target-vertices N] | undo [N]
//   | redo [N] | reset | select-rect X0 Y0 X1 Y1
//   | select-lasso X Y X Y ... select-brush X Y R | select-clear | region-shape vertices|box|sphere
//   region freeze | region plane TOL | region original TOL
//   save-regions PATH | load-regions PATH | pick X Y | preview | commit | discard
//   view shaded|wireframe|both | color-by none|quality|field (volumes) | overlay LIST|none | camera
//   fit|step|orbit DX DY|pan DX DY|zoom F | up auto|y|z | hover X Y | theme light|dark | help
//   on|off | compare on|off | error-map on|off | save PATH | screenshot PATH | dump-buttons PATH |
//   wait N | quit
#pragma once

#include <string>
#include <vector>

namespace decimo::view {

class Viewer;

struct ScriptLine {
    int number;
    std::vector<std::string> words;
};

// Throws std::runtime_error("FILE:LINE: message") on unreadable files.
std::vector<ScriptLine> load_script(const std::string& path);

struct Settings;

struct ScriptContext {
    Viewer& viewer;
    Settings& settings; // theme and the keys overlay
    int width, height;
    std::string pending_screenshot; // taken by the frame loop after drawing
    std::string pending_buttons;    // where to write button rectangles
    bool quit = false;
    int wait_frames = 0;
    bool run_while_loading = false; // after open-async, until wait-load
};

// Runs one line. Returns an error message, or empty on success.
std::string run_script_line(const ScriptLine& line, ScriptContext& ctx);

} // namespace decimo::view
