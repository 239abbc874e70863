#include "mesh/star.hpp"

#include <algorithm>
#include <cmath>

namespace decimo {

StarStatus gather_star(const SurfaceMesh& m, TriMesh::VertexHandle v, Star& star) {
    const TriMesh& mesh = m.mesh;
    star.v = v;
    star.feature = false;
    star.loop.clear();
    star.faces.clear();
    star.loop_halfedges.clear();
    star.loop2d.clear();
    TriMesh::HalfedgeHandle h0 = mesh.halfedge_handle(v);
    if (!h0.is_valid()) return StarStatus::NonManifold;
    star.boundary = mesh.is_boundary(h0);
    // Interior: walk the outgoing halfedges counter-clockwise once round. Boundary: start
    // just past the boundary gap and stop on the boundary halfedge, so the loop runs from
    // one boundary neighbour to the other.
    TriMesh::HalfedgeHandle h = star.boundary ? mesh.ccw_rotated_halfedge_handle(h0) : h0;
    // The walk cannot run past the mesh's halfedges; the bound only guards a corrupt mesh.
    const size_t guard = mesh.n_halfedges();
    for (;;) {
        star.loop.push_back(mesh.to_vertex_handle(h));
        if (star.boundary && h == h0) break;
        if (mesh.is_boundary(h)) return StarStatus::NonManifold; // a second gap
        star.faces.push_back(mesh.face_handle(h));
        star.loop_halfedges.push_back(mesh.next_halfedge_handle(h));
        h = mesh.ccw_rotated_halfedge_handle(h);
        if (!star.boundary && h == h0) break;
        if (star.loop.size() > guard) return StarStatus::NonManifold;
    }
    const size_t d = star.loop.size();
    if (d < 3) return StarStatus::NonManifold;
    // A neighbour met twice (the star wraps onto itself). Pairwise for the usual small
    // loops; sorted for large ones, where d^2 would dominate the removal.
    if (d <= 64) {
        for (size_t i = 0; i < d; ++i)
            for (size_t j = i + 1; j < d; ++j)
                if (star.loop[i] == star.loop[j]) return StarStatus::NonManifold;
    } else {
        thread_local std::vector<int> ids;
        ids.resize(d);
        for (size_t i = 0; i < d; ++i)
            ids[i] = star.loop[i].idx();
        std::sort(ids.begin(), ids.end());
        if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) return StarStatus::NonManifold;
    }

    const Vec3& pv = mesh.point(v);
    if (m.kind == MeshKind::Planar) {
        // The mesh's own plane: nothing to fit, the distance to it is zero, and the
        // projection is exact. Only the star's area must be positive.
        star.loop2d.resize(d);
        for (size_t i = 0; i < d; ++i)
            star.loop2d[i] = project(star, mesh.point(star.loop[i]), m.kind, m.planar_orientation);
        star.v2d = project(star, pv, m.kind, m.planar_orientation);
        double area2 = 0;
        for (int i = 0; i < star.face_count(); ++i) {
            const Vec2 &a = star.loop2d[i], &b = star.loop2d[next_in_loop(i, static_cast<int>(d))];
            area2 +=
                (a.x - star.v2d.x) * (b.y - star.v2d.y) - (a.y - star.v2d.y) * (b.x - star.v2d.x);
        }
        if (!(area2 > 0)) return StarStatus::Degenerate;
        star.normal = Vec3(0, 0, m.planar_orientation);
        star.centroid = pv;
        star.area = 0.5 * area2;
        star.plane_distance = 0;
        return StarStatus::Ok;
    }

    // Eq. 5.1: area-weighted normal and centroid of the star's triangles. In plain doubles,
    // the centroid's thirds taken once at the end: OpenMesh's vector temporaries and three
    // divisions per face were a sixth of a surface plan.
    const double vx = pv[0], vy = pv[1], vz = pv[2];
    double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0, area = 0;
    const int faces = star.face_count(), di = static_cast<int>(d);
    // Each face's second corner is the next one's first: read once.
    const Vec3& first = mesh.point(star.loop[0]);
    double bx = first[0] - vx, by = first[1] - vy, bz = first[2] - vz;
    for (int i = 0; i < faces; ++i) {
        const double ax = bx, ay = by, az = bz;
        const Vec3& b = mesh.point(star.loop[next_in_loop(i, di)]);
        bx = b[0] - vx, by = b[1] - vy, bz = b[2] - vz;
        const double crx = ay * bz - az * by, cry = az * bx - ax * bz, crz = ax * by - ay * bx;
        const double ai = 0.5 * std::sqrt(crx * crx + cry * cry + crz * crz);
        nx += crx, ny += cry, nz += crz;
        // The triangle's centroid relative to v is (a + b - 2v) / 3 + v; summed as a + b
        // relative to v, a third taken at the end.
        cx += ai * (ax + bx), cy += ai * (ay + by), cz += ai * (az + bz);
        area += ai;
    }
    const double nl = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(nl > 0) || !(area > 0)) return StarStatus::Degenerate;
    star.normal = Vec3(nx / nl, ny / nl, nz / nl);
    const double third = 1.0 / (3.0 * area);
    star.centroid = Vec3(vx + cx * third, vy + cy * third, vz + cz * third);
    star.area = area;
    star.plane_distance = std::fabs(OpenMesh::dot(star.normal, pv - star.centroid));

    // R_x from the candidate to its first neighbour, flattened into the plane.
    Vec3 rx = mesh.point(star.loop[0]) - pv;
    rx -= OpenMesh::dot(rx, star.normal) * star.normal;
    double l = rx.norm();
    if (!(l > 0)) return StarStatus::Degenerate;
    star.axis_x = rx / l;
    star.axis_y = OpenMesh::cross(star.normal, star.axis_x);
    // Appended, not resized and overwritten: here the resize's zeroing was 1% of a run (on
    // a planar disk, appending cost 0.6% more than the resize above).
    // As project() does, with the frame in locals: the appends could otherwise write over
    // it as far as the compiler knows, and it would be read again for every point.
    const double ox = star.centroid[0], oy = star.centroid[1], oz = star.centroid[2];
    const double xx = star.axis_x[0], xy = star.axis_x[1], xz = star.axis_x[2];
    const double yx = star.axis_y[0], yy = star.axis_y[1], yz = star.axis_y[2];
    for (size_t i = 0; i < d; ++i) {
        const Vec3& p = mesh.point(star.loop[i]);
        const double dx = p[0] - ox, dy = p[1] - oy, dz = p[2] - oz;
        star.loop2d.push_back({dx * xx + dy * xy + dz * xz, dx * yx + dy * yy + dz * yz});
    }
    star.v2d = project(star, pv, m.kind, m.planar_orientation);
    return StarStatus::Ok;
}

} // namespace decimo
