// Headless rendering through OSMesa: the overlays change the right pixels.
#include "camera.hpp"
#include "decimate/surface_decimator.hpp"
#include "framing.hpp"
#include "heat_map.hpp"
#include "io/surface_io.hpp"
#include "io/volume_io.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include "volume_scene.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>
#include <set>

using namespace decimo;
using namespace decimo::render;

namespace {

constexpr int W = 400, H = 300;

struct Fixture {
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    StepRecord record;
};

Fixture decimated_disk(int steps) {
    Fixture f;
    SurfaceMesh m = load_surface(std::string(DECIMO_SOURCE_DIR) + "/assets/robust-disk-2000.off");
    SurfaceDecimator dec(m, {});
    for (int k = 0; k < steps; ++k)
        dec.step(&f.record);
    compact_surface(m, f.pts, f.faces);
    return f;
}

void ensure_context() {
    static OffscreenContext ctx;
    static bool made = false;
    std::string err;
    if (!made) {
        made = ctx.create(W, H, err);
        EXPECT_TRUE(made) << err;
    }
}

std::vector<uint8_t> draw(const Scene& s, const Camera& cam) {
    ensure_context();
    std::string err;
    Renderer r;
    EXPECT_TRUE(r.init(err)) << err;
    r.upload(s);
    std::vector<uint8_t> px;
    r.draw_to_pixels(cam, W, H, px);
    return px;
}

// RGB at pixel (x, y from the top), from bottom-up GL rows.
std::array<int, 3> at(const std::vector<uint8_t>& px, int x, int y) {
    size_t i = (static_cast<size_t>(H - 1 - y) * W + x) * 4;
    return {px[i], px[i + 1], px[i + 2]};
}

// The disk after 25 steps with the last record's overlays, no legend: what the window
// tests draw.
Scene stepped_disk_scene() {
    Fixture f = decimated_disk(25);
    SceneOptions o;
    o.legend = false;
    return build_scene(f.pts, f.faces, true, &f.record, o);
}

// What the bound window framebuffer holds now, RGBA, bottom row first.
std::vector<uint8_t> read_window() {
    std::vector<uint8_t> px(size_t(W) * H * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
}

} // namespace

TEST(Render, CandidateIsDrawnAtItsProjectedPosition) {
    Fixture f = decimated_disk(25);
    SceneOptions with;
    with.overlays.loop = true;
    with.legend = false;
    Scene s = build_scene(f.pts, f.faces, true, &f.record, with);
    Camera cam = fit_camera(s, double(W) / H);
    glm::dvec2 p = to_pixel(cam, s, W, H, f.record.candidate_position);
    ASSERT_GT(p.x, 5);
    ASSERT_LT(p.x, W - 5);
    ASSERT_GT(p.y, 5);
    ASSERT_LT(p.y, H - 5);
    auto c = at(draw(s, cam), int(p.x), int(p.y));
    EXPECT_GT(c[0], 180); // red candidate
    EXPECT_LT(c[1], 90);
    SceneOptions without;
    without.legend = false;
    Scene plain = build_scene(f.pts, f.faces, true, &f.record, without);
    auto d = at(draw(plain, cam), int(p.x), int(p.y));
    EXPECT_FALSE(d[0] > 180 && d[1] < 90) << "red without the overlay";
}

TEST(Render, StacksOnlyChangePixelsNearTheLoop) {
    Fixture f = decimated_disk(25);
    SceneOptions with;
    with.overlays.stacks = true;
    with.overlays.phase = 1;
    with.legend = false;
    Scene s = build_scene(f.pts, f.faces, true, &f.record, with);
    Camera cam = fit_camera(s, double(W) / H);
    SceneOptions without = with;
    without.overlays.stacks = false;
    Scene plain = build_scene(f.pts, f.faces, true, &f.record, without);
    auto a = draw(s, cam), b = draw(plain, cam);
    // Pixel box of the loop (stack triangles live on loop vertices).
    double x0 = W, x1 = 0, y0 = H, y1 = 0;
    for (const auto& q : f.record.loop_positions) {
        glm::dvec2 p = to_pixel(cam, s, W, H, q);
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
    }
    long changed = 0, outside = 0, dark = 0;
    for (int y = 50; y < H; ++y) // below the labels
        for (int x = 0; x < W; ++x) {
            auto u = at(a, x, y), v = at(b, x, y);
            if (u == v) continue;
            ++changed;
            // The Valid outline's square caps reach a few pixels past a sharp loop vertex.
            if (x < x0 - 6 || x > x1 + 6 || y < y0 - 6 || y > y1 + 6) ++outside;
            if (u[0] < 140) ++dark;
        }
    EXPECT_GT(changed, 100);
    EXPECT_EQ(outside, 0);
    EXPECT_GT(dark, 20); // Exterior stack members are dark grey after Phase 1
}

TEST(Render, OverlaysAloneKeepTheirCircles) {
    // The viewer rebuilds only the overlays after a step (no mesh points in the scene);
    // every circumcircle and centre must still be there.
    Fixture f = decimated_disk(25);
    ASSERT_FALSE(f.record.circles.empty());
    SceneOptions o;
    o.overlays = {true, true, true, 2};
    Scene with_mesh = build_scene(f.pts, f.faces, true, &f.record, o);
    Scene alone = build_scene({}, {}, true, &f.record, o);
    EXPECT_EQ(alone.lines.size(), with_mesh.lines.size());
    EXPECT_EQ(alone.points.size(), with_mesh.points.size());
    EXPECT_GT(alone.lines.size(), f.record.loop.size()); // more than the loop itself
}

TEST(Render, AMovingCameraSkipsSmoothingUntilItRests) {
    // The window's cache: a frame whose camera moved is drawn without the smoothing pass;
    // the next frame at rest must show exactly what a snapshot of that view shows.
    ensure_context();
    const Scene s = stepped_disk_scene();
    Camera a = fit_camera(s, double(W) / H);
    Camera b = a;
    b.half_height *= 0.8; // zoom in
    std::string err;
    Renderer r;
    ASSERT_TRUE(r.init(err)) << err;
    r.upload(s);
    EXPECT_TRUE(r.draw_cached(a, W, H));
    EXPECT_TRUE(r.draw_cached(b, W, H)); // moved: re-rendered, not smoothed
    std::vector<uint8_t> moving = read_window();
    EXPECT_FALSE(r.draw_cached(b, W, H)); // at rest: the same scene image, smoothed
    std::vector<uint8_t> rest = read_window();
    std::vector<uint8_t> snapshot;
    r.draw_to_pixels(b, W, H, snapshot);
    long long moving_off = 0, rest_off = 0;
    for (size_t i = 0; i < snapshot.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) {
            moving_off += moving[i + c] != snapshot[i + c];
            rest_off += rest[i + c] != snapshot[i + c];
        }
    EXPECT_EQ(rest_off, 0);
    EXPECT_GT(moving_off, 100); // the smoothing pass changes the edges of a dense mesh
}

TEST(Render, FittedCameraKeepsTheBoxInViewAtAnyAspect) {
    // A wide box seen from the fitted three-quarter view: every corner must land inside
    // the viewport, for wide windows and for the narrow strip between the viewer's panels.
    Scene s;
    s.lo = {0, 0, 0};
    s.hi = {4, 2, 0.5};
    for (double aspect : {2.0, 1.33, 0.74, 0.4}) {
        const int height = 800, width = static_cast<int>(aspect * height);
        const Camera c = fit_camera(s, aspect);
        for (int k = 0; k < 8; ++k) {
            const Vec3d corner{k & 1 ? s.hi.x : s.lo.x, k & 2 ? s.hi.y : s.lo.y,
                               k & 4 ? s.hi.z : s.lo.z};
            const glm::dvec2 p = to_pixel(c, s, width, height, corner);
            EXPECT_GE(p.x, 0) << "aspect " << aspect;
            EXPECT_LE(p.x, width) << "aspect " << aspect;
            EXPECT_GE(p.y, 0) << "aspect " << aspect;
            EXPECT_LE(p.y, height) << "aspect " << aspect;
        }
    }
}

TEST(Render, APanOfASlowPlanarViewSlidesTheImageUntilItRests) {
    // With every render counted as slow, a pan by 10 pixels shows the last image moved by
    // 10 pixels (background where nothing was drawn yet), and the frame at rest renders.
    ensure_context();
    const Scene s = stepped_disk_scene();
    const Camera a = fit_camera(s, double(W) / H);
    ASSERT_TRUE(a.ortho);
    Camera b = a;
    const double pixel = 2 * a.half_height / H;
    b.target.x += 10 * pixel;
    b.eye.x += 10 * pixel;
    std::string err;
    Renderer r;
    ASSERT_TRUE(r.init(err)) << err;
    r.slide_pans_slower_than = 0;
    r.upload(s);
    r.draw_cached(a, W, H);
    r.draw_cached(a, W, H); // at rest, smoothed
    const std::vector<uint8_t> before = read_window();
    EXPECT_FALSE(r.draw_cached(b, W, H)); // slid, not rendered
    const std::vector<uint8_t> slid = read_window();
    long long off = 0, margin_drawn = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            for (int c = 0; c < 3; ++c) {
                const uint8_t v = slid[(size_t(y) * W + x) * 4 + c];
                if (x < W - 10)
                    off += v != before[(size_t(y) * W + x + 10) * 4 + c];
                else
                    margin_drawn += v != 255;
            }
    EXPECT_EQ(off, 0);
    EXPECT_EQ(margin_drawn, 0);
    EXPECT_TRUE(r.draw_cached(b, W, H)); // at rest: rendered, and what a snapshot shows
    const std::vector<uint8_t> rest = read_window();
    std::vector<uint8_t> snapshot;
    r.draw_to_pixels(b, W, H, snapshot);
    EXPECT_EQ(rest, snapshot);
}

// The cut view coloured by tet quality: the cut faces take the bins of their tets' smallest
// dihedral angle (a TetGen mesh has several), the legend names the five bins, and the
// boundary keeps its colour; plain colouring leaves one colour on the cut.
TEST(Render, VolumeCutColouredByQualityHasItsBinsAndLegend) {
    TetMesh m = load_volume(std::string(DECIMO_SOURCE_DIR) + "/assets/bracket-tets.node");
    SceneOptions so;
    ClipPlane clip;
    auto colours = [](const Scene& s) {
        std::set<std::array<float, 4>> c(s.triangle_colors.begin(), s.triangle_colors.end());
        return c.size();
    };
    const Scene plain = build_volume_scene(m, nullptr, so, clip);
    TetColoring by_quality;
    by_quality.by = TetColoring::By::Quality;
    const Scene coloured = build_volume_scene(m, nullptr, so, clip, by_quality);
    EXPECT_EQ(colours(plain), 2u); // boundary and cut
    EXPECT_GE(colours(coloured), 4u);
    EXPECT_TRUE(plain.legend.empty());
    ASSERT_EQ(coloured.legend.size(), 5u);
    EXPECT_EQ(coloured.legend.front().text, "0 to 5 degrees");
    EXPECT_EQ(coloured.swatches.size(), 5u);
}

TEST(Render, ValidStackDiffersFromTheBackgroundAfterPhase1) {
    // The thesis leaves the Valid stack unshaded; on a white planar mesh that showed nothing.
    Fixture f = decimated_disk(25);
    SceneOptions o;
    o.overlays.stacks = true;
    o.overlays.phase = 1;
    o.legend = false;
    Scene s = build_scene(f.pts, f.faces, true, &f.record, o);
    Camera cam = fit_camera(s, double(W) / H);
    auto px = draw(s, cam);
    const auto& stacks = f.record.classification.phase1;
    int valid = 0;
    for (size_t t = 0; t < stacks.size(); ++t) {
        if (stacks[t] != Stack::Valid) continue;
        const int* q = &f.record.local_simplices[3 * t];
        Vec3d c{0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            const Vec3d& p = f.record.loop_positions[q[k]];
            c = {c.x + p.x / 3, c.y + p.y / 3, c.z + p.z / 3};
        }
        glm::dvec2 p = to_pixel(cam, s, W, H, c);
        auto rgb = at(px, int(p.x), int(p.y));
        EXPECT_FALSE(rgb[0] > 245 && rgb[1] > 245 && rgb[2] > 245)
            << "Valid triangle " << t << " is white at " << p.x << "," << p.y;
        ++valid;
    }
    EXPECT_GT(valid, 0);
}

TEST(Render, FittedCameraFramesA3dMeshFromAnyDirection) {
    // The mesh's pixels must touch no edge of the frame and fill at least half of it in one
    // direction, at wide and tall aspects, perspective and orthographic.
    SurfaceMesh m = load_surface(std::string(DECIMO_SOURCE_DIR) + "/assets/torus-1600.off");
    std::vector<Vec3d> pts;
    std::vector<int> faces;
    compact_surface(m, pts, faces);
    SceneOptions o;
    o.view = View::Shaded;
    o.legend = false;
    Scene s = build_scene(pts, faces, false, nullptr, o);
    s.labels.clear();
    for (int k = 0; k < 4; ++k) {
        Camera view;
        const double yaw = 0.7 + 1.3 * k, pitch = 0.2 + 0.3 * k;
        view.eye = {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                    std::sin(pitch)};
        view.ortho = k % 2 == 1;
        const double aspect = k < 2 ? double(W) / H : 0.5; // a strip between panels
        Camera cam = frame_points(pts, view, aspect);
        // Render at the asked aspect inside the fixed-size context: a W-wide frame, and a
        // H-high one for the tall case.
        const int fw = k < 2 ? W : int(H * aspect), fh = H;
        ensure_context();
        std::string err;
        Renderer r;
        ASSERT_TRUE(r.init(err)) << err;
        r.upload(s);
        std::vector<uint8_t> px;
        r.draw_to_pixels(cam, fw, fh, px);
        int x0 = fw, x1 = -1, y0 = fh, y1 = -1;
        for (int y = 0; y < fh; ++y)
            for (int x = 0; x < fw; ++x) {
                const uint8_t* c = &px[(static_cast<size_t>(y) * fw + x) * 4];
                if (c[0] > 245 && c[1] > 245 && c[2] > 245) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
            }
        ASSERT_GE(x1, 0) << "nothing drawn at orbit " << k;
        EXPECT_GT(x0, 0) << k;
        EXPECT_LT(x1, fw - 1) << k;
        EXPECT_GT(y0, 0) << k;
        EXPECT_LT(y1, fh - 1) << k;
        EXPECT_TRUE(x1 - x0 >= fw / 2 || y1 - y0 >= fh / 2)
            << "orbit " << k << ": " << x1 - x0 << " x " << y1 - y0 << " of " << fw << " x " << fh;
    }
}

TEST(Render, TheHoveredSimplexGetsItsCircleAfterPhase1) {
    // After Phase 1 only the Valid stack's circles are drawn; the triangle under the cursor
    // adds its own (and its outline), whatever its stack.
    Fixture f = decimated_disk(25);
    const auto& stacks = f.record.classification.phase1;
    int other = -1; // the smallest such circle, so it is drawn and not culled to a marker
    for (size_t t = 0; t < stacks.size(); ++t)
        if (stacks[t] != Stack::Valid &&
            (other < 0 || f.record.circles[t].radius < f.record.circles[other].radius))
            other = int(t);
    ASSERT_GE(other, 0) << "the fixture's step has no non-Valid triangle after Phase 1";
    SceneOptions o;
    o.overlays = {true, true, true, 1};
    const Scene plain = build_scene(f.pts, f.faces, true, &f.record, o);
    o.hovered_simplex = other;
    const Scene hovered = build_scene(f.pts, f.faces, true, &f.record, o);
    EXPECT_GT(hovered.lines.size(), plain.lines.size() + 3);
}

TEST(Render, AHeatMapOfRoundOffStaysPale) {
    // A surface decimated on its own planes differs from the original by round-off only;
    // the ramp must not stretch 1e-16 to its darkest red.
    Scene s;
    s.triangles.assign(6, Vec3d{0, 0, 0});
    s.triangle_colors.assign(2, Color{1, 1, 1, 1});
    s.overlay_triangles_begin = 2;
    apply_heat_map(s, {0.0, 2e-16}, 1.0, "distance");
    EXPECT_EQ(s.triangle_colors[1], heat_color(0));
    apply_heat_map(s, {0.0, 0.5}, 1.0, "distance");
    EXPECT_EQ(s.triangle_colors[1], heat_color(1)); // a real error still spans the ramp
}
