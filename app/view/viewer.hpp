// The viewer's state and everything a user can do to it, independent of ImGui: panels,
// mouse handling and scripts all call these. It owns one mesh, one decimator, one
// renderer and the regions; nothing else of substance.
#pragma once

#include "decimate/decimate_options.hpp"
#include "decimate/regions.hpp"
#include "decimate/step_record.hpp"
#include "decimate/surface_decimator.hpp"
#include "decimate/volume_decimator.hpp"
#include "geometry/triangle_bvh.hpp"
#include "io/load_progress.hpp"
#include "orbit_camera.hpp"
#include "renderer.hpp"
#include "run_affinity.hpp"
#include "scene.hpp"
#include "volume_scene.hpp"

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace decimo::view {

enum class PhaseView { Phase1, Phase2, Inserted };
enum class SelectTool { None, Rect, Lasso, Brush };

class Viewer {
  public:
    Viewer() = default;
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    ~Viewer() {
        stop_run();
        cancel_load();
        finish_loader();
    }

    // Opening: a bad file sets error and leaves the current mesh as it was.
    bool open(const std::string& path, std::string& error);
    // The same on a worker thread: the window stays responsive and shows load_progress();
    // poll_load() (every frame) puts the mesh in place when it is read, cancel_load()
    // abandons it and keeps the current mesh.
    void open_async(const std::string& path);
    bool loading() const { return loading_; }
    const LoadProgress& load_progress() const { return *load_progress_; }
    const std::string& loading_path() const { return loading_path_; }
    void cancel_load();
    // True when a load finished this call (`error` set if it failed).
    bool poll_load(std::string& error);
    bool has_mesh() const { return mesh_ != nullptr || volume_ != nullptr; }
    bool is_volume() const { return volume_ != nullptr; }
    const std::string& path() const { return path_; }

    // Decimation
    void reset();      // back to the loaded mesh
    bool step();       // one candidate; false when finished
    void phase_step(); // Phase 1, then Phase 2, then the inserted triangles
    // A run decimates on a worker thread, so the window keeps its frame rate and the run
    // its speed (2 cores: one decimates, one draws). With steps_per_frame > 0 it steps on
    // the main thread instead, that many per frame, for watching it slowly. A run in
    // parallel rounds (options.order rounds, or priority with options.threads > 0) keeps
    // no undo history; while its rounds last the window shows the mesh as it was and the
    // vertex count, since a round holds the mesh until it ends.
    void start_run(long long target_vertices);
    void stop_run(); // waits for the worker; every editing action calls it first
    bool running() const { return running_; }
    // Called on the worker thread when a run ends by itself, so a window that sleeps
    // between paced frames wakes at once (GLFW: glfwPostEmptyEvent).
    void (*on_worker_done)() = nullptr;
    bool worker_done() const { return worker_done_; }
    void run_slice(double budget_seconds); // every frame: take the worker's progress
    bool undo();
    bool redo();
    // Rebuilds the decimator on the current mesh after options or regions changed.
    void apply_options();

    // Inspection: pick the vertex nearest to a pixel, preview its removal.
    int pick(double x, double y, double radius_pixels);
    void preview(int vertex);
    void commit_preview();
    void discard_preview();

    // The mouse at pixel (x, y): the step's local simplex under it (2D steps) is drawn with
    // its circumcircle whatever the phase shows.
    void hover(double x, double y);
    int hovered_simplex() const { return hovered_; }

    // Selection (screen space, visible vertices only) and regions.
    void select_rect(double x0, double y0, double x1, double y1, bool add);
    void select_polygon(const std::vector<glm::dvec2>& polygon, bool add);
    void select_brush(double x, double y, double radius);
    void clear_selection() { selected_.clear(), scene_dirty_ = true; }
    size_t selection_size() const { return selected_.size(); }
    // A region from the selection: "freeze", or a criterion with its tolerance.
    bool add_region(const std::string& criterion, double tolerance, bool frozen);
    bool save_regions(const std::string& path, std::string& error) const;
    bool load_regions(const std::string& path, std::string& error);

    bool save(const std::string& path, std::string& error) const;
    bool save_screenshot(const std::string& path, int width, int height, std::string& error) const;

    // Drawing: rebuilds the scene when something changed (at most every `interval` while
    // running, so decimation keeps most of the frame), then draws.
    void draw(int width, int height);
    // Frames the selection, or else the whole mesh, between the panels, keeping the
    // direction the camera looks from (framing.hpp).
    void fit_view(int width, int height);
    // Centre and zoom on the last step's loop; the framing from before is kept, and a run
    // returns to it.
    void zoom_to_step();
    // Which axis is up: 0 detected from the mesh's extents when opened, 1 +Y, 2 +Z. A change
    // takes the three-quarter view for the new axis.
    void set_up_axis(int choice);
    int up_choice() const { return up_choice_; }

    // Everything the panels show and change.
    DecimateOptions options;
    render::SceneOptions scene_options;
    OrbitCamera orbit;
    std::vector<Region> regions;
    std::string status;      // last message, shown in the window
    int steps_per_frame = 0; // 0: as many as fit in the frame budget
    bool show_selection = true;
    Region::Shape region_shape = Region::Shape::Vertices; // what add_region makes of a selection
    bool follow_steps = true;                             // phase steps zoom to their loop
    render::ClipPlane clip;       // volumes: where the cut view opens the mesh
    render::TetColoring coloring; // volumes: what the cut faces show
    // Before / after: the loaded mesh drawn in the left half of the window beside the
    // current one, through the same camera; and the current surface coloured by each
    // triangle's distance to the loaded one (render/heat_map.hpp).
    bool compare = false;
    bool error_map = false;
    // Fractions of the window's width the panels cover at the left and right (set by the
    // window each frame), so that fitting centres the mesh in the part that shows.
    double covered_left = 0, covered_right = 0;

    const StepRecord& record() const { return record_; }
    bool has_record() const { return has_record_; }
    // The colouring of the last scene drawn (volumes), for the View panel's legend.
    const std::string& legend_title() const { return legend_title_; }
    const std::vector<render::LegendEntry>& legend() const { return legend_; }
    PhaseView phase_view() const { return phase_view_; }
    int preview_vertex() const { return preview_vertex_; }
    SurfaceDecimator* decimator() { return decimator_.get(); }
    // Whichever decimator is active (surface or volume); null before a mesh is open. While
    // a worker runs, a copy taken at the start of the frame.
    const DecimateStats* stats();
    long long vertex_count() const;
    const SurfaceMesh* mesh() const { return mesh_.get(); }
    long long initial_vertices() const { return initial_vertices_; }
    void mark_dirty() { scene_dirty_ = mesh_full_dirty_ = true, original_uploaded_ = false; }

  private:
    bool run_batch(double seconds); // on the active decimator; true when the run is over
    void run_worker();
    const DecimateStats* live_stats();
    long long live_vertex_count() const;
    void lock_for_main(std::unique_lock<std::mutex>& lock);
    // Projected vertices and the depth buffer, for picking and selection; brought up to
    // date only when one asks, since reading depth back costs an orbiting frame ~5 ms.
    void update_picking();
    void project_all(int width, int height);
    bool visible_at(const glm::dvec3& projected) const;
    void after_change();

    void install(std::unique_ptr<SurfaceMesh> fresh, std::unique_ptr<TetMesh> fresh_volume,
                 const std::string& path);
    // The worker of open_async and what it produced.
    std::thread loader_;
    std::unique_ptr<LoadProgress> load_progress_ = std::make_unique<LoadProgress>();
    std::atomic<bool> load_done_{false};
    bool loading_ = false;
    std::string loading_path_, load_error_;
    std::unique_ptr<SurfaceMesh> loaded_, loaded_original_;
    std::unique_ptr<TetMesh> loaded_volume_, loaded_volume_original_;
    void finish_loader(); // joins the worker, whatever it was doing

    enum class Fit { None, Keep, ThreeQuarter }; // the direction a pending fit looks from
    Fit fit_pending_ = Fit::None;
    void fit_now(int width, int height);
    // Puts the points in the free part of the window, seen as `view` looks.
    void frame(const std::vector<Vec3d>& points, const render::Camera& view, double margin,
               int width, int height);
    int up_choice_ = 0;
    std::optional<OrbitCamera> before_step_zoom_;
    void leave_step_zoom(); // back to the framing from before zoom_to_step, if any
    bool mesh_in_view() const;

    std::unique_ptr<SurfaceMesh> mesh_, original_;
    std::unique_ptr<SurfaceDecimator> decimator_;
    // Volumes: stepping, runs, undo, preview, regions (frozen only) and saving.
    std::unique_ptr<TetMesh> volume_, volume_original_;
    std::unique_ptr<VolumeDecimator> volume_decimator_;
    std::string path_;
    long long initial_vertices_ = 0;
    StepRecord record_;
    bool has_record_ = false;
    std::string legend_title_;
    std::vector<render::LegendEntry> legend_;
    PhaseView phase_view_ = PhaseView::Inserted;
    int preview_vertex_ = -1;
    int hovered_ = -1;
    bool running_ = false;
    long long run_target_ = 0;
    // The worker owns the mesh and decimator while it runs; the main thread takes mutex_
    // to read them (once per frame, and to rebuild the scene).
    std::thread worker_;
    RunAffinity affinity_;    // the worker's core is its own while it runs
    bool split_cores_ = true; // whether it does (a run on one thread)
    std::mutex mutex_;
    std::atomic<bool> stop_request_{false}, worker_done_{false}, main_waiting_{false};
    // Set from the start of a run in parallel rounds until they end; meanwhile the main
    // thread does not wait for the lock (a round can take seconds) and reads the count the
    // worker leaves after each round.
    std::atomic<bool> worker_in_rounds_{false};
    std::atomic<long long> rounds_vertex_count_{0};
    DecimateStats stats_copy_;
    long long vertex_count_copy_ = 0;
    std::vector<int> selected_; // original vertex ids, sorted
    // The decimator's changed faces: taken (under the run's lock), then marked in
    // face_dirty_ (which needs no lock).
    void take_changed_faces();
    void mark_changed_faces();
    size_t faces_in_mesh_ = 0;
    bool capture_surface(); // reads the mesh; true: everything must be re-sent
    void build_surface_scene(bool full, const render::SceneOptions& so, render::Scene& s);
    bool vertex_alive(int id) const;
    Vec3d point_of(int id) const;
    // The surface as uploaded: every vertex position by id, one triangle slot per alive
    // face (in face order), and which slot each face index has (-1: none).
    std::vector<Vec3d> shown_points_;
    std::vector<int> shown_faces_;
    std::vector<int> slot_of_face_;   // sized by the face count when the buffer was built
    size_t slots_alive_ = 0;          // of the shown_faces_.size() / 3 slots
    std::vector<uint8_t> face_dirty_; // per face slot: changed since it was last sent
    std::vector<int> changed_faces_;  // the decimator's list, kept for its capacity
    bool structural_pending_ = false; // faces appended or re-created: send everything
    std::vector<int> pending_faces_;  // changed slots in order, and their vertex ids
    std::vector<int> pending_ids_;
    bool mesh_full_dirty_ = true;
    render::Color mesh_color_{1, 1, 1, 1};
    bool freeze_shown_ = false; // showing Phase 1/2: keep the pre-removal mesh on screen

    render::Renderer renderer_;
    bool renderer_ready_ = false;
    render::Renderer original_renderer_; // the loaded mesh, for compare
    bool original_ready_ = false, original_uploaded_ = false;
    bool compare_shown_ = false; // what the last frame drew, to refit when it changes
    int view_x0_ = 0; // where the current mesh's view starts in the window (compare: right half)
    std::unique_ptr<TriangleBvh> original_bvh_; // built when the error map is first shown
    double original_diagonal_ = 0;
    void add_error_map(render::Scene& s);
    render::Scene meta_; // bounds etc. of the uploaded scene (no geometry)
    bool scene_dirty_ = true;
    double last_rebuild_ = 0, rebuild_cost_ = 0;
    bool projection_dirty_ = true, depth_dirty_ = true;
    int width_ = 1, height_ = 1;
    std::vector<float> depth_;
    std::vector<glm::dvec3> projected_; // per shown vertex: pixel x, y and view distance
    render::Matrices matrices_;
};

} // namespace decimo::view
