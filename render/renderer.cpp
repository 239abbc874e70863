#include "renderer.hpp"

#include "caption_font.hpp"
#include "io/surface_io.hpp"
#include "shader_sources.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <malloc.h>
#include <stb_easy_font.h>
#include <stb_image_write.h>

namespace decimo::render {

namespace {

struct MeshVertex {
    float p[3];
    uint8_t c[4];
};
struct LineInstance {
    float from[3], to[3];
    uint8_t c[4];
    float half_width;
};
struct PointInstance {
    float centre[3];
    uint8_t c[4];
    float size;
};
struct ScreenVertex {
    float p[2];
    float uv[2]; // into the caption font's atlas; boxes sample its solid texel
    uint8_t c[4];
};

void to_bytes(const Color& c, uint8_t* out) {
    for (int i = 0; i < 4; ++i)
        out[i] = static_cast<uint8_t>(std::clamp(c[i], 0.0f, 1.0f) * 255.0f + 0.5f);
}

unsigned compile(GLenum type, const char* src, std::string& error) {
    unsigned s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    int ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        error = std::string("shader compile failed: ") + log;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

unsigned link(const char* vs, const char* fs, std::string& error) {
    unsigned v = compile(GL_VERTEX_SHADER, vs, error);
    unsigned f = v ? compile(GL_FRAGMENT_SHADER, fs, error) : 0;
    if (!v || !f) return 0;
    unsigned p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    int ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        error = std::string("shader link failed: ") + log;
        return 0;
    }
    return p;
}

void make(unsigned& vao, unsigned& vbo) {
    if (!vao) glGenVertexArrays(1, &vao);
    if (!vbo) glGenBuffers(1, &vbo);
}

void attrib(unsigned index, int size, GLenum type, bool normalized, int stride, size_t offset,
            int divisor) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, type, normalized ? GL_TRUE : GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(index, divisor);
}

void set_vec2(unsigned prog, const char* name, float x, float y) {
    glUniform2f(glGetUniformLocation(prog, name), x, y);
}

} // namespace

bool load_gl(void* (*get_proc)(const char*)) {
    return gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc)) != 0;
}

Renderer::~Renderer() {
    if (!ready_) return;
    for (Buffers* b : {&mesh_, &overlay_tris_, &lines_, &points_, &screen_}) {
        glDeleteVertexArrays(1, &b->vao);
        glDeleteBuffers(1, &b->vbo);
    }
    glDeleteBuffers(1, &line_corners_);
    glDeleteBuffers(1, &point_corners_);
    for (unsigned p :
         {mesh_program_, line_program_, point_program_, screen_program_, smooth_program_})
        glDeleteProgram(p);
    glDeleteVertexArrays(1, &empty_vao_);
    glDeleteTextures(1, &font_texture_);
    if (scene_fbo_) {
        glDeleteFramebuffers(1, &scene_fbo_);
        glDeleteTextures(1, &scene_color_);
        glDeleteRenderbuffers(1, &scene_depth_);
        glDeleteFramebuffers(1, &image_fbo_);
        glDeleteRenderbuffers(1, &image_color_);
    }
}

bool Renderer::init(std::string& error) {
    mesh_program_ = link(shader_mesh_vert, shader_mesh_frag, error);
    line_program_ = mesh_program_ ? link(shader_line_vert, shader_flat_frag, error) : 0;
    point_program_ = line_program_ ? link(shader_point_vert, shader_point_frag, error) : 0;
    screen_program_ = point_program_ ? link(shader_screen_vert, shader_screen_frag, error) : 0;
    smooth_program_ =
        screen_program_ ? link(shader_fullscreen_vert, shader_smooth_edges_frag, error) : 0;
    if (!smooth_program_) return false;
    glGenVertexArrays(1, &empty_vao_);
    for (Buffers* b : {&mesh_, &overlay_tris_, &lines_, &points_, &screen_})
        make(b->vao, b->vbo);
    const float line_corners[12] = {0, -1, 1, -1, 1, 1, 0, -1, 1, 1, 0, 1};
    const float point_corners[12] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    glGenBuffers(1, &line_corners_);
    glBindBuffer(GL_ARRAY_BUFFER, line_corners_);
    glBufferData(GL_ARRAY_BUFFER, sizeof line_corners, line_corners, GL_STATIC_DRAW);
    glGenBuffers(1, &point_corners_);
    glBindBuffer(GL_ARRAY_BUFFER, point_corners_);
    glBufferData(GL_ARRAY_BUFFER, sizeof point_corners, point_corners, GL_STATIC_DRAW);
    // The caption font's atlas, or one solid texel when the font could not be read.
    const CaptionFont& font = caption_font();
    const uint8_t solid = 255;
    glGenTextures(1, &font_texture_);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.loaded ? font.width : 1,
                 font.loaded ? font.height : 1, 0, GL_RED, GL_UNSIGNED_BYTE,
                 font.loaded ? font.alpha.data() : &solid);
    // Glyph quads are drawn at the size they were packed at (or scaled a little): linear.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    ready_ = true;
    return true;
}

