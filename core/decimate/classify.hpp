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
#include <utility>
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
inline uint64_t face_key(const int* v, int count) {
    // Written out per size and inline because this runs for every face of every local
    // simplex; with a constant count the other branches fold away.
    auto u = [](int x) { return static_cast<uint64_t>(x); };
    if (count == 2) return v[0] < v[1] ? (u(v[0]) << 21) | u(v[1]) : (u(v[1]) << 21) | u(v[0]);
    if (count == 3) {
        int a = v[0], b = v[1], c = v[2];
        if (a > b) std::swap(a, b);
        if (b > c) std::swap(b, c);
        if (a > b) std::swap(a, b);
        return (u(a) << 42) | (u(b) << 21) | u(c);
    }
    int s[4] = {0, 0, 0, 0};
    for (int i = 0; i < count && i < 4; ++i) {
        int x = v[i], j = i;
        for (; j > 0 && s[j - 1] > x; --j)
            s[j] = s[j - 1];
        s[j] = x;
    }
    uint64_t key = 0;
    for (int i = 0; i < count; ++i)
        key = (key << 21) | u(s[i]);
    return key;
}

struct Classification {
    ClassifyFailure failure = ClassifyFailure::None;
    std::vector<Stack> phase1; // per simplex, after Phase 1
    std::vector<Stack> phase2; // per simplex, after Phase 2 (what is not Valid is rejected)
    std::vector<int> valid;    // simplex indices in the order they went on the Valid stack
    bool ok() const { return failure == ClassifyFailure::None; }
    // Empty again, keeping the vectors' capacity from one plan to the next.
    void clear() {
        failure = ClassifyFailure::None;
        phase1.clear();
        phase2.clear();
        valid.clear();
    }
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

    // The same classification where the faces' dense ids are known already, from a
    // triangulation that keeps its adjacency (the cut-and-flip local Delaunay): no key is
    // hashed. face_ids[s * vertices_per_simplex + f] is the id of face f of simplex s (the
    // face opposite its vertex f); the loop faces are 0 .. loops-1, in loop order.
    void classify_by_ids(int vertices_per_simplex, std::span<const int> face_ids, int loops,
                         Classification& out);

  private:
    // Dense ids for face keys through a small open-addressing table; the thesis's integer
    // keys make each lookup one multiply and, almost always, one probe.
    int face_id(uint64_t key);
    template <int vertices_per_simplex>
    void classify_simplices(std::span<const int> simplices, std::span<const uint64_t> loop_faces,
                            Classification& out, std::span<const int> seeds);
    // Steps 4-9 on the faces' ids (face_of, vertices_per_simplex per simplex), all below
    // `faces`.
    template <int vertices_per_simplex>
    void run_stacks(const int* face_of, int count, int loops, int faces, bool repeated_loop_face,
                    Classification& out, std::span<const int> seeds);

    struct Slot {
        uint64_t key = 0;
        uint32_t stamp = 0; // a slot is empty unless its stamp is the current one
        int id = 0;
    };
    std::vector<Slot> table_;
    uint32_t stamp_ = 0;
    uint32_t mask_ = 0;
    int shift_ = 0;
    int next_id_ = 0;

    std::vector<int> face_of_;    // per simplex face: its dense id
    std::vector<int> sharing_;    // per face id: new simplices with that face
    std::vector<int> valid_uses_; // per face id: Valid simplices with that face
    std::vector<int> interior_stack_, exterior_stack_, keep_;
};

} // namespace decimo
