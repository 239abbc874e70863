#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace decimo::render {

namespace {

const Color kBlack = {0, 0, 0, 1};
const Color kLoop = {0.05f, 0.2f, 0.85f, 1};
const Color kSecondHalf = {0.0f, 0.6f, 0.55f, 1};   // the other half of a loop split at a feature
const Color kFeatureLine = {0.95f, 0.55f, 0.0f, 1}; // the feature line across a split loop
const Color kCircle = {0.45f, 0.45f, 0.45f, 1};
const Color kHolds = {0.85f, 0.1f, 0.1f, 1};
const Color kCandidate = {0.9f, 0.1f, 0.1f, 1};
const Color kSurface = {0.72f, 0.78f, 0.86f, 1};
const Color kPlanar = {1, 1, 1, 1};
const Color kValidOutline = {0.1f, 0.5f, 0.2f, 1};
const Color kHovered = {0.95f, 0.45f, 0.0f, 1}; // the simplex under the cursor and its circle
// A step's frame is this many times the loop's extent; circles with a radius above
// kCircleCull loop extents are drawn as markers on the frame's edge.
constexpr double kFrameFromLoop = 1.8;
constexpr double kCircleCull = 1.5;

// A point of the record's projection plane back in 3D.
Vec3d unproject(const StepRecord& r, const Vec2& p) {
    return {r.plane_origin.x + p.x * r.plane_x.x + p.y * r.plane_y.x,
            r.plane_origin.y + p.x * r.plane_x.y + p.y * r.plane_y.y,
            r.plane_origin.z + p.x * r.plane_x.z + p.y * r.plane_y.z};
}

void add_record(Scene& s, const StepRecord& r, const SceneOptions& o) {
    const int n = static_cast<int>(r.loop.size());
    if (n == 0) return;
    auto pos = [&](int i) { return r.loop_positions[i]; };
    if (o.overlays.stacks && r.vertices_per_simplex == 3) {
        const auto& stacks =
            o.overlays.phase == 1 ? r.classification.phase1 : r.classification.phase2;
        const size_t tris = r.local_simplices.size() / 3;
        for (size_t t = 0; t < tris; ++t) {
            Stack st = t < stacks.size() ? stacks[t] : Stack::Interior;
            const int* q = &r.local_simplices[3 * t];
            for (int k = 0; k < 3; ++k)
                s.triangles.push_back(pos(q[k]));
            s.triangle_colors.push_back(stack_color(st));
            // The Valid stack is tinted and outlined, so it reads on a white mesh as well.
            if (st == Stack::Valid)
                for (int k = 0; k < 3; ++k)
                    s.lines.push_back({pos(q[k]), pos(q[(k + 1) % 3]), kValidOutline, 2.5f});
            if (static_cast<int>(t) == o.hovered_simplex)
                for (int k = 0; k < 3; ++k)
                    s.lines.push_back({pos(q[k]), pos(q[(k + 1) % 3]), kHovered, 3.0f});
        }
    }
    // The loop's extent on its plane: circles much larger than it would streak across the
    // picture, so they become a marker on the frame's edge pointing at their centre.
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const Vec2& p : r.loop_projected) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    const double loop_size = r.loop_projected.empty() ? 0 : std::hypot(hi_x - lo_x, hi_y - lo_y);
    const Vec2 loop_mid{(lo_x + hi_x) / 2, (lo_y + hi_y) / 2};
    if (o.overlays.circles) {
        const auto& stacks =
            o.overlays.phase == 1 ? r.classification.phase1 : r.classification.phase2;
        for (size_t t = 0; t < r.circles.size(); ++t) {
            const Circle& c = r.circles[t];
            // After Phase 1 the circles of the Valid stack are the ones being processed;
            // the full set stays for the final picture, like Figure 3.5.
            const bool hovered = static_cast<int>(t) == o.hovered_simplex;
            if (o.overlays.stacks && o.overlays.phase == 1 && t < stacks.size() &&
                stacks[t] != Stack::Valid && !hovered)
                continue;
            if (!(c.radius > 0)) continue;
            if (c.radius > kCircleCull * loop_size) {
                const double dx = c.centre.x - loop_mid.x, dy = c.centre.y - loop_mid.y;
                const double d = std::max(std::hypot(dx, dy), 1e-300);
                const double edge = 0.5 * loop_size * kFrameFromLoop;
                s.points.push_back(
                    {unproject(r, {loop_mid.x + dx / d * edge, loop_mid.y + dy / d * edge}),
                     c.holds_vertex ? kHolds : kCircle, 4.0f});
                continue;
            }
            const int segments = 96;
            for (int k = 0; k < segments; ++k) {
                double a0 = 2 * M_PI * k / segments, a1 = 2 * M_PI * (k + 1) / segments;
                Vec2 p0{c.centre.x + c.radius * std::cos(a0), c.centre.y + c.radius * std::sin(a0)};
                Vec2 p1{c.centre.x + c.radius * std::cos(a1), c.centre.y + c.radius * std::sin(a1)};
                s.lines.push_back({unproject(r, p0), unproject(r, p1),
                                   hovered          ? kHovered
                                   : c.holds_vertex ? kHolds
                                                    : kCircle,
                                   hovered          ? 2.5f
                                   : c.holds_vertex ? 2.0f
                                                    : 1.0f});
            }
            s.points.push_back({unproject(r, c.centre), {0.6f, 0.6f, 0.6f, 1}, 3.5f});
        }
    }
    if (o.overlays.loop) {
        // A loop split at a feature line: its two halves in two colours, and the feature
        // line (the new edge between the two feature neighbours) across it.
        const int fa = r.feature_ends[0], fb = r.feature_ends[1];
        const bool split = fa >= 0 && fb >= 0 && fa < n && fb < n;
        for (int i = 0; i < n; ++i) {
            const bool second = split && !(i >= fa && i < fb);
            s.lines.push_back({pos(i), pos((i + 1) % n), second ? kSecondHalf : kLoop, 4.0f});
        }
        if (split) s.lines.push_back({pos(fa), pos(fb), kFeatureLine, 3.0f});
        for (int i = 0; i < n; ++i)
            s.points.push_back({pos(i), kLoop, 4.5f});
    }
    if (o.overlays.loop || o.overlays.stacks || o.overlays.circles) {
        s.points.push_back({r.candidate_position, kCandidate, 6.0f});
        if (o.focus) {
            // Looking along the average plane's normal at the loop, like Figures 3.5-3.9,
            // with room around it for the circles that are drawn.
            s.focus_points = r.loop_positions;
            s.focus_points.push_back(r.candidate_position);
            s.focus_margin = 1 - 1 / kFrameFromLoop;
            s.focus_normal = r.plane_normal;
            s.focus_up = r.plane_y;
        }
    }
}

} // namespace

