#include "decimate/surface_removal.hpp"

#include "decimate/loop_fills.hpp"
#include "decimate/polygon_fallback.hpp"
#include "geometry/star_delaunay_2d.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace decimo {

namespace {

// The halfedge a -> b, or an invalid handle. OpenMesh's find_halfedge does the same, but
// it lives in the shared library (with its asserts on) and showed up in the profile.
TriMesh::HalfedgeHandle halfedge_between(const TriMesh& mesh, TriMesh::VertexHandle a,
                                         TriMesh::VertexHandle b) {
    TriMesh::HalfedgeHandle found;
    each_outgoing(mesh, a, [&](TriMesh::HalfedgeHandle h) {
        if (mesh.to_vertex_handle(h) == b) found = h;
        return !found.is_valid();
    });
    return found;
}

// Side faces (non-manifold input kept beside the mesh) have only frozen, defect vertices,
// so the sorted searches run only where such vertices meet.
bool on_side_edge(const SurfaceMesh& m, int a, int b) {
    return !m.side_faces.empty() && m.input_defect[a] && m.input_defect[b] && m.side_edge(a, b);
}

bool doubles_side_face(const SurfaceMesh& m, int a, int b, int c) {
    return !m.side_faces.empty() && m.input_defect[a] && m.input_defect[b] && m.input_defect[c] &&
           m.side_face(a, b, c);
}

double area2(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// A new edge a-b that is an edge of the mesh or of its side faces already.
bool edge_taken(const SurfaceMesh& m, TriMesh::VertexHandle a, TriMesh::VertexHandle b) {
    return halfedge_between(m.mesh, a, b).is_valid() || on_side_edge(m, a.idx(), b.idx());
}

// The third vertex of the face across loop edge a -> b (the face of b -> a), or an invalid
// handle where the edge is on the boundary.
TriMesh::VertexHandle far_across(const TriMesh& mesh, TriMesh::VertexHandle a,
                                 TriMesh::VertexHandle b) {
    const auto h = halfedge_between(mesh, b, a);
    if (!h.is_valid() || mesh.is_boundary(h)) return TriMesh::VertexHandle();
    return mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
}

// Faces across an edge whose normals differ by more than this lie on each other.
constexpr double kFoldCos = -0.9999998; // 179.96 degrees

// Whether a new triangle of normal nn on the loop edge `loop_he` (a -> b, in the star)
// folds flat onto the face across it: the last two removals of an octahedron's apexes would
// leave a square covered twice.
bool folds_across(const TriMesh& mesh, TriMesh::HalfedgeHandle loop_he, const Vec3& nn) {
    const TriMesh::HalfedgeHandle across = mesh.opposite_halfedge_handle(loop_he);
    if (mesh.is_boundary(across)) return false;
    const Vec3 &pa = mesh.point(mesh.from_vertex_handle(loop_he)),
               &pb = mesh.point(mesh.to_vertex_handle(loop_he));
    const Vec3& pf = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(across)));
    const Vec3 nf = OpenMesh::cross(pa - pb, pf - pb);
    // dot < kFoldCos |nn| |nf| with kFoldCos < 0, squared: no root for the usual dot >= 0.
    const double dn = OpenMesh::dot(nn, nf);
    return dn < 0 && dn * dn > kFoldCos * kFoldCos * nn.sqrnorm() * nf.sqrnorm();
}

// Whether the angle between a and b exceeds the one whose cosine is `cos_limit`:
// dot < cos_limit |a| |b|, compared squared so that no root is taken.
bool turns_past(const Vec3& a, const Vec3& b, double cos_limit) {
    const double dn = OpenMesh::dot(a, b);
    const double bound2 = cos_limit * cos_limit * a.sqrnorm() * b.sqrnorm();
    return cos_limit >= 0 ? dn < 0 || dn * dn < bound2 : dn < 0 && dn * dn > bound2;
}

} // namespace

Reason SurfaceRemover::plan(const SurfaceMesh& m, TriMesh::VertexHandle v,
                            const RemovalOptions& opt, Criterion* criterion, StepRecord* record) {
    begin_plan();
    knows_cheapest_ = std::exchange(expecting_, false);
    recording_ = record != nullptr;
    if (record) {
        record->clear();
        record->candidate = v.idx();
        const Vec3& p = m.mesh.point(v);
        record->candidate_position = {p[0], p[1], p[2]};
    }
    auto finish = [&](Reason r) {
        if (r != Reason::None) planned_.clear(), path_ = RemovalPath::None;
        if (record) {
            fill_record(m, *record);
            record->outcome = r == Reason::None ? Outcome::Removed : Outcome::Rejected;
            record->reason = r;
        }
        return r;
    };

    if (m.mesh.status(v).deleted()) return finish(Reason::Frozen);
    if (!m.frozen.empty() && m.frozen[v.idx()]) return finish(Reason::Frozen);
    StarStatus st = gather_star(m, v, star_);
    if (st == StarStatus::NonManifold) return finish(Reason::NonManifold);
    if (st == StarStatus::Degenerate) return finish(Reason::ProjectionDegenerate);
    return finish(plan_star(m, opt, criterion));
}

Reason SurfaceRemover::plan_bounded(const SurfaceMesh& m, const RemovalOptions& opt,
                                    Criterion* criterion) {
    // least_cost_bound() began this plan and gathered the star.
    recording_ = false;
    const Reason r = plan_star(m, opt, criterion);
    if (r != Reason::None) planned_.clear(), path_ = RemovalPath::None;
    return r;
}

