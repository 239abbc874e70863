// decimo-view: the interactive step-through viewer. GLFW window, Dear ImGui panels, the
// shared renderer, and a Viewer that owns the mesh and the decimator.
//   decimo-view [IN] [--script FILE] [--screenshot OUT.png] [--frames N]
#include "caption_font.hpp"
#include "panels.hpp"
#include "script.hpp"
#include "settings.hpp"
#include "viewer.hpp"

#include <glad/gl.h>

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <malloc.h>

using namespace decimo::view;

namespace {

std::vector<std::string> g_dropped;

void on_drop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i)
        g_dropped.emplace_back(paths[i]);
}

// Mouse gestures over the scene (not over a panel).
struct Mouse {
    bool dragging = false, moved = false;
    int button = -1;
    double x0 = 0, y0 = 0, lx = 0, ly = 0;
    std::vector<glm::dvec2> lasso;
};

void handle_mouse(GLFWwindow* win, Viewer& v, PanelState& p, Mouse& m, int height) {
    ImGuiIO& io = ImGui::GetIO();
    double x, y;
    glfwGetCursorPos(win, &x, &y);
    if (!io.WantCaptureMouse && io.MouseWheel != 0) v.orbit.zoom(io.MouseWheel > 0 ? 0.87 : 1.15);
    for (int b = 0; b < 3; ++b) {
        if (ImGui::IsMouseClicked(b) && !io.WantCaptureMouse && !m.dragging) {
            m = Mouse{true, false, b, x, y, x, y, {{x, y}}};
        }
    }
    if (!m.dragging) {
        if (!io.WantCaptureMouse) v.hover(x, y); // a step's simplex under the cursor
        return;
    }
    const double dx = x - m.lx, dy = y - m.ly;
    if (std::abs(x - m.x0) + std::abs(y - m.y0) > 3) m.moved = true;
    const bool shift = io.KeyShift;
    if (m.button == 0 && p.tool == SelectTool::None) {
        if (v.orbit.planar)
            v.orbit.pan(dx, dy, height);
        else
            v.orbit.orbit(dx, dy);
    } else if (m.button != 0) {
        v.orbit.pan(dx, dy, height);
    } else if (p.tool == SelectTool::Lasso) {
        m.lasso.push_back({x, y});
    } else if (p.tool == SelectTool::Brush) {
        v.select_brush(x, y, p.brush_radius);
    }
    // Feedback for rectangle and lasso.
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    if (m.button == 0 && p.tool == SelectTool::Rect)
        dl->AddRect(ImVec2(float(m.x0), float(m.y0)), ImVec2(float(x), float(y)),
                    IM_COL32(255, 140, 0, 255), 0, 0, 2);
    if (m.button == 0 && p.tool == SelectTool::Lasso)
        for (size_t i = 1; i < m.lasso.size(); ++i)
            dl->AddLine(ImVec2(float(m.lasso[i - 1].x), float(m.lasso[i - 1].y)),
                        ImVec2(float(m.lasso[i].x), float(m.lasso[i].y)),
                        IM_COL32(255, 140, 0, 255), 2);
    if (m.button == 0 && p.tool == SelectTool::Brush)
        dl->AddCircle(ImVec2(float(x), float(y)), p.brush_radius, IM_COL32(255, 140, 0, 255), 32,
                      2);
    m.lx = x, m.ly = y;
    if (!ImGui::IsMouseDown(m.button)) {
        if (m.button == 0 && p.tool == SelectTool::Rect && m.moved)
            v.select_rect(m.x0, m.y0, x, y, shift);
        if (m.button == 0 && p.tool == SelectTool::Lasso && m.lasso.size() > 2)
            v.select_polygon(m.lasso, shift);
        if (m.button == 0 && p.tool == SelectTool::None && !m.moved) {
            v.stop_run(); // picking reads the mesh the worker is changing
            int id = v.pick(x, y, 10);
            if (id >= 0) v.preview(id);
        }
        m.dragging = false;
    }
}

