#include "geometry/star_delaunay_2d.hpp"

#include <cstring>

namespace decimo {

namespace {

constexpr int kMax = kStarDelaunayMaxPoints;

// A triangulation of at most kMax points, its adjacency kept as the owner of each directed
// edge: the loop's indices are small, so a matrix beats any search.
struct Triangulation {
    std::array<std::array<int, 3>, 2 * kMax> tri; // counter-clockwise
    int count = 0;
    uint8_t owner[kMax * kMax];  // [a * kMax + b]: 1 + the triangle with edge a -> b; 0: none
    uint8_t queued[kMax * kMax]; // [min * kMax + max]: the edge waits in `stack`
    std::array<std::array<uint8_t, 2>, 3 * kMax> stack; // each edge at most once
    int top = 0;

    explicit Triangulation(int n) {
        std::memset(owner, 0, size_t(n) * kMax);
        std::memset(queued, 0, size_t(n) * kMax);
    }
    uint8_t& edge(int a, int b) { return owner[a * kMax + b]; }
    bool add(int a, int b, int c) {
        uint8_t &ab = edge(a, b), &bc = edge(b, c), &ca = edge(c, a);
        if (ab | bc | ca) return false; // an edge used twice one way: not a triangulation
        ab = bc = ca = static_cast<uint8_t>(count + 1);
        tri[count++] = {a, b, c};
        return true;
    }
    // Queues edge a-b for the Delaunay test; the test skips it if it is on the hull.
    void push(int a, int b) {
        if (a > b) std::swap(a, b);
        uint8_t& q = queued[a * kMax + b];
        if (q) return;
        q = 1;
        stack[top++] = {static_cast<uint8_t>(a), static_cast<uint8_t>(b)};
    }
    int third(int t, int a, int b) const { return tri[t][0] + tri[t][1] + tri[t][2] - a - b; }
};

template <bool kInRange> int orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return kInRange ? orient2d_in_range(a, b, c) : orient2d(a, b, c);
}

// kInside: the loop's constrained Delaunay triangulation alone, and only where every spoke
// from the kernel (id kernel_id) is locally Delaunay (see the header), tested unless the
// caller knows it.
template <bool kInRange, bool kInside>
bool triangulate(std::span<const Vec2> loop, std::span<const int64_t> ids, const Vec2& kernel,
                 int64_t kernel_id, bool test_spokes, std::vector<std::array<int, 3>>& out,
                 std::vector<int>* face_ids) {
    const int n = static_cast<int>(loop.size());
    const Vec2* p = loop.data();

    // Strictly star-shaped, once round: every edge turns counter-clockwise about the kernel,
    // and exactly one crosses the ray to its right going up.
    int crossings = 0;
    for (int i = 0; i < n; ++i) {
        const int j = i + 1 == n ? 0 : i + 1;
        if (orient<kInRange>(kernel, p[i], p[j]) <= 0) return false;
        crossings += p[i].y < kernel.y && p[j].y >= kernel.y;
    }
    if (crossings != 1) return false;
    if (kInside && test_spokes) {
        // Spoke to i, between the star's triangles (kernel, i, i+1) and (kernel, i-1, i):
        // i-1 must lie outside the first one's circle.
        for (int i = 0; i < n; ++i) {
            const int a = i == 0 ? n - 1 : i - 1, c = i + 1 == n ? 0 : i + 1;
            const int s = kInRange ? incircle_sos_in_range(kernel, p[i], p[c], p[a], kernel_id,
                                                           ids[i], ids[c], ids[a])
                                   : incircle_sos(kernel, p[i], p[c], p[a], kernel_id, ids[i],
                                                  ids[c], ids[a]);
            if (s >= 0) return false;
        }
    }

    Triangulation T(n);
    int next[kMax], prev[kMax];
    auto relink = [&] {
        for (int i = 0; i < n; ++i)
            next[i] = i + 1 == n ? 0 : i + 1, prev[i] = i == 0 ? n - 1 : i - 1;
    };

    // The inside: cut ears (a, i, b) whose chord a -> b has the kernel strictly on its left.
    // What is left stays star-shaped around the kernel, and one of any two disjoint ears
    // (Meisters) does not hold it, so only collinear points stop the cutting.
    relink();
    for (int left = n, i = 0, since_cut = 0; left > 3;) {
        const int a = prev[i], b = next[i];
        if (orient<kInRange>(p[a], p[b], kernel) > 0 && orient<kInRange>(p[a], p[b], p[i]) < 0) {
            if (!T.add(a, i, b)) return false;
            T.push(a, b);
            next[a] = b, prev[b] = a;
            --left, since_cut = 0;
        } else if (++since_cut > left) {
            return false;
        }
        // On to b either way: after a cut, b's ear has changed too, and going on zig-zags
        // the cuts into a strip, nearer Delaunay than the fan that going back to a made
        // (fewer flips: 5% faster planar removals).
        i = b;
        if (left == 3) {
            const int c = prev[i], d = next[i];
            if (orient<kInRange>(p[c], p[i], p[d]) <= 0 || !T.add(c, i, d)) return false;
        }
    }
    if (n == 3 && !T.add(0, 1, 2)) return false;

    // The pockets between the loop and its hull: a reflex vertex i closes the triangle
    // (a, b, i) outside the loop, and the chain stays star-shaped around the kernel. The
    // hull keeps its collinear points, as Delaunay2D's does.
    if (!kInside) relink();
    for (int left = n, i = 0, since = 0; !kInside && since < left;) {
        const int a = prev[i], b = next[i];
        if (orient<kInRange>(p[a], p[i], p[b]) < 0) {
            if (!T.add(a, b, i)) return false;
            T.push(a, b), T.push(a, i), T.push(i, b); // the sides are inside the hull now
            next[a] = b, prev[b] = a;
            --left, since = 0;
            i = a;
        } else {
            ++since;
            i = b;
        }
    }

    // Lawson's flips until every interior edge is locally Delaunay, with the ids' tie-break:
    // the result is then the Delaunay triangulation itself (without the pockets, the
    // constrained one: a loop edge has no triangle across to flip with).
    for (int flips = 0; T.top > 0;) {
        const auto [a, b] = T.stack[--T.top];
        T.queued[a * kMax + b] = 0;
        const int t = T.edge(a, b) - 1, u = T.edge(b, a) - 1;
        if (t < 0 || u < 0) continue; // on the hull, or flipped away since it was queued
        const int c = T.third(t, a, b), d = T.third(u, a, b); // (a, b, c) and (b, a, d)
        const int s =
            kInRange ? incircle_sos_in_range(p[a], p[b], p[c], p[d], ids[a], ids[b], ids[c], ids[d])
                     : incircle_sos(p[a], p[b], p[c], p[d], ids[a], ids[b], ids[c], ids[d]);
        if (s <= 0) continue;
        // The quadrilateral a, d, b, c must be strictly convex for the flip to keep a
        // triangulation; with three of them collinear Delaunay2D decides instead.
        if (orient<kInRange>(p[c], p[a], p[d]) <= 0 || orient<kInRange>(p[d], p[b], p[c]) <= 0)
            return false;
        if (++flips > kMax * kMax) return false; // cannot happen with exact predicates
        T.tri[t] = {c, a, d};
        T.tri[u] = {d, b, c};
        T.edge(a, b) = T.edge(b, a) = 0;
        T.edge(a, d) = T.edge(d, c) = static_cast<uint8_t>(t + 1); // c -> a stays t's
        T.edge(b, c) = T.edge(c, d) = static_cast<uint8_t>(u + 1); // d -> b stays u's
        // Without pockets a loop edge has nothing across it: no need to queue it.
        auto push = [&](int x, int y) {
            const int gap = x > y ? x - y : y - x;
            if (!kInside || (gap != 1 && gap != n - 1)) T.push(x, y);
        };
        push(c, a), push(a, d), push(d, b), push(b, c);
    }
    out.assign(T.tri.begin(), T.tri.begin() + T.count);
    if (!kInside && face_ids) {
        // The classifier's dense face ids: loop edge i -> i+1 is i, the others n, n+1, ...
        // numbered in `queued`, which the flips left all zero.
        face_ids->resize(3 * static_cast<size_t>(T.count));
        int others = 0;
        for (int t = 0; t < T.count; ++t)
            for (int f = 0; f < 3; ++f) { // face f is the edge opposite vertex f
                int a = T.tri[t][f == 0 ? 1 : 0], b = T.tri[t][f == 2 ? 1 : 2];
                if (a > b) std::swap(a, b);
                int id;
                if (b == a + 1) {
                    id = a;
                } else if (a == 0 && b == n - 1) {
                    id = n - 1;
                } else {
                    uint8_t& slot = T.queued[a * kMax + b];
                    if (!slot) slot = static_cast<uint8_t>(++others);
                    id = n + slot - 1;
                }
                (*face_ids)[3 * t + f] = id;
            }
    }
    return true;
}

} // namespace

