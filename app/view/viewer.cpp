#include "viewer.hpp"

#include "framing.hpp"
#include "geometry/surface_distance.hpp"
#include "heat_map.hpp"
#include "io/input_error.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

namespace decimo::view {

namespace {

double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

const render::Color kSelected = {1.0f, 0.55f, 0.0f, 1};
const render::Color kFrozen = {0.0f, 0.65f, 0.75f, 1};
const render::Color kRegion = {0.55f, 0.2f, 0.75f, 1};

bool inside_polygon(const std::vector<glm::dvec2>& poly, double x, double y) {
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        if ((poly[i].y > y) != (poly[j].y > y) &&
            x < (poly[j].x - poly[i].x) * (y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
            in = !in;
    }
    return in;
}

} // namespace

bool Viewer::open(const std::string& path, std::string& error) {
    cancel_load();
    finish_loader();
    std::unique_ptr<SurfaceMesh> fresh;
    std::unique_ptr<TetMesh> fresh_volume;
    try {
        if (is_volume_path(path))
            fresh_volume = std::make_unique<TetMesh>(load_volume(path));
        else
            fresh = std::make_unique<SurfaceMesh>(load_surface(path));
    } catch (const InputError& e) {
        error = e.what();
        status = error;
        return false;
    }
    install(std::move(fresh), std::move(fresh_volume), path);
    return true;
}

void Viewer::open_async(const std::string& path) {
    cancel_load();
    finish_loader();
    load_progress_ = std::make_unique<LoadProgress>();
    load_done_ = false;
    loading_ = true;
    loading_path_ = path;
    status = "opening " + path;
    loader_ = std::thread([this, path, progress = load_progress_.get()] {
        ReportLoadProgress report(*progress);
        try {
            // The copy kept for reset and compare is made here too: on a 2M-triangle mesh
            // it would hold the window up for a good fraction of a second.
            if (is_volume_path(path)) {
                loaded_volume_ = std::make_unique<TetMesh>(load_volume(path));
                loaded_volume_original_ = std::make_unique<TetMesh>(*loaded_volume_);
            } else {
                loaded_ = std::make_unique<SurfaceMesh>(load_surface(path));
                loaded_original_ = std::make_unique<SurfaceMesh>(*loaded_);
            }
        } catch (const LoadCancelled&) {
            load_error_.clear();
        } catch (const std::exception& e) { // InputError, or memory for a huge file
            load_error_ = e.what();
        }
        load_done_ = true;
        if (on_worker_done) on_worker_done();
    });
}

void Viewer::finish_loader() {
    if (loader_.joinable()) loader_.join();
    loaded_.reset(), loaded_volume_.reset();
    loaded_original_.reset(), loaded_volume_original_.reset();
    load_error_.clear();
}

void Viewer::cancel_load() {
    if (!loading_) return;
    // The worker stops at its next check (a chunk of the file, or a stage) and its result
    // is dropped; the window goes back to the current mesh now.
    load_progress_->cancel = true;
    loading_ = false;
    status = "cancelled opening " + loading_path_;
}

bool Viewer::poll_load(std::string& error) {
    if (!loading_ && load_done_ && loader_.joinable()) finish_loader(); // a cancelled load ended
    if (!loading_ || !load_done_) return false;
    loader_.join();
    loading_ = false;
    if (!load_error_.empty() || (!loaded_ && !loaded_volume_)) {
        error = status = load_error_.empty() ? "cancelled opening " + loading_path_ : load_error_;
        finish_loader();
        return true;
    }
    install(std::move(loaded_), std::move(loaded_volume_), loading_path_);
    original_ = std::move(loaded_original_);
    volume_original_ = std::move(loaded_volume_original_);
    error.clear();
    return true;
}

void Viewer::install(std::unique_ptr<SurfaceMesh> fresh, std::unique_ptr<TetMesh> fresh_volume,
                     const std::string& path) {
    stop_run();
    mesh_ = std::move(fresh);
    volume_ = std::move(fresh_volume);
    // open_async's worker made these copies already and puts them in place after this.
    if (!loaded_original_ && !loaded_volume_original_) {
        original_ = mesh_ ? std::make_unique<SurfaceMesh>(*mesh_) : nullptr;
        volume_original_ = volume_ ? std::make_unique<TetMesh>(*volume_) : nullptr;
    }
    decimator_.reset();
    volume_decimator_.reset();
    path_ = path;
    regions.clear();
    selected_.clear();
    initial_vertices_ = mesh_ ? static_cast<long long>(mesh_->mesh.n_vertices())
                              : static_cast<long long>(volume_->vertex_count());
    apply_options();
    has_record_ = false;
    freeze_shown_ = false;
    preview_vertex_ = -1;
    running_ = false;
    scene_dirty_ = mesh_full_dirty_ = true;
    meta_.lo = meta_.hi = {0, 0, 0};
    before_step_zoom_.reset();
    original_uploaded_ = false;
    original_bvh_.reset();
    fit_pending_ = Fit::ThreeQuarter; // on the next draw, when the scene's box is known
    status = "opened " + path;
}

void Viewer::apply_options() {
    stop_run();
    mesh_full_dirty_ = true; // a new decimator does not know what the old one changed
    // Parallel rounds keep no undo history (their parts would have to record one each).
    // Volumes have no greedy rounds.
    const bool parallel = options.order == Order::Rounds ||
                          (!volume_ && options.order == Order::Priority && options.threads > 0);
    options.keep_history = !parallel;
    options.report_changes = true;
    // One core is left to drawing.
    if (parallel && options.threads <= 0)
        options.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
    options.regions = regions;
    // Options the mesh refuses (a surface criterion left from the last mesh, scalar
    // without a field, an order tets do not have, original in rounds) give way to the
    // default criterion and order; the status line says why.
    auto make = [&] {
        if (volume_)
            volume_decimator_ = std::make_unique<VolumeDecimator>(*volume_, options);
        else if (mesh_)
            decimator_ = std::make_unique<SurfaceDecimator>(*mesh_, options);
    };
    try {
        make();
    } catch (const std::exception& e) {
        status = e.what();
        options.criterion.clear();
        options.order = Order::Queue;
        options.threads = 0;
        options.keep_history = true;
        make();
    }
}

void Viewer::after_change() {
    freeze_shown_ = false;
    preview_vertex_ = -1;
    scene_dirty_ = true;
}

const DecimateStats* Viewer::live_stats() {
    if (volume_decimator_) return &volume_decimator_->stats();
    if (decimator_) return &decimator_->stats();
    return nullptr;
}

const DecimateStats* Viewer::stats() {
    return worker_.joinable() ? &stats_copy_ : live_stats();
}

long long Viewer::live_vertex_count() const {
    if (volume_decimator_) return volume_decimator_->vertex_count();
    if (decimator_) return decimator_->vertex_count();
    return 0;
}

long long Viewer::vertex_count() const {
    return worker_.joinable() ? vertex_count_copy_ : live_vertex_count();
}

void Viewer::lock_for_main(std::unique_lock<std::mutex>& lock) {
    // The worker re-locks at once after each batch; this flag makes it step aside.
    main_waiting_ = true;
    lock.lock();
    main_waiting_ = false;
}

void Viewer::start_run(long long target_vertices) {
    if (running_ || !has_mesh()) return;
    if (preview_vertex_ >= 0) discard_preview();
    running_ = true;
    run_target_ = target_vertices;
    leave_step_zoom();
    worker_done_ = false; // also for stepped runs, which the frame pacer asks about
    // The first picture of the run's progress comes a rebuild interval in (ten times what
    // the last rebuild cost, so that redrawing takes at most a tenth of the run): redrawing
    // the mesh as the run starts would only compete with it, and a short run needs none.
    last_rebuild_ = now_seconds();
    if (steps_per_frame > 0 || !live_stats()) return; // stepped by run_slice
    stats_copy_ = *live_stats();
    vertex_count_copy_ = live_vertex_count();
    stop_request_ = false;
    // Before the worker exists, so the main thread never waits for a round's lock.
    worker_in_rounds_ =
        decimator_ ? decimator_->rounds_pending() : volume_decimator_->rounds_pending();
    rounds_vertex_count_ = vertex_count_copy_;
    // A run on more threads than one leaves the cores to the scheduler: its own threads
    // (oneTBB's) already leave one core to drawing.
    split_cores_ = !worker_in_rounds_ || options.threads <= 1;
    worker_ = std::thread(&Viewer::run_worker, this);
}

bool Viewer::run_batch(double seconds) {
    // Between rounds: the count for the window, and the Stop button's request.
    auto between_rounds = [this] {
        rounds_vertex_count_ = live_vertex_count();
        return !stop_request_;
    };
    return decimator_ ? decimator_->run_for(seconds, run_target_, between_rounds)
                      : volume_decimator_->run_for(seconds, run_target_, between_rounds);
}

void Viewer::run_worker() {
    if (split_cores_) keep_others_off_this_core(affinity_);
    // Batches of about a millisecond, so the main thread waits at most that long.
    bool finished = false;
    while (!finished && !stop_request_) {
        while (main_waiting_)
            std::this_thread::yield();
        std::lock_guard<std::mutex> lock(mutex_);
        finished = run_batch(0.001);
        worker_in_rounds_ = false; // the first batch made them all
    }
    worker_done_ = true;
    if (finished && on_worker_done) on_worker_done();
}

void Viewer::stop_run() {
    if (worker_.joinable()) {
        stop_request_ = true;
        worker_.join();
        restore_affinity(affinity_);
    }
    if (!running_) return;
    running_ = false;
    has_record_ = false;
    after_change();
}

void Viewer::reset() {
    stop_run();
    if (volume_original_) {
        volume_ = std::make_unique<TetMesh>(*volume_original_);
        apply_options();
        has_record_ = false;
        running_ = false;
        after_change();
        status = "reset to the loaded mesh";
        return;
    }
    if (!original_) return;
    mesh_ = std::make_unique<SurfaceMesh>(*original_);
    apply_options();
    has_record_ = false;
    running_ = false;
    after_change();
    status = "reset to the loaded mesh";
}

bool Viewer::step() {
    stop_run();
    if (!decimator_ && !volume_decimator_) return false;
    Outcome o = volume_decimator_ ? volume_decimator_->step(&record_) : decimator_->step(&record_);
    has_record_ = o != Outcome::Finished;
    phase_view_ = PhaseView::Inserted;
    after_change();
    if (o == Outcome::Finished) status = "finished: no candidate left or target reached";
    return o != Outcome::Finished;
}

void Viewer::phase_step() {
    stop_run();
    if (!decimator_ && !volume_decimator_) return;
    if (has_record_ && freeze_shown_ && phase_view_ == PhaseView::Phase1) {
        phase_view_ = PhaseView::Phase2;
    } else if (has_record_ && freeze_shown_ && phase_view_ == PhaseView::Phase2) {
        phase_view_ = PhaseView::Inserted;
        freeze_shown_ = false; // now show the mesh with the new triangles
    } else {
        if (!step()) return;
        // Surfaces keep the mesh from before the removal on screen for Phase 1 and Phase 2
        // (its changed faces stay marked in face_dirty_); volumes redraw.
        freeze_shown_ = true;
        phase_view_ = PhaseView::Phase1;
        if (follow_steps) zoom_to_step();
    }
    scene_dirty_ = true;
}

void Viewer::run_slice(double budget) {
    if (!running_ || !live_stats()) return;
    bool finished = false;
    if (worker_.joinable() && worker_in_rounds_) {
        vertex_count_copy_ = rounds_vertex_count_; // the rounds hold the mesh
    } else if (worker_.joinable()) {
        finished = worker_done_;
        std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
        lock_for_main(lock);
        stats_copy_ = *live_stats();
        vertex_count_copy_ = live_vertex_count();
        take_changed_faces(); // keeps the decimator's list short between scene rebuilds
        lock.unlock();
        mark_changed_faces(); // tens of thousands of scattered writes: not under the lock
    } else if (steps_per_frame > 0) {
        for (int done = 0; done < steps_per_frame && !finished; ++done)
            finished = live_vertex_count() <= run_target_ ||
                       (volume_decimator_ ? volume_decimator_->step(nullptr)
                                          : decimator_->step(nullptr)) == Outcome::Finished;
    } else {
        finished = run_batch(budget);
    }
    if (finished) {
        if (worker_.joinable()) worker_.join();
        restore_affinity(affinity_);
        running_ = false;
        status = "run finished";
        if (!mesh_in_view()) fit_pending_ = Fit::Keep; // the mesh shrank out of the frame
    }
    has_record_ = false;
    after_change();
}

bool Viewer::undo() {
    stop_run();
    if (volume_decimator_) {
        if (!volume_decimator_->undo()) return false;
        has_record_ = false;
        after_change();
        return true;
    }
    if (!decimator_ || !decimator_->undo()) return false;
    has_record_ = false;
    after_change();
    return true;
}

bool Viewer::redo() {
    stop_run();
    if (volume_decimator_) {
        if (!volume_decimator_->redo()) return false;
        has_record_ = false;
        after_change();
        return true;
    }
    if (!decimator_ || !decimator_->redo()) return false;
    has_record_ = false;
    after_change();
    return true;
}

void Viewer::project_all(int width, int height) {
    // Pixel position and distance along the view direction of every vertex, for picking
    // and selection; the distance is compared with the depth buffer's, linearized.
    projected_.resize(shown_points_.size());
    matrices_ = render::centred_matrices(orbit.camera(), meta_, double(width) / height);
    glm::dvec3 o = render::scene_origin(meta_);
    glm::dmat4 vp(matrices_.view_projection), view(matrices_.view);
    for (size_t i = 0; i < shown_points_.size(); ++i) {
        const Vec3d& p = shown_points_[i];
        glm::dvec4 q(p.x - o.x, p.y - o.y, p.z - o.z, 1.0);
        glm::dvec4 c = vp * q;
        double distance = -(view * q).z; // the camera looks down -z
        projected_[i] = {view_x0_ + (c.x / c.w + 1) * 0.5 * width, (1 - c.y / c.w) * 0.5 * height,
                         distance};
    }
}

bool Viewer::visible_at(const glm::dvec3& projected) const {
    if (depth_.empty()) return true; // planar: everything is visible
    int px = int(projected.x) - view_x0_, py = height_ - 1 - int(projected.y);
    if (px < 0 || py < 0 || px >= width_ || py >= height_) return false;
    // On the drawn surface at its pixel: not behind it (hidden, back-facing) and not in front
    // of it (cut away in a volume's cut view). Tolerance: 1% of the scene's size.
    double drawn = matrices_.distance_at_depth(depth_[size_t(py) * width_ + px]);
    double size =
        std::hypot(meta_.hi.x - meta_.lo.x, meta_.hi.y - meta_.lo.y, meta_.hi.z - meta_.lo.z);
    return std::fabs(projected.z - drawn) <= 0.01 * size;
}

int Viewer::pick(double x, double y, double radius) {
    update_picking();
    int best = -1;
    double best_d = radius * radius;
    for (size_t i = 0; i < projected_.size(); ++i) {
        double dx = projected_[i].x - x, dy = projected_[i].y - y;
        double d = dx * dx + dy * dy;
        if (d > best_d) continue;
        if (!visible_at(projected_[i])) continue;
        if (!vertex_alive(int(i))) continue;
        best_d = d;
        best = int(i);
    }
    return best;
}

void Viewer::preview(int v) {
    stop_run();
    if ((!decimator_ && !volume_decimator_) || v < 0) return;
    Reason r = volume_decimator_ ? volume_decimator_->preview(v, record_)
                                 : decimator_->preview(v, record_);
    has_record_ = true;
    phase_view_ = PhaseView::Phase2;
    preview_vertex_ = v;
    status =
        "preview of vertex " + std::to_string(v) + ": " +
        (r == Reason::None ? std::string("can be removed (") + to_string(record_.path) + " path)"
                           : std::string("kept: ") + to_string(r));
    scene_dirty_ = true;
}

void Viewer::commit_preview() {
    stop_run();
    if ((!decimator_ && !volume_decimator_) || preview_vertex_ < 0) return;
    int v = preview_vertex_;
    Reason r = volume_decimator_ ? volume_decimator_->remove(v, &record_)
                                 : decimator_->remove(v, &record_);
    status = r == Reason::None ? "removed vertex " + std::to_string(v)
                               : std::string("not removed: ") + to_string(r);
    has_record_ = r == Reason::None;
    phase_view_ = PhaseView::Inserted;
    after_change();
}

void Viewer::discard_preview() {
    preview_vertex_ = -1;
    has_record_ = false;
    scene_dirty_ = true;
}

void Viewer::select_polygon(const std::vector<glm::dvec2>& poly, bool add) {
    stop_run();
    if (poly.size() < 3) return;
    update_picking();
    if (!add) selected_.clear();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (auto& p : poly)
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
    for (size_t i = 0; i < projected_.size(); ++i) {
        const auto& q = projected_[i];
        if (q.x < x0 || q.x > x1 || q.y < y0 || q.y > y1 || !inside_polygon(poly, q.x, q.y))
            continue;
        if (!visible_at(q)) continue;
        if (!vertex_alive(int(i))) continue;
        selected_.push_back(int(i));
    }
    std::sort(selected_.begin(), selected_.end());
    selected_.erase(std::unique(selected_.begin(), selected_.end()), selected_.end());
    status = std::to_string(selected_.size()) + " vertices selected";
    scene_dirty_ = true;
}

void Viewer::select_rect(double x0, double y0, double x1, double y1, bool add) {
    stop_run();
    select_polygon({{std::min(x0, x1), std::min(y0, y1)},
                    {std::max(x0, x1), std::min(y0, y1)},
                    {std::max(x0, x1), std::max(y0, y1)},
                    {std::min(x0, x1), std::max(y0, y1)}},
                   add);
}

void Viewer::select_brush(double x, double y, double r) {
    stop_run();
    // A brush paints: it always adds to the selection.
    std::vector<glm::dvec2> circle;
    for (int k = 0; k < 24; ++k)
        circle.push_back({x + r * std::cos(k * M_PI / 12), y + r * std::sin(k * M_PI / 12)});
    select_polygon(circle, true);
}

bool Viewer::add_region(const std::string& criterion, double tolerance, bool frozen) {
    stop_run();
    if (selected_.empty()) {
        status = "select vertices first";
        return false;
    }
    Region g;
    g.name = "region " + std::to_string(regions.size() + 1);
    g.frozen = frozen;
    if (!frozen) {
        g.criterion = criterion;
        g.tolerance = tolerance;
    }
    // The selection as picked, or the box / sphere around it (which then also catches
    // vertices hidden behind, and is what a CAD user expects to hand to the CLI).
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int id : selected_) {
        const Vec3d p = point_of(id);
        lo = glm::min(lo, glm::dvec3(p.x, p.y, p.z));
        hi = glm::max(hi, glm::dvec3(p.x, p.y, p.z));
    }
    switch (region_shape) {
    case Region::Shape::Vertices:
        g.shape = Region::Shape::Vertices, g.vertices = selected_;
        break;
    case Region::Shape::Box:
        g.shape = Region::Shape::Box;
        g.lo = {lo.x, lo.y, lo.z};
        g.hi = {hi.x, hi.y, hi.z};
        break;
    case Region::Shape::Sphere: {
        g.shape = Region::Shape::Sphere;
        glm::dvec3 c = (lo + hi) * 0.5;
        g.centre = {c.x, c.y, c.z};
        g.radius = 0.5 * glm::length(hi - lo);
        break;
    }
    }
    regions.push_back(g);
    const size_t n = selected_.size();
    selected_.clear();
    apply_options();
    scene_dirty_ = true;
    status = g.name + ": " + std::to_string(n) + " selected vertices, " +
             (frozen ? "frozen" : criterion);
    return true;
}

bool Viewer::save_regions(const std::string& path, std::string& error) const {
    try {
        write_atomically(path, regions_to_json(regions));
        return true;
    } catch (const InputError& e) {
        error = e.what();
        return false;
    }
}

bool Viewer::load_regions(const std::string& path, std::string& error) {
    stop_run();
    try {
        regions = decimo::load_regions(path);
    } catch (const InputError& e) {
        error = e.what();
        return false;
    }
    apply_options();
    scene_dirty_ = true;
    return true;
}

bool Viewer::save(const std::string& path, std::string& error) const {
    if (!mesh_ && !volume_) return false;
    try {
        if (volume_)
            save_volume(*volume_, path);
        else
            save_surface(*mesh_, path);
        return true;
    } catch (const InputError& e) {
        error = e.what();
        return false;
    }
}

bool Viewer::save_screenshot(const std::string& path, int width, int height,
                             std::string& error) const {
    std::vector<uint8_t> px(static_cast<size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    for (size_t i = 3; i < px.size(); i += 4)
        px[i] = 255;
    try {
        render::write_png(path, width, height, px);
        return true;
    } catch (const InputError& e) {
        error = e.what();
        return false;
    }
}

void Viewer::fit_view(int width, int height) {
    width_ = width, height_ = height;
    before_step_zoom_.reset();
    fit_pending_ = Fit::Keep;
}

void Viewer::set_up_axis(int choice) {
    up_choice_ = choice;
    before_step_zoom_.reset();
    fit_pending_ = Fit::ThreeQuarter;
}

void Viewer::fit_now(int width, int height) {
    if (worker_in_rounds_) return; // it reads the mesh: when the rounds end
    orbit.planar = meta_.planar;
    orbit.up_axis = up_choice_ ? up_choice_ : render::detect_up_axis(meta_.lo, meta_.hi);
    render::Camera view = orbit.camera();
    if (fit_pending_ == Fit::ThreeQuarter && !meta_.planar) {
        view.eye = view.target + render::three_quarter_direction(orbit.up_axis);
        view.up = render::up_vector(orbit.up_axis);
    }
    // A volume's cut faces the eye (and, in a fresh view, goes across its thinnest extent).
    if (volume_ && clip.axis >= 0) {
        const glm::dvec3 d = view.eye - view.target;
        if (fit_pending_ == Fit::ThreeQuarter)
            clip = render::default_clip(meta_.lo, meta_.hi, {d.x, d.y, d.z});
        else
            render::face_cut_to(clip, {d.x, d.y, d.z});
        mark_dirty();
    }
    std::vector<Vec3d> points;
    {
        std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
        if (worker_.joinable()) lock_for_main(lock);
        for (int id : selected_)
            if (vertex_alive(id)) points.push_back(point_of(id));
        // A cut-open volume shows the tets on its kept side only: frame those.
        if (points.empty() && volume_) points = render::points_shown(*volume_, clip);
        if (points.empty() && mesh_)
            for (int id = 0; id < static_cast<int>(mesh_->mesh.n_vertices()); ++id)
                if (vertex_alive(id)) points.push_back(point_of(id));
    }
    fit_pending_ = Fit::None;
    if (points.empty()) return;
    frame(points, view, 0.06, width, height);
}

void Viewer::frame(const std::vector<Vec3d>& points, const render::Camera& view, double margin,
                   int width, int height) {
    // Framed in the strip between the panels, then slid so that strip is its centre (in
    // compare, each view is already a half of that strip).
    const double shown = compare ? 1.0 : std::max(0.3, 1.0 - covered_left - covered_right);
    orbit.set(render::frame_points(points, view, shown * width / height, margin));
    if (!compare) orbit.pan(0.5 * (covered_left - covered_right) * width, 0, height);
    projection_dirty_ = true;
}

void Viewer::leave_step_zoom() {
    if (before_step_zoom_) orbit = *before_step_zoom_;
    before_step_zoom_.reset();
}

bool Viewer::mesh_in_view() const {
    // Any vertex inside the free part of the window, in front of the eye.
    const render::Matrices m =
        render::centred_matrices(orbit.camera(), meta_, double(width_) / height_);
    const glm::dvec3 o = render::scene_origin(meta_);
    const glm::dmat4 vp(m.view_projection);
    for (size_t id = 0; id < shown_points_.size(); ++id) {
        if (!vertex_alive(static_cast<int>(id))) continue;
        const Vec3d& p = shown_points_[id];
        const glm::dvec4 c = vp * glm::dvec4(p.x - o.x, p.y - o.y, p.z - o.z, 1.0);
        if (c.w <= 0) continue;
        const double x = c.x / c.w, y = c.y / c.w;
        const double x0 = compare ? -1 : 2 * covered_left - 1,
                     x1 = compare ? 1 : 1 - 2 * covered_right;
        if (x > x0 && x < x1 && y > -1 && y < 1) return true;
    }
    return false;
}

void Viewer::zoom_to_step() {
    if (!has_record_ || record_.loop_positions.empty()) return;
    if (!before_step_zoom_) before_step_zoom_ = orbit;
    // The loop and the candidate, framed like the snapshot of a step (scene.cpp): a surface
    // seen along its average plane's normal, a volume from where the camera is.
    std::vector<Vec3d> points = record_.loop_positions;
    points.push_back(record_.candidate_position);
    render::Camera view = orbit.camera();
    const Vec3d& n = record_.plane_normal;
    const bool surface = !volume_ && !orbit.planar && (n.x != 0 || n.y != 0 || n.z != 0);
    if (surface) {
        view.eye = view.target + glm::dvec3(n.x, n.y, n.z);
        view.up = render::up_vector(orbit.up_axis);
    }
    frame(points, view, surface ? 0.45 : 0.12, width_, height_);
}

void Viewer::hover(double x, double y) {
    int found = -1;
    if (has_record_ && record_.vertices_per_simplex == 3 && scene_options.overlays.circles) {
        const render::Camera cam = orbit.camera();
        const size_t n = record_.local_simplices.size() / 3;
        for (size_t t = 0; t < n && found < 0; ++t) {
            glm::dvec2 q[3];
            for (int k = 0; k < 3; ++k)
                q[k] =
                    render::to_pixel(cam, meta_, width_, height_,
                                     record_.loop_positions[record_.local_simplices[3 * t + k]]) +
                    glm::dvec2(view_x0_, 0);
            // Inside when on the same side of all three edges, either orientation.
            auto side = [&](const glm::dvec2& a, const glm::dvec2& b) {
                return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
            };
            const double s0 = side(q[0], q[1]), s1 = side(q[1], q[2]), s2 = side(q[2], q[0]);
            if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
                found = static_cast<int>(t);
        }
    }
    if (found != hovered_) hovered_ = found, scene_dirty_ = true;
}

void Viewer::update_picking() {
    // The scene target still holds the last image drawn, so its depth matches the camera.
    if (projection_dirty_) project_all(width_, height_);
    projection_dirty_ = false;
    if (!depth_dirty_) return;
    depth_dirty_ = false;
    if (meta_.planar)
        depth_.clear(); // everything on a plane is visible
    else
        renderer_.read_depth(width_, height_, depth_);
}

bool Viewer::vertex_alive(int id) const {
    if (volume_)
        return id >= 0 && id < static_cast<int>(volume_->vertex_tet.size()) &&
               volume_->vertex_tet[id] >= 0;
    if (!mesh_ || id < 0 || id >= static_cast<int>(mesh_->mesh.n_vertices())) return false;
    return !mesh_->mesh.status(TriMesh::VertexHandle(id)).deleted();
}

Vec3d Viewer::point_of(int id) const {
    if (volume_) return volume_->points[id];
    const Vec3& p = mesh_->mesh.point(TriMesh::VertexHandle(id));
    return {p[0], p[1], p[2]};
}

void Viewer::take_changed_faces() {
    if (!decimator_ || !mesh_) return;
    bool structural = false;
    decimator_->take_changed_faces(changed_faces_, structural);
    structural_pending_ = structural_pending_ || structural;
    faces_in_mesh_ = mesh_->mesh.n_faces();
}

void Viewer::mark_changed_faces() {
    face_dirty_.resize(faces_in_mesh_, 0);
    for (int f : changed_faces_)
        if (f < static_cast<int>(face_dirty_.size())) face_dirty_[f] = 1;
    changed_faces_.clear();
}

bool Viewer::capture_surface() {
    // The mesh buffer holds the alive faces in face-index order, one slot each, so a
    // removal changes a handful of slots and only those are re-sent: its reused faces in
    // place, its deleted ones collapsed to a point. Faces that have no slot (appended or
    // re-created: undo, boundary removals), view changes, and a buffer that is mostly
    // collapsed slots (after a long run every frame would still draw them all) rebuild it.
    // This part reads the mesh (under the run's lock); build_surface_scene does the rest.
    const TriMesh& tm = mesh_->mesh;
    take_changed_faces();
    mark_changed_faces();
    const bool structural = structural_pending_;
    structural_pending_ = false;
    auto ids_of = [&](int f, int* out) {
        int k = 0;
        for (auto v : tm.fv_range(TriMesh::FaceHandle(f)))
            out[k++] = v.idx();
    };
    auto alive = [&](int f) { return !tm.status(TriMesh::FaceHandle(f)).deleted(); };
    auto rebuild_all = [&] {
        shown_points_.resize(tm.n_vertices());
        for (size_t v = 0; v < tm.n_vertices(); ++v) {
            const Vec3& p = tm.point(TriMesh::VertexHandle(static_cast<int>(v)));
            shown_points_[v] = {p[0], p[1], p[2]};
        }
        shown_faces_.clear();
        slot_of_face_.assign(tm.n_faces(), -1);
        for (size_t f = 0; f < tm.n_faces(); ++f) {
            if (!alive(static_cast<int>(f))) continue;
            slot_of_face_[f] = static_cast<int>(shown_faces_.size() / 3);
            shown_faces_.resize(shown_faces_.size() + 3);
            ids_of(static_cast<int>(f), &shown_faces_[shown_faces_.size() - 3]);
        }
        // Faces kept beside the mesh (non-manifold input) never change: drawn after the rest.
        for (const auto& t : mesh_->side_faces)
            shown_faces_.insert(shown_faces_.end(), t.begin(), t.end());
        slots_alive_ = shown_faces_.size() / 3;
        std::fill(face_dirty_.begin(), face_dirty_.end(), 0);
        mesh_full_dirty_ = false;
        pending_faces_.clear();
        pending_ids_.clear();
        return true;
    };
    pending_faces_.clear();
    pending_ids_.clear();
    if (mesh_full_dirty_ || structural || tm.n_faces() != slot_of_face_.size())
        return rebuild_all();
    if (freeze_shown_) return false; // a frozen view keeps its picture and the marks for later
    // The marks, scanned in order: slots follow face order, so these come sorted.
    for (size_t f = 0; f < face_dirty_.size(); ++f) {
        if (!face_dirty_[f]) continue;
        face_dirty_[f] = 0;
        int& slot = slot_of_face_[f];
        const bool is_alive = alive(static_cast<int>(f));
        if (slot < 0 && is_alive) return rebuild_all(); // a face with no slot yet
        if (slot < 0) continue;                         // deleted before it was ever shown
        pending_faces_.push_back(slot);
        int ids[3] = {0, 0, 0};
        if (is_alive) {
            ids_of(static_cast<int>(f), ids);
        } else {
            slot = -1;
            --slots_alive_;
        }
        pending_ids_.insert(pending_ids_.end(), ids, ids + 3);
    }
    return 2 * slots_alive_ < shown_faces_.size() / 3 ? rebuild_all() : false;
}

void Viewer::build_surface_scene(bool full, const render::SceneOptions& so, render::Scene& s) {
    const bool planar = mesh_->kind == MeshKind::Planar;
    const StepRecord* rec = has_record_ ? &record_ : nullptr;
    if (full) {
        s = render::build_scene(shown_points_, shown_faces_, planar, rec, so);
        mesh_color_ =
            s.triangle_colors.empty() ? render::Color{1, 1, 1, 1} : s.triangle_colors.front();
        if (error_map) add_error_map(s);
        return;
    }
    // Consecutive slots go in one call.
    render::Scene run;
    for (size_t i = 0; i < pending_faces_.size();) {
        size_t j = i;
        run.triangles.clear();
        run.triangle_colors.clear();
        while (j < pending_faces_.size() && pending_faces_[j] == pending_faces_[i] + int(j - i)) {
            for (int k = 0; k < 3; ++k)
                run.triangles.push_back(shown_points_[pending_ids_[3 * j + k]]);
            run.triangle_colors.push_back(mesh_color_);
            ++j;
        }
        run.overlay_triangles_begin = j - i;
        renderer_.update_mesh_triangles(run, static_cast<size_t>(pending_faces_[i]), j - i);
        i = j;
    }
    // Overlays only; the mesh part of this scene is empty.
    static const std::vector<Vec3d> no_points;
    static const std::vector<int> no_faces;
    s = render::build_scene(no_points, no_faces, planar, rec, so);
}

void Viewer::add_error_map(render::Scene& s) {
    if (!original_bvh_) {
        const TriangleSurface o = triangle_surface(*original_);
        original_diagonal_ = bounding_box_diagonal(o.points);
        original_bvh_ = std::make_unique<TriangleBvh>(o.points, o.triangles);
    }
    TriangleSurface now;
    now.points = shown_points_;
    for (size_t f = 0; f + 2 < shown_faces_.size(); f += 3)
        now.triangles.push_back({shown_faces_[f], shown_faces_[f + 1], shown_faces_[f + 2]});
    render::apply_heat_map(s, triangle_distances(now, *original_bvh_), original_diagonal_,
                           "distance to the loaded surface");
    legend_title_ = s.legend_title;
    legend_ = s.legend;
}

void Viewer::draw(int width, int height) {
    if (!renderer_ready_) {
        std::string err;
        renderer_ready_ = renderer_.init(err);
        if (!renderer_ready_) status = err;
        // Slower than 30 fps: a pan slides the last image until the camera rests.
        renderer_.slide_pans_slower_than = 1.0 / 30;
    }
    // Compare: the part of the window the panels leave free is split in two, the loaded mesh
    // on the left and the current one on the right (picking and fitting see that half).
    const int free_x0 = static_cast<int>(covered_left * width);
    const int free_w = std::max(2, static_cast<int>((1 - covered_left - covered_right) * width));
    const int original_x0 = free_x0;
    const render::Color bg = render::background_color(scene_options.dark);
    if (compare || !has_mesh() || !renderer_ready_) { // what no view covers
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        glClearColor(bg[0], bg[1], bg[2], 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    if (compare) width = free_w / 2;
    view_x0_ = compare ? free_x0 + free_w - width : 0;
    width_ = width, height_ = height;
    if (!has_mesh() || !renderer_ready_) return;
    const double t = now_seconds();
    // While running, rebuild at most every 0.25 s and never more than a tenth of the time,
    // so decimation keeps the frame.
    bool scene_rebuilt = false;
    // The rounds of a parallel run hold the mesh: the picture waits for their end.
    if (scene_dirty_ && !worker_in_rounds_ &&
        (!running_ || t - last_rebuild_ > std::max(0.25, 10 * rebuild_cost_))) {
        scene_rebuilt = true;
        render::SceneOptions so = scene_options;
        so.focus = false;
        so.hovered_simplex = hovered_;
        so.overlays.phase = phase_view_ == PhaseView::Phase1 ? 1 : 2;
        render::Scene s;
        bool full = true;
        std::vector<render::ScenePoint> marks; // selection and regions as coloured points
        {
            // What reads the mesh holds the run's lock; building and uploading do not.
            std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
            if (worker_.joinable()) lock_for_main(lock);
            if (volume_) {
                shown_points_ =
                    volume_->points; // picking and selection (hidden ones fail the depth test)
                s = render::build_volume_scene(*volume_, has_record_ ? &record_ : nullptr, so, clip,
                                               coloring);
                legend_title_ = s.legend_title;
                legend_ = s.legend;
            } else {
                // The heat map colours every triangle from its distance: no partial sends.
                if (error_map) mesh_full_dirty_ = true;
                full = capture_surface();
                if (!error_map) legend_title_.clear(), legend_.clear();
            }
            if (show_selection)
                for (int id : selected_)
                    marks.push_back({point_of(id), kSelected, 3.0f});
            for (const auto& g : regions) {
                if (g.hidden) continue;
                const render::Color c = g.frozen ? kFrozen : kRegion;
                if (g.shape == Region::Shape::Vertices) {
                    for (int id : g.vertices)
                        if (vertex_alive(id)) marks.push_back({point_of(id), c, 2.5f});
                    continue;
                }
                for (int id = 0; id < static_cast<int>(shown_points_.size());
                     ++id) // what a box or sphere holds
                    if (vertex_alive(id) && g.contains(id, point_of(id)))
                        marks.push_back({point_of(id), c, 2.5f});
            }
        }
        if (!volume_) build_surface_scene(full, so, s);
        s.points.insert(s.points.end(), marks.begin(), marks.end());
        s.labels.clear(); // the panels say it
        s.swatches.clear();
        if (full) {
            renderer_.upload(s);
            meta_.planar = s.planar;
            meta_.lo = s.lo;
            meta_.hi = s.hi;
        } else {
            renderer_.upload_overlays(s);
        }
        scene_dirty_ = false;
        last_rebuild_ = t;
        projection_dirty_ = true;
    }
    if (fit_pending_ != Fit::None) fit_now(width, height);
    if (compare != compare_shown_) {
        compare_shown_ = compare;
        fit_now(width, height); // a view of half the width frames differently
    }
    // A volume's cut turns to face the eye as the camera orbits round it.
    if (volume_ && clip.axis >= 0) {
        const glm::dvec3 d = orbit.camera().eye - orbit.camera().target;
        if (render::face_cut_to(clip, {d.x, d.y, d.z})) mark_dirty();
    }
    if (renderer_.draw_cached(orbit.camera(), width, height, view_x0_))
        projection_dirty_ = depth_dirty_ = true;
    if (compare) {
        if (!original_uploaded_) {
            render::SceneOptions so = scene_options;
            so.overlays = {};
            render::Scene o;
            if (volume_original_) {
                o = render::build_volume_scene(*volume_original_, nullptr, so, clip, coloring);
            } else {
                std::vector<Vec3d> pts;
                std::vector<int> faces;
                compact_surface(*original_, pts, faces);
                o = render::build_scene(pts, faces, original_->kind == MeshKind::Planar, nullptr,
                                        so);
            }
            o.labels.clear(), o.swatches.clear();
            std::string err;
            if (!original_ready_) original_ready_ = original_renderer_.init(err);
            original_renderer_.upload(o);
            original_uploaded_ = true;
        }
        original_renderer_.draw_cached(orbit.camera(), width, height, original_x0);
    }
    if (scene_rebuilt) rebuild_cost_ = now_seconds() - t;
}

} // namespace decimo::view
