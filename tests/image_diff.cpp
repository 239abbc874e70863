// Compares a rendered PNG with its golden: counts pixels whose channels differ by more than
// a tolerance, writes a diff image (changed pixels red over a faded golden) next to the
// build, and fails when more than the allowed number differ.
//   image_diff GOLDEN ACTUAL DIFF_OUT [--channel-tolerance 24] [--max-pixels 200]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stb_image.h>
#include <stb_image_write.h>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(
            stderr,
            "usage: image_diff GOLDEN ACTUAL DIFF_OUT [--channel-tolerance T] [--max-pixels N]\n");
        return 2;
    }
    int tol = 24, max_pixels = 200;
    for (int i = 4; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--channel-tolerance"))
            tol = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--max-pixels"))
            max_pixels = std::atoi(argv[i + 1]);
    }
    int gw, gh, gc, aw, ah, ac;
    unsigned char* g = stbi_load(argv[1], &gw, &gh, &gc, 4);
    unsigned char* a = stbi_load(argv[2], &aw, &ah, &ac, 4);
    if (!g || !a) {
        std::fprintf(stderr, "image_diff: cannot read %s\n", !g ? argv[1] : argv[2]);
        return 2;
    }
    if (gw != aw || gh != ah) {
        std::fprintf(stderr, "image_diff: size %dx%d differs from golden %dx%d\n", aw, ah, gw, gh);
        return 1;
    }
    std::vector<unsigned char> diff(static_cast<size_t>(gw) * gh * 4);
    long differing = 0;
    for (long i = 0; i < long(gw) * gh; ++i) {
        int worst = 0;
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(int(g[4 * i + k]) - int(a[4 * i + k])));
        bool bad = worst > tol;
        differing += bad;
        for (int k = 0; k < 3; ++k)
            diff[4 * i + k] = bad ? (k == 0 ? 255 : 0) : 128 + g[4 * i + k] / 2;
        diff[4 * i + 3] = 255;
    }
    stbi_write_png(argv[3], gw, gh, 4, diff.data(), gw * 4);
    std::printf("%s: %ld of %d pixels differ by more than %d (allowed %d); diff image %s\n",
                argv[2], differing, gw * gh, tol, max_pixels, argv[3]);
    stbi_image_free(g);
    stbi_image_free(a);
    return differing > max_pixels ? 1 : 0;
}
