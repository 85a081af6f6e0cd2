// Internal to lib/transfer.cpp: LU with partial pivoting of L independent 9x9 complex
// matrices at once, one matrix per SIMD lane (the lane index is the innermost array index),
// and the solves and 1-norm condition estimate that go with it (docs/performance.md,
// "The solve kernel").
//
// The arithmetic is written on GCC/Clang vector types of W doubles (V): every
// operation acts on all lanes with the same instruction, which the compiler maps onto one
// register of the instruction set the kernel is built for (W = 8 with AVX-512, 4 with AVX2,
// 2 with SSE2: wider generic vectors are lowered badly, lane by lane). Data-dependent choices (the
// pivot row, the estimator's stopping test) are per-lane selects, never branches on one lane's
// value: the lanes stay in lock step, and a lane's result does not depend on which other
// frequencies share its block (no lane reads another lane's data). Compile with
// -fno-math-errno so that the element-wise square roots vectorise.
//
// Conventions follow LAPACK's zgetrf/zgetrs/zgecon with two deliberate choices of its own:
//   - the pivot is the largest |re| + |im| of the column (izamax / dcabs1), not the modulus;
//   - each pivot's reciprocal is formed once, scaled so that it neither overflows nor
//     underflows for |u_kk| in [1e-300, 1e300], and the column is multiplied by it.
// Pivot rows and flags are stored as doubles so that every select compares doubles.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

// The block kernel is compiled for several instruction sets and the best one the CPU has is
// chosen at the first solve (x86-64 with GCC or Clang): x86-64-v4 (AVX-512), x86-64-v3 (AVX2
// with FMA) and the baseline x86-64 (SSE2). FR9DOF_MULTIVERSION=OFF (CMake) and other
// targets build one version, for the compiler's flags (lib/transfer.cpp, lib/fused_lanes.cpp).
#if defined(FR9DOF_MULTIVERSION) && defined(__GNUC__) && defined(__x86_64__)
#define FR9DOF_HAVE_KERNEL_VERSIONS 1
#else
#define FR9DOF_HAVE_KERNEL_VERSIONS 0
#endif
#if defined(__GNUC__)
#define FR9DOF_FLATTEN __attribute__((flatten))
#else
#define FR9DOF_FLATTEN
#endif

namespace fr9dof::detail {

inline constexpr int kN = 9;
/// Largest |x| [rad] of the vectorised sine and cosine (beyond it: libm).
inline constexpr double kSinCosFastLimit = 1e5;

#if defined(__GNUC__)
#define FR9DOF_INLINE inline __attribute__((always_inline))
#else
#define FR9DOF_INLINE inline
#endif

/// GCC/Clang vector types of W doubles and their masks (-1 true, 0 false). Specialised per
/// width: GCC ignores a vector_size that depends on a template parameter.
template <int W>
struct VectorTypes;
template <>
struct VectorTypes<2> {
    typedef double V __attribute__((vector_size(16)));
    typedef std::int64_t Mask __attribute__((vector_size(16)));
};
template <>
struct VectorTypes<4> {
    typedef double V __attribute__((vector_size(32)));
    typedef std::int64_t Mask __attribute__((vector_size(32)));
};
template <>
struct VectorTypes<8> {
    typedef double V __attribute__((vector_size(64)));
    typedef std::int64_t Mask __attribute__((vector_size(64)));
};

/// The kernel on W lanes (W = 8: one AVX-512 register; 4: AVX2; 2: SSE2): every type and
/// function below is per lane, nothing crosses lanes except the any() tests that skip work
/// no lane needs.
template <int W>
struct Lanes {
    using V = typename VectorTypes<W>::V;        ///< one double per lane (frequency)
    using Mask = typename VectorTypes<W>::Mask;  ///< what comparisons of V give

    static FR9DOF_INLINE V splat(double x) { return V{} + x; }
    static FR9DOF_INLINE V vabs(V x) {
        return (V)((Mask)x & (Mask{} + std::int64_t(0x7fffffffffffffff)));
    }
    static FR9DOF_INLINE V vsqrt(V x) {
        V r;
        for (int l = 0; l < W; ++l) r[l] = __builtin_sqrt(x[l]);
        return r;
    }
    static FR9DOF_INLINE V vmax(V a, V b) { return a > b ? a : b; }
    /// True when any lane of m is set: a reduction tree over register halves (GCC lowers the
    /// memcpys to extracts), not a lane-by-lane scan.
    static FR9DOF_INLINE bool any(Mask m) {
        if constexpr (W > 2) {
            typename VectorTypes<W / 2>::Mask a, b;
            std::memcpy(&a, &m, sizeof a);
            std::memcpy(&b, reinterpret_cast<const char*>(&m) + sizeof a, sizeof b);
            return Lanes<W / 2>::any(a | b);
        } else {
            std::int64_t r = 0;
            for (int l = 0; l < W; ++l) r |= m[l];
            return r != 0;
        }
    }