void Renderer::fill_mesh_vertices(const Scene& s, size_t first, size_t last,
                                  std::vector<uint8_t>& bytes) const {
    // Positions relative to the box centre, so float precision serves large coordinates.
    const glm::dvec3 o = scene_origin(meta_);
    bytes.resize((last - first) * 3 * sizeof(MeshVertex));
    auto* v = reinterpret_cast<MeshVertex*>(bytes.data());
    for (size_t t = first; t < last; ++t)
        for (int k = 0; k < 3; ++k) {
            MeshVertex& mv = v[(t - first) * 3 + k];
            const Vec3d& p = s.triangles[3 * t + k];
            mv.p[0] = static_cast<float>(p.x - o.x);
            mv.p[1] = static_cast<float>(p.y - o.y);
            mv.p[2] = static_cast<float>(p.z - o.z);
            to_bytes(s.triangle_colors[t], mv.c);
        }
}

void Renderer::upload(const Scene& s) {
    upload_mesh(s);
    upload_overlays(s);
}

void Renderer::upload_mesh(const Scene& s) {
    cache_valid_ = false;
    meta_.planar = s.planar;
    meta_.shade = s.shade;
    meta_.lo = s.lo;
    meta_.hi = s.hi;
    meta_.mesh_edges = s.mesh_edges;
    meta_.background = s.background;
    const size_t mesh_tris = std::min(s.overlay_triangles_begin, s.triangles.size() / 3);
    fill_mesh_vertices(s, 0, mesh_tris, scratch_);
    glBindVertexArray(mesh_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_.vbo);
    glBufferData(GL_ARRAY_BUFFER, scratch_.size(), scratch_.data(), GL_DYNAMIC_DRAW);
    attrib(0, 3, GL_FLOAT, false, sizeof(MeshVertex), offsetof(MeshVertex, p), 0);
    attrib(1, 4, GL_UNSIGNED_BYTE, true, sizeof(MeshVertex), offsetof(MeshVertex, c), 0);
    mesh_.count = static_cast<int>(mesh_tris * 3);
    glBindVertexArray(0);
}

void Renderer::update_mesh_triangles(const Scene& slots, size_t first, size_t count) {
    // slots holds the replacement triangles [first, first + count) of the mesh buffer.
    if (first + count > static_cast<size_t>(mesh_.count / 3) || count == 0) return;
    fill_mesh_vertices(slots, 0, count, scratch_);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_.vbo);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * 3 * sizeof(MeshVertex)),
                    static_cast<GLsizeiptr>(scratch_.size()), scratch_.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    cache_valid_ = false;
}

