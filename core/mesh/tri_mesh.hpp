// The triangle mesh type shared by planar and surface decimation: OpenMesh's array kernel
// with double-precision points and status flags, so vertices and faces can be deleted in
// place during a run and their ids (the input order) stay stable.
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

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

// Triangles around a vertex (valence - 1 on the boundary; counted, so non-manifold fans
// come out right too).
inline int incident_faces(const TriMesh& m, TriMesh::VertexHandle v) {
    int n = 0;
    for (auto it = m.cvf_begin(v); it != m.cvf_end(v); ++it)
        ++n;
    return n;
}

enum class MeshKind { Planar, Surface, Volume };
const char* to_string(MeshKind k);

// A loaded triangle mesh and what was learned about it while loading.
struct SurfaceMesh {
    TriMesh mesh;
    MeshKind kind = MeshKind::Surface;
    // Planar meshes only: +1 if faces are counter-clockwise seen from +z, -1 otherwise.
    int planar_orientation = 1;
    // Planar meshes only: verified at load to cover the plane at most once (see
    // planar_embedding.hpp); removals keep it so.
    bool planar_embedding = false;
    // Vertices that must stay: members of degenerate or non-manifold input elements.
    std::vector<char> frozen;
    // Optional per-vertex scalar field (PLY property or side file), empty if none.
    std::vector<double> scalar;
    std::string scalar_name;
    std::vector<std::string> notes; // what the loader fixed (merged vertices, dropped faces)
};

} // namespace decimo