    /// c[0] + x (c[1] + x (c[2] + ...)), innermost first.
    template <std::size_t N>
    static FR9DOF_INLINE V horner(V x, const double (&c)[N]) {
        V r = splat(c[N - 1]);
        for (int i = int(N) - 2; i >= 0; --i) r = c[i] + x * r;
        return r;
    }

    /// sin x and cos x per lane, |x| <= kSinCosFastLimit: Cody-Waite reduction by pi/2 in
    /// three parts (q pi/2 exact for |q| < 2^23), Taylor polynomials to x^17 and x^18 on
    /// [-pi/4, pi/4] (truncation below 1e-19), the quadrant from q's low bits. Agrees with
    /// libm to a few units in the last place (tests/lane_kernel.test.cpp). Lanes beyond the
    /// limit, or not finite, go to std::sin / std::cos, for the whole vector.
    static FR9DOF_INLINE void vsincos(V x, V& s, V& c) {
        if (any(!(vabs(x) <= kSinCosFastLimit))) {
            alignas(sizeof(V)) double sv[W], cv[W];
            for (int l = 0; l < W; ++l) {
                sv[l] = std::sin(x[l]);
                cv[l] = std::cos(x[l]);
            }
            std::memcpy(&s, sv, sizeof(V));
            std::memcpy(&c, cv, sizeof(V));
            return;
        }
        constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
        constexpr double pio2_a = 0x1.921fb548p+0;  // pi/2 = a + b + c
        constexpr double pio2_b = -0x1.de973ddp-31;
        constexpr double pio2_c = 0x1.313198a2e037p-61;
        constexpr double round_magic = 0x1.8p52;  // t + magic - magic = rint(t)
        const V t = x * two_over_pi + round_magic;
        const V q = t - round_magic;
        const Mask qi = (Mask)t;  // low bits: q mod 4
        const V r = ((x - q * pio2_a) - q * pio2_b) - q * pio2_c;
        const V r2 = r * r;
        // 1/k! with alternating signs: sin r = r + r^3 S(r^2), cos r = 1 + r^2 C(r^2).
        constexpr double sin_c[] = {
            -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
            -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
        constexpr double cos_c[] = {-0.5,
                                    1.0 / 24,
                                    -1.0 / 720,
                                    1.0 / 40320,
                                    -1.0 / 3628800,
                                    1.0 / 479001600,
                                    -1.0 / 87178291200,
                                    1.0 / 20922789888000,
                                    -1.0 / 6402373705728000};
        const V sp = r + r * r2 * horner(r2, sin_c);
        const V cp = 1.0 + r2 * horner(r2, cos_c);
        const Mask swap = (qi & 1) != 0;
        const V s0 = swap ? cp : sp, c0 = swap ? sp : cp;
        s = (qi & 2) != 0 ? -s0 : s0;
        c = ((qi + 1) & 2) != 0 ? -c0 : c0;
    }

    struct LaneLu {
        V re[kN][kN];  ///< in: Z; out: L (unit, below) and U (on and above)
        V im[kN][kN];
        V inv_re[kN];  ///< 1 / u_kk
        V inv_im[kN];
        V piv[kN];           ///< row exchanged with row k at step k
        bool swaps[kN][kN];  ///< swaps[k][i]: some lane exchanged rows k and i at step k
        V norm1;             ///< ||Z||_1 (moduli), before factorising
        V ok;                ///< 1: every pivot nonzero and finite; 0: singular
        V same_pivots;       ///< lane_factor<true>: 1 where the dense search would have
                             ///< chosen the same pivots (the factors are the dense ones)
    };

    /// A right-hand side (or solution) per lane.
    struct LaneVec {
        V re[kN];
        V im[kN];
    };

    /// Whether Z(i, j) is zero in every model with the arrowhead structure: the couplings
    /// of the front truck (DOFs 0-2) and the rear truck (3-5), exactly zero in M, C and K.
    static constexpr bool arrow_zero(int i, int j) {
        return (i < 3 && j >= 3 && j < 6) || (i >= 3 && i < 6 && j < 3);
    }

    /// LU with partial pivoting of each lane's Z into a (see LaneLu). Arrow: Z has the
    /// arrowhead structure (arrow_zero, checked by the caller); the pivot of a truck's
    /// columns is then sought among that truck's rows only, and the products with the
    /// other truck's zero block are skipped (about half the multiply-adds). Where the
    /// dense search would have chosen the same pivots (no car-body row larger, in
    /// |re| + |im|, than the truck's pivot in any truck column: same_pivots), the factors
    /// are the dense ones bit for bit, since the skipped terms add exact zeros; the caller
    /// factorises the other lanes densely.
    template <bool Arrow = false>
    static FR9DOF_INLINE void lane_factor(LaneLu& a) {
        a.norm1 = splat(0.0);
        a.ok = splat(1.0);
        a.same_pivots = splat(1.0);
        for (int j = 0; j < kN; ++j) {
            V s = splat(0.0);
            for (int i = 0; i < kN; ++i)
                s += vsqrt(a.re[i][j] * a.re[i][j] + a.im[i][j] * a.im[i][j]);
            a.norm1 = vmax(s, a.norm1);
        }
        for (int k = 0; k < kN; ++k) {
            // Pivot search: largest |re| + |im| in column k at or below the diagonal.
            V best = vabs(a.re[k][k]) + vabs(a.im[k][k]);
            V p = splat(k);
            // Arrow: rows of k's own block (a truck's 3, or the body's).
            const int rows_end = Arrow ? (k / 3 + 1) * 3 : kN;
            for (int i = k + 1; i < rows_end; ++i) {
                const V s = vabs(a.re[i][k]) + vabs(a.im[i][k]);
                const Mask gt = s > best;
                best = gt ? s : best;
                p = gt ? splat(i) : p;
            }
            if constexpr (Arrow) {
                if (k < 6) {  // would a body row have won the dense search?
                    V body = splat(0.0);
                    for (int i = 6; i < kN; ++i)
                        body = vmax(body, vabs(a.re[i][k]) + vabs(a.im[i][k]));
                    a.same_pivots = body > best ? splat(0.0) : a.same_pivots;
                }
            }
            a.piv[k] = p;
            // Row exchange k <-> p (whole rows: the multipliers of L move with them).
            for (int i = k + 1; i < kN; ++i) {
                if (i >= rows_end) {
                    a.swaps[k][i] = false;
                    continue;
                }
                const Mask m = p == splat(i);
                a.swaps[k][i] = any(m);
                if (!a.swaps[k][i]) continue;
                for (int j = 0; j < kN; ++j) {
                    const V rk = a.re[k][j], ri = a.re[i][j], ik = a.im[k][j], ii = a.im[i][j];
                    a.re[k][j] = m ? ri : rk;
                    a.re[i][j] = m ? rk : ri;
                    a.im[k][j] = m ? ii : ik;
                    a.im[i][j] = m ? ik : ii;
                }
            }
            // Reciprocal of the pivot, scaled; a zero, infinite or NaN pivot marks the lane,
            // which then divides 1 by 1, so that no lane raises a floating-point exception
            // (a user may run with traps enabled; tests/fpe.test.cpp does).
            const Mask good = (best > 0) & (best <= std::numeric_limits<double>::max());
            const V x = good ? a.re[k][k] : splat(1.0), y = good ? a.im[k][k] : splat(0.0);
            // 1/(x + jy) = (xs - j ys) / (s (xs^2 + ys^2)), xs = x/s, ys = y/s: two divisions.
            const V inv_s = 1.0 / vmax(vabs(x), vabs(y));
            const V xs = x * inv_s, ys = y * inv_s;
            const V d = inv_s / (xs * xs + ys * ys);
            const V ir = good ? xs * d : splat(0.0);
            const V ii = good ? -ys * d : splat(0.0);
            a.inv_re[k] = ir;
            a.inv_im[k] = ii;
            a.ok = good ? a.ok : splat(0.0);
            // Elimination below the pivot.
            for (int i = k + 1; i < kN; ++i) {
                if (Arrow && arrow_zero(i, k)) continue;  // l_ik = 0: row i does not change
                const V lr = a.re[i][k] * ir - a.im[i][k] * ii;
                const V li = a.re[i][k] * ii + a.im[i][k] * ir;
                a.re[i][k] = lr;
                a.im[i][k] = li;
                for (int j = k + 1; j < kN; ++j) {
                    if (Arrow && arrow_zero(k, j)) continue;  // u_kj = 0
                    a.re[i][j] -= lr * a.re[k][j] - li * a.im[k][j];
                    a.im[i][j] -= lr * a.im[k][j] + li * a.re[k][j];
                }
            }
        }
    }

    /// a = b in the lanes of `take` (every per-lane field; the swap flags of both kept,
    /// since a flag only says that some lane may exchange those rows).
    static FR9DOF_INLINE void lane_select(LaneLu& a, const LaneLu& b, Mask take) {
        for (int i = 0; i < kN; ++i) {
            for (int j = 0; j < kN; ++j) {
                a.re[i][j] = take ? b.re[i][j] : a.re[i][j];
                a.im[i][j] = take ? b.im[i][j] : a.im[i][j];
                // Only swaps[k][i] with i > k exist (lane_factor writes no others).
                if (j > i) a.swaps[i][j] = a.swaps[i][j] || b.swaps[i][j];
            }
            a.inv_re[i] = take ? b.inv_re[i] : a.inv_re[i];
            a.inv_im[i] = take ? b.inv_im[i] : a.inv_im[i];
            a.piv[i] = take ? b.piv[i] : a.piv[i];
        }
        a.norm1 = take ? b.norm1 : a.norm1;
        a.ok = take ? b.ok : a.ok;
        a.same_pivots = take ? b.same_pivots : a.same_pivots;
    }

    /// Swap entries k and i of x in the lanes where piv == i (the row exchanges of the LU).
    static FR9DOF_INLINE void lane_swap(const LaneLu& a, int k, int i, LaneVec& x) {
        if (!a.swaps[k][i]) return;
        const Mask m = a.piv[k] == splat(i);
        const V rk = x.re[k], ri = x.re[i], ik = x.im[k], ii = x.im[i];
        x.re[k] = m ? ri : rk;
        x.re[i] = m ? rk : ri;
        x.im[k] = m ? ii : ik;
        x.im[i] = m ? ik : ii;
    }

    /// x -= u * y (complex, per lane).
    static FR9DOF_INLINE void sub_mul(V& xr, V& xi, V ur, V ui, V yr, V yi) {
        xr -= ur * yr - ui * yi;
        xi -= ur * yi + ui * yr;
    }

    /// x_i -= sum_j c_ij y_j over j in [j0, j1), c = (cr + j ci) as given by `coef`, with two
    /// interleaved partial sums: half the dependent multiply-add chain of one sum.
    template <class Coef>
    static FR9DOF_INLINE void sub_dot(V& xr, V& xi, int j0, int j1, const LaneVec& y, Coef coef) {
        V r0 = xr, i0 = xi, r1 = splat(0.0), i1 = splat(0.0);
        for (int j = j0; j < j1; ++j) {
            V cr, ci;
            coef(j, cr, ci);
            if ((j - j0) % 2 == 0)
                sub_mul(r0, i0, cr, ci, y.re[j], y.im[j]);
            else
                sub_mul(r1, i1, cr, ci, y.re[j], y.im[j]);
        }
        xr = r0 + r1;
        xi = i0 + i1;
    }

    /// Z x = b in place: P b, then L y = P b (unit diagonal), then U x = y. One right-hand
    /// side (the estimator's); lane_solve_many for several.
    static FR9DOF_INLINE void lane_solve(const LaneLu& a, LaneVec& x) {
        for (int k = 0; k < kN; ++k)
            for (int i = k + 1; i < kN; ++i) lane_swap(a, k, i, x);
        for (int i = 1; i < kN; ++i)
            sub_dot(x.re[i], x.im[i], 0, i, x, [&](int j, V& cr, V& ci) {
                cr = a.re[i][j];
                ci = a.im[i][j];
            });
        for (int i = kN - 1; i >= 0; --i) {
            sub_dot(x.re[i], x.im[i], i + 1, kN, x, [&](int j, V& cr, V& ci) {
                cr = a.re[i][j];
                ci = a.im[i][j];
            });
            const V xr = x.re[i], xi = x.im[i];
            x.re[i] = xr * a.inv_re[i] - xi * a.inv_im[i];
            x.im[i] = xr * a.inv_im[i] + xi * a.inv_re[i];
        }
    }

    /// lane_solve of R right-hand sides at once, each with exactly lane_solve's operations:
    /// the R substitution chains are independent, so they overlap instead of each waiting
    /// for its own multiply-add latencies (a single solve is latency-bound).
    template <int R>
    static FR9DOF_INLINE void lane_solve_many(const LaneLu& a, LaneVec* const (&x)[R]) {
        for (int k = 0; k < kN; ++k)
            for (int i = k + 1; i < kN; ++i)
                for (int r = 0; r < R; ++r) lane_swap(a, k, i, *x[r]);
        for (int i = 1; i < kN; ++i)
            for (int j = 0; j < i; ++j)
                for (int r = 0; r < R; ++r)
                    sub_mul(x[r]->re[i], x[r]->im[i], a.re[i][j], a.im[i][j], x[r]->re[j],
                            x[r]->im[j]);
        for (int i = kN - 1; i >= 0; --i) {
            for (int j = i + 1; j < kN; ++j)
                for (int r = 0; r < R; ++r)
                    sub_mul(x[r]->re[i], x[r]->im[i], a.re[i][j], a.im[i][j], x[r]->re[j],
                            x[r]->im[j]);
            for (int r = 0; r < R; ++r) {
                const V xr = x[r]->re[i], xi = x[r]->im[i];
                x[r]->re[i] = xr * a.inv_re[i] - xi * a.inv_im[i];
                x[r]->im[i] = xr * a.inv_im[i] + xi * a.inv_re[i];
            }
        }
    }

    /// Z^H x = b in place: U^H y = b, L^H z = y, x = P^T z.
    static FR9DOF_INLINE void lane_solve_adjoint(const LaneLu& a, LaneVec& x) {
        for (int i = 0; i < kN; ++i) {
            sub_dot(x.re[i], x.im[i], 0, i, x, [&](int j, V& cr, V& ci) {  // conj(u_ji) y_j
                cr = a.re[j][i];
                ci = -a.im[j][i];
            });
            const V vr = a.inv_re[i], vi = -a.inv_im[i];  // 1 / conj(u_ii) = conj(1 / u_ii)
            const V xr = x.re[i], xi = x.im[i];
            x.re[i] = xr * vr - xi * vi;
            x.im[i] = xr * vi + xi * vr;
        }
        for (int i = kN - 1; i >= 0; --i)
            sub_dot(x.re[i], x.im[i], i + 1, kN, x, [&](int j, V& cr, V& ci) {  // conj(l_ji)
                cr = a.re[j][i];
                ci = -a.im[j][i];
            });
        for (int k = kN - 1; k >= 0; --k)
            for (int i = k + 1; i < kN; ++i) lane_swap(a, k, i, x);
    }

    static FR9DOF_INLINE V lane_norm1(const LaneVec& x) {
        V s = splat(0.0);
        for (int i = 0; i < kN; ++i) s += vsqrt(x.re[i] * x.re[i] + x.im[i] * x.im[i]);
        return s;
    }

    /// The two fixed start vectors of the estimator (they ride along with the right-hand sides).
    static FR9DOF_INLINE void lane_estimator_starts(LaneVec& ones, LaneVec& alternating) {
        double sign = 1;
        for (int i = 0; i < kN; ++i) {
            ones.re[i] = splat(1.0 / kN);
            ones.im[i] = splat(0.0);
            alternating.re[i] = splat(sign * (1.0 + double(i) / (kN - 1)));
            alternating.im[i] = splat(0.0);
            sign = -sign;
        }
    }

    /// A proven lower bound of the reciprocal 1-norm condition number of the factored
    /// matrix per lane, cheap next to lane_rcond (no solve with complex numbers, no square
    /// root): Z^-1 = U^-1 L^-1 P, and for a triangular T, |T^-1| <= M(T)^-1 entrywise with
    /// M(T) the comparison matrix (|t_ii| on the diagonal, -|t_ij| off it; Higham, "Accuracy
    /// and Stability of Numerical Algorithms", 2nd ed., sec. 8.3), so
    ///   ||Z^-1||_1 <= ||M(U)^-1||_1 ||M(L)^-1||_1,
    /// and the column sums of the nonnegative M(T)^-1 are one real substitution with M(T)^T.
    /// |re| + |im| bounds each off-diagonal modulus from above and |Re| + |Im| of the stored
    /// reciprocal 1/u_kk bounds 1/|u_kk| from above, so every step only enlarges the bound.
    /// The result is 1 / (||Z||_1 B), B the product; 0 for singular lanes. It is a bound of
    /// the factors the estimator reads too: lane_rcond's estimate is >= it but for the
    /// rounding of its own solves (callers certify with a margin; transfer.cpp).
    static FR9DOF_INLINE V lane_rcond_lower_bound(const LaneLu& a) {
        // U: y = M(U)^-T e, y_i = (1 + sum_{j<i} |u_ji| y_j) / |u_ii|.
        V yu[kN];
        V bu = splat(0.0);
        for (int i = 0; i < kN; ++i) {
            V s0 = splat(1.0), s1 = splat(0.0);
            for (int j = 0; j < i; ++j) {
                const V c = vabs(a.re[j][i]) + vabs(a.im[j][i]);
                if (j % 2 == 0)
                    s0 += c * yu[j];
                else
                    s1 += c * yu[j];
            }
            yu[i] = (s0 + s1) * (vabs(a.inv_re[i]) + vabs(a.inv_im[i]));
            bu = vmax(bu, yu[i]);
        }
        // L (unit diagonal): y = M(L)^-T e, y_i = 1 + sum_{j>i} |l_ji| y_j.
        V yl[kN];
        V bl = splat(0.0);
        for (int i = kN - 1; i >= 0; --i) {
            V s0 = splat(1.0), s1 = splat(0.0);
            for (int j = i + 1; j < kN; ++j) {
                const V c = vabs(a.re[j][i]) + vabs(a.im[j][i]);
                if ((j - i) % 2 == 1)
                    s0 += c * yl[j];
                else
                    s1 += c * yl[j];
            }
            yl[i] = s0 + s1;
            bl = vmax(bl, yl[i]);
        }
        const V denom = a.norm1 * (bu * bl);
        const Mask good = (a.ok != 0) & (denom > 0) &
                          (denom <= std::numeric_limits<double>::max());
        return good ? 1.0 / (good ? denom : splat(1.0)) : splat(0.0);
    }

    /// Reciprocal 1-norm condition estimate per lane from the LU: Hager's ascent with
    /// Higham's alternating vector, as LAPACK's zlacn2 and Eigen's
    /// rcond_invmatrix_L1_norm_estimate (at most 4 ascent steps). v comes in as Z^-1 ones/n,
    /// alt_norm as ||Z^-1 alternating||_1 (lane_estimator_starts). Lanes stop independently;
    /// a stopped lane's state no longer changes while the others go on. 0 for singular lanes.
    static FR9DOF_INLINE V lane_rcond(const LaneLu& a, LaneVec& v, V alt_norm) {
        V old_lower = lane_norm1(v);
        V old_index = splat(-1.0);
        Mask active = a.ok != 0;
        for (int it = 0; it < 4 && any(active); ++it) {
            for (int i = 0; i < kN; ++i) {  // complex sign v / |v| (1 where v = 0)
                const V m = vsqrt(v.re[i] * v.re[i] + v.im[i] * v.im[i]);
                const Mask zero = !(m > 0);
                const V inv = 1.0 / (zero ? splat(1.0) : m);
                v.re[i] = zero ? splat(1.0) : v.re[i] * inv;
                v.im[i] = zero ? splat(0.0) : v.im[i] * inv;
            }
            lane_solve_adjoint(a, v);
            V index = splat(0.0), biggest = vabs(v.re[0]);
            for (int i = 1; i < kN; ++i) {
                const V s = vabs(v.re[i]);
                const Mask gt = s > biggest;
                biggest = gt ? s : biggest;
                index = gt ? splat(i) : index;
            }
            active &= index != old_index;
            if (!any(active)) break;  // the e_index solve would change no lane's state
            for (int i = 0; i < kN; ++i) {
                v.re[i] = index == splat(i) ? splat(1.0) : splat(0.0);
                v.im[i] = splat(0.0);
            }
            lane_solve(a, v);
            const V lower = lane_norm1(v);
            active &= lower > old_lower;
            old_index = active ? index : old_index;
            old_lower = active ? lower : old_lower;
        }
        const V alternate = 2 * alt_norm / (3.0 * kN);
        const V inv_norm = vmax(alternate, old_lower);
        const Mask good = (a.ok != 0) & (inv_norm > 0) & (a.norm1 > 0);
        return good ? (1.0 / (good ? inv_norm : splat(1.0))) / (good ? a.norm1 : splat(1.0))
                    : splat(0.0);
    }
};

}  // namespace fr9dof::detail
