#include "heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace decimo::render {

Color heat_color(double u) {
    u = std::clamp(u, 0.0, 1.0);
    // Stops of the ramp; linear between them.
    static const Color stops[] = {{0.72f, 0.78f, 0.86f, 1},
                                  {0.98f, 0.90f, 0.45f, 1},
                                  {0.97f, 0.60f, 0.20f, 1},
                                  {0.85f, 0.25f, 0.12f, 1},
                                  {0.50f, 0.05f, 0.08f, 1}};
    constexpr int last = 4;
    const double x = u * last;
    const int i = std::min(static_cast<int>(x), last - 1);
    const float f = static_cast<float>(x - i);
    Color c;
    for (int k = 0; k < 4; ++k)
        c[k] = stops[i][k] + (stops[i + 1][k] - stops[i][k]) * f;
    return c;
}

void apply_heat_map(Scene& s, const std::vector<double>& values, double reference,
                    const std::string& title) {
    const size_t n = std::min(values.size(), s.overlay_triangles_begin);
    // The ramp spans at least a millionth of the reference: a surface that kept its shape
    // (flat faces decimated on their plane) has only round-off, which must stay pale.
    double top = 1e-6 * reference;
    for (size_t t = 0; t < n; ++t)
        top = std::max(top, values[t]);
    for (size_t t = 0; t < n; ++t)
        s.triangle_colors[t] = heat_color(top > 0 ? values[t] / top : 0);
    s.legend_title = title;
    s.legend.clear();
    char buf[96];
    for (int k = 0; k <= 4; ++k) {
        const double v = top * k / 4;
        std::snprintf(buf, sizeof buf, "%.3g (%.3g%% of the diagonal)", v,
                      reference > 0 ? 100 * v / reference : 0.0);
        s.legend.push_back({heat_color(k / 4.0), buf});
    }
    // Below the captions at the top left, in the scene's theme: light ink on a dark
    // background.
    const bool dark = s.background[0] < 0.5f;
    const Color ink = dark ? Color{0.92f, 0.92f, 0.92f, 1} : Color{0, 0, 0, 1};
    const Color backing = {s.background[0], s.background[1], s.background[2], 0.82f};
    const float x = 10, y0 = 60;
    s.labels.push_back({title, x, y0, ink, 1.75f, backing});
    for (size_t k = 0; k < s.legend.size(); ++k) {
        const float y = y0 + 22 + 20 * static_cast<float>(k);
        s.swatches.push_back({x, y, 16, 14, s.legend[k].color});
        s.labels.push_back({s.legend[k].text, x + 22, y + 1, ink, 1.5f, backing});
    }
}

} // namespace decimo::render
