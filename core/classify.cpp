#include "classify.hpp"

#include <algorithm>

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

uint64_t face_key(const int* v, int count) {
    // Sorted indices concatenated; written out per size because this runs for every face
    // of every local simplex.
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

namespace {
constexpr size_t kLinearLookup = 32;
} // namespace

int Classifier::loop_lookup(uint64_t key) const {
    // A linear scan beats binary search's mispredicted branches on the usual dozen faces.
    const size_t n = loop_sorted_.size();
    if (n <= kLinearLookup) { // unsorted: see classify()
        for (size_t i = 0; i < n; ++i)
            if (loop_sorted_[i] == key) return static_cast<int>(i);
        return -1;
    }
    auto it = std::lower_bound(loop_sorted_.begin(), loop_sorted_.end(), key);
    return (it != loop_sorted_.end() && *it == key) ? static_cast<int>(it - loop_sorted_.begin())
                                                    : -1;
}

bool Classifier::in_interior(uint64_t key) const {
    return std::find(interior_.begin(), interior_.end(), key) != interior_.end();
}

bool Classifier::toggle_interior(uint64_t key) {
    auto it = std::find(interior_.begin(), interior_.end(), key);
    if (it == interior_.end()) {
        interior_.push_back(key);
        return false;
    }
    *it = interior_.back();
    interior_.pop_back();
    return true;
}

void Classifier::classify(int vps, std::span<const int> simplices,
                          std::span<const uint64_t> loop_faces, Classification& out,
                          std::span<const int> seeds) {
    const int count = static_cast<int>(simplices.size()) / vps;
    const int fps = vps; // an n-simplex has n+1 faces, one opposite each vertex
    out.failure = ClassifyFailure::None;
    out.phase1.resize(count);
    out.phase2.resize(count);
    out.valid.clear();

    // Step 1: the loop faces; sorted for binary search only when there are many.
    loop_sorted_.assign(loop_faces.begin(), loop_faces.end());
    if (loop_sorted_.size() > kLinearLookup) std::sort(loop_sorted_.begin(), loop_sorted_.end());
    loop_count_.assign(loop_sorted_.size(), 0);
    loop_covered_.assign(loop_sorted_.size(), 0);

    // Steps 2-3: a key for every face of every new simplex; count loop-face sharing.
    keys_.resize(static_cast<size_t>(count) * fps);
    loop_index_.resize(keys_.size());
    int face[4];
    for (int s = 0; s < count; ++s) {
        const int* v = &simplices[static_cast<size_t>(s) * vps];
        for (int f = 0; f < fps; ++f) {
            int k = 0;
            for (int i = 0; i < vps; ++i)
                if (i != f) face[k++] = v[i];
            uint64_t key = face_key(face, vps - 1);
            size_t slot = static_cast<size_t>(s) * fps + f;
            keys_[slot] = key;
            int li = loop_lookup(key);
            loop_index_[slot] = li;
            if (li >= 0) ++loop_count_[li];
        }
    }

    // Step 4: the failure case, a loop face missing from the local tessellation.
    for (int c : loop_count_) {
        if (c == 0) {
            out.failure = ClassifyFailure::LoopFaceMissing;
            std::fill(out.phase1.begin(), out.phase1.end(), Stack::Interior); // not classified
            out.phase2 = out.phase1;
            return;
        }
    }

    // Steps 5-7, Phase 1. A simplex that owns a loop face no other new simplex shares must
    // lie inside the loop (the other side of that face is outside the convex tessellation).
    interior_.clear();
    interior_stack_.clear();
    exterior_stack_.clear();
    auto accept = [&](int s) {
        out.valid.push_back(s);
        for (int f = 0; f < fps; ++f) {
            size_t slot = static_cast<size_t>(s) * fps + f;
            if (loop_index_[slot] >= 0)
                ++loop_covered_[loop_index_[slot]];
            else
                toggle_interior(keys_[slot]);
        }
    };
    for (int s = 0; s < count; ++s) {
        bool exclusive = false, touches_loop = false;
        for (int f = 0; f < fps; ++f) {
            int li = loop_index_[static_cast<size_t>(s) * fps + f];
            if (li < 0) continue;
            touches_loop = true;
            if (loop_count_[li] == 1) exclusive = true;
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
    // valid interior face set, i.e. it is reached from inside without crossing the loop.
    auto sweep = [&](std::vector<int>& stack) {
        bool changed = false;
        keep_.clear();
        for (int s : stack) {
            bool joins = false;
            for (int f = 0; f < fps && !joins; ++f) {
                size_t slot = static_cast<size_t>(s) * fps + f;
                if (loop_index_[slot] < 0 && in_interior(keys_[slot])) joins = true;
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
    for (int c : loop_covered_) {
        if (c == 0) {
            out.failure = ClassifyFailure::LoopFaceUncovered;
            return;
        }
        if (c > 1) {
            out.failure = ClassifyFailure::LoopFaceCoveredTwice;
            return;
        }
    }
    if (!interior_.empty()) out.failure = ClassifyFailure::InteriorFacesOpen;
}

} // namespace decimo
