// The compact tetrahedral mesh (OpenMesh has none): positions, tets as four vertex ids kept
// positively oriented, the neighbour across each face, one incident tet per vertex, and a
// free list so removals and insertions reuse slots. Boundary faces (used by one tet) and
// boundary vertices are found once at load [6, Volume Boundary Extraction].
#pragma once

#include "geometry/predicates.hpp"
#include "mesh/point_field.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace decimo {

// The face of a tet opposite its vertex i, ordered so that its normal points away from
// that vertex: outward for the tet, so boundary faces come out oriented outward.
inline constexpr int kTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct TetMesh {
    std::vector<Vec3d> points;
    std::vector<std::array<int, 4>> tets; // orient3d(p0, p1, p2, p3) > 0
    std::vector<std::array<int, 4>> nb;   // across the face opposite tets[t][i]; -1 boundary
    std::vector<char> alive;
    std::vector<int> free_slots;
    std::vector<int> vertex_tet; // one alive incident tet, -1 if none (removed or unused)
    std::vector<char> boundary;  // vertex on the boundary surface
    std::vector<char> frozen;    // kept: zero-volume tets, region interfaces, kept faces
    std::vector<char> held;      // used by a kept element or another cell (see below)
    std::vector<char> interface; // on a region interface (frozen; counted with the boundary)
    std::vector<std::string> notes;
    // Per tet slot: its region (Medit tet reference, TetGen region attribute, Gmsh
    // physical group); empty when the input has none. A vertex whose tets span two
    // regions is frozen like a boundary vertex, so a removable star lies in one region
    // and the tets that replace it take that region.
    std::vector<int> tet_region;
    // Per vertex: Medit vertex reference or TetGen node marker; empty when none.
    std::vector<int> vertex_ref;
    // Per-vertex arrays (VTK POINT_DATA, TetGen node attributes), indexed like points.
    std::vector<PointField> point_fields;
    // Faces and edges the input lists with a reference (Medit Triangles and Edges, TetGen
    // .face markers): written back unchanged, their vertices frozen.
    struct KeptElement {
        std::array<int, 3> v; // an edge uses v[0], v[1]
        int size;             // 2 or 3
        int ref;
    };
    std::vector<KeptElement> kept_elements;
    // Cells other than tets (hexahedra, prisms, pyramids) of a mixed mesh: kept unchanged
    // with their vertices frozen; the tets beside them see their shared faces as boundary.
    struct OtherCell {
        int vtk_type; // 12 hexahedron, 13 wedge (prism), 14 pyramid
        std::vector<int> v;
        int region;
    };
    std::vector<OtherCell> other_cells;
    // Whether vertex v is in the output: used by a tet, or by a kept element or cell.
    bool survives(int v) const { return vertex_tet[v] >= 0 || held[v]; }

    size_t tet_count() const { return tets.size() - free_slots.size(); }
    size_t vertex_count() const;
    int add_tet(const std::array<int, 4>& v);
    // Puts a tet back into a free slot it had before (undo keeps ids stable this way).
    void add_tet_at(int slot, const std::array<int, 4>& v);
    void remove_tet(int t);
};

// Builds adjacency, boundary flags and vertex_tet from points + tets. Inverted tets are
// reoriented (noted); zero-volume tets are kept and their vertices frozen. Non-manifold
// faces (shared by 3+ tets) are an error (returns the message, empty if fine).
std::string finish_tet_mesh(TetMesh& m);

// The star of v: incident tets, link vertices (global ids) and the link faces opposite v,
// gathered by walking face neighbours, in time proportional to its size.
struct TetStar {
    int v = -1;
    std::vector<int> tets;
    std::vector<int> link;                      // global vertex ids
    std::vector<std::array<int, 3>> link_faces; // link-local indices, facing away from v
    std::vector<std::array<int, 2>>
        link_outside; // per link face: the tet beyond it and its face index
};
bool gather_tet_star(const TetMesh& m, int v, TetStar& star, std::vector<uint32_t>& marks,
                     uint32_t& stamp);

// A face of a hole's boundary and the tet beyond it (-1 on the mesh boundary).
struct OutsideFace {
    std::array<int, 3> face; // global vertex ids, sorted
    int tet, index;          // the outside tet and the index of its face
};

// Replaces the tets `remove` by `insert` (global vertex ids, positively oriented): links
// their faces on the hole's boundary to the tets outside and inner faces to each other,
// and points every inserted vertex at a new tet. Returns the new tets' ids. Removal and
// its undo are both this, with the roles of old and new swapped.
// `slots`, if given, are the ids the inserted tets must get (undo restores old ids).
std::vector<int> replace_tets(TetMesh& m, const std::vector<int>& remove,
                              const std::vector<std::array<int, 4>>& insert,
                              const std::vector<OutsideFace>& outside,
                              const std::vector<int>* slots = nullptr);

// The same in place, for removals that run at once in disjoint parts of the mesh: the
// inserted tets take the first slots of `remove` (there must be no fewer of them), the rest
// go to `freed` instead of the shared free list (the caller adds them after the round), and
// `fresh` receives the new tets' ids.
void replace_tets_in_place(TetMesh& m, const std::vector<int>& remove,
                           const std::vector<std::array<int, 4>>& insert,
                           const std::vector<OutsideFace>& outside, std::vector<int>& freed,
                           std::vector<int>& fresh);

// Whether visit(tet) holds for some tet that contains a, walking breadth-first through the
// faces that contain a. `marks` (per tet slot) and `stamp` mark the tets met, `queue` holds
// them: callers keep these between walks so that a walk costs only the star it visits.
template <class Visit>
bool any_tet_around(const TetMesh& m, int a, std::vector<uint32_t>& marks, uint32_t& stamp,
                    std::vector<int>& queue, Visit visit) {
    const int t0 = m.vertex_tet[a];
    if (t0 < 0) return false;
    if (marks.size() < m.tets.size()) marks.resize(m.tets.size(), 0);
    ++stamp;
    queue.assign(1, t0);
    marks[t0] = stamp;
    for (size_t k = 0; k < queue.size(); ++k) {
        const auto& tv = m.tets[queue[k]];
        if (visit(tv)) return true;
        for (int i = 0; i < 4; ++i) {
            if (tv[i] == a) continue;
            const int n = m.nb[queue[k]][i];
            if (n >= 0 && marks[n] != stamp) {
                marks[n] = stamp;
                queue.push_back(n);
            }
        }
    }
    return false;
}

// The two vertices of t other than a and b, ordered so that (a, b, x, y) has t's
// orientation: the step x -> y round the edge (a, b). False when t does not hold both.
bool others_in_order(const std::array<int, 4>& t, int a, int b, int& x, int& y);

// The boundary surface as triangles oriented outward (consistently, Figures 6.2-6.3).
void boundary_triangles(const TetMesh& m, std::vector<std::array<int, 3>>& out);

double tet_volume(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);

} // namespace decimo
