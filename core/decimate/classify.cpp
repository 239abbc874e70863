#include "decimate/classify.hpp"

#include <algorithm>
#include <stdexcept>

namespace decimo {

const char* to_string(ClassifyFailure f) {
    switch (f) {
    case ClassifyFailure::None:
        return "none";
    case ClassifyFailure::LoopFaceMissing:
        return "loop_face_missing";
    case ClassifyFailure::NoSeed:
        return "no_valid_seed";
    case ClassifyFailure::LoopFaceUncovered:
        return "loop_face_uncovered";
    case ClassifyFailure::LoopFaceCoveredTwice:
        return "loop_face_covered_twice";
    case ClassifyFailure::InteriorFacesOpen:
        return "interior_faces_open";
    }
    return "unknown";
}

int Classifier::face_id(uint64_t key) {
    // Half the lookups find the key and half do not, so the common cases are written
    // without branches: an empty slot or the key's own slot is (re)written either way.
    uint32_t i = static_cast<uint32_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
    for (;;) {
        Slot& s = table_[i];
        const bool empty = s.stamp != stamp_;
        if (empty || s.key == key) {
            const int id = empty ? next_id_ : s.id;
            next_id_ += empty;
            s = {key, stamp_, id};
            return id;
        }
        i = (i + 1) & mask_;
    }
}

void Classifier::classify(int vps, std::span<const int> simplices,
                          std::span<const uint64_t> loop_faces, Classification& out,
                          std::span<const int> seeds) {
    // The dimension is a template parameter below so the per-face loops unroll.
    if (vps == 3)
        classify_simplices<3>(simplices, loop_faces, out, seeds);
    else if (vps == 4)
        classify_simplices<4>(simplices, loop_faces, out, seeds);
    else
        throw std::invalid_argument("classify: simplices of 3 or 4 vertices only");
}

template <int vps>
void Classifier::classify_simplices(std::span<const int> simplices,
                                    std::span<const uint64_t> loop_faces, Classification& out,
                                    std::span<const int> seeds) {
    const int count = static_cast<int>(simplices.size()) / vps;
    constexpr int fps = vps; // an n-simplex has n+1 faces, one opposite each vertex
    const size_t slots = static_cast<size_t>(count) * fps;

    // A table at least twice the number of keys, emptied by bumping the stamp.
    int bits = 4;
    while ((size_t(1) << bits) < 2 * (loop_faces.size() + slots))
        ++bits;
    if (table_.size() < (size_t(1) << bits)) {
        table_.assign(size_t(1) << bits, Slot{});
        stamp_ = 0;
    }
    if (++stamp_ == 0) { // wrapped: no stale stamp may match
        std::fill(table_.begin(), table_.end(), Slot{});
        stamp_ = 1;
    }
    mask_ = (1u << bits) - 1;
    shift_ = 64 - bits;
    next_id_ = 0;

    // Step 1: the loop faces take ids 0 .. loops-1.
    const int loops = static_cast<int>(loop_faces.size());
    bool repeated_loop_face = false;
    for (uint64_t key : loop_faces)
        if (face_id(key) != next_id_ - 1) repeated_loop_face = true;

    // Steps 2-3: a key for every face of every new simplex.
    face_of_.resize(slots);
    int face[4];
    for (int s = 0; s < count; ++s) {
        const int* v = &simplices[static_cast<size_t>(s) * vps];
        for (int f = 0; f < fps; ++f) {
            for (int i = 0; i < vps - 1; ++i)
                face[i] = v[i < f ? i : i + 1];
            face_of_[static_cast<size_t>(s) * fps + f] = face_id(face_key(face, vps - 1));
        }
    }
    run_stacks<vps>(face_of_.data(), count, loops, next_id_, repeated_loop_face, out, seeds);
}

void Classifier::classify_by_ids(int vps, std::span<const int> face_ids, int loops,
                                 Classification& out) {
    int faces = loops;
    for (int id : face_ids)
        faces = std::max(faces, id + 1);
    const int count = static_cast<int>(face_ids.size()) / vps;
    if (vps == 3)
        run_stacks<3>(face_ids.data(), count, loops, faces, false, out, {});
    else if (vps == 4)
        run_stacks<4>(face_ids.data(), count, loops, faces, false, out, {});
    else
        throw std::invalid_argument("classify: simplices of 3 or 4 vertices only");
}

template <int vps>
void Classifier::run_stacks(const int* face_of, int count, int loops, int faces,
                            bool repeated_loop_face, Classification& out,
                            std::span<const int> seeds) {
    constexpr int fps = vps;
    out.failure = ClassifyFailure::None;
    out.phase1.resize(count);
    out.phase2.resize(count);
    out.valid.clear();
    // Per face id: how many new simplices have the face, and how many Valid ones. Ids are
    // dense, so plain arrays; the counting below is branch-free because whether a face is
    // a loop face is as good as random to the branch predictor.
    sharing_.assign(faces, 0);
    valid_uses_.assign(faces, 0);
    for (size_t k = 0; k < static_cast<size_t>(count) * fps; ++k)
        ++sharing_[face_of[k]];

    // Step 4: the failure case, a loop face missing from the local tessellation.
    bool missing = repeated_loop_face;
    for (int id = 0; id < loops; ++id)
        missing |= sharing_[id] == 0;
    if (missing) {
        out.failure = ClassifyFailure::LoopFaceMissing;
        std::fill(out.phase1.begin(), out.phase1.end(), Stack::Interior); // not classified
        out.phase2 = out.phase1;
        return;
    }

    // Steps 5-7, Phase 1. A simplex that owns a loop face no other new simplex shares must
    // lie inside the loop (the other side of that face is outside the convex tessellation).
    interior_stack_.clear();
    exterior_stack_.clear();
    auto accept = [&](int s) {
        out.valid.push_back(s);
        for (int f = 0; f < fps; ++f)
            ++valid_uses_[face_of[static_cast<size_t>(s) * fps + f]];
    };
    for (int s = 0; s < count; ++s) {
        bool exclusive = false, touches_loop = false;
        for (int f = 0; f < fps; ++f) {
            int id = face_of[static_cast<size_t>(s) * fps + f];
            bool on_loop = id < loops;
            touches_loop |= on_loop;
            exclusive |= on_loop & (sharing_[id] == 1);
        }
        if (!exclusive && !seeds.empty())
            exclusive = std::find(seeds.begin(), seeds.end(), s) != seeds.end();
        if (exclusive) {
            out.phase1[s] = Stack::Valid;
            accept(s);
        } else if (!touches_loop) {
            out.phase1[s] = Stack::Interior;
            interior_stack_.push_back(s);
        } else {
            out.phase1[s] = Stack::Exterior;
            exterior_stack_.push_back(s);
        }
    }
    out.phase2 = out.phase1;
    if (out.valid.empty()) {
        out.failure = ClassifyFailure::NoSeed;
        return;
    }

    // Step 8, Phase 2: Interior stack first (its members are probably inside), then
    // Exterior, until neither changes. A simplex joins Valid when it shares a face with the
    // valid interior face set (non-loop faces with an odd number of Valid simplices: one,
    // in a tessellation), i.e. it is
    // reached from inside without crossing the loop.
    auto sweep = [&](std::vector<int>& stack) {
        bool changed = false;
        keep_.clear();
        for (int s : stack) {
            bool joins = false;
            for (int f = 0; f < fps; ++f) {
                int id = face_of[static_cast<size_t>(s) * fps + f];
                joins |= (id >= loops) & ((valid_uses_[id] & 1) != 0);
            }
            if (joins) {
                out.phase2[s] = Stack::Valid;
                accept(s);
                changed = true;
            } else {
                keep_.push_back(s);
            }
        }
        stack.swap(keep_);
        return changed;
    };
    for (;;) {
        bool a = sweep(interior_stack_);
        bool b = sweep(exterior_stack_);
        if (!a && !b) break;
    }

    // Topology consistency: every loop face covered exactly once, no open interior face.
    for (int id = 0; id < loops; ++id) {
        if (valid_uses_[id] == 0) {
            out.failure = ClassifyFailure::LoopFaceUncovered;
            return;
        }
        if (valid_uses_[id] > 1) {
            out.failure = ClassifyFailure::LoopFaceCoveredTwice;
            return;
        }
    }
    for (int id = loops; id < faces; ++id) {
        if (valid_uses_[id] & 1) { // an odd count leaves the face open
            out.failure = ClassifyFailure::InteriorFacesOpen;
            return;
        }
    }
}

} // namespace decimo