Reason SurfaceRemover::plan_star(const SurfaceMesh& m, const RemovalOptions& opt,
                                 Criterion* criterion) {
    const TriMesh::VertexHandle v = star_.v;
    const int d = static_cast<int>(star_.loop.size());

    Reason reason = Reason::None;
    if (star_.boundary) {
        // Boundary decimation: distance to the edge through the two boundary neighbours.
        if (opt.boundary_tolerance < 0) return Reason::Boundary;
        const Vec3& p = m.mesh.point(star_.loop.front());
        const Vec3& q = m.mesh.point(star_.loop.back());
        double d2 = point_triangle_distance2(m.mesh.point(v), p, q, q);
        if (std::sqrt(d2) > opt.boundary_tolerance) return Reason::Boundary;
        // Only convex (or straight) boundary corners: the chord must cut into the star.
        if (orient2d(star_.loop2d.back(), star_.loop2d.front(), star_.v2d) > 0)
            return Reason::Boundary;
    } else if (m.kind == MeshKind::Surface && opt.features && opt.features->any() &&
               split_at_feature(m, opt, reason)) {
        if (reason != Reason::None) return reason;
    }
    if (!star_.boundary && criterion && !criterion->accepts(m, star_)) return Reason::Criterion;
    if (patch_count_ == 0) { // the whole loop
        Patch& p = patches_[0];
        p.idx.resize(d);
        for (int i = 0; i < d; ++i)
            p.idx[i] = i;
        p.p2d.assign(star_.loop2d.begin(), star_.loop2d.end());
        p.normal = star_.normal;
        p.open = star_.boundary;
        patch_count_ = 1;
    }
    if (opt.min_angle > 0) {
        star_min_angle_ = 180;
        const Vec3& pv = m.mesh.point(v);
        for (int i = 0; i < star_.face_count(); ++i)
            star_min_angle_ = std::min(
                star_min_angle_, smallest_angle_deg(pv, m.mesh.point(star_.loop[i]),
                                                    m.mesh.point(star_.loop[next_in_loop(i, d)])));
    }
    // Angles are compared by their cosines (surfaces only: planar fills have no 3D angle to
    // bound): the normals' limit's when the options change, the angle floor's per star and
    // only where there is one (two cosines a plan were 0.4% of a run).
    if (m.kind == MeshKind::Surface) {
        if (opt.max_normal_change != normal_cos_degrees_) {
            normal_cos_degrees_ = opt.max_normal_change;
            normal_cos_ = std::cos(opt.max_normal_change * M_PI / 180);
        }
        if (opt.min_angle > 0)
            floor_cos_ = std::cos(std::min(opt.min_angle, star_min_angle_) * M_PI / 180);
    }
    if (cheapest_fill_passes(m, opt, criterion)) {
        if (criterion && cost_ > criterion->tolerance()) return Reason::Criterion;
        return Reason::None;
    }
    // The candidate fills of each patch, checked as they are made or, deferred, as the
    // choice reaches them.
    first_fill_enough_ =
        pricing_only_ && !(criterion && criterion->prices_fill()) && opt.attribute_weights.empty();
    // A criterion that prices the star alone gives every fill one cost, and so does one
    // that prices a feature line's halves by the line's new segment alone (the quadric's):
    // then each patch's choice is its best-shaped fill that passes the checks. Fills are
    // ranked by shape and checked in that order, and the first to pass is the choice
    // (surfaces, where shape chooses). On the armadillo, whose scan noise makes many
    // feature lines, checking every fill of both halves was 5% of a run.
    double segment = 0; // asked only whether there is one: choose() prices the fill it picks
    const bool one_cost =
        opt.attribute_weights.empty() &&
        (patch_count_ == 1 ? !(criterion && criterion->prices_fill())
                           : criterion && criterion->segment_cost(m, star_, segment));
    // A guided criterion ranks one patch's fills by its guide's prices, as the shapes rank
    // them where every fill costs the same: only the first to pass is priced.
    guide_ranked_ = criterion && criterion->guide() && patch_count_ == 1 &&
                    opt.attribute_weights.empty(); // else attributes price every fill
    shape_ranked_ =
        !first_fill_enough_ && m.kind == MeshKind::Surface && (one_cost || guide_ranked_);
    // Fills priced by their triangles: one patch only, since with two each patch's fills
    // are weighed with the other's best held, which needs that one checked first.
    defer_checks_ = shape_ranked_ || (!first_fill_enough_ && criterion &&
                                      criterion->prices_fill() && patch_count_ == 1);
    for (size_t k = 0; k < patch_count_; ++k) {
        reason = gather_candidates(m, opt, k);
        if (reason != Reason::None) return reason;
    }
    reason = choose(m, opt, criterion);
    if (all_refused_) reason = after_all_refused(m, opt, criterion);
    return reason;
}

Reason SurfaceRemover::after_all_refused(const SurfaceMesh& m, const RemovalOptions& opt,
                                         Criterion* criterion) {
    defer_checks_ = false;
    if (patch_count_ != 1) {
        // With two patches the other's fills may not all have been checked: plan again,
        // checking each fill as it is made.
        Reason reason = Reason::None;
        for (size_t k = 0; k < patch_count_ && reason == Reason::None; ++k)
            reason = gather_candidates(m, opt, k);
        return reason == Reason::None ? choose(m, opt, criterion) : reason;
    }
    // One patch: choose() checked every fill, so planning again would make each one only to
    // refuse it (4.5% of the shark's run to 5%, in stars along its boundary).
    // What that plan would say: the local Delaunay fill's verdict or why there was none, or
    // the fallback's.
    Reason reason = delaunay_reason_[0];
    if (reason == Reason::None) reason = candidates_[0][0].verdict; // the Delaunay fill's
    candidate_count_[0] = 0;
    const Patch& p = patches_[0];
    if (!opt.fallback || !triangulate_polygon(p.p2d, ids_, chosen_)) return reason;
    double shape;
    reason = check(m, opt, p, chosen_, shape);
    if (reason != Reason::None) return reason;
    add_candidate(0, chosen_, RemovalPath::Fallback, shape, true);
    return choose(m, opt, criterion);
}

// Where the criterion names the triangle no fill can price below (the quadric's), the
// fill around it: the least cost of every triangulation of the loop, so the choice among
// the candidates below whenever it passes the checks (a fill of equal cost holds the same
// triangle, and this one is the best-shaped of those). One check instead of a dozen fills
// priced and ranked. A step drawn for the viewer, and every other loop, take the candidates.
bool SurfaceRemover::cheapest_fill_passes(const SurfaceMesh& m, const RemovalOptions& opt,
                                          Criterion* criterion) {
    const int d = static_cast<int>(star_.loop.size());
    std::array<int, 3> t;
    if (!opt.best_fill || recording_ || !criterion || m.kind != MeshKind::Surface ||
        patch_count_ != 1 || star_.boundary || d > kMaxLeastCostLoop ||
        !opt.attribute_weights.empty())
        return false;
    Criterion* guide = criterion->guide();
    if (bounded_) { // named by least_cost_bound(), the criterion's state still its
        t = bounded_triangle_, cost_ = bounded_cost_;
    } else if (!(guide ? guide : criterion)
                    ->cheapest_triangle(m, star_, t, cost_,
                                        knows_cheapest_ ? &expected_ : nullptr)) {
        return false;
    }
    patch_points_.clear();
    for (auto v : star_.loop)
        patch_points_.push_back(m.mesh.point(v));
    fill_around(patch_points_, t, chosen_, shape_scratch_);
    double shape; // not compared: no other fill costs as little
    if (check(m, opt, patches_[0], chosen_, shape, false) != Reason::None) return false;
    plan_chosen();
    path_ = RemovalPath::LeastCost; // cost_ and the criterion's state are the triangle's
    if (guide) cost_ = criterion->cost(m, star_, planned_, kUnlimited);
    return true;
}

bool SurfaceRemover::least_cost_bound(const SurfaceMesh& m, TriMesh::VertexHandle v,
                                      const RemovalOptions& opt, Criterion* criterion,
                                      double& bound, bool corners) {
    begin_plan();
    bounded_corner_ = false;
    if (!opt.best_fill || !criterion || criterion->guide() || m.kind != MeshKind::Surface ||
        !opt.attribute_weights.empty() || m.mesh.status(v).deleted() ||
        (!m.frozen.empty() && m.frozen[v.idx()]))
        return false;
    if (gather_star(m, v, star_) != StarStatus::Ok || star_.boundary ||
        star_.loop.size() > kMaxLeastCostLoop)
        return false;
    Reason reason = Reason::None;
    if (opt.features && opt.features->any() && split_at_feature(m, opt, reason)) {
        if (reason == Reason::None) {
            // On a feature line, split in two halves whose fills all cost the segment's
            // price, where the criterion has one.
            bounded_ = criterion->accepts(m, star_) && criterion->segment_cost(m, star_, bound);
            bounded_cost_ = bound;
            return bounded_;
        }
        if (reason != Reason::Feature || !corners) return false; // degenerate, or a kept corner
        bounded_corner_ = true;
    }
    bounded_ = criterion->accepts(m, star_) &&
               criterion->cheapest_triangle(m, star_, bounded_triangle_, bound);
    bounded_cost_ = bound;
    return bounded_;
}

