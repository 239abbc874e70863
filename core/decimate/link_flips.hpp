// Flips of the edges of a vertex's link, for the vertices that no fill of their star
// removes (TetGen -R's flipnm one level out). The tets round a link edge (a, b) lie partly
// in v's star and partly outside it; replacing them by the tets over a fan of the edge's
// ring (a 3-2 flip for three tets, a 4-4 flip for four, larger rings a 2-3 and 3-2
// sequence) from p, v's neighbour in the ring, turns the link faces (a, b, p), (a, b, q)
// into (p, q, a), (p, q, b): an edge flip of the link surface, which v keeps. A flip
// changes no boundary face: the edge must be interior (its ring closes), in no kept face or
// edge of the input, its tets in one region and of non-zero volume; every new tet is
// decided positive exactly and the fan's new edges and faces must not exist already, so
// the mesh stays a valid tiling.
#pragma once

#include "mesh/tet_mesh.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace decimo {

// One flip done, and what undoes or redoes it exactly (slots included).
struct LinkFlip {
    std::vector<int> old_ids, new_ids;
    std::vector<std::array<int, 4>> old_tets, new_tets;
    std::vector<OutsideFace> outside; // the faces round the edge's tets, which stay
};

struct LinkFlipScratch {
    std::vector<int> ring, tets, around;
    std::vector<uint32_t> marks;
    uint32_t stamp = 0;
    TetStar star;
    struct Face {
        std::array<int, 3> v; // global ids, facing away from the centre vertex
        int tet;              // the star's tet on it
    };
    std::vector<Face> faces;
    std::vector<std::pair<int, int>> order;                // (faces against u, u)
    std::vector<std::pair<uint64_t, int>> edges, blockers; // (edge_key, a tet on it)
    LinkFlip trial, first;
    std::vector<std::array<int, 3>> ends;
    int trials = 0; // flips the search may still try
};

// The edges of the input's kept faces and edges (TetMesh::kept_elements), sorted, as
// edge_key(a, b): the edges no flip may remove.
std::vector<uint64_t> kept_edge_keys(const TetMesh& m);
inline uint64_t edge_key(int a, int b) {
    if (a > b) std::swap(a, b);
    return static_cast<uint64_t>(a) << 32 | static_cast<uint32_t>(b);
}

// The ring size of edge (a, b), one of whose tets is t, or 0 when it cannot be flipped (a
// boundary or kept edge, a ring longer than 8, tets of two regions or of zero volume).
int link_edge_ring(const TetMesh& m, int t, int a, int b, const std::vector<uint64_t>& kept,
                   LinkFlipScratch& s);
// Flips the edge to the fan of its ring from ring[apex]; true when the flip was valid and
// done (`done` then undoes it).
bool flip_link_edge(TetMesh& m, int t, int a, int b, int apex, const std::vector<uint64_t>& kept,
                    LinkFlip& done, LinkFlipScratch& s);
void undo_link_flip(TetMesh& m, const LinkFlip& f);
void redo_link_flip(TetMesh& m, const LinkFlip& f);

// Removes v by flips of its link's edges, for a vertex no fill of its star removes. First
// it flips link edges until the link is star-shaped from a link vertex u (every link face
// without u sees u on v's side, so collapsing v onto u makes positive tets), greedily: each
// move (one flip, or two when the first unblocks the second) leaves fewer faces against u,
// or as many less deep. The link vertices with the fewest faces against them are tried
// first; one that a face on the domain's boundary is against never is. Failing that, it
// shrinks the star by removing edges (v, a) on the mesh, boundary vertices a first, and
// searches again. After each search `removable` is asked (the caller plans the removal on
// the flipped mesh): true with all the flips in `done`, else every flip is undone and the
// mesh is as it was.
bool remove_by_link_flips(TetMesh& m, int v, const std::vector<uint64_t>& kept,
                          std::vector<LinkFlip>& done, LinkFlipScratch& s,
                          const std::function<bool()>& removable);

} // namespace decimo
