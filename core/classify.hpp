// The two-phase Valid / Interior / Exterior stack classification of chapter 3 (steps 1-9)
// and chapter 6, written once for n-simplices and their (n-1)-faces: triangles with edges
// in the plane and on surfaces, tetrahedra with triangles in volumes.
//
// Input: the simplices of the unconstrained local Delaunay tessellation of the loop
// vertices, and the loop faces (the faces of the old star opposite the candidate), both
// in loop-local vertex indices. Output: which simplices fill the hole, with the stack
// contents after each phase kept for drawing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace decimo {

enum class Stack : uint8_t { Valid, Interior, Exterior };

enum class ClassifyFailure : uint8_t {
    None,
    LoopFaceMissing,   // step 4: a loop face is not in the local tessellation
    NoSeed,            // nothing on the Valid stack after Phase 1 (Figure 3.10)
    LoopFaceUncovered, // Phase 2 converged without reaching some loop face
    LoopFaceCoveredTwice,
    InteriorFacesOpen, // the valid interior face set is not empty at exit
};

const char* to_string(ClassifyFailure f);

// A face key: the face's loop-local vertex indices, sorted, concatenated 21 bits each
// (the bit-concatenation hashing of chapter 3; loops up to 2^21 vertices).
uint64_t face_key(const int* verts, int count);

struct Classification {
    ClassifyFailure failure = ClassifyFailure::None;
    std::vector<Stack> phase1; // per simplex, after Phase 1
    std::vector<Stack> phase2; // per simplex, after Phase 2 (what is not Valid is rejected)
    std::vector<int> valid;    // simplex indices in the order they went on the Valid stack
    bool ok() const { return failure == ClassifyFailure::None; }
};

// Scratch buffers live in the object, so repeated calls do not allocate once warm.
class Classifier {
  public:
    // simplices: vertices_per_simplex indices each (3 for triangles, 4 for tetrahedra).
    // loop_faces: keys of the loop faces (face_key of vertices_per_simplex - 1 indices).
    // seeds (beyond the thesis, may be empty): simplices known by geometry to lie inside
    // the loop; they go on the Valid stack in Phase 1 like those owning an exclusive face.
    void classify(int vertices_per_simplex, std::span<const int> simplices,
                  std::span<const uint64_t> loop_faces, Classification& out,
                  std::span<const int> seeds = {});

  private:
    bool toggle_interior(uint64_t key); // returns true if the key was present (and removed)
    bool in_interior(uint64_t key) const;
    int loop_lookup(uint64_t key) const; // index into loop_sorted_, or -1

    std::vector<uint64_t> loop_sorted_;
    std::vector<int> loop_count_, loop_covered_;
    std::vector<uint64_t> keys_;  // per simplex face keys
    std::vector<int> loop_index_; // per simplex face: index into loop_sorted_ or -1
    std::vector<uint64_t> interior_;
    std::vector<int> interior_stack_, exterior_stack_, keep_;
};

} // namespace decimo
