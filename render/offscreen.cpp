#include "offscreen.hpp"

#include "renderer.hpp"

#include <glad/gl.h> // first: its guard keeps osmesa.h from pulling in libGL's gl.h

#include <GL/osmesa.h>

namespace decimo::render {

OffscreenContext::~OffscreenContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool OffscreenContext::create(int width, int height, std::string& error) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        error = "OSMesa could not create an OpenGL 3.3 core context";
        return false;
    }
    context_ = ctx;
    buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        error = "OSMesaMakeCurrent failed";
        return false;
    }
    if (!load_gl(reinterpret_cast<void* (*)(const char*)>(OSMesaGetProcAddress))) {
        error = "could not load OpenGL entry points from OSMesa";
        return false;
    }
    return true;
}

} // namespace decimo::render
