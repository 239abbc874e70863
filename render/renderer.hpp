// Draws a Scene with OpenGL 3.3 core into whatever context is current. All GL calls go
// through glad pointers (load_gl), never through libGL, so the same code runs in a GLFW
// window and in an OSMesa context.
#pragma once

#include "camera.hpp"
#include "scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace decimo::render {

// Loads the GL entry points for the current context; call after every context switch.
bool load_gl(void* (*get_proc)(const char*));

class Renderer {
  public:
    Renderer() = default;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    ~Renderer();

    // Compiles the shaders; false (and a message) if the context cannot.
    bool init(std::string& error);
    // Replaces the buffers' contents with the scene's.
    void upload(const Scene& scene);
    // The same in two parts: the mesh triangles, and everything drawn over them. Stepping
    // re-uploads the overlays and replaces only the changed mesh triangles.
    void upload_mesh(const Scene& scene);
    void upload_overlays(const Scene& scene);
    // Replaces mesh triangles [first, first + count) with slots' triangles [0, count).
    void update_mesh_triangles(const Scene& slots, size_t first, size_t count);
    // Draws offscreen, smooths the edges and reads the image back: RGBA, bottom row first.
    void draw_to_pixels(const Camera& camera, int width, int height, std::vector<uint8_t>& rgba);
    // For windows: re-renders only when the scene or camera changed, then copies the
    // cached image to the bound window framebuffer, so frames where nothing moved cost a
    // blit. Frames of a moving camera are not smoothed; the next frame at rest is.
    // Returns true if it re-rendered (and the depth changed).
    // x: where the image's left edge goes in the window (side-by-side views).
    bool draw_cached(const Camera& camera, int width, int height, int x = 0);
    // A planar view whose last render took longer than this (seconds; negative: never)
    // slides the cached image while it pans instead of rendering.
    double slide_pans_slower_than = -1;
    // Depth of the last cached or offscreen image (window-depth formats may not match ours,
    // so a window reads visibility here rather than from its own depth buffer).
    void read_depth(int width, int height, std::vector<float>& depth);

  private:
    struct Buffers {
        unsigned vao = 0, vbo = 0;
        int count = 0;
    };
    unsigned mesh_program_ = 0, line_program_ = 0, point_program_ = 0, screen_program_ = 0,
             smooth_program_ = 0;
    unsigned empty_vao_ = 0; // the full-screen pass has no vertex data, but core GL wants a VAO
    Buffers mesh_, overlay_tris_, lines_, points_, screen_; // lines_: overlays only
    unsigned line_corners_ = 0, point_corners_ = 0;
    unsigned font_texture_ = 0; // caption_font()'s atlas
    void ensure_targets(int width, int height);
    void fill_mesh_vertices(const Scene& s, size_t first, size_t last,
                            std::vector<uint8_t>& bytes) const;
    void draw_scene(const Camera& camera, int width, int height);
    void draw_screen(int width, int height);
    void render_scene(const Camera& camera, int width, int height); // into scene_fbo_
    void finish_image(bool smooth, int width, int height);          // scene -> image_fbo_
    void render_resolved(const Camera& camera, int width, int height);

    // The scene is drawn into scene_fbo_ (a colour texture, and the depth that picking
    // reads), then smoothed into image_fbo_, which the window blits and snapshots read.
    // Why not 4x multisampling: on llvmpipe it tripled the frame time of a large mesh.
    unsigned scene_fbo_ = 0, scene_color_ = 0, scene_depth_ = 0, image_fbo_ = 0, image_color_ = 0;
    int fbo_w_ = 0, fbo_h_ = 0;
    bool cache_valid_ = false, smoothed_ = false;
    Camera cached_camera_, last_camera_; // what the image shows; what the last frame asked
    double render_seconds_ = 0;          // of the last render_scene
    Scene meta_;                         // bounding box, planar, shade (no geometry)
    std::vector<uint8_t> scratch_;       // vertex data on its way to a buffer, reused
    bool ready_ = false;
};

// llvmpipe allocates large buffers every frame; glibc would hand them out with mmap and
// take them back each time (page faults dominated the profile). Keeping them in the heap
// (mmap threshold at its 32 MB maximum, no trimming) makes frames much cheaper.
void tune_malloc_for_llvmpipe();

// Writes RGBA pixels (bottom row first, as GL reads them) to a PNG, atomically.
void write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

} // namespace decimo::render
