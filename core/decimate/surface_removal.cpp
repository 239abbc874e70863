#include "decimate/surface_removal.hpp"

#include "decimate/polygon_fallback.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace decimo {

namespace {

// The halfedge a -> b, or an invalid handle. OpenMesh's find_halfedge does the same, but
// it lives in the shared library (with its asserts on) and showed up in the profile.
TriMesh::HalfedgeHandle halfedge_between(const TriMesh& mesh, TriMesh::VertexHandle a,
                                         TriMesh::VertexHandle b) {
    const TriMesh::HalfedgeHandle start = mesh.halfedge_handle(a);
    if (!start.is_valid()) return TriMesh::HalfedgeHandle();
    TriMesh::HalfedgeHandle h = start;
    do {
        if (mesh.to_vertex_handle(h) == b) return h;
        h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h)); // clockwise
    } while (h != start);
    return TriMesh::HalfedgeHandle();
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

} // namespace

Reason SurfaceRemover::plan(const SurfaceMesh& m, TriMesh::VertexHandle v,
                            const RemovalOptions& opt, Criterion* criterion, StepRecord* record) {
    path_ = RemovalPath::None;
    classification_.failure = ClassifyFailure::None;
    classification_.phase1.clear();
    classification_.phase2.clear();
    classification_.valid.clear();
    local_.clear();
    planned_.clear();
    if (record) {
        record->clear();
        record->candidate = v.idx();
        const Vec3& p = m.mesh.point(v);
        record->candidate_position = {p[0], p[1], p[2]};
    }
    auto finish = [&](Reason r) {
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
    const int d = static_cast<int>(star_.loop.size());

    if (star_.boundary) {
        // Boundary decimation: distance to the edge through the two boundary neighbours.
        if (opt.boundary_tolerance < 0) return finish(Reason::Boundary);
        const Vec3& p = m.mesh.point(star_.loop.front());
        const Vec3& q = m.mesh.point(star_.loop.back());
        double d2 = point_triangle_distance2(m.mesh.point(v), p, q, q);
        if (std::sqrt(d2) > opt.boundary_tolerance) return finish(Reason::Boundary);
        // Only convex (or straight) boundary corners: the chord must cut into the star.
        if (orient2d(star_.loop2d.back(), star_.loop2d.front(), star_.v2d) > 0)
            return finish(Reason::Boundary);
    } else if (criterion && !criterion->accepts(m, star_)) {
        return finish(Reason::Criterion);
    }

    // Local unconstrained Delaunay tessellation of the projected loop.
    ids_.resize(d);
    for (int i = 0; i < d; ++i)
        ids_[i] = star_.loop[i].idx();
    loop_keys_.clear();
    for (int i = 0; i < d; ++i) {
        int e[2] = {i, next_in_loop(i, d)};
        loop_keys_.push_back(face_key(e, 2)); // for boundary vertices the last is the chord
    }
    // Scanning every triangle to locate a point is fastest for the usual loops of a few
    // dozen vertices, but d^2 for a vertex of high degree; loop order keeps a walk short.
    bool have_dt =
        dt_.build(star_.loop2d, ids_, d > 64 ? Delaunay2D::Locate::Walk : Delaunay2D::Locate::Scan);
    if (have_dt) {
        dt_.finite_triangles(local_);
        flat_.clear();
        for (auto& t : local_)
            flat_.insert(flat_.end(), t.begin(), t.end());
        classifier_.classify(3, flat_, loop_keys_, classification_);
    } else {
        classification_.failure = ClassifyFailure::LoopFaceMissing;
    }

    Reason reason = Reason::None;
    if (have_dt && classification_.ok()) {
        chosen_.clear();
        for (int s : classification_.valid)
            chosen_.push_back(local_[s]);
        path_ = RemovalPath::Delaunay;
        reason = check(m);
    } else {
        reason = have_dt ? Reason::Classification : Reason::ProjectionDegenerate;
    }
    if (reason != Reason::None && opt.fallback) {
        // Beyond the thesis: a simple projected loop can always be triangulated.
        if (triangulate_polygon(star_.loop2d, ids_, chosen_)) {
            path_ = RemovalPath::Fallback;
            reason = check(m);
        }
    }
    if (reason != Reason::None) {
        path_ = RemovalPath::None;
        planned_.clear();
        return finish(reason);
    }
    if (criterion && !star_.boundary && !criterion->accepts_result(m, star_, planned_)) {
        planned_.clear();
        return finish(Reason::OriginalDistance);
    }
    return finish(Reason::None);
}

Reason SurfaceRemover::check(const SurfaceMesh& m) {
    const int d = static_cast<int>(star_.loop.size());
    planned_.clear();
    if (static_cast<int>(chosen_.size()) != d - 2) return Reason::CountMismatch;
    double new_area = 0;
    // In a verified planar embedding the new triangles tile the old star, so a diagonal
    // cannot be an edge outside it; the searches below would only touch memory.
    const bool search_edges = !(m.planar_embedding && !star_.boundary);
    for (const auto& t : chosen_) {
        const Vec2 &a = star_.loop2d[t[0]], &b = star_.loop2d[t[1]], &c = star_.loop2d[t[2]];
        if (orient2d(a, b, c) <= 0) return Reason::Flipped;
        if (doubles_side_face(m, star_.loop[t[0]].idx(), star_.loop[t[1]].idx(),
                              star_.loop[t[2]].idx()))
            return Reason::EdgeExists;
        new_area += area2(a, b, c);
        if (m.kind == MeshKind::Surface) {
            // The 3D triangle must face the same way as the average plane.
            const Vec3& pa = m.mesh.point(star_.loop[t[0]]);
            Vec3 n = OpenMesh::cross(m.mesh.point(star_.loop[t[1]]) - pa,
                                     m.mesh.point(star_.loop[t[2]]) - pa);
            if (!(OpenMesh::dot(n, star_.normal) > 0)) return Reason::Flipped;
        }
        // A new edge between non-consecutive loop vertices must not exist already,
        // or OpenMesh would have to make it non-manifold.
        for (int e = 0; e < 3 && search_edges; ++e) {
            int i = t[e], j = t[(e + 1) % 3];
            bool loop_edge = j == next_in_loop(i, d) || i == next_in_loop(j, d);
            bool chord = star_.boundary && ((i == 0 && j == d - 1) || (j == 0 && i == d - 1));
            if (chord) loop_edge = false; // the closing chord is new
            // A diagonal is shared by two new triangles, once in each direction; the chord
            // has one.
            if (!loop_edge && (i < j || chord) &&
                (halfedge_between(m.mesh, star_.loop[i], star_.loop[j]).is_valid() ||
                 on_side_edge(m, star_.loop[i].idx(), star_.loop[j].idx())))
                return Reason::EdgeExists;
            if (loop_edge && d == 3) {
                // The face across this loop edge must not be the new triangle reversed
                // (a degree-3 vertex on a tetrahedron-like part of a closed surface).
                // For d > 3 every new triangle has a diagonal, checked above.
                auto h = halfedge_between(m.mesh, star_.loop[j], star_.loop[i]);
                if (h.is_valid() && !m.mesh.is_boundary(h)) {
                    auto far = m.mesh.to_vertex_handle(m.mesh.next_halfedge_handle(h));
                    if (far == star_.loop[t[(e + 2) % 3]]) return Reason::EdgeExists;
                }
            }
        }
    }
    if (!star_.boundary) {
        // The hole's area is conserved: the new triangles tile the same polygon.
        double old_area = 0;
        for (int i = 0; i < d; ++i)
            old_area += area2(star_.v2d, star_.loop2d[i], star_.loop2d[next_in_loop(i, d)]);
        if (std::fabs(new_area - old_area) > 1e-9 * std::fabs(old_area))
            return Reason::MeasureChanged;
    }
    for (const auto& t : chosen_)
        planned_.push_back(
            {star_.loop[t[0]].idx(), star_.loop[t[1]].idx(), star_.loop[t[2]].idx()});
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
}

// Replaces the star of an interior vertex in place. A degree-d star has d faces and d
// spoke edges; the hole needs d-2 faces and d-3 diagonals. So the first d-2 faces and
// d-3 spokes are reused with new connectivity, and 2 faces, 3 edges and the vertex are
// marked deleted. The loop halfedges keep their identity. This avoids OpenMesh's
// delete_vertex + add_face, which dominated the profile (allocation and searches).
void SurfaceRemover::rewire_interior(TriMesh& mesh) {
    const int d = static_cast<int>(star_.loop.size());
    spokes_.resize(d);
    loop_he_.resize(d);
    {
        // Outgoing spokes v -> loop[i], in loop order (gather_star started at halfedge(v)).
        TriMesh::HalfedgeHandle h = mesh.halfedge_handle(star_.v);
        for (int i = 0; i < d; ++i) {
            spokes_[i] = h;
            loop_he_[i] = mesh.next_halfedge_handle(h);
            h = mesh.ccw_rotated_halfedge_handle(h);
        }
    }
    // Loop vertices whose outgoing halfedge is a spoke get their loop halfedge instead.
    // (Such a vertex is interior: a boundary vertex's outgoing halfedge is on the boundary.)
    for (int i = 0; i < d; ++i) {
        TriMesh::VertexHandle a = star_.loop[i];
        if (mesh.halfedge_handle(a) == mesh.opposite_halfedge_handle(spokes_[i]))
            mesh.set_halfedge_handle(a, loop_he_[i]);
    }
    // Diagonals reuse spoke edges 0 .. d-4.
    diagonals_.clear();
    auto halfedge_for = [&](int i, int j) {
        if (j == next_in_loop(i, d)) return loop_he_[i];
        for (const auto& dg : diagonals_) {
            if (dg.i == i && dg.j == j) return dg.h;
            if (dg.i == j && dg.j == i) return mesh.opposite_halfedge_handle(dg.h);
        }
        auto e = mesh.edge_handle(spokes_[diagonals_.size()]);
        TriMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
        mesh.set_vertex_handle(h, star_.loop[j]);
        mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), star_.loop[i]);
        diagonals_.push_back({i, j, h});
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
    for (const auto& t : local_) {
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
    r.classification = classification_;
    r.classify_failure = classification_.failure;
    r.inserted.clear();
    if (!planned_.empty())
        for (const auto& t : chosen_)
            r.inserted.insert(r.inserted.end(), t.begin(), t.end());
    r.path = path_;
}

int undo_removal(SurfaceMesh& m, const RemovalUndo& undo) {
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
    return old_count - static_cast<int>(inside.size());
}

} // namespace decimo