// planned_ (global ids) for chosen_ (loop indices).
void SurfaceRemover::plan_chosen() {
    planned_.clear();
    for (const auto& t : chosen_)
        planned_.push_back(
            {star_.loop[t[0]].idx(), star_.loop[t[1]].idx(), star_.loop[t[2]].idx()});
}

// What a plan starts from: no choice, no tessellation, no patches (room for two).
void SurfaceRemover::begin_plan() {
    path_ = RemovalPath::None;
    cost_ = 0;
    replanned_ = false;
    bounded_ = false;
    knows_cheapest_ = false;
    classification_.clear();
    local_.clear();
    planned_.clear();
    chosen_.clear();
    loop_keys_.clear();
    patch_count_ = 0;
    if (patches_.size() < 2) patches_.resize(2), candidates_.resize(2), candidate_count_.resize(2);
}

namespace {
uint32_t loop_hash(const std::vector<TriMesh::VertexHandle>& loop) {
    uint32_t h = 2166136261u; // FNV-1a over the ids
    for (auto v : loop)
        h = (h ^ static_cast<uint32_t>(v.idx())) * 16777619u;
    return h;
}
} // namespace

bool SurfaceRemover::keep_choice(KeptChoice& out) const {
    out.count = 0;
    const size_t d = star_.loop.size();
    if (path_ == RemovalPath::None || star_.boundary || d > kMaxKept || chosen_.size() != d - 2)
        return false;
    for (size_t k = 0; k < chosen_.size(); ++k)
        for (int e = 0; e < 3; ++e)
            out.tris[k][e] = static_cast<uint8_t>(chosen_[k][e]);
    out.count = static_cast<uint8_t>(chosen_.size());
    out.path = path_;
    out.local = static_cast<uint8_t>(std::min<size_t>(local_triangle_count(), 255));
    out.loop_hash = loop_hash(star_.loop);
    return true;
}

bool SurfaceRemover::replan(const SurfaceMesh& m, TriMesh::VertexHandle v,
                            const RemovalOptions& opt, Criterion* criterion,
                            const KeptChoice& kept) {
    begin_plan();
    if (kept.count == 0 || m.mesh.status(v).deleted()) return false;
    if (gather_star(m, v, star_) != StarStatus::Ok || star_.boundary) return false;
    if (star_.loop.size() != size_t(kept.count) + 2 || loop_hash(star_.loop) != kept.loop_hash)
        return false;
    Reason reason = Reason::None;
    // The feature split sets what the criterion reads of the star (the line, its ends).
    if (m.kind == MeshKind::Surface && opt.features && opt.features->any() &&
        split_at_feature(m, opt, reason) && reason != Reason::None)
        return false;
    if (criterion && !criterion->accepts(m, star_)) return false;
    for (int k = 0; k < kept.count; ++k) {
        const auto& t = kept.tris[k];
        chosen_.push_back({t[0], t[1], t[2]});
    }
    plan_chosen();
    // The checks that look beyond the star: a removal elsewhere may have made one of the
    // fill's diagonals an edge since, or changed a face across its loop (the rest of
    // check() reads the star alone).
    if (!fits_outside(m)) return false;
    const double extra = opt.attribute_weights.empty() ? 0.0 : attribute_error(m, opt);
    cost_ = (criterion ? criterion->cost(m, star_, planned_, kUnlimited) : 0.0) + extra;
    if (criterion && cost_ > criterion->tolerance()) return false;
    path_ = kept.path;
    replanned_ = true;
    replanned_local_ = kept.local;
    return true;
}

bool SurfaceRemover::fits_outside(const SurfaceMesh& m) const {
    const int d = static_cast<int>(star_.loop.size());
    auto vh = [&](int i) { return star_.loop[i]; };
    for (const auto& t : chosen_) {
        if (doubles_side_face(m, vh(t[0]).idx(), vh(t[1]).idx(), vh(t[2]).idx())) return false;
        const Vec3 nn = OpenMesh::cross(m.mesh.point(vh(t[1])) - m.mesh.point(vh(t[0])),
                                        m.mesh.point(vh(t[2])) - m.mesh.point(vh(t[0])));
        for (int e = 0; e < 3; ++e) {
            const int i = t[e], j = t[(e + 1) % 3];
            if (j != next_in_loop(i, d)) {
                if (i < j && edge_taken(m, vh(i), vh(j))) return false; // each diagonal once
                continue;
            }
            // The face across must not be this triangle reversed, nor lie under it.
            if (d == 3 && far_across(m.mesh, vh(i), vh(j)) == vh(t[(e + 2) % 3])) return false;
            if (m.kind == MeshKind::Surface && folds_across(m.mesh, star_.loop_halfedges[i], nn))
                return false;
        }
    }
    return true;
}

// A vertex on exactly two feature edges is split along them into two halves; a corner (one
// feature edge, or three or more) stays. Returns true when the vertex is on a feature, with
// `reason` set if it cannot go.
bool SurfaceRemover::split_at_feature(const SurfaceMesh& m, const RemovalOptions& opt,
                                      Reason& reason) {
    if (!opt.features->touches(star_.v.idx())) return false;
    const TriMesh& mesh = m.mesh;
    const int d = static_cast<int>(star_.loop.size());
    const Vec3& pv = mesh.point(star_.v);
    int ends[3], count = 0;
    for (int i = 0; i < d; ++i)
        if (opt.features->contains(star_.v.idx(), star_.loop[i].idx())) {
            if (count < 3) ends[count] = i;
            ++count;
        }
    if (count == 0) return false;
    reason = Reason::None;
    if (count != 2) {
        reason = Reason::Feature;
        return true;
    }
    const int a = ends[0], b = ends[1];
    // Each half needs a triangle: two feature spokes on one face would fold the line onto it.
    if (b - a < 2 || d - (b - a) < 2) {
        reason = Reason::Feature;
        return true;
    }
    star_.feature = true;
    star_.feature_ends[0] = a;
    star_.feature_ends[1] = b;
    const Vec3 &pa = mesh.point(star_.loop[a]), &pb = mesh.point(star_.loop[b]);
    star_.feature_distance = std::sqrt(point_triangle_distance2(pv, pa, pb, pb));
    make_half(m, a, b, patches_[0]);
    make_half(m, b, a, patches_[1]);
    patch_count_ = 2;
    if (!(patches_[0].normal.sqrnorm() > 0) || !(patches_[1].normal.sqrnorm() > 0))
        reason = Reason::ProjectionDegenerate;
    return true;
}

