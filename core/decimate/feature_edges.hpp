// Feature edges (Schroeder 1992): the edges whose two faces' normals differ by more than
// the feature angle. Found once, on the input: as a smooth region coarsens its triangles
// turn more sharply against each other, and features found on the current mesh would
// spread over it and pin it down. The new edge that replaces a feature vertex's two
// feature edges (the feature line, straightened) becomes a feature in their place.
#pragma once

#include "mesh/huge_pages.hpp"
#include "mesh/tri_mesh.hpp"

#include <vector>

namespace decimo {

class FeatureEdges {
  public:
    // Every interior edge sharper than angle_deg; none when angle_deg >= 180. Runs on the
    // calling arena's threads; the lists are the same for any number of them.
    void find(const TriMesh& mesh, double angle_deg);
    // Whether any were found: without them a plan skips the feature logic.
    bool any() const { return any_; }
    // Whether a is on any: most vertices are not, and their stars need no edge looked up.
    bool touches(int a) const { return any_ && !nb_[a].empty(); }
    bool contains(int a, int b) const {
        if (!any_) return false;
        for (int x : nb_[a])
            if (x == b) return true;
        return false;
    }
    // Writes only a's and b's lists, so removals in different parts of a parallel round
    // (which own their loop vertices) can add lines at once.
    void add(int a, int b) {
        if (contains(a, b)) return;
        nb_[a].push_back(b);
        nb_[b].push_back(a);
    }

  private:
    // Per vertex, the other ends of its feature edges: a feature vertex has two or, at a
    // corner, a few, so a list beats a hash set and needs no lock.
    HugeVector<std::vector<int>> nb_;
    bool any_ = false;
};

} // namespace decimo
