// Feature edges (Schroeder 1992): the edges whose two faces' normals differ by more than
// the feature angle. Found once, on the input: as a smooth region coarsens its triangles
// turn more sharply against each other, and features found on the current mesh would
// spread over it and pin it down. The new edge that replaces a feature vertex's two
// feature edges (the feature line, straightened) becomes a feature in their place.
#pragma once

#include "mesh/tri_mesh.hpp"

#include <cstdint>
#include <unordered_set>

namespace decimo {

class FeatureEdges {
  public:
    // Every interior edge sharper than angle_deg; none when angle_deg >= 180.
    void find(const TriMesh& mesh, double angle_deg);
    bool contains(int a, int b) const { return !keys_.empty() && keys_.count(key(a, b)); }
    void add(int a, int b) { keys_.insert(key(a, b)); }
    size_t size() const { return keys_.size(); }

  private:
    static uint64_t key(int a, int b) {
        return a < b ? (uint64_t(uint32_t(a)) << 32 | uint32_t(b))
                     : (uint64_t(uint32_t(b)) << 32 | uint32_t(a));
    }
    std::unordered_set<uint64_t> keys_;
};

} // namespace decimo