// The half of the loop from loop index `from` counter-clockwise to `to`, projected on the
// area-weighted plane of the star faces it replaces (eq. 5.1 on that half alone).
void SurfaceRemover::make_half(const SurfaceMesh& m, int from, int to, Patch& p) {
    const TriMesh& mesh = m.mesh;
    const int d = static_cast<int>(star_.loop.size());
    p.idx.clear();
    for (int i = from;; i = next_in_loop(i, d)) {
        p.idx.push_back(i);
        if (i == to) break;
    }
    p.open = true;
    const Vec3& pv = mesh.point(star_.v);
    Vec3 n(0, 0, 0), c(0, 0, 0);
    double area = 0;
    for (size_t k = 0; k + 1 < p.idx.size(); ++k) {
        const Vec3& a = mesh.point(star_.loop[p.idx[k]]);
        const Vec3& b = mesh.point(star_.loop[p.idx[k + 1]]);
        const Vec3 cr = OpenMesh::cross(a - pv, b - pv);
        const double ai = 0.5 * cr.norm();
        n += 0.5 * cr;
        c += ai * (pv + a + b) / 3.0;
        area += ai;
    }
    p.p2d.clear();
    const double nl = n.norm();
    if (!(nl > 0) || !(area > 0)) {
        p.normal = Vec3(0, 0, 0);
        return;
    }
    p.normal = n / nl;
    c /= area;
    Vec3 ax = mesh.point(star_.loop[p.idx[0]]) - pv;
    ax -= OpenMesh::dot(ax, p.normal) * p.normal;
    if (!(ax.norm() > 0)) {
        p.normal = Vec3(0, 0, 0);
        return;
    }
    ax.normalize();
    const Vec3 ay = OpenMesh::cross(p.normal, ax);
    for (int i : p.idx) {
        const Vec3 q = mesh.point(star_.loop[i]) - c;
        p.p2d.push_back({OpenMesh::dot(q, ax), OpenMesh::dot(q, ay)});
    }
}

// The fills of patch `which` that pass every check: the thesis's local Delaunay + stacks
// first, then (best fill, surfaces) the fans and the best-shaped triangulation, and the
// constrained fallback when nothing else is valid. Planar input keeps the Delaunay fill
// whenever it is valid, so a Delaunay mesh stays Delaunay.
Reason SurfaceRemover::gather_candidates(const SurfaceMesh& m, const RemovalOptions& opt,
                                         size_t which) {
    const Patch& p = patches_[which];
    const int n = static_cast<int>(p.idx.size());
    size_t& count = candidate_count_[which];
    count = 0;
    // valid: the fill is known to pass check() (its shape then is the planar one, -1).
    auto add = [&](std::span<const std::array<int, 3>> tris, RemovalPath path, bool valid = false) {
        double shape = -1;
        if (!valid && !defer_checks_) {
            Reason r = check(m, opt, p, tris, shape);
            if (r != Reason::None) return r;
        } else if (!valid && shape_ranked_) {
            shape = shape_of(m, p, tris);
        }
        add_candidate(which, tris, path, shape, valid || !defer_checks_);
        return Reason::None;
    };
    ids_.resize(n);
    for (int i = 0; i < n; ++i)
        ids_[i] = star_.loop[p.idx[i]].idx();
    Reason reason = Reason::None;
    // The record shows the first patch's tessellation and stacks (the whole loop unless
    // the loop is split at a feature).
    std::vector<std::array<int, 3>>& local = which == 0 ? local_ : scratch_tris_;
    local.clear();
    const bool whole = patch_count_ == 1 && !p.open;
    const bool planar = m.kind == MeshKind::Planar;
    const StarFacts known{planar && m.planar_delaunay.get(), planar && m.planar_in_filter_range};
    if (whole && !recording_ &&
        star_delaunay_inside(p.p2d, ids_, star_.v2d, star_.v.idx(), local, known)) {
        // Every spoke is locally Delaunay (always, in a Delaunay planar mesh): the stacks
        // would keep exactly the loop's constrained Delaunay triangulation, made here
        // without the hull's pockets and the stacks. A step drawn for the viewer takes the
        // thesis's path, to show them. In a verified planar embedding this fill passes
        // check() by construction: n - 2 counter-clockwise triangles (exact predicates) that
        // tile the loop, and no diagonal can be an edge outside the star.
        reason = add(local, RemovalPath::Delaunay, planar && m.planar_embedding);
    } else {
        // Loop faces in patch-local indices; for an open patch the last is the chord.
        patch_keys_.clear();
        for (int i = 0; i < n; ++i) {
            int e[2] = {i, next_in_loop(i, n)};
            patch_keys_.push_back(face_key(e, 2));
        }
        Classification& cls = which == 0 ? classification_ : classification2_;
        // A whole loop is usually star-shaped about the vertex in the plane (always, for
        // planar input): then cut and flip make the same triangles as Bowyer-Watson, with a
        // seventh fewer instructions per planar removal.
        const bool star_shaped = whole && star_delaunay(p.p2d, ids_, star_.v2d, local, &face_ids_);
        bool have_dt = star_shaped;
        if (!have_dt) {
            // Scanning every triangle to locate a point is fastest for the usual loops of a
            // few dozen vertices, but d^2 for a vertex of high degree; loop order keeps a walk
            // short.
            have_dt = dt_.build(p.p2d, ids_,
                                n > 64 ? Delaunay2D::Locate::Walk : Delaunay2D::Locate::Scan);
            if (have_dt) dt_.finite_triangles(local);
        }
        if (star_shaped) {
            classifier_.classify_by_ids(3, face_ids_, n, cls); // the adjacency gives the ids
            if (which == 0) loop_keys_ = patch_keys_;
        } else if (have_dt) {
            flat_.clear();
            for (auto& t : local)
                flat_.insert(flat_.end(), t.begin(), t.end());
            classifier_.classify(3, flat_, patch_keys_, cls);
            if (which == 0) loop_keys_ = patch_keys_;
        } else {
            cls.failure = ClassifyFailure::LoopFaceMissing;
        }
        if (have_dt && cls.ok()) {
            chosen_.clear();
            for (int s : cls.valid)
                chosen_.push_back(local[s]);
            reason = add(chosen_, RemovalPath::Delaunay);
        } else {
            reason = have_dt ? Reason::Classification : Reason::ProjectionDegenerate;
        }
    }
    delaunay_reason_[which] = reason;
    const bool surface = m.kind == MeshKind::Surface;
    if (first_fill_enough_ && count) return Reason::None;
    if (opt.best_fill && surface && n <= 16) {
        for (int apex = 0; apex < n && !(first_fill_enough_ && count); ++apex) {
            fan_fill(n, apex, chosen_);
            add(chosen_, RemovalPath::Fan);
        }
        if (n <= 12 && !(first_fill_enough_ && count)) {
            patch_points_.clear();
            for (int i : p.idx)
                patch_points_.push_back(m.mesh.point(star_.loop[i]));
            best_shape_fill(patch_points_, chosen_, shape_scratch_);
            add(chosen_, RemovalPath::Shape);
        }
    }
    if (count == 0 && opt.fallback) {
        // Beyond the thesis: a simple projected loop can always be triangulated.
        if (triangulate_polygon(p.p2d, ids_, chosen_)) reason = add(chosen_, RemovalPath::Fallback);
    }
    // Without a candidate, why the last path tried could not fill the hole.
    return count ? Reason::None : reason;
}