std::string step_caption(const StepRecord& r) {
    char head[120], tail[160] = "";
    std::snprintf(head, sizeof head, "step %llu: vertex %d ",
                  static_cast<unsigned long long>(r.step), r.candidate);
    if (r.outcome == Outcome::Removed) {
        std::snprintf(tail, sizeof tail, "removed, loop of %zu, %s fill%s", r.loop.size(),
                      to_string(r.path), r.feature_ends[0] >= 0 ? ", split at a feature" : "");
        return std::string(head) + tail;
    }
    const char* why = "";
    switch (r.reason) {
    case Reason::None:
        why = "not tried";
        break;
    case Reason::Boundary:
        why = "on the boundary";
        break;
    case Reason::Frozen:
        why = "frozen (a region, or a degenerate element)";
        break;
    case Reason::NonManifold:
        why = "its star is not a disk";
        break;
    case Reason::Criterion:
        why = "the criterion refused it";
        break;
    case Reason::ProjectionDegenerate:
        why = "its loop is degenerate on the plane";
        break;
    case Reason::Classification:
        why = "the classification failed";
        break;
    case Reason::CountMismatch:
        why = "the fill has the wrong number of elements";
        break;
    case Reason::EdgeExists:
        why = "a new edge exists already";
        break;
    case Reason::Flipped:
        why = "a new element would be inverted";
        break;
    case Reason::MeasureChanged:
        why = "the hole's area (volume) would change";
        break;
    case Reason::OriginalDistance:
        why = "a removed point would end too far away";
        break;
    case Reason::ElementIncrease:
        why = "more elements than the star";
        break;
    case Reason::Feature:
        why = "a corner, or a feature line would be crossed";
        break;
    case Reason::Quality:
        why = "no fill meets the quality bounds";
        break;
    }
    if (r.reason == Reason::Classification)
        std::snprintf(tail, sizeof tail, " (%s)", to_string(r.classify_failure));
    else if (r.reason == Reason::Criterion || r.reason == Reason::OriginalDistance)
        std::snprintf(tail, sizeof tail, " (cost %.3g)", r.cost);
    return std::string(head) + "kept, loop of " + std::to_string(r.loop.size()) + ": " + why + tail;
}