// ImGui 1.86 with the GLFW backend indexes keys by GLFW key code.
void handle_keys(Viewer& v, Settings& s) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_S)) v.step();
    if (ImGui::IsKeyPressed(GLFW_KEY_P)) v.phase_step();
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) v.running() ? v.stop_run() : v.start_run(0);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) v.undo();
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) v.redo();
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) v.fit_view(s.width, s.height);
    if (ImGui::IsKeyPressed(GLFW_KEY_F1) || (io.KeyShift && ImGui::IsKeyPressed(GLFW_KEY_SLASH)))
        s.show_help = !s.show_help;
}

// ImGui fills every panel pixel by sampling its font atlas (solid shapes use a white texel
// of it), and llvmpipe's filtered sampling made ImGui about a fifth of a frame. The font is
// rasterised at the size it is drawn, without oversampling and snapped to whole pixels
// (load_fonts), so nearest sampling draws the same panels for 15-20% less per frame.
// DejaVu Sans (the captions' font) at 15 pixels times the window's content scale, with the
// style scaled to match on high-DPI screens; ImGui's own pixel font if the file is missing.
void load_fonts(GLFWwindow* win) {
    float xs = 1, ys = 1;
    glfwGetWindowContentScale(win, &xs, &ys);
    const float scale = std::clamp(std::max(xs, ys), 1.0f, 4.0f);
    ImFontConfig config;
    config.OversampleH = config.OversampleV = 1;
    config.PixelSnapH = true;
    ImGuiIO& io = ImGui::GetIO();
    if (!io.Fonts->AddFontFromFileTTF(decimo::render::caption_font_path(), std::round(15 * scale),
                                      &config))
        io.Fonts->AddFontDefault();
    ImGui::GetStyle().ScaleAllSizes(scale);
}

void apply_theme(bool dark) {
    if (dark)
        ImGui::StyleColorsDark();
    else
        ImGui::StyleColorsLight();
}

