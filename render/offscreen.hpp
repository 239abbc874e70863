// A headless OpenGL 3.3 core context on OSMesa (llvmpipe), for snapshots and tests.
// No X display is needed.
#pragma once

#include <string>
#include <vector>

namespace decimo::render {

class OffscreenContext {
  public:
    OffscreenContext() = default;
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;
    ~OffscreenContext();

    // Creates the context, makes it current and loads GL through OSMesaGetProcAddress.
    bool create(int width, int height, std::string& error);

  private:
    void* context_ = nullptr;
    std::vector<unsigned char> buffer_; // OSMesa's default framebuffer (unused: we draw to FBOs)
};

} // namespace decimo::render
