// The space-filling curves behind insertion orders and the parallel rounds' parts.
#include "geometry/curve_keys.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

using namespace decimo;

// A Hilbert curve visits every cell once, each next to the last: its first 4^8 steps fill
// the 256 x 256 block at the origin, and the whole curve ends in the corner (65535, 0).
TEST(CurveKeys, HilbertVisitsEachCellOnceEachNextToTheLast) {
    constexpr int kSide = 256;
    std::vector<int> cell(kSide * kSide, -1); // cell index by key
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const uint32_t d = hilbert_index(x, y);
            ASSERT_LT(d, uint32_t(kSide * kSide)) << x << ", " << y;
            ASSERT_EQ(cell[d], -1) << "key " << d << " twice";
            cell[d] = static_cast<int>(y * kSide + x);
        }
    for (int d = 0; d + 1 < kSide * kSide; ++d) {
        const int a = cell[d], b = cell[d + 1];
        const int step = std::abs(a % kSide - b % kSide) + std::abs(a / kSide - b / kSide);
        ASSERT_EQ(step, 1) << "keys " << d << " and " << d + 1;
    }
    EXPECT_EQ(hilbert_index(0, 0), 0u);
    EXPECT_EQ(hilbert_index(65535, 0), 0xffffffffu);
}
