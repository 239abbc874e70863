// Exact arithmetic on floating-point expansions (Shewchuk, "Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997).
//
// An expansion is a sum of doubles, sorted by increasing magnitude, no two of which overlap
// in their bits; its value is exact and its sign is the sign of its largest component. Sums
// and products of doubles are turned into expansions without rounding error (two_sum,
// two_product), so a polynomial of double inputs can be evaluated exactly on the stack.
//
// Why not GMP rationals: every GMP rational operation allocates. Four projected points of a
// grid-like surface are often nearly co-circular, so the 100k-triangle torus run takes the
// exact in-circle test 1554 times; as rationals that was 55k mallocs (contending for malloc's
// lock with a viewer's drawing threads) at ~3 us a test, as expansions 0.4 us and none.
//
// Exactness holds while no intermediate overflows or underflows; the callers check their
// inputs' range and keep GMP for the rest. The 3D tests are expansions too: a removal in a
// ball whose 10000 link vertices are cospherical took 4.6 s with GMP rationals, 85% of it
// in GMP's gcd, mul and malloc.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace decimo::expansion {

// x + y == a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
    x = a + b;
    const double bv = x - a, av = x - bv;
    y = (a - av) + (b - bv);
}

// x + y == a - b exactly.
inline void two_diff(double a, double b, double& x, double& y) {
    x = a - b;
    const double bv = a - x, av = x + bv;
    y = (a - av) + (bv - b);
}

// x + y == a * b exactly. fma rounds once, so its error term is exact; Dekker's splitting
// would break if the compiler contracted its products into fma instructions.
inline void two_product(double a, double b, double& x, double& y) {
    x = a * b;
    y = std::fma(a, b, -x);
}

// At most N components; n of them in use, zero components removed (zero is {0}, n = 1).
template <int N> struct Expansion {
    double v[N];
    int n = 0;

    int sign() const { return (v[n - 1] > 0) - (v[n - 1] < 0); }
};

inline Expansion<2> difference(double a, double b) {
    Expansion<2> e;
    double x, y;
    two_diff(a, b, x, y);
    if (y != 0) e.v[e.n++] = y;
    e.v[e.n++] = x;
    return e;
}

// h = e + f; h has room for en + fn components and may not alias e or f. Merges by
// magnitude, then carries the running sum from small to large (Shewchuk's
// Fast-Expansion-Sum with zero elimination; exact under round-to-nearest-even). The carry
// works in place: it writes h[k] only after reading h[m] for some m > k.
inline int sum_into(const double* e, int en, const double* f, int fn, double* h) {
    int i = 0, j = 0, k = 0;
    while (i < en && j < fn)
        h[k++] = std::fabs(e[i]) < std::fabs(f[j]) ? e[i++] : f[j++];
    while (i < en)
        h[k++] = e[i++];
    while (j < fn)
        h[k++] = f[j++];
    int n = 0;
    double q = h[0];
    for (int m = 1; m < k; ++m) {
        double s, err;
        two_sum(q, h[m], s, err);
        if (err != 0) h[n++] = err;
        q = s;
    }
    if (q != 0 || n == 0) h[n++] = q;
    return n;
}

// h = e * b for a double b; h has room for 2 en components (Shewchuk's Scale-Expansion
// with zero elimination).
inline int scale_into(const double* e, int en, double b, double* h) {
    int n = 0;
    double q, err;
    two_product(e[0], b, q, err);
    if (err != 0) h[n++] = err;
    for (int i = 1; i < en; ++i) {
        double hi, lo, s;
        two_product(e[i], b, hi, lo);
        two_sum(q, lo, s, err);
        if (err != 0) h[n++] = err;
        two_sum(hi, s, q, err);
        if (err != 0) h[n++] = err;
    }
    if (q != 0 || n == 0) h[n++] = q;
    return n;
}

template <int A, int B> Expansion<A + B> sum(const Expansion<A>& e, const Expansion<B>& f) {
    Expansion<A + B> h;
    h.n = sum_into(e.v, e.n, f.v, f.n, h.v);
    return h;
}

template <int A> Expansion<A> negated(Expansion<A> e) {
    for (int i = 0; i < e.n; ++i)
        e.v[i] = -e.v[i];
    return e;
}

template <int A, int B> Expansion<A + B> difference(const Expansion<A>& e, const Expansion<B>& f) {
    return sum(e, negated(f));
}

// h = e * f into caller storage, for products too large for the stack: h and spare have
// room for 2 en fn components, term for 2 max(en, fn). Returns h's component count.
inline int product_into(const double* e, int en, const double* f, int fn, double* h, double* spare,
                        double* term) {
    // One merge per component of f: f should be the shorter (term then needs 2 max(en, fn)).
    if (fn > en) std::swap(e, f), std::swap(en, fn);
    double* acc = h;
    double* next = spare;
    int n = scale_into(e, en, f[0], acc);
    for (int j = 1; j < fn; ++j) {
        const int tn = scale_into(e, en, f[j], term);
        n = sum_into(acc, n, term, tn, next);
        std::swap(acc, next);
    }
    if (acc != h) std::copy(acc, acc + n, h);
    return n;
}

// e * f as the sum of e scaled by each component of f, accumulated in two buffers in turn
// (one merge per component of f: pass the shorter expansion as f).
template <int A, int B> Expansion<2 * A * B> product(const Expansion<A>& e, const Expansion<B>& f) {
    double buffers[2][2 * A * B], term[2 * A];
    double* acc = buffers[0];
    double* next = buffers[1];
    int n = scale_into(e.v, e.n, f.v[0], acc);
    for (int j = 1; j < f.n; ++j) {
        const int tn = scale_into(e.v, e.n, f.v[j], term);
        n = sum_into(acc, n, term, tn, next);
        std::swap(acc, next);
    }
    Expansion<2 * A * B> h;
    h.n = n;
    std::copy(acc, acc + n, h.v);
    return h;
}

} // namespace decimo::expansion
