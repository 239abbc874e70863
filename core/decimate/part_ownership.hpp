// Which vertices a part of a parallel round may remove (parts.hpp says why a part needs
// the two rings of a vertex to itself). Both answers hold for a whole round: edges between
// parts stay (neither end can go), and a removal's new edges join its loop, whose vertices
// have no neighbour on the frontier, so no vertex gains or loses a frontier neighbour.
#pragma once

#include "mesh/tri_mesh.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// frontier[v]: v has a neighbour in another part. From the edges whose ends are in
// different parts, the edge array read in order: walking each vertex's ring jumps about
// the halfedges (on a 1M-vertex disk, a third of a round's setup). Runs on the calling
// arena's threads.
void find_frontier(const TriMesh& mesh, std::span<const uint16_t> part,
                   std::vector<char>& frontier);

// Whether every vertex within two edges of v is in v's part: neither v nor a neighbour is
// on the frontier.
inline bool owns_two_rings(const TriMesh& mesh, TriMesh::VertexHandle v,
                           const std::vector<char>& frontier) {
    return !frontier[v.idx()] && each_outgoing(mesh, v, [&](TriMesh::HalfedgeHandle h) {
        return !frontier[mesh.to_vertex_handle(h).idx()];
    });
}

// owned[v] = interior[v] && owns_two_rings(v) for every vertex at once, from the rings of
// the frontier's vertices only. Where every candidate is asked in a separate pass (the
// greedy rounds price all of them first) this walks far fewer rings: with the greedy
// rounds' order taken from the parts' queues, the armadillo's run to 15% went from 517M
// instructions to 490M. Where a part asks each vertex just before planning its star (the
// queue rounds), asking owns_two_rings then is faster: the star is about to be read
// anyway, where these walks are a pass of their own (a 1M-vertex disk's run 4% slower).
void find_owned(const TriMesh& mesh, const std::vector<char>& frontier,
                std::span<const char> interior, std::vector<char>& owned);

} // namespace decimo