// F1 or '?': what the keys and the mouse do.
void draw_key_help(bool& open) {
    if (!open) return;
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Appearing,
                            {0.5f, 0.5f});
    if (ImGui::Begin("Keys and mouse (F1)", &open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        const char* rows[][2] = {
            {"S", "one decimation step"},
            {"P", "phase step: Phase 1, Phase 2, then the new elements"},
            {"Space", "run / stop"},
            {"Ctrl+Z / Ctrl+Y", "undo / redo one removal"},
            {"F", "fit the view to the selection or the mesh"},
            {"F1 or ?", "this help"},
            {"left drag", "orbit (3D) or pan (planar); a selection tool selects"},
            {"right or middle drag", "pan"},
            {"wheel", "zoom"},
            {"click a vertex", "preview its removal (orbit/pick tool)"},
            {"drop a file", "open it"}};
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const auto& r : rows) {
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(r[0]);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(r[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

void sample_font_nearest() {
    const auto font = static_cast<GLuint>(reinterpret_cast<intptr_t>(ImGui::GetIO().Fonts->TexID));
    glBindTexture(GL_TEXTURE_2D, font);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
}

// Software OpenGL shares the CPU with decimation, so frames are paced. A run is drawn at
// kRunFps, a little above the 30 a person watching needs so that a slow frame keeps the
// rate above 30; each frame costs ~8 ms of llvmpipe at 1280x800, drawn on the cores the
// run's worker does not use (run_affinity.hpp). An idle window sleeps until input arrives
// instead of redrawing the same picture hundreds of times a second.
constexpr double kRunFps = 36;
constexpr double kIdleWake = 0.5; // seconds; a redraw now and then even without input

struct FramePacer {
    double last = 0;
    int settle = 3; // frames to draw after input (and at start), for ImGui's late layout
};

void pace_frame(const Viewer& v, bool busy, FramePacer& p) {
    const double now = glfwGetTime();
    if (v.running()) {
        // Input does not cut the wait short (the frame would cost the worker); the end
        // of the run does (the worker posts an empty event).
        for (double t = now; t < p.last + 1.0 / kRunFps && !v.worker_done(); t = glfwGetTime())
            glfwWaitEventsTimeout(p.last + 1.0 / kRunFps - t);
    } else if (busy || p.settle > 0) {
        --p.settle;
    } else {
        glfwWaitEventsTimeout(kIdleWake);
        if (glfwGetTime() - now < kIdleWake * 0.9) p.settle = 2; // woken by input
    }
    p.last = glfwGetTime();
}

} // namespace

int main(int argc, char** argv) {
    // llvmpipe allocates large buffers per frame; keeping them off mmap is much faster.
    decimo::render::tune_malloc_for_llvmpipe();
    // One malloc arena for all threads: the run's worker then reuses memory the load freed
    // instead of faulting in fresh pages of its own arena (measured 35% slower runs).
    mallopt(M_ARENA_MAX, 1);
    CLI::App app{"decimo-view: step through vertex-removal decimation"};
    std::string in = DECIMO_DEFAULT_MESH, script_path, screenshot;
    int frames = 0;
    app.add_option("IN", in, "Mesh to open (default: the thesis's 2000-vertex disk)");
    app.add_option("--script", script_path, "Commands to run, one per frame (see README)");
    app.add_option("--screenshot", screenshot, "Save a PNG after --frames frames and quit");
    app.add_option("--frames", frames, "Frames to draw before --screenshot (or before quitting)");
    CLI11_PARSE(app, argc, argv);

    std::vector<ScriptLine> script;
    if (!script_path.empty()) {
        try {
            script = load_script(script_path);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "decimo-view: %s\n", e.what());
            return 2;
        }
    }

    Settings settings = load_settings();
    if (!glfwInit()) {
        std::fprintf(stderr, "decimo-view: cannot initialise GLFW (no display?)\n");
        return 2;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* win =
        glfwCreateWindow(settings.width, settings.height, "decimo-view", nullptr, nullptr);
    if (!win) {
        std::fprintf(stderr, "decimo-view: cannot create an OpenGL 3.3 window\n");
        glfwTerminate();
        return 2;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(0);
    glfwSetDropCallback(win, on_drop);
    if (!decimo::render::load_gl(reinterpret_cast<void* (*)(const char*)>(glfwGetProcAddress))) {
        std::fprintf(stderr, "decimo-view: cannot load OpenGL\n");
        return 2;
    }
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    static std::string imgui_ini = config_dir() + "/imgui.ini";
    ImGui::GetIO().IniFilename = imgui_ini.c_str();
    apply_theme(settings.dark);
    load_fonts(win);
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    ImGui_ImplOpenGL3_Init("#version 330");

    Viewer viewer;
    viewer.on_worker_done = glfwPostEmptyEvent;
    viewer.scene_options.view = static_cast<decimo::render::View>(settings.view);
    viewer.scene_options.overlays = {true, true, true, 2};
    viewer.scene_options.dark = settings.dark;
    PanelState panels;
    std::snprintf(panels.open_path, sizeof panels.open_path, "%s", in.c_str());
    std::string err;
    viewer.open_async(in); // the window shows its progress; scripts wait for it
    std::snprintf(panels.save_path, sizeof panels.save_path, "%s", "decimated.off");

    ScriptContext ctx{viewer, settings, settings.width, settings.height, {}, {}, false, 0};
    size_t next_line = 0;
    int exit_code = 0, frame = 0;
    Mouse mouse;
    // A run's figures (printed when it ends): wall time, frames drawn, removals.
    bool was_running = false;
    int run_frames = 0;
    FramePacer pacer;
    long long run_removed0 = 0;
    double run_t0 = 0, run_busy0 = 0;
    while (!glfwWindowShouldClose(win)) {
        glfwPollEvents();
        int w, h;
        glfwGetFramebufferSize(win, &w, &h);
        glfwGetWindowSize(win, &settings.width, &settings.height);
        ctx.width = w, ctx.height = h;
        if (!g_dropped.empty()) viewer.open_async(g_dropped.back());
        g_dropped.clear();
        if (viewer.poll_load(err)) {
            if (err.empty()) settings.add_recent(viewer.path());
        }

        // One script line per frame, unless a run or a wait is in progress.
        if (next_line < script.size() && !viewer.running() &&
            (!viewer.loading() || ctx.run_while_loading) && ctx.wait_frames == 0 && frame > 1) {
            const ScriptLine& line = script[next_line++];
            std::string e = run_script_line(line, ctx);
            if (!e.empty()) {
                std::fprintf(stderr, "decimo-view: %s:%d: %s\n", script_path.c_str(), line.number,
                             e.c_str());
                exit_code = 1;
                break;
            }
        }
        if (ctx.wait_frames > 0) --ctx.wait_frames;
        if (viewer.running() && !was_running) {
            was_running = true;
            run_frames = 0;
            run_t0 = glfwGetTime();
            run_removed0 = viewer.stats() ? viewer.stats()->removed : 0;
            run_busy0 = viewer.stats() ? viewer.stats()->seconds : 0;
        }
        viewer.run_slice(0.030);
        if (was_running) ++run_frames;
        if (was_running && !viewer.running()) {
            was_running = false;
            double t = glfwGetTime() - run_t0;
            long long removed = viewer.stats()->removed - run_removed0;
            // Wall time (what the user waits) and the decimator's own time (comparable
            // with the CLI's --stats seconds). The frame rate counts intervals: the frame
            // that started the run and the one that showed its end bound them.
            std::printf("decimo-view: run removed %lld vertices in %.3f s (%.0f/s), %d frames, "
                        "%.1f fps; decimation %.3f s\n",
                        removed, t, t > 0 ? removed / t : 0.0, run_frames,
                        t > 0 ? (run_frames - 1) / t : 0.0, viewer.stats()->seconds - run_busy0);
            std::fflush(stdout);
        }

        ImGui_ImplOpenGL3_NewFrame();
        if (frame == 0) sample_font_nearest(); // the backend made the atlas just now
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_panels(viewer, panels, settings, w, h);
        draw_key_help(settings.show_help);
        if (viewer.scene_options.dark != settings.dark) {
            apply_theme(settings.dark);
            viewer.scene_options.dark = settings.dark;
            viewer.mark_dirty();
        }
        handle_mouse(win, viewer, panels, mouse, h);
        handle_keys(viewer, settings);
        ImGui::Render();

        viewer.draw(w, h);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        if (!panels.request_screenshot.empty()) {
            viewer.status = viewer.save_screenshot(panels.request_screenshot, w, h, err)
                                ? "screenshot " + panels.request_screenshot
                                : err;
            panels.request_screenshot.clear();
        }
        if (!ctx.pending_screenshot.empty()) {
            if (!viewer.save_screenshot(ctx.pending_screenshot, w, h, err)) {
                std::fprintf(stderr, "decimo-view: %s\n", err.c_str());
                exit_code = 1;
                break;
            }
            ctx.pending_screenshot.clear();
        }
        if (!ctx.pending_buttons.empty()) {
            std::ofstream out(ctx.pending_buttons + ".tmp");
            for (const auto& [label, r] : panels.buttons)
                out << label << '\t' << int((r.x0 + r.x1) / 2) << '\t' << int((r.y0 + r.y1) / 2)
                    << '\t' << int(r.x1 - r.x0) << '\t' << int(r.y1 - r.y0) << '\n';
            // The part of the window the panels leave free, where the mesh is framed.
            const int x0 = int(viewer.covered_left * w), x1 = int((1 - viewer.covered_right) * w);
            out << "free area" << '\t' << (x0 + x1) / 2 << '\t' << h / 2 << '\t' << x1 - x0 << '\t'
                << h << '\n';
            out.close();
            std::rename((ctx.pending_buttons + ".tmp").c_str(), ctx.pending_buttons.c_str());
            ctx.pending_buttons.clear();
        }
        ++frame;
        if (!screenshot.empty() && frame >= std::max(frames, 3) && next_line >= script.size() &&
            !viewer.running() && !viewer.loading()) {
            if (!viewer.save_screenshot(screenshot, w, h, err)) {
                std::fprintf(stderr, "decimo-view: %s\n", err.c_str());
                exit_code = 1;
            }
            break;
        }
        glfwSwapBuffers(win);
        if (ctx.quit) break;
        const bool scripted = next_line < script.size() || ctx.wait_frames > 0 ||
                              (frames > 0 && frame < frames) || !screenshot.empty();
        pace_frame(viewer, scripted || mouse.dragging || viewer.loading(), pacer);
        if (screenshot.empty() && frames > 0 && frame >= frames && next_line >= script.size())
            break;
    }
    save_settings(settings);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(win);
    glfwTerminate();
    return exit_code;
}
