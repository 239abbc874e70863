#include "offscreen.hpp"

#include "renderer.hpp"

#include <glad/gl.h> // first: its guard keeps osmesa.h from pulling in libGL's gl.h

#include <GL/osmesa.h>

#include <dlfcn.h>

#include <string>
#include <type_traits>

namespace decimo::render {

namespace {

// OSMesa is opened when a snapshot first needs it, not linked: it brings in Mesa and
// LLVM, whose loading took 80 of the 90 ms `decimo --help` took, paid by every command,
// decimate and check too. It stays open (Mesa does not expect to be unloaded).
struct OsMesa {
    decltype(&OSMesaCreateContextAttribs) create = nullptr;
    decltype(&OSMesaDestroyContext) destroy = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc = nullptr;
    std::string error; // why it could not be opened, if so
};

const OsMesa& osmesa() {
    static const OsMesa api = [] {
        OsMesa a;
        void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!lib) lib = dlopen(DECIMO_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            const char* why = dlerror();
            a.error = std::string("could not load OSMesa (Debian's libosmesa6): ") +
                      (why ? why : DECIMO_OSMESA_LIBRARY);
            return a;
        }
        auto get = [&](auto& fn, const char* name) {
            fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
            if (!fn && a.error.empty()) a.error = std::string("OSMesa lacks ") + name;
        };
        get(a.create, "OSMesaCreateContextAttribs");
        get(a.destroy, "OSMesaDestroyContext");
        get(a.make_current, "OSMesaMakeCurrent");
        get(a.get_proc, "OSMesaGetProcAddress");
        return a;
    }();
    return api;
}

} // namespace

OffscreenContext::~OffscreenContext() {
    if (context_) osmesa().destroy(static_cast<OSMesaContext>(context_));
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
    const OsMesa& api = osmesa();
    if (!api.error.empty()) {
        error = api.error;
        return false;
    }
    OSMesaContext ctx = api.create(attribs, nullptr);
    if (!ctx) {
        error = "OSMesa could not create an OpenGL 3.3 core context";
        return false;
    }
    context_ = ctx;
    buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    if (!api.make_current(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        error = "OSMesaMakeCurrent failed";
        return false;
    }
    if (!load_gl(reinterpret_cast<void* (*)(const char*)>(api.get_proc))) {
        error = "could not load OpenGL entry points from OSMesa";
        return false;
    }
    return true;
}

} // namespace decimo::render