void Renderer::upload_overlays(const Scene& s) {
    cache_valid_ = false;
    const glm::dvec3 o = scene_origin(meta_);
    auto rel = [&](const Vec3d& p, float* out) {
        out[0] = static_cast<float>(p.x - o.x);
        out[1] = static_cast<float>(p.y - o.y);
        out[2] = static_cast<float>(p.z - o.z);
    };
    const size_t ntris = s.triangles.size() / 3;
    fill_mesh_vertices(s, std::min(s.overlay_triangles_begin, ntris), ntris, scratch_);
    glBindVertexArray(overlay_tris_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, overlay_tris_.vbo);
    glBufferData(GL_ARRAY_BUFFER, scratch_.size(), scratch_.data(), GL_DYNAMIC_DRAW);
    attrib(0, 3, GL_FLOAT, false, sizeof(MeshVertex), offsetof(MeshVertex, p), 0);
    attrib(1, 4, GL_UNSIGNED_BYTE, true, sizeof(MeshVertex), offsetof(MeshVertex, c), 0);
    overlay_tris_.count = static_cast<int>(scratch_.size() / sizeof(MeshVertex));

    std::vector<LineInstance> lines(s.lines.size());
    for (size_t i = 0; i < s.lines.size(); ++i) {
        rel(s.lines[i].from, lines[i].from);
        rel(s.lines[i].to, lines[i].to);
        to_bytes(s.lines[i].color, lines[i].c);
        lines[i].half_width = s.lines[i].width * 0.5f;
    }
    glBindVertexArray(lines_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, lines_.vbo);
    glBufferData(GL_ARRAY_BUFFER, lines.size() * sizeof(LineInstance), lines.data(),
                 GL_DYNAMIC_DRAW);
    attrib(0, 3, GL_FLOAT, false, sizeof(LineInstance), offsetof(LineInstance, from), 1);
    attrib(1, 3, GL_FLOAT, false, sizeof(LineInstance), offsetof(LineInstance, to), 1);
    attrib(3, 4, GL_UNSIGNED_BYTE, true, sizeof(LineInstance), offsetof(LineInstance, c), 1);
    attrib(4, 1, GL_FLOAT, false, sizeof(LineInstance), offsetof(LineInstance, half_width), 1);
    glBindBuffer(GL_ARRAY_BUFFER, line_corners_);
    attrib(2, 2, GL_FLOAT, false, 0, 0, 0);
    lines_.count = static_cast<int>(lines.size());
    std::vector<PointInstance> pts(s.points.size());
    for (size_t i = 0; i < s.points.size(); ++i) {
        rel(s.points[i].centre, pts[i].centre);
        to_bytes(s.points[i].color, pts[i].c);
        pts[i].size = s.points[i].size;
    }
    glBindVertexArray(points_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, points_.vbo);
    glBufferData(GL_ARRAY_BUFFER, pts.size() * sizeof(PointInstance), pts.data(), GL_STATIC_DRAW);
    attrib(0, 3, GL_FLOAT, false, sizeof(PointInstance), offsetof(PointInstance, centre), 1);
    attrib(2, 4, GL_UNSIGNED_BYTE, true, sizeof(PointInstance), offsetof(PointInstance, c), 1);
    attrib(3, 1, GL_FLOAT, false, sizeof(PointInstance), offsetof(PointInstance, size), 1);
    glBindBuffer(GL_ARRAY_BUFFER, point_corners_);
    attrib(1, 2, GL_FLOAT, false, 0, 0, 0);
    points_.count = static_cast<int>(pts.size());

    // Screen space: legend swatches, then the captions in DejaVu Sans (stb_easy_font's
    // pixel font when the TrueType file cannot be read).
    const CaptionFont& font = caption_font();
    std::vector<ScreenVertex> sv;
    auto quad = [&](float x0, float y0, float x1, float y1, const uint8_t* c, float u0, float v0,
                    float u1, float v1) {
        const float q[6][4] = {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
                               {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
        for (const auto& p : q) {
            ScreenVertex v{{p[0], p[1]}, {p[2], p[3]}, {c[0], c[1], c[2], c[3]}};
            sv.push_back(v);
        }
    };
    auto box = [&](float x0, float y0, float x1, float y1, const uint8_t* c) {
        quad(x0, y0, x1, y1, c, font.solid_u, font.solid_v, font.solid_u, font.solid_v);
    };
    for (const auto& w : s.swatches) {
        uint8_t c[4];
        to_bytes(w.color, c);
        box(w.x, w.y, w.x + w.w, w.y + w.h, c);
    }
    std::vector<GlyphQuad> glyphs;
    static char easy_buffer[200000];
    for (const auto& l : s.labels) {
        // A label's scale is in units of the pixel font's 8-pixel height.
        const float pixels = 8 * l.scale;
        uint8_t c[4], backing[4];
        to_bytes(l.color, c);
        to_bytes(l.backing, backing);
        if (font.loaded) {
            const float w = font.text_width(l.text, pixels);
            if (backing[3]) box(l.x - 3, l.y - 3, l.x + w + 3, l.y + pixels + 3, backing);
            glyphs.clear();
            font.layout(l.text, l.x, l.y, pixels, glyphs);
            for (const GlyphQuad& g : glyphs)
                quad(g.x0, g.y0, g.x1, g.y1, c, g.u0, g.v0, g.u1, g.v1);
            continue;
        }
        const float w =
            static_cast<float>(stb_easy_font_width(const_cast<char*>(l.text.c_str()))) * l.scale;
        if (backing[3]) box(l.x - 3, l.y - 3, l.x + w + 3, l.y + pixels + 3, backing);
        const int quads = stb_easy_font_print(0, 0, const_cast<char*>(l.text.c_str()), nullptr,
                                              easy_buffer, sizeof easy_buffer);
        // stb_easy_font vertices: x, y, z floats and 4 colour bytes (16 bytes).
        for (int q = 0; q < quads; ++q) {
            const float* v0 = reinterpret_cast<const float*>(easy_buffer + (q * 4 + 0) * 16);
            const float* v2 = reinterpret_cast<const float*>(easy_buffer + (q * 4 + 2) * 16);
            box(l.x + v0[0] * l.scale, l.y + v0[1] * l.scale, l.x + v2[0] * l.scale,
                l.y + v2[1] * l.scale, c);
        }
    }
    glBindVertexArray(screen_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, screen_.vbo);
    glBufferData(GL_ARRAY_BUFFER, sv.size() * sizeof(ScreenVertex), sv.data(), GL_STATIC_DRAW);
    attrib(0, 2, GL_FLOAT, false, sizeof(ScreenVertex), offsetof(ScreenVertex, p), 0);
    attrib(1, 4, GL_UNSIGNED_BYTE, true, sizeof(ScreenVertex), offsetof(ScreenVertex, c), 0);
    attrib(2, 2, GL_FLOAT, false, sizeof(ScreenVertex), offsetof(ScreenVertex, uv), 0);
    screen_.count = static_cast<int>(sv.size());
    glBindVertexArray(0);
}

void Renderer::draw_scene(const Camera& camera, int width, int height) {
    if (!ready_ || width <= 0 || height <= 0) return;
    const double aspect = double(width) / height;
    Matrices m = centred_matrices(camera, meta_, aspect);

    glViewport(0, 0, width, height);
    glClearColor(meta_.background[0], meta_.background[1], meta_.background[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);

    auto mesh_pass = [&](const Buffers& b, float shading, float edge_alpha, float edge_width) {
        if (!b.count) return;
        glUseProgram(mesh_program_);
        glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "u_view_projection"), 1, GL_FALSE,
                           glm::value_ptr(m.view_projection));
        glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "u_view"), 1, GL_FALSE,
                           glm::value_ptr(m.view));
        glUniform1f(glGetUniformLocation(mesh_program_, "u_shading"), shading);
        glUniform1f(glGetUniformLocation(mesh_program_, "u_edge_alpha"), edge_alpha);
        glUniform1f(glGetUniformLocation(mesh_program_, "u_edge_width"), edge_width);
        glBindVertexArray(b.vao);
        glDrawArrays(GL_TRIANGLES, 0, b.count);
    };
    auto line_pass = [&](const Buffers& b) {
        if (!b.count) return;
        glUseProgram(line_program_);
        glUniformMatrix4fv(glGetUniformLocation(line_program_, "u_view_projection"), 1, GL_FALSE,
                           glm::value_ptr(m.view_projection));
        set_vec2(line_program_, "u_viewport", width * 0.5f, height * 0.5f);
        glBindVertexArray(b.vao);
        glDrawArraysInstanced(GL_TRIANGLES, 0, 6, b.count);
    };

    // The mesh with its edges, depth-tested. It is opaque, and blending would make
    // llvmpipe read back every covered sample.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    mesh_pass(mesh_, meta_.shade ? 1.0f : 0.0f, meta_.mesh_edges ? 1.0f : 0.0f, 1.2f);
    glEnable(GL_BLEND);
    // Overlays on top of everything, in the order the scene gave them.
    glDisable(GL_DEPTH_TEST);
    mesh_pass(overlay_tris_, 0.0f, 1.0f, 1.8f);
    line_pass(lines_);
    if (points_.count) {
        glUseProgram(point_program_);
        glUniformMatrix4fv(glGetUniformLocation(point_program_, "u_view_projection"), 1, GL_FALSE,
                           glm::value_ptr(m.view_projection));
        set_vec2(point_program_, "u_viewport", width * 0.5f, height * 0.5f);
        glBindVertexArray(points_.vao);
        glDrawArraysInstanced(GL_TRIANGLES, 0, 6, points_.count);
    }
    glBindVertexArray(0);
}