void SurfaceRemover::add_candidate(size_t which, std::span<const std::array<int, 3>> tris,
                                   RemovalPath path, double shape, bool checked) {
    std::vector<Candidate>& out = candidates_[which];
    size_t& count = candidate_count_[which];
    if (out.size() <= count) out.resize(count + 1);
    out[count].tris.assign(tris.begin(), tris.end());
    out[count].path = path;
    out[count].shape = shape;
    out[count].checked = checked;
    out[count].verdict = Reason::None;
    ++count;
}

// Whether candidate c of a patch passes the checks, running them if they were deferred.
bool SurfaceRemover::passes(const SurfaceMesh& m, const RemovalOptions& opt, size_t patch, size_t c,
                            Reason& refused) {
    Candidate& f = candidates_[patch][c];
    if (!f.checked) f.verdict = check(m, opt, patches_[patch], f.tris, f.shape), f.checked = true;
    if (f.verdict != Reason::None) refused = f.verdict;
    return f.verdict == Reason::None;
}

// Picks one candidate per patch: the least cost by the criterion, and among equal costs
// the largest smallest angle (the best shape). With two patches each is varied with the other's
// best held.
Reason SurfaceRemover::choose(const SurfaceMesh& m, const RemovalOptions& opt,
                              Criterion* criterion) {
    pick_ = {0, 0};
    auto smallest = [&] { // the worst shape of the picked fills
        double a = 1;
        for (size_t k = 0; k < patch_count_; ++k)
            a = std::min(a, candidates_[k][pick_[k]].shape);
        return a;
    };
    auto evaluate = [&](double bound) {
        assemble(pick_);
        const double extra = opt.attribute_weights.empty() ? 0.0 : attribute_error(m, opt);
        return (criterion ? criterion->cost(m, star_, planned_, bound - extra) : 0.0) + extra;
    };
    double best_cost = kUnlimited, best_shape = kNoFill;
    Reason refused = Reason::None; // why the last fill checked here failed
    best_pick_ = pick_;
    bool state_is_best = false; // the last evaluate() was the best fill's, so it stands
    if (shape_ranked_) {
        // One cost: each patch's best-shaped fill that passes (the first of equal shapes),
        // with one patch what the loop below would find after checking every fill.
        bool found = true;
        for (size_t k = 0; k < patch_count_ && found; ++k) {
            order_.clear();
            for (size_t c = 0; c < candidate_count_[k]; ++c)
                order_.push_back({-candidates_[k][c].shape, c});
            if (guide_ranked_) {
                // The guide's price first, then the shape, then the candidate's order.
                guide_order_.clear();
                for (size_t c = 0; c < candidate_count_[k]; ++c) {
                    pick_[k] = c;
                    assemble(pick_);
                    guide_order_.push_back(
                        {criterion->guide()->cost(m, star_, planned_, kUnlimited),
                         -candidates_[k][c].shape, c});
                }
                std::sort(guide_order_.begin(), guide_order_.end());
                for (size_t i = 0; i < guide_order_.size(); ++i)
                    order_[i] = {std::get<1>(guide_order_[i]), std::get<2>(guide_order_[i])};
            } else {
                std::sort(order_.begin(), order_.end());
            }
            found = false;
            for (const auto& [negative_shape, c] : order_) {
                if (!passes(m, opt, k, c, refused)) continue;
                pick_[k] = c, found = true;
                break;
            }
        }
        if (found) {
            best_cost = evaluate(kUnlimited), best_shape = smallest(), best_pick_ = pick_;
            state_is_best = true;
        }
    }
    for (size_t k = 0; k < patch_count_ && !shape_ranked_; ++k) {
        // Cheapest first by a lower bound (what the criterion prices before its costly
        // part: bound 0), so that most fills are dropped on that bound alone. A single
        // candidate (planar input, the thesis's fill) needs no order.
        const bool rank = criterion && candidate_count_[k] > 1;
        const bool ranked_exactly = rank && criterion->exact_at_any_bound();
        order_.clear();
        for (size_t c = 0; c < candidate_count_[k]; ++c) {
            pick_ = best_pick_;
            pick_[k] = c;
            order_.push_back({rank ? evaluate(0) : 0.0, c});
        }
        if (rank) std::sort(order_.begin(), order_.end());
        for (const auto& [low, c] : order_) {
            pick_ = best_pick_;
            pick_[k] = c;
            const bool first = best_shape == kNoFill;
            const double slack = first ? 0 : 1e-9 * best_cost;
            if (!first && low > best_cost + slack) break; // neither cheaper nor a tie
            if (!passes(m, opt, k, c, refused)) continue;
            const double shape = smallest();
            // A fill no better-shaped need only be priced until it cannot win.
            const double cost = ranked_exactly ? low
                                               : evaluate(first                ? kUnlimited
                                                          : shape > best_shape ? best_cost + slack
                                                                               : best_cost - slack);
            const bool cheaper = first || cost < best_cost - slack;
            const bool tie = !cheaper && cost <= best_cost + slack;
            const bool best = cheaper || (tie && shape > best_shape);
            // A price from the ranking left the criterion's state at the last fill ranked.
            state_is_best = best && !ranked_exactly;
            if (best) best_cost = cost, best_shape = shape, best_pick_ = pick_;
        }
    }
    all_refused_ = best_shape == kNoFill; // only when checks were deferred
    if (all_refused_) return refused;
    pick_ = best_pick_;
    // Otherwise priced once more (only as far as it takes: bound 0), so that chosen_,
    // planned_ and the criterion's state are this fill's; its cost was exact when it
    // became the best.
    if (!state_is_best) evaluate(0);
    cost_ = best_cost;
    path_ = RemovalPath::Delaunay;
    for (size_t k = 0; k < patch_count_; ++k) {
        const RemovalPath p = candidates_[k][pick_[k]].path;
        if (p == RemovalPath::Fallback ||
            (p != RemovalPath::Delaunay && path_ == RemovalPath::Delaunay))
            path_ = p;
    }
    if (criterion && cost_ > criterion->tolerance())
        return criterion->name() == "original" ? Reason::OriginalDistance : Reason::Criterion;
    return Reason::None;
}

