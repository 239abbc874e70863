// Decimation criteria: small types behind one interface. A criterion screens a candidate
// before any fill is built (accepts), and prices a planned fill (cost: the error the
// removal would make, in the units of its tolerance). The decimator refuses a fill whose
// cost exceeds the tolerance, picks the cheapest of the candidate fills, and orders the
// priority queue by the cost of the fill each vertex would get.
#pragma once

#include "mesh/star.hpp"
#include "mesh/tri_mesh.hpp"

#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace decimo {

using NewTriangles = std::span<const std::array<int, 3>>; // global vertex ids

constexpr double kUnlimited = std::numeric_limits<double>::infinity();

class Criterion {
  public:
    virtual ~Criterion() = default;
    virtual std::string name() const = 0;
    // A quick rank from the star alone (eq. 5.2 for plane), and whether v may be tried.
    virtual double value(const SurfaceMesh& m, const Star& s) const = 0;
    virtual bool accepts(const SurfaceMesh& m, const Star& s) const = 0;
    // The error of removing s.v with these triangles. May stop early and return anything
    // >= bound once the cost is known to reach it. The last call before removed() must be
    // for the fill that is applied (criteria that carry points keep its assignment).
    virtual double cost(const SurfaceMesh& m, const Star& s, NewTriangles, double bound) {
        (void)bound;
        return value(m, s);
    }
    // Whether cost() depends on the triangles, not on the star alone.
    virtual bool prices_fill() const { return false; }
    // Whether cost() is exact whatever the bound (it never stops early), so a price taken
    // with bound 0 to rank the fills need not be taken again.
    virtual bool exact_at_any_bound() const { return false; }
    // A lower bound of cost() over every fill of v's star as the mesh is now, cheap next
    // to planning the removal, or NaN if the criterion has none. The greedy order keys
    // vertices not yet priced by it, and stale ones by it where it exceeds their old
    // price, so that a vertex is planned when it comes to the top of the heap.
    virtual double lower_bound(const SurfaceMesh&, TriMesh::VertexHandle) const {
        return std::numeric_limits<double>::quiet_NaN();
    }
    // For a criterion whose cost() is set by one triangle of the fill alone (the quadric's:
    // the triangle over v), the triangle of loop vertices (loop indices, counter-clockwise)
    // that no fill can price below, and its cost: any fill holding it is a least-cost fill.
    // Leaves the criterion's state as cost() of such a fill would, so that one may be applied
    // without pricing it again. False where the criterion has no such triangle (the cost is
    // the star's, or every triangle's). `known`: the triangle an earlier call gave for this
    // same star and state, so that only its cost and state are made again.
    virtual bool cheapest_triangle(const SurfaceMesh&, const Star&, std::array<int, 3>&,
                                   double& /*cost*/,
                                   const std::array<int, 3>* /*known*/ = nullptr) {
        return false;
    }
    // A cheaper criterion that picks the fill this one prices, or none (the guided
    // criterion's quadrics): a plan takes the guide's cheapest triangle's fill where it
    // passes the checks, or else the candidate the guide prices least that passes, and
    // prices only that fill with cost(). Its keys bound nothing of this one's prices.
    virtual Criterion* guide() { return nullptr; }
    // Whether cost() can give instead a cheap lower bound of a fill's price, and turning
    // that on and off: the greedy order keys a stale vertex by it, and prices in full only
    // a vertex whose key comes to the top (the guided criterion: its carried points' side
    // alone, without the samples against the input).
    virtual bool has_partial_price() const { return false; }
    virtual void price_partially(bool) {}
    // For a criterion that can take over a run another measure began (the guided
    // criterion: the quadrics first, then the distances): starts measuring on m as it is
    // now, every vertex removed so far carried by its nearest face. False where it cannot.
    virtual bool start_measuring(const SurfaceMesh&) { return false; }
    // Of the removed points start_measuring() gave to faces: the largest distance.
    virtual double carried_error() const { return 0; }
    // For a star split at a feature line (Star::feature): the cost every fill of its two
    // halves has, where the criterion prices v's place on the line's new segment alone (the
    // quadric's). Leaves the criterion's state as cost() of any such fill would. False
    // where the cost depends on the fill.
    virtual bool segment_cost(const SurfaceMesh&, const Star&, double& /*cost*/) { return false; }
    virtual double tolerance() const { return kUnlimited; }
    // After a removal was applied: the new faces, in the order of the planned triangles.
    virtual void removed(const SurfaceMesh&, const Star&, std::span<const TriMesh::FaceHandle>) {}
    // With undo history kept: take back the state the last removed() call not yet taken
    // back made (last in, first out), so that an undone removal leaves no trace. Criteria
    // whose state is the star alone have nothing to take back. Called after the mesh is
    // put back: `deleted` are the faces the undo took away (what the removal made),
    // `restored` the star's faces made again, in the order of the removed star's faces.
    virtual void keep_undo() {}
    virtual void unremoved(std::span<const TriMesh::FaceHandle> deleted,
                           std::span<const TriMesh::FaceHandle> restored) {
        (void)deleted, (void)restored;
    }
};

// Every interior vertex is a candidate [2, Pathological].
std::unique_ptr<Criterion> make_pathological();
// Distance to the average plane, eq. 5.2; tolerance absolute (already scaled by the caller).
std::unique_ptr<Criterion> make_plane(double tolerance);
// A two-sided bound on the distance to the original surface: every original vertex
// removed so far stays within tolerance of the current surface (each face carries the
// original points it now stands for; they move to the new faces), and every new triangle
// stays within tolerance of the original surface (checked at 7 points per triangle: edge
// midpoints, centroid and three inner points, against a BVH of the input).
struct OriginalOptions {
    bool later = false; // measure only once start_measuring() is called (guided's first phase)
    int samples = 7;    // of the 7 points per new triangle, the first (4: edge midpoints, centroid)
    // Whether a removal hands each carried point to its nearest new triangle, or to one the
    // pricing found within the price (no search of its own: the guided criterion's).
    bool nearest_owners = true;
};
std::unique_ptr<Criterion> make_original(double tolerance, const SurfaceMesh& m,
                                         const OriginalOptions& options = {});
// Garland-Heckbert error quadrics carried by vertex removal: the weighted RMS distance from
// the fill's point over v to the planes v stands for (quadric_error.cpp); tolerance absolute.
std::unique_ptr<Criterion> make_quadric(double tolerance, const SurfaceMesh& m);
// original's two-sided bound, priced on the fill the quadrics pick (guided_distance.cpp).
// measuring false: the quadrics alone until start_measuring().
std::unique_ptr<Criterion> make_guided(double tolerance, const SurfaceMesh& m, bool measuring);
// A per-vertex scalar from the input; vertices with field <= threshold may go, lowest first.
std::unique_ptr<Criterion> make_scalar(double threshold, std::vector<double> field);

// Squared distance from point p to triangle abc (closest point on the closed triangle).
double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace decimo
