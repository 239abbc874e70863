#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace decimo::view {

namespace {

const char* kCriteria[] = {"pathological", "plane", "original", "guided", "quadric"};
const char* kVolumeCriteria[] = {"pathological", "quality", "scalar", "quality,scalar"};
// The last two are parallel: --order rounds, and --order priority --threads N.
const char* kOrders[] = {"queue", "shuffle", "priority", "rounds", "priority rounds"};
constexpr int kPriorityRounds = 4;

// Where the last item is, by label, for tests that click or measure it.
void note_item(PanelState& p, const char* label) {
    ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    p.buttons[label] = {a.x, a.y, b.x, b.y};
}

// A button whose rectangle is remembered, so scripts and tests can find it.
bool button(PanelState& p, const char* label) {
    bool pressed = ImGui::Button(label);
    note_item(p, label);
    return pressed;
}

// A tooltip on the last item: every control says what it does.
void tip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// The colouring of the last scene drawn (a cut's quality or field, the error map).
void draw_legend(const Viewer& v) {
    if (v.legend().empty()) return;
    ImGui::TextUnformatted(v.legend_title().c_str());
    for (const auto& e : v.legend()) {
        ImGui::ColorButton(e.text.c_str(), ImVec4(e.color[0], e.color[1], e.color[2], 1),
                           ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::TextUnformatted(e.text.c_str());
    }
}

void copy(char* dst, size_t n, const std::string& s) {
    std::snprintf(dst, n, "%s", s.c_str());
}

void file_section(Viewer& v, PanelState& p, Settings& settings) {
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::InputText("##open", p.open_path, sizeof p.open_path);
    ImGui::SameLine();
    if (button(p, "Open")) v.open_async(p.open_path);
    tip("Open the file (read on a worker; Cancel stops it)");
    if (v.loading()) {
        // Bytes read, then the mesh being built; the current mesh stays until it is done.
        const LoadProgress& lp = v.load_progress();
        const double total = static_cast<double>(lp.bytes_total),
                     read = static_cast<double>(lp.bytes_read);
        char text[160];
        if (lp.stage == LoadProgress::Reading)
            std::snprintf(text, sizeof text, "reading %.1f of %.1f MB", read / 1048576,
                          total / 1048576);
        else
            std::snprintf(text, sizeof text, "%s (%.1f MB read)",
                          lp.stage == LoadProgress::Parsing ? "parsing" : "building the mesh",
                          read / 1048576);
        const float fraction =
            lp.stage == LoadProgress::Reading && total > 0
                ? static_cast<float>(read / total)
                : static_cast<float>(0.5 + 0.5 * std::fmod(ImGui::GetTime(), 1.0));
        const float button_w =
            ImGui::CalcTextSize("Cancel load").x + 2 * ImGui::GetStyle().FramePadding.x;
        ImGui::ProgressBar(fraction, ImVec2(-button_w - ImGui::GetStyle().ItemSpacing.x, 0), text);
        note_item(p, "load progress");
        ImGui::SameLine();
        if (button(p, "Cancel load")) v.cancel_load();
        tip("Stop reading; the current mesh stays");
    }
    if (!settings.recent.empty() && ImGui::BeginCombo("Recent", "choose...")) {
        for (const auto& r : settings.recent)
            if (ImGui::Selectable(r.c_str())) {
                copy(p.open_path, sizeof p.open_path, r);
                v.open_async(r);
            }
        ImGui::EndCombo();
    }
    ImGui::InputText("##save", p.save_path, sizeof p.save_path);
    ImGui::SameLine();
    const bool save = button(p, "Save");
    tip("Write the current mesh (atomically; the format from the extension)");
    if (save) {
        std::error_code ec;
        bool same = std::filesystem::equivalent(p.save_path, v.path(), ec);
        if (same && !p.allow_overwrite) {
            v.status = "refusing to overwrite the input; tick 'overwrite input'";
        } else {
            std::string err;
            v.stop_run(); // saving reads the mesh the worker is changing
            v.status = v.save(p.save_path, err) ? std::string("saved ") + p.save_path : err;
        }
    }
    ImGui::Checkbox("overwrite input", &p.allow_overwrite);
    tip("Allow Save to replace the file the mesh was read from");
    ImGui::InputText("##shot", p.shot_path, sizeof p.shot_path);
    ImGui::SameLine();
    if (button(p, "Screenshot")) p.request_screenshot = p.shot_path;
    tip("Save the window as a PNG");
}

void decimation_section(Viewer& v, PanelState& p) {
    if (!ImGui::CollapsingHeader("Decimation", ImGuiTreeNodeFlags_DefaultOpen)) return;
    // No criterion chosen yet: show the one the decimator uses (plane for surfaces).
    if (v.options.criterion.empty())
        p.criterion = v.mesh() && v.mesh()->kind == MeshKind::Surface ? 1 : 0;
    else // set elsewhere too (a script, the settings): the combo shows what runs
        for (int i = 0; i < IM_ARRAYSIZE(kCriteria); ++i)
            if (v.options.criterion == kCriteria[i]) p.criterion = i;
    const bool volume = v.is_volume();
    bool changed =
        volume ? ImGui::Combo("criterion", &p.volume_criterion, kVolumeCriteria, 4)
               : ImGui::Combo("criterion", &p.criterion, kCriteria, IM_ARRAYSIZE(kCriteria));
    tip(volume ? "quality: no new tet's smallest dihedral angle below min(DEG, the star's); "
                 "scalar: the first point field interpolated within the tolerance (a fraction "
                 "of its range)"
               : "pathological: every interior vertex may go; plane: distance to the average "
                 "plane; original: distance to the original surface, both within the tolerance; "
                 "guided: original's distance, on the fill the quadrics pick (faster); "
                 "quadric: error quadrics (vtkQuadricDecimation's, meshoptimizer's measure), "
                 "fast and close to the input");
    if (volume) {
        changed |= ImGui::Checkbox("min dihedral", &p.use_min_dihedral);
        ImGui::SameLine();
        changed |= ImGui::InputFloat("##mindihedral", &p.min_dihedral, 0, 0, "%.1f deg");
        tip("quality: never below this smallest dihedral angle (or the star's, if smaller)");
    }
    changed |= ImGui::Checkbox("tolerance", &p.use_tolerance);
    ImGui::SameLine();
    changed |= ImGui::InputFloat("##tol", &p.tolerance, 0, 0, "%.5f");
    tip("The criterion's bound, as a fraction of the bounding-box diagonal");
    // Set elsewhere too (a script): the combo shows what runs.
    p.order = v.options.order == Order::Priority && v.options.threads > 0
                  ? kPriorityRounds
                  : static_cast<int>(v.options.order);
    if (v.options.threads > 0) p.threads = v.options.threads;
    changed |= ImGui::Combo("order", &p.order, kOrders, 5);
    tip("queue: the thesis's passes in vertex order; shuffle: a seeded random order; "
        "priority: least cost first; rounds: the queue's order in spatial parts on several "
        "threads; priority rounds: the greedy order in parallel rounds. The parallel two "
        "give the same mesh for any thread count and keep no undo history");
    if (p.order >= static_cast<int>(Order::Rounds)) {
        changed |=
            ImGui::SliderInt("threads", &p.threads, 1,
                             std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
        tip("Threads a parallel run decimates on; by default one core is left to drawing");
    }
    changed |= ImGui::Checkbox("fallback", &v.options.fallback);
    tip("When the thesis's fill fails: the constrained fallback (surfaces), seeding, "
        "collapse and flips (volumes)");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("allow more tets (volumes)", &v.options.allow_element_increase);
    tip("Accept fills with more tets than the star they replace");
    changed |= ImGui::Checkbox("boundary", &p.boundary);
    ImGui::SameLine();
    changed |= ImGui::InputFloat("##btol", &p.boundary_tolerance, 0, 0, "%.5f");
    tip("Boundary vertices may go when the boundary moves less than this (of the diagonal)");
    // Surfaces: the thesis exactly is fill "delaunay" with features off.
    changed |= ImGui::Combo("fill", &p.fill, "delaunay (thesis)\0best\0");
    tip("delaunay: the thesis's local Delaunay + stacks only; best: also fans and the "
        "least-cost triangulation, the cheapest valid one wins");
    changed |= ImGui::Checkbox("features", &p.features);
    ImGui::SameLine();
    changed |= ImGui::InputFloat("##fangle", &p.feature_angle, 0, 0, "%.0f deg");
    tip("Edges whose faces meet at more than this are features: corners stay, feature-line "
        "vertices go only along the line");
    if (changed) {
        v.options.criterion = volume ? kVolumeCriteria[p.volume_criterion] : kCriteria[p.criterion];
        v.options.min_dihedral = volume && p.use_min_dihedral
                                     ? std::clamp(p.min_dihedral, 0.0f, 70.5f)
                                     : static_cast<float>(NAN);
        v.options.tolerance = p.use_tolerance ? p.tolerance : NAN;
        v.options.order =
            p.order == kPriorityRounds ? Order::Priority : static_cast<Order>(p.order);
        v.options.threads = p.order >= static_cast<int>(Order::Rounds) ? p.threads : 0;
        v.options.boundary_tolerance = p.boundary ? p.boundary_tolerance : NAN;
        v.options.fill = p.fill == 0 ? Fill::Delaunay : Fill::Best;
        v.options.feature_angle = p.features ? std::clamp(p.feature_angle, 0.0f, 180.0f) : 180.0;
        v.apply_options();
        v.status = v.options.keep_history ? "options applied (undo history starts again)"
                                          : "options applied (a parallel order: no undo history)";
    }
    ImGui::Separator();
    if (button(p, "Step")) v.step();
    tip("Remove one candidate (S)");
    ImGui::SameLine();
    if (button(p, "Phase step")) v.phase_step();
    tip("The next removal in three pictures: after Phase 1, after Phase 2, inserted (P)");
    ImGui::SameLine();
    if (button(p, v.running() ? "Pause" : "Run")) {
        if (v.running())
            v.stop_run();
        else
            v.start_run(0);
    }
    ImGui::SliderInt("steps/frame", &v.steps_per_frame, 0, 2000,
                     v.steps_per_frame == 0 ? "as fast as possible" : "%d");
    tip("0 runs on a worker as fast as it goes; more steps that many removals a frame");
    // One target, shown both ways: a fraction of the loaded vertices, or a vertex count.
    const long long n0 = v.initial_vertices();
    const double lo = 0, hi = 1;
    ImGui::SliderScalar("target ratio", ImGuiDataType_Double, &p.target_ratio, &lo, &hi, "%.3f");
    tip("Run to target stops at this fraction of the loaded vertices");
    long long count = std::llround(p.target_ratio * n0);
    const bool typed = ImGui::InputScalar("target count", ImGuiDataType_S64, &count);
    note_item(p, "target count");
    tip("The same target as a vertex count");
    if (typed && n0 > 0) p.target_ratio = std::clamp(double(count), 0.0, double(n0)) / double(n0);
    if (button(p, "Run to target")) v.start_run(std::llround(p.target_ratio * n0));
    tip("Run until the target vertex count");
    if (v.stats()) {
        const long long n = v.vertex_count();
        float done = n0 > 0 ? float(n0 - n) / float(std::max<long long>(1, n0)) : 0;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%lld of %lld vertices", n, n0);
        ImGui::ProgressBar(done, ImVec2(-1, 0), buf);
    }
    if (v.running() && button(p, "Cancel")) v.stop_run();
    // The parallel orders keep no undo history.
    ImGui::BeginDisabled(!v.options.keep_history);
    if (button(p, "Undo")) v.undo();
    tip("Put the last removal back (Ctrl+Z)");
    ImGui::SameLine();
    if (button(p, "Redo")) v.redo();
    tip("Remove it again (Ctrl+Y)");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (button(p, "Reset")) v.reset();
    tip("Back to the mesh as loaded");
}

void view_section(Viewer& v, PanelState& p, Settings& settings) {
    if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int view = static_cast<int>(v.scene_options.view);
    bool changed = ImGui::RadioButton("shaded", &view, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("wireframe", &view, 1);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("both", &view, 2);
    tip("Faces, edges with hidden ones removed, or both (edges fade where dense)");
    auto& o = v.scene_options.overlays;
    changed |= ImGui::Checkbox("loop", &o.loop);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("circles", &o.circles);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("stacks", &o.stacks);
    tip("Overlays of a step: its loop, circumcircles, and the local triangles by stack");
    if (changed) {
        v.scene_options.view = static_cast<render::View>(view);
        settings.view = view;
        v.mark_dirty();
    }
    if (v.is_volume()) {
        bool cut = v.clip.axis >= 0;
        bool c = ImGui::Checkbox("cut open", &cut);
        int axis = std::max(v.clip.axis, 0);
        ImGui::SameLine();
        c |= ImGui::Combo("##axis", &axis, "x\0y\0z\0");
        float f = static_cast<float>(v.clip.fraction);
        c |= ImGui::SliderFloat("clip", &f, 0.0f, 1.0f, "%.2f");
        tip("Where the cut goes across the mesh's box; the kept side faces the eye");
        int by = static_cast<int>(v.coloring.by);
        c |= ImGui::Combo("colour cut by", &by, "nothing\0smallest dihedral\0point field\0");
        tip("The tets the cut shows: by their smallest dihedral angle, or by "
            "the mesh's first one-component point field");
        if (c) {
            v.clip.axis = cut ? axis : -1;
            v.clip.fraction = f;
            v.coloring.by = static_cast<render::TetColoring::By>(by);
            v.mark_dirty();
        }
        if (v.coloring.by != render::TetColoring::By::Plain) draw_legend(v);
    }
    if (v.has_mesh() && !(v.mesh() && v.mesh()->kind == MeshKind::Planar)) {
        int up = v.up_choice();
        if (ImGui::Combo("up axis", &up, "auto\0+Y\0+Z\0")) v.set_up_axis(up);
        tip("Which axis points up; auto takes +Y when Y is the mesh's largest "
            "extent, else +Z. A change returns to the three-quarter view.");
    }
    if (ImGui::Checkbox("before | after", &v.compare)) v.mark_dirty();
    tip("The loaded mesh on the left, the current one on the right, one camera");
    if (!v.is_volume()) {
        ImGui::SameLine();
        if (ImGui::Checkbox("error map", &v.error_map)) v.mark_dirty();
        tip("Colour each triangle by its distance to the loaded surface");
        if (v.error_map) draw_legend(v);
    }
    ImGui::Checkbox("dark theme", &settings.dark);
    tip("Dark panels and background (remembered)");
    ImGui::SameLine();
    if (button(p, "Keys (F1)")) settings.show_help = !settings.show_help;
    tip("What the keys and the mouse do");
    if (button(p, "Fit view")) v.fit_view(settings.width, settings.height);
    tip("Frame the selection, or the whole mesh, between the panels (F)");
    ImGui::SameLine();
    if (button(p, "Zoom to step")) v.zoom_to_step();
    tip("Frame the last step's loop (a run returns to the framing from before)");
    ImGui::SameLine();
    ImGui::Checkbox("follow phase steps", &v.follow_steps);
    tip("Phase step zooms to its loop");
    // The stack legend (Figure 3.4).
    const char* names[] = {"Valid", "Interior", "Exterior"};
    for (int i = 0; i < 3; ++i) {
        render::Color c = render::stack_color(static_cast<Stack>(i));
        ImGui::ColorButton(names[i], ImVec4(c[0], c[1], c[2], 1), ImGuiColorEditFlags_NoTooltip,
                           ImVec2(14, 14));
        ImGui::SameLine();
        ImGui::TextUnformatted(names[i]);
        if (i < 2) ImGui::SameLine();
    }
}

void selection_section(Viewer& v, PanelState& p) {
    if (!ImGui::CollapsingHeader("Regions", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int tool = static_cast<int>(p.tool);
    ImGui::RadioButton("orbit/pick", &tool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("rect", &tool, 1);
    ImGui::SameLine();
    ImGui::RadioButton("lasso", &tool, 2);
    ImGui::SameLine();
    ImGui::RadioButton("brush", &tool, 3);
    tip("What a left drag does: orbit (and click to pick a vertex), or select visible vertices "
        "by rectangle, lasso or brush (Shift adds)");
    p.tool = static_cast<SelectTool>(tool);
    if (p.tool == SelectTool::Brush)
        ImGui::SliderFloat("brush radius", &p.brush_radius, 3, 100, "%.0f px");
    ImGui::Text("%zu selected", v.selection_size());
    ImGui::SameLine();
    if (button(p, "Clear")) v.clear_selection();
    tip("Deselect everything");
    ImGui::InputFloat("region tolerance", &p.region_tolerance, 0, 0, "%.5f");
    tip("The tolerance of a Plane or Original region (of the diagonal)");
    int shape = static_cast<int>(v.region_shape);
    ImGui::TextUnformatted("as");
    ImGui::SameLine();
    ImGui::RadioButton("vertices", &shape, static_cast<int>(Region::Shape::Vertices));
    ImGui::SameLine();
    ImGui::RadioButton("box", &shape, static_cast<int>(Region::Shape::Box));
    ImGui::SameLine();
    ImGui::RadioButton("sphere", &shape, static_cast<int>(Region::Shape::Sphere));
    tip("A region is the selected vertices, or the box or sphere around them (hidden ones too)");
    v.region_shape = static_cast<Region::Shape>(shape);
    if (button(p, "Freeze")) v.add_region("", 0, true);
    tip("The selection's vertices are never removed");
    ImGui::SameLine();
    if (button(p, "Plane")) v.add_region("plane", p.region_tolerance, false);
    tip("The selection decimated by the plane criterion at the region tolerance");
    ImGui::SameLine();
    if (button(p, "Original")) v.add_region("original", p.region_tolerance, false);
    tip("The selection decimated by the original criterion at the region tolerance");
    ImGui::SameLine();
    if (button(p, "Quadric")) v.add_region("quadric", p.region_tolerance, false);
    tip("The selection decimated by the quadric criterion at the region tolerance");
    int remove = -1;
    for (size_t i = 0; i < v.regions.size(); ++i) {
        Region& g = v.regions[i];
        ImGui::PushID(static_cast<int>(i));
        char name[128];
        copy(name, sizeof name, g.name);
        ImGui::SetNextItemWidth(110);
        if (ImGui::InputText("##name", name, sizeof name)) g.name = name;
        ImGui::SameLine();
        std::string what = g.shape == Region::Shape::Box ? "box"
                           : g.shape == Region::Shape::Sphere
                               ? "sphere"
                               : std::to_string(g.vertices.size()) + " v";
        ImGui::Text("%s %s", g.frozen ? "frozen" : g.criterion.c_str(), what.c_str());
        ImGui::SameLine();
        bool shown = !g.hidden;
        if (ImGui::Checkbox("show", &shown)) g.hidden = !shown, v.mark_dirty();
        ImGui::SameLine();
        if (ImGui::SmallButton("delete")) remove = static_cast<int>(i);
        ImGui::PopID();
    }
    if (remove >= 0) {
        v.regions.erase(v.regions.begin() + remove);
        v.apply_options();
        v.mark_dirty();
    }
    ImGui::InputText("##regions", p.regions_path, sizeof p.regions_path);
    std::string err;
    if (button(p, "Save regions"))
        v.status = v.save_regions(p.regions_path, err) ? "regions saved" : err;
    tip("Write the regions as JSON (what decimo decimate --regions reads)");
    ImGui::SameLine();
    if (button(p, "Load regions"))
        v.status = v.load_regions(p.regions_path, err) ? "regions loaded" : err;
    tip("Read regions from JSON");
}

void inspect_section(Viewer& v, PanelState& p) {
    if (!ImGui::CollapsingHeader("Inspect", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::TextWrapped("Click a vertex (orbit/pick tool) to preview its removal.");
    int pv = v.preview_vertex();
    if (pv >= 0) {
        const StepRecord& r = v.record();
        if (v.mesh()) {
            const TriMesh& m = v.mesh()->mesh;
            TriMesh::VertexHandle h(pv);
            ImGui::Text("vertex %d: degree %u, %s", pv, m.valence(h),
                        m.is_boundary(h) ? "boundary" : "interior");
        } else {
            ImGui::Text("vertex %d: link of %zu vertices", pv, r.loop.size());
        }
        ImGui::Text("outcome: %s",
                    r.outcome == Outcome::Removed ? "can be removed" : to_string(r.reason));
        if (button(p, "Commit")) v.commit_preview();
        tip("Remove the previewed vertex as shown (undoable)");
        ImGui::SameLine();
        if (button(p, "Discard")) v.discard_preview();
        tip("Leave the mesh as it is");
    }
}

// How much of the window's width the current panel hides, from its side to its far edge
// (nothing when it is collapsed or not against that side).
void covered_side(Viewer& v, bool left) {
    const float w = ImGui::GetIO().DisplaySize.x;
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    double& covered = left ? v.covered_left : v.covered_right;
    covered = 0;
    if (w <= 0 || ImGui::IsWindowCollapsed()) return;
    if (left && pos.x < 0.25f * w) covered = (pos.x + size.x) / w;
    if (!left && pos.x + size.x > 0.75f * w) covered = (w - pos.x) / w;
}

void stats_window(Viewer& v, PanelState& p) {
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 360, 10), ImGuiCond_FirstUseEver);
    // A fixed width (a million removals fit on a line) and the height of its content: what
    // it does not need stays scene.
    ImGui::SetNextWindowSizeConstraints(ImVec2(350, 0), ImVec2(350, FLT_MAX));
    ImGui::Begin("Statistics", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    covered_side(v, false);
    if (const DecimateStats* st = v.stats()) {
        const DecimateStats& s = *st;
        ImGui::Text("%s, %lld vertices (%lld at load)", s.kind.c_str(), s.vertices_final,
                    v.initial_vertices());
        // Passes count when they end: a run stopped at its target is inside the next one.
        ImGui::Text("%lld elements, %lld removed, %lld passes completed", s.elements_final,
                    s.removed, s.passes);
        std::string paths = "paths:";
        for (int p = 1; p < kPathCount; ++p)
            if (s.paths[p] || p <= int(RemovalPath::Collapse))
                paths += std::string(p == 1 ? " " : ", ") + to_string(RemovalPath(p)) + " " +
                         std::to_string(s.paths[p]);
        ImGui::TextUnformatted(paths.c_str());
        if (s.parallel_removed)
            ImGui::Text("%lld removed in parallel parts on %d thread%s", s.parallel_removed,
                        s.threads, s.threads == 1 ? "" : "s");
        for (int r = 1; r < kReasonCount; ++r)
            if (s.rejected[r])
                ImGui::Text("  rejected %s: %lld", to_string(static_cast<Reason>(r)),
                            s.rejected[r]);
        // ImGui 1.86's plots take no negative "fill the width" size (it draws nothing).
        const ImVec2 plot_size(ImGui::GetContentRegionAvail().x, 70);
        // Removals per second of busy time, each point a block of 500 removals: the
        // thesis's Figures 7.2-7.7, growing as the run goes.
        if (s.block_rates.size() >= 2) {
            std::vector<float> rate(s.block_rates.begin(), s.block_rates.end());
            char over[64];
            std::snprintf(over, sizeof over, "%.0f removals/s (blocks of 500)", rate.back());
            ImGui::TextUnformatted(over); // the title above the plot, not over its data
            ImGui::PlotLines("##rate", rate.data(), int(rate.size()), 0, nullptr, 0,
                             1.1f * *std::max_element(rate.begin(), rate.end()), plot_size);
            note_item(p, "removal rate plot");
        }
        std::vector<float> hist(s.incident_histogram.begin(), s.incident_histogram.end());
        if (!hist.empty()) {
            char over[64];
            std::snprintf(over, sizeof over, "vertices by incident elements 0-%zu (at load)",
                          hist.size() - 1);
            ImGui::TextUnformatted(over);
            ImGui::PlotHistogram("##hist", hist.data(), int(hist.size()), 0, nullptr, 0, FLT_MAX,
                                 plot_size);
            note_item(p, "incident histogram");
        }
        // Tets: the radius ratio in deciles at load and after the run, with the range of
        // dihedral angles, as `--stats` and `check` report them.
        auto quality = [&](const TetQuality& q, const char* when, const char* id) {
            std::vector<float> deciles(q.radius_ratio_deciles.begin(),
                                       q.radius_ratio_deciles.end());
            ImGui::Text("%s: dihedral angles %.3g-%.4g deg", when, q.min_dihedral_deg,
                        q.max_dihedral_deg);
            ImGui::Text("  radius ratio min %.3g, mean %.3g", q.min_radius_ratio,
                        q.mean_radius_ratio);
            ImGui::TextUnformatted("tets by radius ratio, 0-1");
            ImGui::PlotHistogram(id, deciles.data(), 10, 0, nullptr, 0, FLT_MAX, plot_size);
            note_item(p, id + 2);
        };
        if (s.quality_initial) quality(*s.quality_initial, "at load", "##quality at load");
        if (s.quality_final) quality(*s.quality_final, "after the run", "##quality after");
    }
    if (v.has_record()) {
        const StepRecord& r = v.record();
        ImGui::Separator();
        const bool preview = v.preview_vertex() >= 0; // planned, the mesh unchanged
        const bool tets = r.vertices_per_simplex == 4;
        char what[32] = "preview";
        if (!preview)
            std::snprintf(what, sizeof what, "step %llu", static_cast<unsigned long long>(r.step));
        ImGui::Text("%s: vertex %d, %s of %zu", what, r.candidate, tets ? "link" : "loop",
                    r.loop.size());
        const bool removed = r.outcome == Outcome::Removed;
        const char* verdict = preview ? (removed ? "would be removed" : "would stay")
                                      : (removed ? "removed" : "kept");
        if (r.local_simplices.empty()) {
            // Rejected before any tessellation (the criterion, a frozen region, ...).
            ImGui::Text("%s: %s, before tessellating", verdict, to_string(r.reason));
        } else {
            int counts[2][3] = {};
            for (auto st : r.classification.phase1)
                ++counts[0][int(st)];
            for (auto st : r.classification.phase2)
                ++counts[1][int(st)];
            ImGui::Text("local Delaunay: %zu %s", r.local_simplices.size() / r.vertices_per_simplex,
                        tets ? "tetrahedra" : "triangles");
            ImGui::Text("Phase 1: %d valid, %d interior, %d exterior", counts[0][0], counts[0][1],
                        counts[0][2]);
            ImGui::Text("Phase 2: %d valid, %d rejected", counts[1][0],
                        counts[1][1] + counts[1][2]);
            if (removed)
                ImGui::Text("%s via %s", verdict, to_string(r.path));
            else
                ImGui::Text("%s: %s", verdict, to_string(r.reason));
            if (v.phase_view() != PhaseView::Inserted)
                ImGui::Text("showing %s", v.phase_view() == PhaseView::Phase1 ? "after Phase 1"
                                                                              : "after Phase 2");
        }
    }
    ImGui::End();
}

} // namespace

void draw_panels(Viewer& v, PanelState& p, Settings& settings, int, int) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, 740), ImGuiCond_FirstUseEver);
    ImGui::Begin("Decimo");
    covered_side(v, true);
    file_section(v, p, settings);
    decimation_section(v, p);
    view_section(v, p, settings);
    selection_section(v, p);
    inspect_section(v, p);
    ImGui::Separator();
    ImGui::TextWrapped("%s", v.status.c_str());
    ImGui::End();
    stats_window(v, p);
}

} // namespace decimo::view