// Text and legend, in pixels, over the finished image (after smoothing, so text stays sharp).
void Renderer::draw_screen(int width, int height) {
    if (!ready_ || !screen_.count) return;
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(screen_program_);
    set_vec2(screen_program_, "u_viewport", float(width), float(height));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glUniform1i(glGetUniformLocation(screen_program_, "u_font"), 0);
    glBindVertexArray(screen_.vao);
    glDrawArrays(GL_TRIANGLES, 0, screen_.count);
    glBindVertexArray(0);
}

void Renderer::ensure_targets(int width, int height) {
    if (scene_fbo_ && fbo_w_ == width && fbo_h_ == height) return;
    if (!scene_fbo_) {
        glGenFramebuffers(1, &scene_fbo_);
        glGenTextures(1, &scene_color_);
        glGenRenderbuffers(1, &scene_depth_);
        glGenFramebuffers(1, &image_fbo_);
        glGenRenderbuffers(1, &image_color_);
    }
    glBindTexture(GL_TEXTURE_2D, scene_color_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, scene_depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_color_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, scene_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, image_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, image_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, image_color_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    fbo_w_ = width;
    fbo_h_ = height;
    cache_valid_ = false;
}

void Renderer::render_scene(const Camera& camera, int width, int height) {
    ensure_targets(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo_);
    draw_scene(camera, width, height);
}

void Renderer::finish_image(bool smooth, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, image_fbo_);
    if (smooth) {
        glViewport(0, 0, width, height);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glUseProgram(smooth_program_);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, scene_color_);
        glUniform1i(glGetUniformLocation(smooth_program_, "u_image"), 0);
        set_vec2(smooth_program_, "u_texel", 1.0f / width, 1.0f / height);
        glBindVertexArray(empty_vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindTexture(GL_TEXTURE_2D, 0);
    } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_fbo_);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    draw_screen(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::render_resolved(const Camera& camera, int width, int height) {
    render_scene(camera, width, height);
    finish_image(true, width, height);
}

void Renderer::draw_to_pixels(const Camera& camera, int width, int height,
                              std::vector<uint8_t>& rgba) {
    render_resolved(camera, width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, image_fbo_);
    rgba.resize(static_cast<size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    cache_valid_ = false; // the image target now holds this image, not the window's
}

namespace {

// b is a with the target moved within the view plane of an orthographic camera: the image
// slides and nothing in it changes. Returns whether it does, and by how many pixels.
bool slide_offset(const Camera& a, const Camera& b, int height, int& dx, int& dy) {
    if (!a.ortho || !b.ortho || a.half_height != b.half_height || a.up != b.up) return false;
    const glm::dvec3 da = a.eye - a.target, db = b.eye - b.target;
    if (glm::length(da - db) > 1e-9 * glm::length(da)) return false;
    const glm::dvec3 forward = glm::normalize(-da);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, a.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double per_unit = height / (2 * a.half_height);
    const glm::dvec3 d = a.target - b.target;
    dx = static_cast<int>(std::lround(glm::dot(d, right) * per_unit));
    dy = static_cast<int>(std::lround(glm::dot(d, up) * per_unit));
    return true;
}

} // namespace

bool Renderer::draw_cached(const Camera& camera, int width, int height, int x) {
    const bool resized = width != fbo_w_ || height != fbo_h_;
    const bool moved = camera != cached_camera_ || resized;
    // A pan of a planar view whose render is slow slides the cached image while the
    // camera moves (the uncovered margin stays background); the first frame at rest
    // renders. Panning a 400k-triangle disk on llvmpipe went from 16 fps to a blit's rate.
    const bool still = camera == last_camera_;
    last_camera_ = camera;
    int dx = 0, dy = 0;
    const bool slide = moved && !resized && cache_valid_ && !still && slide_pans_slower_than >= 0 &&
                       render_seconds_ > slide_pans_slower_than &&
                       slide_offset(cached_camera_, camera, height, dx, dy);
    const bool render = !slide && (moved || !cache_valid_);
    if (slide) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, 0, width, height);
        glClearColor(meta_.background[0], meta_.background[1], meta_.background[2], 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    } else if (render) {
        const auto t0 = std::chrono::steady_clock::now();
        render_scene(camera, width, height);
        // The vertex stage runs as the draw calls are made, so their time is most of a
        // software render's cost.
        render_seconds_ =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // While the camera moves, frames skip the smoothing pass (on llvmpipe at 1280x800
        // it costs about what a 100k-triangle mesh does); the first frame at rest smooths
        // the same scene image, so what stays on screen is always the smoothed one.
        const bool smooth = !moved || still;
        finish_image(smooth, width, height);
        smoothed_ = smooth;
        cached_camera_ = camera;
        cache_valid_ = true;
    } else if (!smoothed_) {
        finish_image(true, width, height);
        smoothed_ = true;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, image_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width, height, x + dx, dy, x + width + dx, height + dy,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return render;
}

void Renderer::read_depth(int width, int height, std::vector<float>& depth) {
    depth.resize(static_cast<size_t>(width) * height);
    if (!scene_fbo_ || width != fbo_w_ || height != fbo_h_) {
        std::fill(depth.begin(), depth.end(), 1.0f);
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

void tune_malloc_for_llvmpipe() {
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

void write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
    std::string bytes;
    stbi_flip_vertically_on_write(1); // GL rows are bottom-up
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size);
        },
        &bytes, width, height, 4, rgba.data(), width * 4);
    write_atomically(path, bytes);
}

} // namespace decimo::render
