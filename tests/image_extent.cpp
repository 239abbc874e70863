// The box of a PNG's pixels that differ from its background (the colour of the pixel at
// X0, Y0) inside the rectangle X0 Y0 X1 Y1, for framing tests: prints "x0 y0 x1 y1" of that
// box (inclusive), or "empty". With --warm, the box of the warm pixels instead (red well
// above blue: the error map's yellows to reds); with --colourful, of the pixels whose
// channels differ by more than 80 (plotted series, not grey axes and text); with
// --near R,G,B, of the pixels within 10 of that colour in every channel (a tint that
// no grey matches).
//   image_extent PNG X0 Y0 X1 Y1 [--warm | --colourful | --near R,G,B]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stb_image.h>
#include <string>

int main(int argc, char** argv) {
    const bool warm = argc == 7 && std::string(argv[6]) == "--warm";
    const bool colourful = argc == 7 && std::string(argv[6]) == "--colourful";
    int near[3] = {-1, -1, -1};
    const bool near_colour = argc == 8 && std::string(argv[6]) == "--near" &&
                             std::sscanf(argv[7], "%d,%d,%d", &near[0], &near[1], &near[2]) == 3;
    if (argc != 6 && !warm && !colourful && !near_colour) {
        std::fprintf(stderr,
                     "usage: image_extent PNG X0 Y0 X1 Y1 [--warm | --colourful | --near R,G,B]\n");
        return 2;
    }
    int w, h, c;
    unsigned char* px = stbi_load(argv[1], &w, &h, &c, 4);
    if (!px) {
        std::fprintf(stderr, "image_extent: cannot read %s\n", argv[1]);
        return 2;
    }
    const int x0 = std::clamp(std::atoi(argv[2]), 0, w - 1),
              y0 = std::clamp(std::atoi(argv[3]), 0, h - 1);
    const int x1 = std::clamp(std::atoi(argv[4]), 0, w - 1),
              y1 = std::clamp(std::atoi(argv[5]), 0, h - 1);
    const unsigned char* bg = px + 4 * (static_cast<size_t>(y0) * w + x0);
    int lo_x = w, lo_y = h, hi_x = -1, hi_y = -1;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const unsigned char* p = px + 4 * (static_cast<size_t>(y) * w + x);
            const int spread = std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
            const int from_bg =
                std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]);
            const bool off_near = std::abs(p[0] - near[0]) > 10 || std::abs(p[1] - near[1]) > 10 ||
                                  std::abs(p[2] - near[2]) > 10;
            if (warm          ? p[0] < p[2] + 80
                : colourful   ? spread <= 80
                : near_colour ? off_near
                              : from_bg <= 24)
                continue;
            lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
            lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
        }
    if (hi_x < 0)
        std::printf("empty\n");
    else
        std::printf("%d %d %d %d\n", lo_x, lo_y, hi_x, hi_y);
    stbi_image_free(px);
    return 0;
}
