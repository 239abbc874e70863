// The greedy order's heap against the lazy-deletion heap it replaced: with every push
// after a bump of the vertex's version (as the decimator pushes), both give the same
// live entries in the same order, and the slot table is left clear.
#include "decimate/vertex_heap.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <queue>
#include <random>
#include <vector>

using namespace decimo;

namespace {

struct Item {
    double value;
    int v;
    uint32_t version;
    bool operator>(const Item& o) const { return value > o.value || (value == o.value && v > o.v); }
};

} // namespace

TEST(VertexHeap, PopsTheLiveEntriesInTheLazyHeapsOrder) {
    constexpr int kVertices = 300;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> vertex(0, kVertices - 1), action(0, 9);
    std::uniform_int_distribution<int> price(0, 40); // coarse, so that values tie often
    std::vector<uint32_t> version(kVertices, 0);
    std::vector<int32_t> slot(kVertices, -1);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> lazy;
    std::vector<Item> first;
    for (int v = 0; v < kVertices; v += 2)
        first.push_back({double(price(rng)), v, version[v]});
    for (const Item& e : first)
        lazy.push(e);
    long long live_pops = 0;
    {
        VertexHeap<Item> heap(slot);
        heap.assign(std::move(first));
        auto pop_live = [&](auto& h, Item& out) {
            while (!h.empty()) {
                out = h.top();
                h.pop();
                if (out.version == version[out.v]) return true;
            }
            return false;
        };
        for (int step = 0; step < 20000; ++step) {
            const int a = action(rng);
            if (a < 5) { // a neighbour's removal: the vertex is keyed again
                const int v = vertex(rng);
                ++version[v];
                const Item e{double(price(rng)), v, version[v]};
                lazy.push(e);
                heap.push(e);
            } else if (a < 6) { // priced and refused: the entry goes stale, nothing pushed
                ++version[vertex(rng)];
            } else { // the next vertex comes off, and is consumed
                Item x{}, y{};
                const bool got_lazy = pop_live(lazy, x), got_heap = pop_live(heap, y);
                ASSERT_EQ(got_lazy, got_heap) << "step " << step;
                if (!got_lazy) continue;
                ASSERT_EQ(x.v, y.v) << "step " << step;
                ASSERT_EQ(x.value, y.value) << "step " << step;
                ++version[x.v];
                ++live_pops;
            }
            ASSERT_LE(heap.size(), static_cast<size_t>(kVertices)); // one entry per vertex
        }
        EXPECT_GT(live_pops, 3000);
    }
    for (int32_t s : slot)
        ASSERT_EQ(s, -1); // the destructor clears what the heap still held
}
