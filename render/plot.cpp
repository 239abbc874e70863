#include "plot.hpp"

#include "caption_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace decimo::render {

namespace {

const Color kInk = {0.1f, 0.1f, 0.1f, 1};
const Color kGrid = {0.85f, 0.85f, 0.85f, 1};
const Color kNoBacking = {1, 1, 1, 0};
constexpr float kLeft = 90, kRight = 30, kTop = 50, kBottom = 86;

float text_width(const std::string& text, float pixels) {
    const CaptionFont& f = caption_font();
    return f.loaded ? f.text_width(text, pixels) : static_cast<float>(text.size()) * pixels * 0.6f;
}

std::string tick_text(double v, bool log) {
    char buf[32];
    if (log)
        std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, v));
    else if (v != 0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3))
        std::snprintf(buf, sizeof buf, "%.3g", v);
    else
        std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace

std::vector<double> nice_ticks(double lo, double hi) {
    std::vector<double> ticks;
    if (!(hi > lo)) return {lo};
    const double span = hi - lo;
    double step = std::pow(10.0, std::floor(std::log10(span)));
    for (double m : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0})
        if (span / (step * m) <= 8) {
            step *= m;
            break;
        }
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0 : t);
    return ticks;
}

Camera plot_camera(int width, int height) {
    Camera c;
    c.ortho = true;
    c.target = {width / 2.0, height / 2.0, 0};
    c.eye = {width / 2.0, height / 2.0, 10};
    c.up = {0, 1, 0};
    c.half_height = height / 2.0;
    return c;
}

Scene plot_scene(const Plot& p, int width, int height) {
    Scene s;
    s.planar = true;
    s.shade = false;
    s.lo = {0, 0, 0};
    s.hi = {double(width), double(height), 0};
    const float x0 = kLeft, x1 = width - kRight, y0 = kBottom, y1 = height - kTop; // y up

    // Data ranges, in log10 where the axis is logarithmic.
    auto tx = [&](double v) { return p.log_x ? std::log10(std::max(v, 1e-300)) : v; };
    auto ty = [&](double v) { return p.log_y ? std::log10(std::max(v, 1e-300)) : v; };
    double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
    for (const auto& ser : p.series)
        for (size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) {
            lx = std::min(lx, tx(ser.x[i])), hx = std::max(hx, tx(ser.x[i]));
            ly = std::min(ly, ty(ser.y[i])), hy = std::max(hy, ty(ser.y[i]));
        }
    if (!(hx > lx)) lx -= 1, hx += 1;
    for (const auto& ser : p.series) // bars are a unit wide: room for the outer halves
        if (ser.style == PlotSeries::Style::Bars && !p.log_x) {
            lx -= 0.5, hx += 0.5;
            break;
        }
    if (!p.log_y) ly = std::min(ly, 0.0); // linear y axes start at zero
    if (!p.log_y) hy += 0.06 * (hy - ly); // the top series off the frame
    if (!(hy > ly)) ly -= 1, hy += 1;
    if (p.log_x) lx = std::floor(lx), hx = std::ceil(hx);
    if (p.log_y) ly = std::floor(ly), hy = std::ceil(hy);
    auto decades = [](double lo, double hi) {
        std::vector<double> t;
        for (double d = std::ceil(lo); d <= hi + 1e-9; d += 1)
            t.push_back(d);
        return t;
    };
    const std::vector<double> xt = p.log_x ? decades(lx, hx) : nice_ticks(lx, hx);
    const std::vector<double> yt = p.log_y ? decades(ly, hy) : nice_ticks(ly, hy);
    if (!p.log_x) lx = std::min(lx, xt.front()), hx = std::max(hx, xt.back());
    if (!p.log_y) hy = std::max(hy, yt.back());
    auto px = [&](double v) { return x0 + (tx(v) - lx) / (hx - lx) * (x1 - x0); };
    auto py = [&](double v) { return y0 + (std::min(ty(v), hy) - ly) / (hy - ly) * (y1 - y0); };
    auto line = [&](double ax, double ay, double bx, double by, Color c, float w) {
        s.lines.push_back({{ax, ay, 0}, {bx, by, 0}, c, w});
    };
    // Labels are placed in pixels from the top; world y is up.
    auto label = [&](const std::string& text, float x, float y_up, float size, bool centre,
                     bool right = false) {
        const float w = text_width(text, size);
        const float left = centre ? x - w / 2 : right ? x - w : x;
        s.labels.push_back({text, left, height - y_up - size / 2, kInk, size / 8, kNoBacking});
    };

    // Grid and ticks.
    for (double t : xt) {
        if (t < lx - 1e-9 || t > hx + 1e-9) continue;
        const float x = x0 + static_cast<float>((t - lx) / (hx - lx)) * (x1 - x0);
        line(x, y0, x, y1, kGrid, 1);
        line(x, y0 - 5, x, y0, kInk, 1.5f);
        label(tick_text(t, p.log_x), x, y0 - 18, 13, true);
    }
    for (double t : yt) {
        if (t < ly - 1e-9 || t > hy + 1e-9) continue;
        const float y = y0 + static_cast<float>((t - ly) / (hy - ly)) * (y1 - y0);
        line(x0, y, x1, y, kGrid, 1);
        line(x0 - 5, y, x0, y, kInk, 1.5f);
        label(tick_text(t, p.log_y), x0 - 9, y, 13, false, true);
    }
    line(x0, y0, x1, y0, kInk, 1.5f);
    line(x0, y0, x0, y1, kInk, 1.5f);

    for (const auto& ser : p.series) {
        const size_t n = std::min(ser.x.size(), ser.y.size());
        for (size_t i = 0; i < n; ++i) {
            const double X = px(ser.x[i]), Y = py(ser.y[i]);
            switch (ser.style) {
            case PlotSeries::Style::Line:
                if (i + 1 < n) line(X, Y, px(ser.x[i + 1]), py(ser.y[i + 1]), ser.color, 2);
                break;
            case PlotSeries::Style::Points:
                s.points.push_back({{X, Y, 0}, ser.color, 3});
                break;
            case PlotSeries::Style::Bars: {
                // Bars are a unit wide in x, centred on it, drawn as legend boxes in pixels.
                const double half = (px(ser.x[i] + 0.5) - px(ser.x[i] - 0.5)) * 0.42;
                s.swatches.push_back({static_cast<float>(X - half), static_cast<float>(height - Y),
                                      static_cast<float>(2 * half), static_cast<float>(Y - y0),
                                      ser.color});
                break;
            }
            }
        }
    }
    // Legend, top right inside the plot.
    float legend_y = y1 - 18;
    for (const auto& ser : p.series) {
        if (ser.name.empty()) continue;
        const float w = text_width(ser.name, 13);
        const float lx0 = x1 - w - 34;
        s.swatches.push_back({lx0, height - legend_y - 6, 22, 12, ser.color});
        label(ser.name, lx0 + 28, legend_y, 13, false);
        legend_y -= 20;
    }
    label(p.title, width / 2.0f, height - kTop / 2, 18, true);
    label(p.x_label, (x0 + x1) / 2, y0 - 44, 14, true);
    // The y label sits above the axis (text is not rotated).
    label(p.y_label, x0 - 60, y1 + 14, 14, false);
    label(p.caption, 12, 18, 12, false);
    return s;
}

} // namespace decimo::render
