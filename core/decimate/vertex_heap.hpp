// The greedy order's heap: the cheapest entry first, at most one entry per vertex.
//
// Every push for a vertex follows a bump of its version, so the entry it already has is
// stale. A heap with lazy deletion keeps such entries until they come to the top; here a push
// replaces the vertex's entry in place (a slot table gives its index), so the heap holds
// only the latest entries and no pop is spent on a stale one. The entries that come off
// are the same, in the same order: the cheapest by (value, vertex) of the latest ones, of
// which the caller still skips those whose version has moved on since.
// On mech-holes-shark the lazy heap's pushes and pops were 12% of a run's instructions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace decimo {

// Entry: a vertex id `v` and `a > b` when b comes off first. Several heaps may share one
// slot table when no vertex is in two of them at once (the parts of a greedy round).
template <class Entry> class VertexHeap {
  public:
    // slot: per vertex, its entry's index here or -1; all -1 to begin with, and left so
    // by clear() and the destructor.
    explicit VertexHeap(std::vector<int32_t>& slot) : slot_(&slot) {}
    VertexHeap(const VertexHeap&) = delete;
    VertexHeap& operator=(const VertexHeap&) = delete;
    ~VertexHeap() { clear(); }

    bool empty() const { return items_.empty(); }
    size_t size() const { return items_.size(); }
    const Entry& top() const { return items_.front(); }

    // The entries of distinct vertices absent from the heap, at once (one heapify).
    void assign(std::vector<Entry>&& entries) {
        clear();
        items_ = std::move(entries);
        for (size_t i = 0; i < items_.size(); ++i)
            (*slot_)[items_[i].v] = static_cast<int32_t>(i);
        for (size_t i = items_.size() / 2; i-- > 0;)
            sift_down(i);
    }

    // e becomes its vertex's entry, replacing the one it had.
    void push(const Entry& e) {
        int32_t& at = (*slot_)[e.v];
        if (at < 0) {
            items_.push_back(e);
            sift_up(items_.size() - 1);
            return;
        }
        const size_t i = static_cast<size_t>(at);
        const bool cheaper = items_[i] > e;
        items_[i] = e;
        if (cheaper)
            sift_up(i);
        else
            sift_down(i);
    }

    void pop() {
        (*slot_)[items_.front().v] = -1;
        if (items_.size() == 1) {
            items_.pop_back();
            return;
        }
        items_.front() = items_.back();
        items_.pop_back();
        sift_down(0);
    }

    void clear() {
        for (const Entry& e : items_)
            (*slot_)[e.v] = -1;
        items_.clear();
    }

  private:
    void place(size_t i, const Entry& e) {
        items_[i] = e;
        (*slot_)[e.v] = static_cast<int32_t>(i);
    }
    void sift_up(size_t i) {
        const Entry e = items_[i];
        while (i > 0) {
            const size_t parent = (i - 1) / 2;
            if (!(items_[parent] > e)) break;
            place(i, items_[parent]);
            i = parent;
        }
        place(i, e);
    }
    void sift_down(size_t i) {
        const Entry e = items_[i];
        const size_t n = items_.size();
        for (;;) {
            size_t child = 2 * i + 1;
            if (child >= n) break;
            if (child + 1 < n && items_[child] > items_[child + 1]) ++child;
            if (!(e > items_[child])) break;
            place(i, items_[child]);
            i = child;
        }
        place(i, e);
    }

    std::vector<int32_t>* slot_;
    std::vector<Entry> items_;
};

} // namespace decimo