bool star_delaunay(std::span<const Vec2> loop, std::span<const int64_t> ids, const Vec2& kernel,
                   std::vector<std::array<int, 3>>& out, std::vector<int>* face_ids) {
    const int n = static_cast<int>(loop.size());
    if (n < 3 || n > kMax) return false;
    const Vec2 k[1] = {kernel};
    return in_filter_range(loop) && in_filter_range(k)
               ? triangulate<true, false>(loop, ids, kernel, -1, false, out, face_ids)
               : triangulate<false, false>(loop, ids, kernel, -1, false, out, face_ids);
}

bool star_delaunay_inside(std::span<const Vec2> loop, std::span<const int64_t> ids,
                          const Vec2& kernel, int64_t kernel_id,
                          std::vector<std::array<int, 3>>& out, const StarFacts& known) {
    const int n = static_cast<int>(loop.size());
    if (n < 3 || n > kMax) return false;
    const Vec2 k[1] = {kernel};
    const bool in_range = known.in_filter_range || (in_filter_range(loop) && in_filter_range(k));
    const bool test = !known.spokes_delaunay;
    return in_range ? triangulate<true, true>(loop, ids, kernel, kernel_id, test, out, nullptr)
                    : triangulate<false, true>(loop, ids, kernel, kernel_id, test, out, nullptr);
}

} // namespace decimo