// The weighted attribute error of the planned fill at the removed vertex: its values
// against those interpolated at its nearest point on the new triangles (barycentric, as
// meshoptimizer's simplifyWithAttributes prices attributes).
double SurfaceRemover::attribute_error(const SurfaceMesh& m, const RemovalOptions& opt) const {
    const Vec3& p = m.mesh.point(star_.v);
    double best = kUnlimited;
    size_t nearest = 0;
    for (size_t t = 0; t < planned_.size(); ++t) {
        const auto& q = planned_[t];
        const double d2 = point_triangle_distance2(p, m.mesh.point(TriMesh::VertexHandle(q[0])),
                                                   m.mesh.point(TriMesh::VertexHandle(q[1])),
                                                   m.mesh.point(TriMesh::VertexHandle(q[2])));
        if (d2 < best) best = d2, nearest = t;
    }
    const auto& q = planned_[nearest];
    const Vec3 &a = m.mesh.point(TriMesh::VertexHandle(q[0])),
               &b = m.mesh.point(TriMesh::VertexHandle(q[1])),
               &c = m.mesh.point(TriMesh::VertexHandle(q[2]));
    // Barycentrics of p's projection, clamped into the triangle.
    const Vec3 n = OpenMesh::cross(b - a, c - a);
    const double n2 = n.sqrnorm();
    double w[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    if (n2 > 0) {
        w[0] = OpenMesh::dot(OpenMesh::cross(c - b, p - b), n) / n2;
        w[1] = OpenMesh::dot(OpenMesh::cross(a - c, p - c), n) / n2;
        w[2] = 1 - w[0] - w[1];
        double sum = 0;
        for (double& x : w)
            sum += (x = std::max(x, 0.0));
        for (double& x : w)
            x = sum > 0 ? x / sum : 1.0 / 3;
    }
    double error = 0;
    for (const auto& aw : opt.attribute_weights) {
        const std::vector<double>& f = *aw.values;
        const double at = w[0] * f[q[0]] + w[1] * f[q[1]] + w[2] * f[q[2]];
        error += aw.weight * std::fabs(f[star_.v.idx()] - at);
    }
    return error;
}

// chosen_ (loop-local) and planned_ (global ids) for one candidate per patch.
void SurfaceRemover::assemble(const Pick& pick) {
    chosen_.clear();
    planned_.clear();
    for (size_t k = 0; k < patch_count_; ++k) {
        const Patch& p = patches_[k];
        for (const auto& t : candidates_[k][pick[k]].tris) {
            chosen_.push_back({p.idx[t[0]], p.idx[t[1]], p.idx[t[2]]});
            planned_.push_back({star_.loop[p.idx[t[0]]].idx(), star_.loop[p.idx[t[1]]].idx(),
                                star_.loop[p.idx[t[2]]].idx()});
        }
    }
}

// Minus the cosine of the fill's smallest angle, as check() measures it (surfaces).
double SurfaceRemover::shape_of(const SurfaceMesh& m, const Patch& p,
                                std::span<const std::array<int, 3>> tris) const {
    double worst_cos = -1;
    auto point = [&](int i) -> const Vec3& { return m.mesh.point(star_.loop[p.idx[i]]); };
    for (const auto& t : tris)
        worst_cos = std::max(worst_cos, smallest_angle_cos(point(t[0]), point(t[1]), point(t[2])));
    return -worst_cos;
}

Reason SurfaceRemover::check(const SurfaceMesh& m, const RemovalOptions& opt, const Patch& p,
                             std::span<const std::array<int, 3>> tris, double& shape,
                             bool want_shape) {
    const int n = static_cast<int>(p.idx.size());
    shape = 1;
    if (static_cast<int>(tris.size()) != n - 2) return Reason::CountMismatch;
    double new_area = 0;
    // In a verified planar embedding the new triangles tile the old star, so a diagonal
    // cannot be an edge outside it; the searches below would only touch memory.
    const bool search_edges = !(m.planar_embedding && !star_.boundary);
    const bool surface = m.kind == MeshKind::Surface;
    const double normal_cos = normal_cos_, floor_cos = floor_cos_;
    double worst_cos = -1;
    const Vec3& pv = m.mesh.point(star_.v);
    auto vh = [&](int i) { return star_.loop[p.idx[i]]; };
    for (const auto& t : tris) {
        const Vec2 &a = p.p2d[t[0]], &b = p.p2d[t[1]], &c = p.p2d[t[2]];
        if (orient2d(a, b, c) <= 0) return Reason::Flipped;
        if (doubles_side_face(m, vh(t[0]).idx(), vh(t[1]).idx(), vh(t[2]).idx()))
            return Reason::EdgeExists;
        new_area += area2(a, b, c);
        if (surface) {
            // The 3D triangle must face the same way as the (half's) average plane, and
            // turn no more than allowed against the old face on each of its loop edges.
            const Vec3 &pa = m.mesh.point(vh(t[0])), &pb = m.mesh.point(vh(t[1])),
                       &pc = m.mesh.point(vh(t[2]));
            const Vec3 nn = OpenMesh::cross(pb - pa, pc - pa);
            if (!(OpenMesh::dot(nn, p.normal) > 0)) return Reason::Flipped;
            for (int e = 0; e < 3; ++e) {
                const int i = t[e], j = t[(e + 1) % 3];
                if (j != next_in_loop(i, n) || (p.open && i == n - 1)) continue;
                if (opt.max_normal_change < 180) {
                    const Vec3 no =
                        OpenMesh::cross(m.mesh.point(vh(i)) - pv, m.mesh.point(vh(j)) - pv);
                    if (turns_past(nn, no, normal_cos)) return Reason::Quality;
                }
                if (folds_across(m.mesh, star_.loop_halfedges[p.idx[i]], nn))
                    return Reason::Flipped;
            }
            if (opt.min_angle > 0 || want_shape) {
                const double cos_angle = smallest_angle_cos(pa, pb, pc);
                worst_cos = std::max(worst_cos, cos_angle);
                if (opt.min_angle > 0 && cos_angle > floor_cos) return Reason::Quality;
            }
        }
        // A new edge between non-consecutive loop vertices must not exist already,
        // or OpenMesh would have to make it non-manifold.
        for (int e = 0; e < 3 && search_edges; ++e) {
            int i = t[e], j = t[(e + 1) % 3];
            bool loop_edge = j == next_in_loop(i, n) || i == next_in_loop(j, n);
            bool chord = p.open && ((i == 0 && j == n - 1) || (j == 0 && i == n - 1));
            if (chord) loop_edge = false; // the closing chord is new
            // A diagonal is shared by two new triangles, once in each direction; the chord
            // has one.
            if (!loop_edge && (i < j || chord) && edge_taken(m, vh(i), vh(j)))
                return Reason::EdgeExists;
            if (loop_edge && n == 3 && !p.open) {
                // The face across this loop edge must not be the new triangle reversed
                // (a degree-3 vertex on a tetrahedron-like part of a closed surface).
                // For d > 3 every new triangle has a diagonal, checked above.
                if (far_across(m.mesh, vh(i), vh(j)) == vh(t[(e + 2) % 3]))
                    return Reason::EdgeExists;
            }
        }
    }
    // The hole's area is conserved: the new triangles tile the same polygon. An open
    // polygon (closed by its chord) must also turn counter-clockwise: where the chord runs
    // outside the star (a reflex boundary corner, a feature half bent past 180 degrees)
    // ccw triangles would tile it reversed.
    double old_area = 0;
    const Vec2 origin = p.open ? p.p2d[0] : star_.v2d;
    for (int i = 0; i < n; ++i)
        old_area += area2(origin, p.p2d[i], p.p2d[next_in_loop(i, n)]);
    if (p.open && !(old_area > 0)) return Reason::Flipped;
    if (std::fabs(new_area - old_area) > 1e-9 * std::fabs(old_area)) return Reason::MeasureChanged;
    shape = surface ? -worst_cos : -1;
    return Reason::None;
}

// The faces a removal (or its undo) made take the one value their star had.
void label_new_faces(SurfaceMesh& m, const std::vector<double>& star_values,
                     const std::vector<TriMesh::FaceHandle>& fresh) {
    for (size_t k = 0; k < m.face_attributes.size(); ++k) {
        std::vector<double>& v = m.face_attributes[k].values;
        if (v.size() < m.mesh.n_faces()) v.resize(m.mesh.n_faces(), star_values[k]);
        for (auto f : fresh)
            v[f.idx()] = star_values[k];
    }
}

// The entry each corner attribute uses at each vertex of `faces` (one per vertex: a
// removable star has no seam), keyed (attribute << 32 | vertex) and sorted for lookup.
void gather_corner_entries(const SurfaceMesh& m, const std::vector<TriMesh::FaceHandle>& faces,
                           std::vector<std::pair<uint64_t, int>>& out) {
    out.clear();
    for (size_t k = 0; k < m.corner_attributes.size(); ++k)
        for (auto f : faces)
            for (auto h : m.mesh.fh_range(f))
                out.push_back({uint64_t(k) << 32 | uint32_t(m.mesh.to_vertex_handle(h).idx()),
                               m.corner_attributes[k].halfedge_entry[h.idx()]});
    std::sort(out.begin(), out.end());
}

// The corners of faces a removal (or its undo) made take the entries gathered before.
void label_new_corners(SurfaceMesh& m, const std::vector<std::pair<uint64_t, int>>& entries,
                       const std::vector<TriMesh::FaceHandle>& fresh) {
    for (size_t k = 0; k < m.corner_attributes.size(); ++k) {
        std::vector<int>& e = m.corner_attributes[k].halfedge_entry;
        e.resize(m.mesh.n_halfedges(), -1);
        for (auto f : fresh)
            for (auto h : m.mesh.fh_range(f)) {
                const uint64_t key = uint64_t(k) << 32 | uint32_t(m.mesh.to_vertex_handle(h).idx());
                auto it = std::lower_bound(entries.begin(), entries.end(), std::pair{key, INT_MIN});
                e[h.idx()] = it != entries.end() && it->first == key ? it->second : -1;
            }
    }
}

void SurfaceRemover::apply(SurfaceMesh& m, Criterion* criterion) {
    TriMesh& mesh = m.mesh;
    fresh_.clear();
    star_values_.clear();
    for (const FaceAttribute& a : m.face_attributes)
        star_values_.push_back(a.values[star_.faces.front().idx()]);
    if (!m.corner_attributes.empty()) gather_corner_entries(m, star_.faces, star_corners_);
    if (star_.boundary) {
        // Rare (boundary decimation): the simple path through OpenMesh.
        mesh.delete_vertex(star_.v, false);
        for (const auto& t : planned_) {
            fvh_ = {TriMesh::VertexHandle(t[0]), TriMesh::VertexHandle(t[1]),
                    TriMesh::VertexHandle(t[2])};
            fresh_.push_back(mesh.add_face(fvh_));
        }
    } else {
        rewire_interior(mesh);
    }
    label_new_faces(m, star_values_, fresh_);
    if (!m.corner_attributes.empty()) label_new_corners(m, star_corners_, fresh_);
    if (criterion) criterion->removed(m, star_, fresh_);
    // Only an interior star's Delaunay fill keeps a Delaunay mesh Delaunay.
    if ((star_.boundary || path_ != RemovalPath::Delaunay) && m.planar_delaunay.get())
        m.planar_delaunay.set(false);
}

// Replaces the star of an interior vertex in place. A degree-d star has d faces and d
// spoke edges; the hole needs d-2 faces and d-3 diagonals. So the first d-2 faces and
// d-3 spokes are reused with new connectivity, and 2 faces, 3 edges and the vertex are
// marked deleted. The loop halfedges keep their identity. This avoids OpenMesh's
// delete_vertex + add_face, which dominated the profile (allocation and searches).
void SurfaceRemover::rewire_interior(TriMesh& mesh) {
    const int d = static_cast<int>(star_.loop.size());
    // The loop halfedges loop[i] -> loop[i+1] as gather_star found them, and before them in
    // their faces the spokes v -> loop[i], taken before any link changes.
    const std::vector<TriMesh::HalfedgeHandle>& loop_he = star_.loop_halfedges;
    spokes_.resize(d);
    for (int i = 0; i < d; ++i)
        spokes_[i] = mesh.prev_halfedge_handle(loop_he[i]);
    // Loop vertices whose outgoing halfedge is a spoke get their loop halfedge instead.
    // (Such a vertex is interior: a boundary vertex's outgoing halfedge is on the boundary.)
    for (int i = 0; i < d; ++i) {
        TriMesh::VertexHandle a = star_.loop[i];
        if (mesh.halfedge_handle(a) == mesh.opposite_halfedge_handle(spokes_[i]))
            mesh.set_halfedge_handle(a, loop_he[i]);
    }
    // Diagonals reuse spoke edges 0 .. d-4.
    diagonals_.clear();
    const bool table = d <= kTableLoop;
    auto halfedge_for = [&](int i, int j) {
        if (j == next_in_loop(i, d)) return loop_he[i];
        if (table) {
            if (const int h = diagonal_table_[i * kTableLoop + j]; h >= 0)
                return TriMesh::HalfedgeHandle(h);
        } else {
            for (const auto& dg : diagonals_) {
                if (dg.i == i && dg.j == j) return dg.h;
                if (dg.i == j && dg.j == i) return mesh.opposite_halfedge_handle(dg.h);
            }
        }
        auto e = mesh.edge_handle(spokes_[diagonals_.size()]);
        TriMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
        mesh.set_vertex_handle(h, star_.loop[j]);
        mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), star_.loop[i]);
        diagonals_.push_back({i, j, h});
        if (table) {
            diagonal_table_[i * kTableLoop + j] = h.idx();
            diagonal_table_[j * kTableLoop + i] = mesh.opposite_halfedge_handle(h).idx();
        }
        return h;
    };
    for (size_t k = 0; k < chosen_.size(); ++k) {
        const auto& t = chosen_[k];
        TriMesh::FaceHandle f = star_.faces[k];
        TriMesh::HalfedgeHandle h[3];
        for (int e = 0; e < 3; ++e)
            h[e] = halfedge_for(t[e], t[(e + 1) % 3]);
        for (int e = 0; e < 3; ++e) {
            mesh.set_next_halfedge_handle(h[e], h[(e + 1) % 3]);
            mesh.set_face_handle(h[e], f);
        }
        mesh.set_halfedge_handle(f, h[0]);
        fresh_.push_back(f);
    }
    if (table)
        for (const auto& dg : diagonals_)
            diagonal_table_[dg.i * kTableLoop + dg.j] = diagonal_table_[dg.j * kTableLoop + dg.i] =
                -1;
    for (int k = d - 2; k < d; ++k)
        mesh.status(star_.faces[k]).set_deleted(true);
    for (int k = d - 3; k < d; ++k) {
        auto e = mesh.edge_handle(spokes_[k]);
        mesh.status(e).set_deleted(true);
        mesh.status(mesh.halfedge_handle(e, 0)).set_deleted(true);
        mesh.status(mesh.halfedge_handle(e, 1)).set_deleted(true);
    }
    mesh.status(star_.v).set_deleted(true);
    mesh.set_halfedge_handle(star_.v, TriMesh::HalfedgeHandle());
}

