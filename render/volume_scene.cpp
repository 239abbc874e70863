#include "volume_scene.hpp"

#include "mesh/tet_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

namespace decimo::render {

namespace {

constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
const Color kBoundary = {0.72f, 0.78f, 0.86f, 1};
const Color kCut = {0.96f, 0.80f, 0.55f, 1};
const Color kLoop = {0.05f, 0.2f, 0.85f, 1};
const Color kCandidate = {0.9f, 0.1f, 0.1f, 1};
const Color kEdge = {0.15f, 0.15f, 0.15f, 1};

double coord(const Vec3d& p, int axis) {
    return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

// Bins of the smallest dihedral angle (degrees) an FEM user reads: slivers red, good green.
constexpr double kDihedralBins[] = {0, 5, 10, 20, 40};
const Color kBinColors[5] = {{0.85f, 0.1f, 0.1f, 1},
                             {0.95f, 0.5f, 0.1f, 1},
                             {0.95f, 0.85f, 0.2f, 1},
                             {0.6f, 0.85f, 0.35f, 1},
                             {0.2f, 0.65f, 0.3f, 1}};
// A field's range in five bins, blue (low) to red (high).
const Color kFieldColors[5] = {{0.2f, 0.3f, 0.85f, 1},
                               {0.3f, 0.75f, 0.9f, 1},
                               {0.45f, 0.8f, 0.4f, 1},
                               {0.95f, 0.8f, 0.25f, 1},
                               {0.85f, 0.2f, 0.15f, 1}};

// Whether a tet is on the kept side of a cut, by its centroid.
struct CutTest {
    const TetMesh& m;
    const ClipPlane& clip;
    double at;
    CutTest(const TetMesh& mesh, const ClipPlane& c, const Vec3d& lo, const Vec3d& hi)
        : m(mesh), clip(c),
          at(c.axis < 0
                 ? 0
                 : coord(lo, c.axis) + c.fraction * (coord(hi, c.axis) - coord(lo, c.axis))) {}
    bool keeps(int t) const {
        if (clip.axis < 0) return true;
        double c = 0;
        for (int v : m.tets[t])
            c += coord(m.points[v], clip.axis);
        return clip.keep_above ? c / 4 >= at : c / 4 <= at;
    }
};

} // namespace

void used_box(const TetMesh& m, Vec3d& lo, Vec3d& hi) {
    lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t v = 0; v < m.points.size(); ++v) {
        if (m.vertex_tet[v] < 0) continue;
        const Vec3d& p = m.points[v];
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    if (lo.x > hi.x) lo = hi = {0, 0, 0}; // no vertex in use
}

std::vector<Vec3d> points_shown(const TetMesh& m, const ClipPlane& clip) {
    Vec3d lo, hi;
    used_box(m, lo, hi);
    const CutTest cut{m, clip, lo, hi};
    std::vector<char> shown(m.points.size(), 0);
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t] && cut.keeps(static_cast<int>(t)))
            for (int v : m.tets[t])
                shown[v] = 1;
    std::vector<Vec3d> out;
    for (size_t v = 0; v < shown.size(); ++v)
        if (shown[v]) out.push_back(m.points[v]);
    return out;
}