Color background_color(bool dark) {
    return dark ? Color{0.13f, 0.14f, 0.16f, 1} : Color{1, 1, 1, 1};
}

void apply_dark_theme(Scene& s) {
    s.background = background_color(true);
    for (SceneLabel& l : s.labels)
        if (l.color == kBlack) l.color = {0.92f, 0.92f, 0.92f, 1};
    for (SceneLabel& l : s.labels)
        l.backing = {s.background[0], s.background[1], s.background[2], l.backing[3]};
    for (SceneSwatch& w : s.swatches)
        if (w.color == kBlack) w.color = {0.92f, 0.92f, 0.92f, 1};
}

Color stack_color(Stack s) {
    switch (s) {
    case Stack::Valid: // the thesis leaves it unshaded; a green tint keeps it off white
        return {0.80f, 0.93f, 0.80f, 1};
    case Stack::Interior:
        return {0.78f, 0.78f, 0.78f, 1};
    case Stack::Exterior:
        return {0.42f, 0.42f, 0.42f, 1};
    }
    return kBlack;
}

Scene build_scene(const std::vector<Vec3d>& points, const std::vector<int>& faces, bool planar,
                  const StepRecord* record, const SceneOptions& o) {
    Scene s;
    s.planar = planar;
    s.shade = !planar;
    if (!points.empty()) {
        s.lo = s.hi = points[0];
        for (const auto& p : points) {
            s.lo = {std::min(s.lo.x, p.x), std::min(s.lo.y, p.y), std::min(s.lo.z, p.z)};
            s.hi = {std::max(s.hi.x, p.x), std::max(s.hi.y, p.y), std::max(s.hi.z, p.z)};
        }
    }
    // Wireframe is the mesh unshaded in the background colour with its edges: hidden
    // edges stay hidden, as in the thesis's wireframe figures.
    const size_t nf = faces.size() / 3;
    s.mesh_edges = o.view != View::Shaded;
    if (o.view == View::Wireframe) s.shade = false;
    s.triangles.reserve(3 * nf);
    for (size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k)
            s.triangles.push_back(points[faces[3 * f + k]]);
    s.triangle_colors.assign(nf, planar || o.view == View::Wireframe ? kPlanar : kSurface);
    s.overlay_triangles_begin = s.triangles.size() / 3;
    if (record) add_record(s, *record, o);

    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s%zu vertices  %zu triangles", o.title.c_str(),
                  o.title.empty() ? "" : "  ", points.size(), nf);
    s.labels.push_back({buf, 10, 10, kBlack, 2.0f});
    if (record && record->candidate >= 0)
        s.labels.push_back({step_caption(*record), 10, 34, kBlack, 2.0f});
    if (o.legend && record && o.overlays.stacks) {
        const char* names[3] = {"Valid", "Interior", "Exterior"};
        for (int i = 0; i < 3; ++i) {
            float y = 62.0f + 26.0f * i;
            s.swatches.push_back({10, y - 1, 20, 18, kBlack});
            s.swatches.push_back({12, y + 1, 16, 14, stack_color(static_cast<Stack>(i))});
            s.labels.push_back({names[i], 38, y + 2, kBlack, 2.0f});
        }
        s.labels.push_back(
            {o.overlays.phase == 1 ? "after Phase 1" : "after Phase 2", 10, 142, kBlack, 2.0f});
    }
    if (o.dark) apply_dark_theme(s);
    return s;
}

} // namespace decimo::render
