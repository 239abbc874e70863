// libFuzzer target for every reader. The input's first byte picks the format;
// the rest is written to a temporary file with that extension and loaded. Any exception
// other than InputError, any crash or hang is a bug.
#include "io/input_error.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    static const char* ext[] = {"off", "obj", "ply", "stl", "mesh", "vtk", "msh", "node"};
    const char* e = ext[data[0] % 8];
    std::string path = "/tmp/decimo_fuzz_" + std::to_string(::getpid()) + "." + e;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    try {
        if (decimo::is_volume_path(path))
            decimo::load_volume(path);
        else
            decimo::load_surface(path);
    } catch (const decimo::InputError&) {
    }
    std::remove(path.c_str());
    return 0;
}
