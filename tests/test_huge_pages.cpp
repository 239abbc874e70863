// The large-array allocator: big arrays start on a huge-page boundary (so the kernel can
// back them with huge pages), small ones are ordinary, and both hold what is put in them
// through growth and copies.
#include "mesh/huge_pages.hpp"

#include <cstdint>
#include <gtest/gtest.h>

using namespace decimo;

TEST(HugePages, LargeArraysStartOnAHugePageAndHoldTheirValues) {
    HugeVector<double> big(600000, 1.5); // 4.8 MB
    EXPECT_EQ(reinterpret_cast<uintptr_t>(big.data()) % HugePageAllocator<double>::kHugePage, 0u);
    for (size_t i = 0; i < big.size(); i += 4096)
        big[i] = static_cast<double>(i);
    big.resize(big.size() * 2, 2.5); // moves into a new block
    EXPECT_EQ(reinterpret_cast<uintptr_t>(big.data()) % HugePageAllocator<double>::kHugePage, 0u);
    EXPECT_EQ(big[4096], 4096.0);
    EXPECT_EQ(big[4097], 1.5);
    EXPECT_EQ(big.back(), 2.5);
    HugeVector<double> copy = big;
    EXPECT_EQ(copy[8192], 8192.0);

    HugeVector<int> small(1000, 7); // ordinary memory
    small.push_back(8);
    EXPECT_EQ(small.front(), 7);
    EXPECT_EQ(small.back(), 8);
}
