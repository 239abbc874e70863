// The triangle mesh type shared by planar and surface decimation: OpenMesh's array kernel
// with double-precision points and status flags, so vertices and faces can be deleted in
// place during a run and their ids (the input order) stay stable.
#pragma once

#include "mesh/corner_attribute.hpp"
#include "mesh/face_attribute.hpp"
#include "mesh/soup_topology.hpp"
#include "mesh/vertex_attribute.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <atomic>
#include <cstdint>

#include <string>
#include <vector>

namespace decimo {

struct MeshTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using Vec3 = OpenMesh::Vec3d;

// Calls visit(h) for each outgoing halfedge h of v, clockwise, until it returns false;
// false if it did. Walked directly: OpenMesh's circulators, with their checks, took most of
// a 1M-vertex decimator's setup and showed in every per-removal profile.
template <class Visit>
bool each_outgoing(const TriMesh& m, TriMesh::VertexHandle v, Visit&& visit) {
    const TriMesh::HalfedgeHandle start = m.halfedge_handle(v);
    if (!start.is_valid()) return true;
    TriMesh::HalfedgeHandle h = start;
    do {
        if (!visit(h)) return false;
        h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    } while (h != start);
    return true;
}

// Triangles around a vertex (valence - 1 on the boundary; counted, so non-manifold fans
// come out right too): the outgoing halfedges that have a face.
inline int incident_faces(const TriMesh& m, TriMesh::VertexHandle v) {
    int n = 0;
    each_outgoing(m, v, [&](TriMesh::HalfedgeHandle h) {
        n += m.face_handle(h).is_valid();
        return true;
    });
    return n;
}

enum class MeshKind { Planar, Surface, Volume };
const char* to_string(MeshKind k);

// A fact about a mesh that removals on several threads may each find broken and clear at
// once. Relaxed: a removal reads it only for a star no other thread is changing, and the
// rounds' end orders everything else. Copies take the value.
struct ClearableFlag {
    std::atomic<bool> on{false};
    ClearableFlag() = default;
    ClearableFlag(const ClearableFlag& o) : on(o.get()) {}
    ClearableFlag& operator=(const ClearableFlag& o) {
        set(o.get());
        return *this;
    }
    bool get() const { return on.load(std::memory_order_relaxed); }
    void set(bool v) { on.store(v, std::memory_order_relaxed); }
};

// A loaded triangle mesh and what was learned about it while loading.
struct SurfaceMesh {
    TriMesh mesh;
    MeshKind kind = MeshKind::Surface;
    // Planar meshes only: +1 if faces are counter-clockwise seen from +z, -1 otherwise.
    int planar_orientation = 1;
    // Planar meshes only: verified at load to cover the plane at most once (see
    // planar_embedding.hpp); removals keep it so.
    bool planar_embedding = false;
    // Planar meshes only, verified at load: every interior edge is locally Delaunay (by
    // the ids' perturbation, as count_non_delaunay_edges tests), so every spoke is, and a
    // removal need not test its spokes (star_delaunay_2d.hpp). Removals by the Delaunay
    // fill keep it so; any other removal clears it. A program that edits the mesh itself
    // must clear it (and planar_embedding) or verify them again.
    ClearableFlag planar_delaunay;
    // Planar meshes only: every coordinate is in the predicates' filter range
    // (in_filter_range), so every star's is; coordinates never change.
    bool planar_in_filter_range = false;
    // Vertices that must stay: members of degenerate or non-manifold input elements.
    std::vector<char> frozen;
    // Optional per-vertex scalar field (PLY property or side file), empty if none.
    std::vector<double> scalar;
    std::string scalar_name;
    // Every per-vertex value the input had besides the position, by vertex id.
    std::vector<VertexAttribute> attributes;
    // Per-face values by face id (side faces apart); see face_attribute.hpp.
    std::vector<FaceAttribute> face_attributes;
    // Per-corner values by halfedge (side faces apart); see corner_attribute.hpp.
    std::vector<CornerAttribute> corner_attributes;
    std::string mtllib;
    std::vector<std::string> notes; // what the loader fixed (merged vertices, dropped faces)
    // Input faces OpenMesh cannot link (a third face on an edge, a duplicate): kept as they
    // are, beside the mesh, and written with its faces. Their vertices are frozen.
    std::vector<std::array<int, 3>> side_faces;
    std::vector<uint64_t> side_edges;               // their edges, sorted keys (lo << 32 | hi)
    std::vector<std::array<int, 3>> side_triangles; // their vertex sets, sorted, for lookups
    // Per vertex: non-manifold in the input (a pinch, on a non-manifold edge or a side
    // face). Frozen; checks accept such a vertex as the input had it.
    std::vector<char> input_defect;
    SoupTopology topology;    // the input's, as loaded (vertex_defect left empty)
    Reorientation reoriented; // faces the loader turned to agree with their neighbours

    // Whether a removal that makes the edge a-b would double an edge of a side face.
    bool side_edge(int a, int b) const;
    // Whether a triangle on these three vertices is a side face already.
    bool side_face(int a, int b, int c) const;
};

} // namespace decimo
