#include "decimate/parts.hpp"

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
    // Bucket b's part is floor(x * count / n) for x = (below[b] + half) mod n. x only grows
    // (but for one wrap, shifted), so the part steps up at thresholds found once per part
    // rather than by a division per bucket.
    std::vector<uint16_t> of_bucket(kBuckets);
    auto start_of = [&](long long p) { return (p * n + count - 1) / count; }; // least x of p
    long long p = 0, next = start_of(1), prev = -1;
    for (size_t b = 0; b < kBuckets; ++b) {
        long long x = below[b] + half;
        if (x >= n) x -= n;
        if (x < prev) p = 0, next = start_of(1);
        prev = x;
        while (x >= next)
            next = start_of(++p + 1);
        of_bucket[b] = static_cast<uint16_t>(p);
    }
    part.resize(key.size());
    tbb::parallel_for(size_t(0), key.size(),
                      [&](size_t v) { part[v] = of_bucket[key[v] >> shift]; });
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
