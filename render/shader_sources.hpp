// GLSL sources from shaders/, embedded at build time (shader_sources.cpp is generated).
#pragma once

namespace decimo::render {

extern const char* const shader_mesh_vert;
extern const char* const shader_mesh_frag;
extern const char* const shader_line_vert;
extern const char* const shader_flat_frag;
extern const char* const shader_point_vert;
extern const char* const shader_point_frag;
extern const char* const shader_screen_vert;
extern const char* const shader_screen_frag;
extern const char* const shader_fullscreen_vert;
extern const char* const shader_smooth_edges_frag;

} // namespace decimo::render
