// An allocator for the large arrays a run fills end to end (per vertex, per face): it asks
// the kernel for transparent huge pages where it gives them only on request (`madvise`
// mode, Debian's default), so that first touching a few megabytes takes a few page faults
// instead of a thousand. On the shared VMs measured a fault costs about 10 us: zeroing a
// 3.5 MB array took 8.5 ms in 4 KB pages and 0.5 ms in huge pages, and the quadric
// criterion's setup on a 44k-vertex mesh was mostly that. Small arrays, and kernels without
// huge pages, get ordinary memory. The line is at 512 KB: a huge page took 0.2-0.35 ms to
// first touch, 256 KB of small pages 0.6 ms and 624 KB 1.3-1.4 ms; on the armadillo
// (26k vertices: the feature lists 624 KB, the kept fills 1.02 MB) the setup went from
// 5.5-8.8 ms to 4.4-8.9 ms (medians 8.4 and 4.8 ms, seven runs each) for 2.5 MB more peak
// memory. Not lower: from 256 KB a third of the 5k-vertex shark's runs took 5 ms to set up
// instead of 2. Free 2 MB blocks were there; a huge page came cheap (0.5 ms for the
// shark's quadrics) only once an earlier process had touched that memory, so a single run
// often pays the full 5 ms.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace decimo {

template <class T> struct HugePageAllocator {
    using value_type = T;
    static constexpr size_t kHugePage = size_t(2) << 20;
    static constexpr size_t kWorthIt = size_t(1) << 19; // below this, ordinary pages

    HugePageAllocator() = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(size_t n) {
        const size_t bytes = n * sizeof(T);
        if (bytes < kWorthIt) return static_cast<T*>(::operator new(bytes));
        const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
        madvise(p, rounded, MADV_HUGEPAGE); // advice only: a refusal leaves 4 KB pages
        return static_cast<T*>(p);
    }
    void deallocate(T* p, size_t n) {
        if (n * sizeof(T) < kWorthIt)
            ::operator delete(p);
        else
            std::free(p);
    }
    template <class U> bool operator==(const HugePageAllocator<U>&) const { return true; }
};

template <class T> using HugeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace decimo
