// Exact signs of the four predicates in GMP integers, the tests' reference: independent of
// the library's filters and expansions.
#pragma once

#include "geometry/predicates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gmpxx.h>

namespace decimo::testing {

// The doubles as integers of one common scale (all times 2^-e for the smallest exponent e):
// the determinants are homogeneous, so their signs are unchanged, and GMP's integers are
// several times faster than its rationals.
template <size_t N> inline std::array<mpz_class, N> as_integers(const std::array<double, N>& v) {
    long min_exp = 0;
    bool any = false;
    for (double x : v)
        if (x != 0) {
            int e;
            std::frexp(x, &e);
            min_exp = any ? std::min<long>(min_exp, e - 53) : e - 53;
            any = true;
        }
    std::array<mpz_class, N> out;
    for (size_t i = 0; i < N; ++i) {
        if (v[i] == 0) continue;
        int e;
        const double m = std::frexp(v[i], &e);
        out[i] = static_cast<long>(std::ldexp(m, 53));
        mpz_mul_2exp(out[i].get_mpz_t(), out[i].get_mpz_t(), e - 53 - min_exp);
    }
    return out;
}

inline int sign_orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
    auto z = as_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y});
    mpz_class acx = z[0] - z[4], acy = z[1] - z[5], bcx = z[2] - z[4], bcy = z[3] - z[5];
    return sgn(mpz_class(acx * bcy - acy * bcx));
}

inline int sign_incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    auto z = as_integers<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
    mpz_class x[3], y[3], l[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = z[2 * i] - z[6];
        y[i] = z[2 * i + 1] - z[7];
        l[i] = x[i] * x[i] + y[i] * y[i];
    }
    mpz_class det = l[0] * (x[1] * y[2] - x[2] * y[1]) + l[1] * (x[2] * y[0] - x[0] * y[2]) +
                    l[2] * (x[0] * y[1] - x[1] * y[0]);
    return sgn(det);
}

// det of the 3x3 rows m[r0], m[r1], m[r2] (first three columns).
template <class M> inline mpz_class det3(const M& m, int r0, int r1, int r2) {
    return mpz_class(m[r0][0] * (m[r1][1] * m[r2][2] - m[r1][2] * m[r2][1]) -
                     m[r0][1] * (m[r1][0] * m[r2][2] - m[r1][2] * m[r2][0]) +
                     m[r0][2] * (m[r1][0] * m[r2][1] - m[r1][1] * m[r2][0]));
}

// Positive when d lies above the counter-clockwise triangle a, b, c (Decimo's convention).
inline int sign_orient3d(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    auto z = as_integers<12>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
    mpz_class m[3][3];
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            m[i][k] = z[3 * (i + 1) + k] - z[k];
    return sgn(det3(m, 0, 1, 2));
}

// Positive when e lies inside the sphere through the positively oriented a, b, c, d.
inline int sign_insphere(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d,
                         const Vec3d& e) {
    auto z = as_integers<15>(
        {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z, e.x, e.y, e.z});
    mpz_class m[4][4];
    for (int i = 0; i < 4; ++i) {
        for (int k = 0; k < 3; ++k)
            m[i][k] = z[3 * i + k] - z[12 + k];
        m[i][3] = m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2];
    }
    mpz_class det = -m[0][3] * det3(m, 1, 2, 3) + m[1][3] * det3(m, 0, 2, 3) -
                    m[2][3] * det3(m, 0, 1, 3) + m[3][3] * det3(m, 0, 1, 2);
    // det > 0 means e inside for a negatively oriented a, b, c, d; orient the answer.
    return -sgn(det) * sign_orient3d(a, b, c, d);
}

} // namespace decimo::testing
