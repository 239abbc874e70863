// Which vertices a part of a parallel round may remove (parts.hpp says why a part needs
// the two rings of a vertex to itself).
#pragma once

#include "mesh/tri_mesh.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

// owned[v]: v is interior and every vertex within two edges of it is in its part, i.e.
// neither v nor a neighbour is on the frontier (has a neighbour in another part).
// `frontier` is scratch, sized to the vertices. The frontier comes from the edges whose
// ends are in different parts, the edge array read in order (walking each vertex's ring
// jumps about the halfedges: on a 1M-vertex disk, a third of a round's setup); then only
// the frontier's rings are walked, where each candidate walked its two rings every round
// (with the greedy rounds' order taken from the parts' queues, the armadillo's run to 15%
// went from 517M instructions to 490M). Runs on the calling arena's threads.
//
// It holds for a whole round: edges between parts stay (neither end can go), and a
// removal's new edges join its loop, whose vertices have no neighbour on the frontier, so
// no vertex gains or loses a frontier neighbour.
void find_owned(const TriMesh& mesh, std::span<const uint16_t> part, std::span<const char> interior,
                std::vector<char>& frontier, std::vector<char>& owned);

} // namespace decimo