void SurfaceRemover::fill_record(const SurfaceMesh& m, StepRecord& r) const {
    const int d = static_cast<int>(star_.loop.size());
    r.loop.clear();
    r.loop_positions.clear();
    for (auto h : star_.loop) {
        r.loop.push_back(h.idx());
        const Vec3& p = m.mesh.point(h);
        r.loop_positions.push_back({p[0], p[1], p[2]});
    }
    r.loop_projected = star_.loop2d;
    r.candidate_projected = star_.v2d;
    if (m.kind == MeshKind::Planar) {
        // Planar projection is (x, +-y) itself: origin at z of the plane, no shift.
        r.plane_origin = {0, 0, m.mesh.point(star_.v)[2]};
        r.plane_x = {1, 0, 0};
        r.plane_y = {0, double(m.planar_orientation), 0};
    } else {
        r.plane_origin = {star_.centroid[0], star_.centroid[1], star_.centroid[2]};
        r.plane_x = {star_.axis_x[0], star_.axis_x[1], star_.axis_x[2]};
        r.plane_y = {star_.axis_y[0], star_.axis_y[1], star_.axis_y[2]};
    }
    r.plane_normal = {star_.normal[0], star_.normal[1], star_.normal[2]};
    r.vertices_per_simplex = 3;
    r.local_simplices.clear();
    r.circles.clear();
    // The first patch's tessellation, in loop indices (a split loop's first half is
    // drawn in the star's plane; it was tessellated in its own).
    const bool split = star_.feature && patch_count_ == 2;
    for (auto t : local_) {
        if (split)
            for (int& i : t)
                i = patches_[0].idx[i];
        r.local_simplices.insert(r.local_simplices.end(), t.begin(), t.end());
        const Vec2 &a = star_.loop2d[t[0]], &b = star_.loop2d[t[1]], &c = star_.loop2d[t[2]];
        // Circumcentre relative to a, for accuracy.
        double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
        double den = 2 * (bx * cy - by * cx);
        Circle circle;
        if (den != 0) {
            double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
            double ux = (cy * b2 - by * c2) / den, uy = (bx * c2 - cx * b2) / den;
            circle.centre = {a.x + ux, a.y + uy};
            circle.radius = std::sqrt(ux * ux + uy * uy);
        }
        for (int i = 0; i < d && !circle.holds_vertex; ++i)
            if (i != t[0] && i != t[1] && i != t[2] && incircle(a, b, c, star_.loop2d[i]) > 0)
                circle.holds_vertex = true;
        r.circles.push_back(circle);
    }
    r.loop_faces = loop_keys_;
    r.feature_ends[0] = split ? star_.feature_ends[0] : -1;
    r.feature_ends[1] = split ? star_.feature_ends[1] : -1;
    r.cost = cost_;
    r.classification = classification_;
    r.classify_failure = classification_.failure;
    r.inserted.clear();
    if (!planned_.empty())
        for (const auto& t : chosen_)
            r.inserted.insert(r.inserted.end(), t.begin(), t.end());
    r.path = path_;
}