ClipPlane default_clip(const Vec3d& lo, const Vec3d& hi, const Vec3d& to_eye) {
    ClipPlane c;
    const double e[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
    c.axis = static_cast<int>(std::min_element(e, e + 3) - e);
    face_cut_to(c, to_eye);
    return c;
}

bool face_cut_to(ClipPlane& clip, const Vec3d& to_eye) {
    if (clip.axis < 0) return false;
    const bool above = coord(to_eye, clip.axis) < 0;
    const bool changed = above != clip.keep_above;
    clip.keep_above = above;
    return changed;
}

Scene build_volume_scene(const TetMesh& m, const StepRecord* r, const SceneOptions& o,
                         const ClipPlane& clip, const TetColoring& coloring) {
    Scene s;
    s.planar = false;
    s.shade = true;
    s.mesh_edges = o.view != View::Shaded;
    used_box(m, s.lo, s.hi);
    // Keep the tets whose centroid lies on the kept side of the clip plane; draw the faces
    // of the kept set that face nothing kept: the boundary (blue-grey) and the cut (sand).
    const CutTest cut{m, clip, s.lo, s.hi};
    auto kept = [&](int t) { return t >= 0 && m.alive[t] && cut.keeps(t); };
    const PointField* field = coloring.by == TetColoring::By::Field
                                  ? find_point_field(m.point_fields, coloring.field)
                                  : nullptr;
    if (field && field->components != 1) field = nullptr;
    double field_lo = INFINITY, field_hi = -INFINITY;
    if (field)
        for (size_t v = 0; v < m.points.size(); ++v)
            if (m.vertex_tet[v] >= 0)
                field_lo = std::min(field_lo, field->values[v]),
                field_hi = std::max(field_hi, field->values[v]);
    auto field_bin = [&](double x) {
        const double u = field_hi > field_lo ? (x - field_lo) / (field_hi - field_lo) : 0;
        return std::clamp(static_cast<int>(u * 5), 0, 4);
    };
    auto cut_color = [&](size_t t, int face) {
        const auto& q = m.tets[t];
        if (coloring.by == TetColoring::By::Quality) {
            const double d =
                dihedral_range(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]])
                    .min_deg;
            int bin = 0;
            while (bin + 1 < 5 && d >= kDihedralBins[bin + 1])
                ++bin;
            return kBinColors[bin];
        }
        if (field) {
            double sum = 0;
            for (int k = 0; k < 3; ++k)
                sum += field->values[q[kFace[face][k]]];
            return kFieldColors[field_bin(sum / 3)];
        }
        return kCut;
    };
    size_t tets = 0;
    for (size_t t = 0; t < m.tets.size(); ++t) {
        if (!m.alive[t]) continue;
        ++tets;
        if (!kept(static_cast<int>(t))) continue;
        for (int i = 0; i < 4; ++i) {
            int n = m.nb[t][i];
            if (kept(n)) continue;
            for (int k = 0; k < 3; ++k)
                s.triangles.push_back(m.points[m.tets[t][kFace[i][k]]]);
            s.triangle_colors.push_back(n < 0 ? kBoundary : cut_color(t, i));
        }
    }
    s.overlay_triangles_begin = s.triangles.size() / 3;
    if (r && r->vertices_per_simplex == 4 && !r->loop.empty()) {
        auto P = [&](int i) { return r->loop_positions[i]; };
        const auto& stacks =
            o.overlays.phase == 1 ? r->classification.phase1 : r->classification.phase2;
        if (o.overlays.stacks) {
            const size_t n = r->local_simplices.size() / 4;
            for (size_t t = 0; t < n; ++t) {
                Stack st = t < stacks.size() ? stacks[t] : Stack::Interior;
                const int* q = &r->local_simplices[4 * t];
                for (int i = 0; i < 4; ++i) {
                    for (int k = 0; k < 3; ++k)
                        s.triangles.push_back(P(q[kFace[i][k]]));
                    Color c = stack_color(st);
                    c[3] = st == Stack::Valid ? 0.35f : 0.55f; // see the tets behind
                    s.triangle_colors.push_back(c);
                }
                for (int a = 0; a < 4; ++a)
                    for (int b = a + 1; b < 4; ++b)
                        s.lines.push_back({P(q[a]), P(q[b]), kEdge, 1.2f});
            }
        }
        if (o.overlays.loop) {
            // Link faces from their keys: 21 bits per loop-local index.
            for (uint64_t key : r->loop_faces) {
                int f[3] = {int((key >> 42) & 0x1fffff), int((key >> 21) & 0x1fffff),
                            int(key & 0x1fffff)};
                for (int e = 0; e < 3; ++e)
                    s.lines.push_back({P(f[e]), P(f[(e + 1) % 3]), kLoop, 2.5f});
            }
            for (size_t i = 0; i < r->loop.size(); ++i)
                s.points.push_back({P(int(i)), kLoop, 4.0f});
        }
        // Only the spheres of the Valid stack (the tets kept at the phase shown) and none
        // much larger than the link: all of them bury the link in outlines.
        Vec3d link_lo = r->candidate_position, link_hi = link_lo;
        for (const auto& p : r->loop_positions) {
            link_lo = {std::min(link_lo.x, p.x), std::min(link_lo.y, p.y),
                       std::min(link_lo.z, p.z)};
            link_hi = {std::max(link_hi.x, p.x), std::max(link_hi.y, p.y),
                       std::max(link_hi.z, p.z)};
        }
        const double link_size =
            std::hypot(link_hi.x - link_lo.x, link_hi.y - link_lo.y, link_hi.z - link_lo.z);
        if (o.overlays.circles)
            for (size_t t = 0; t < r->spheres.size(); ++t) {
                const Sphere& sp = r->spheres[t];
                if (!(sp.radius > 0) || sp.radius > 1.5 * link_size) continue;
                if (t < stacks.size() && stacks[t] != Stack::Valid) continue;
                // A sphere as the great circle facing the eye (its outline, near enough),
                // or as three great circles when the eye is not known.
                const glm::dvec3 d(o.view_direction.x, o.view_direction.y, o.view_direction.z);
                std::vector<std::pair<glm::dvec3, glm::dvec3>> frames;
                if (glm::length(d) > 0) {
                    const glm::dvec3 n = glm::normalize(d);
                    glm::dvec3 u = glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0)
                                                                     : glm::dvec3(0, 1, 0));
                    u = glm::normalize(u);
                    frames.push_back({u, glm::cross(n, u)});
                } else {
                    frames = {
                        {{0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}}};
                }
                const glm::dvec3 c(sp.centre.x, sp.centre.y, sp.centre.z);
                const int seg = 64;
                for (const auto& frame : frames)
                    for (int k = 0; k < seg; ++k) {
                        auto at = [&](int i) {
                            const double a = 2 * M_PI * i / seg;
                            const glm::dvec3 q = c + sp.radius * (std::cos(a) * frame.first +
                                                                  std::sin(a) * frame.second);
                            return Vec3d{q.x, q.y, q.z};
                        };
                        s.lines.push_back({at(k), at(k + 1), {0.5f, 0.5f, 0.5f, 0.6f}, 1.0f});
                    }
            }
        s.points.push_back({r->candidate_position, kCandidate, 6.0f});
        if (o.focus) {
            s.focus_points = r->loop_positions;
            s.focus_points.push_back(r->candidate_position);
            s.focus_margin = 0.12;
        }
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s%s%zu vertices  %zu tets%s", o.title.c_str(),
                  o.title.empty() ? "" : "  ", m.vertex_count(), tets,
                  clip.axis >= 0 ? "  (cut open)" : "");
    s.labels.push_back({buf, 10, 10, {0, 0, 0, 1}, 2.0f});
    // The legend: five swatches with their ranges, below the captions.
    if (coloring.by == TetColoring::By::Quality || field) {
        s.legend_title = field ? "cut coloured by " + field->name
                               : std::string("cut coloured by smallest dihedral angle");
        for (int b = 0; b < 5; ++b) {
            if (field) {
                const double w = (field_hi - field_lo) / 5;
                std::snprintf(buf, sizeof buf, "%.4g to %.4g", field_lo + b * w,
                              field_lo + (b + 1) * w);
            } else if (b < 4) {
                std::snprintf(buf, sizeof buf, "%g to %g degrees", kDihedralBins[b],
                              kDihedralBins[b + 1]);
            } else {
                std::snprintf(buf, sizeof buf, "%g degrees and more", kDihedralBins[b]);
            }
            s.legend.push_back({field ? kFieldColors[b] : kBinColors[b], buf});
        }
        const float y0 = 60;
        s.labels.push_back({s.legend_title, 10, y0, {0, 0, 0, 1}, 1.5f});
        for (size_t b = 0; b < s.legend.size(); ++b) {
            const float y = y0 + 20 + 20 * static_cast<float>(b);
            s.swatches.push_back({10, y, 16, 14, s.legend[b].color});
            s.labels.push_back({s.legend[b].text, 32, y + 2, {0, 0, 0, 1}, 1.5f});
        }
    }
    if (r && r->candidate >= 0) {
        std::snprintf(buf, sizeof buf, ", %zu local tets", r->local_simplices.size() / 4);
        s.labels.push_back({step_caption(*r) + buf, 10, 34, {0, 0, 0, 1}, 2.0f});
    }
    if (o.dark) apply_dark_theme(s);
    return s;
}

} // namespace decimo::render
