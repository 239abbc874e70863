#include "decimate/parts.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace decimo {

int part_count(long long vertices, long long per_part) {
    if (vertices < 2 * kPartVertices) return 1;
    return static_cast<int>(std::clamp<long long>(vertices / per_part, 1, 64));
}

void cut_parts(std::span<const uint32_t> key, int shift, std::span<const int> members, int count,
               bool shifted, std::vector<uint16_t>& part) {
    constexpr size_t kBuckets = size_t(1) << 16;
    std::vector<uint32_t> below(kBuckets + 1, 0); // members in the buckets before each
    for (int v : members)
        ++below[(key[v] >> shift) + 1];
    for (size_t b = 1; b <= kBuckets; ++b)
        below[b] += below[b - 1];
    const long long n = std::max<long long>(1, static_cast<long long>(members.size()));
    const long long half = shifted ? n / (2LL * count) : 0;
    // Bucket b's part is floor(x * count / n) for x = (below[b] + half) mod n: it grows
    // with b up to the bucket where below[b] + half reaches n, and is 0 from there. So each
    // part is a range of buckets, its end found by a binary search of below (a division
    // per bucket was most of a round's sequential cut).
    std::vector<uint16_t> of_bucket(kBuckets); // from the wrap on, part 0 as made
    auto first_reaching = [&](long long x) {   // the first bucket with below[b] + half >= x
        const long long need = std::max<long long>(0, x - half);
        return static_cast<size_t>(std::lower_bound(below.begin(), below.begin() + kBuckets, need,
                                                    [](uint32_t a, long long y) { return a < y; }) -
                                   below.begin());
    };
    const size_t wrap = first_reaching(n);
    size_t begin = 0;
    for (int p = 0; p < count && begin < wrap; ++p) {
        // The least x of part p + 1 is ceil((p + 1) n / count).
        const size_t end = p + 1 < count
                               ? std::min(wrap, first_reaching(((p + 1) * n + count - 1) / count))
                               : wrap;
        std::fill(of_bucket.begin() + begin, of_bucket.begin() + end, static_cast<uint16_t>(p));
        begin = std::max(begin, end);
    }
    part.resize(key.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, key.size()), [&](const auto& r) {
        for (size_t v = r.begin(); v < r.end(); ++v)
            part[v] = of_bucket[key[v] >> shift];
    });
}

void PartRun::add_to(DecimateStats& s) const {
    s.removed += removed;
    s.removed_interior += removed;
    s.parallel_removed += removed;
    s.attempts += attempts;
    s.plans.add(plans);
    for (int k = 0; k < kReasonCount; ++k)
        s.rejected[k] += rejected[k];
    for (int k = 0; k < kPathCount; ++k)
        s.paths[k] += paths[k];
}

} // namespace decimo