int undo_removal(SurfaceMesh& m, const RemovalUndo& undo, std::vector<TriMesh::FaceHandle>* deleted,
                 std::vector<TriMesh::FaceHandle>* restored) {
    TriMesh& mesh = m.mesh;
    const int d = static_cast<int>(undo.loop.size());
    const int old_count = undo.boundary ? d - 1 : d;
    auto vh = [&](int i) { return TriMesh::VertexHandle(undo.loop[i]); };
    auto on_loop = [&](TriMesh::HalfedgeHandle h) { // loop[i] -> loop[i+1] for some i
        const int from = mesh.from_vertex_handle(h).idx(), to = mesh.to_vertex_handle(h).idx();
        for (int i = 0; i < old_count; ++i)
            if (undo.loop[i] == from) return undo.loop[next_in_loop(i, d)] == to;
        return false;
    };
    // The new faces keep the loop's halfedges (loop[i] -> loop[i+1], as in the old faces)
    // and tile the inside of the loop, so a fill from those halfedges that never crosses
    // the loop finds them all (a polygon's triangulation is connected across diagonals).
    std::vector<TriMesh::FaceHandle> inside;
    for (int i = 0; i < old_count; ++i) {
        TriMesh::FaceHandle f = mesh.face_handle(mesh.find_halfedge(vh(i), vh(next_in_loop(i, d))));
        if (f.is_valid() && std::find(inside.begin(), inside.end(), f) == inside.end())
            inside.push_back(f);
    }
    for (size_t k = 0; k < inside.size(); ++k)
        for (auto h : mesh.fh_range(inside[k])) {
            if (on_loop(h)) continue;
            TriMesh::FaceHandle g = mesh.opposite_face_handle(h);
            if (g.is_valid() && std::find(inside.begin(), inside.end(), g) == inside.end())
                inside.push_back(g);
        }
    std::vector<double> values;
    for (const FaceAttribute& a : m.face_attributes)
        values.push_back(inside.empty() ? 0.0 : a.values[inside.front().idx()]);
    std::vector<std::pair<uint64_t, int>> corners;
    if (!m.corner_attributes.empty()) {
        gather_corner_entries(m, inside, corners);
        for (size_t k = 0; k < m.corner_attributes.size(); ++k) // the vertex coming back
            corners.push_back({uint64_t(k) << 32 | uint32_t(undo.vertex),
                               m.corner_attributes[k].vertex_entry[undo.vertex]});
        std::sort(corners.begin(), corners.end());
    }
    for (auto f : inside)
        mesh.delete_face(f, false);
    TriMesh::VertexHandle v(undo.vertex);
    mesh.status(v).set_deleted(false);
    mesh.set_halfedge_handle(v, TriMesh::HalfedgeHandle());
    std::vector<TriMesh::VertexHandle> f(3);
    std::vector<TriMesh::FaceHandle> added;
    for (int i = 0; i < old_count; ++i) {
        f = {v, vh(i), vh(next_in_loop(i, d))};
        added.push_back(mesh.add_face(f));
    }
    label_new_faces(m, values, added);
    if (!m.corner_attributes.empty()) label_new_corners(m, corners, added);
    const int change = old_count - static_cast<int>(inside.size());
    if (deleted) *deleted = std::move(inside);
    if (restored) *restored = std::move(added);
    return change;
}

} // namespace decimo
