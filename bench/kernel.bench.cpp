// The 9x9 complex solve kernel: Eigen's fixed-size PartialPivLU (what TransferSolver uses)
// against a hand-written split real/imaginary LU, with and without the reciprocal
// condition estimate. The split kernel here is a proposal for lib/transfer.cpp; its
// results are checked against TransferSolver before any timing (the program aborts on a
// mismatch). FLOP counts: bench_common.hpp; docs/performance.md discusses the figures.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_common.hpp"
#include "fr9dof/fr9dof.hpp"

namespace proposal {

/// LU with partial pivoting of a 9x9 complex matrix stored as two row-major real arrays.
/// Pivot on |re| + |im| (LAPACK's izamax / dcabs1), one reciprocal per column, no calls
/// to cabs or __divdc3. P Z = L U with the row exchanges in swap_row.
struct SplitLu9 {
    static constexpr int n = 9;
    double re[n][n];
    double im[n][n];
    double inv_re[n], inv_im[n];  ///< 1 / u_kk
    int swap_row[n];
    double norm1 = 0;  ///< ||Z||_1 (true moduli)
    bool zero_pivot = false;
};

/// 1/(a + jb) without overflow for moderate exponents (scaled), as (ir, ii).
inline void reciprocal(double a, double b, double& ir, double& ii) {
    const double s = std::fabs(a) > std::fabs(b) ? std::fabs(a) : std::fabs(b);
    const double as = a / s, bs = b / s;
    const double d = 1.0 / (s * (as * as + bs * bs));
    ir = as * d;
    ii = -bs * d;
}

inline void factor(SplitLu9& lu) {
    constexpr int n = SplitLu9::n;
    // ||Z||_1: largest column sum of moduli.
    double norm1 = 0;
    for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int i = 0; i < n; ++i)
            s += std::sqrt(lu.re[i][j] * lu.re[i][j] + lu.im[i][j] * lu.im[i][j]);
        norm1 = s > norm1 ? s : norm1;
    }
    lu.norm1 = norm1;
    lu.zero_pivot = false;
    for (int k = 0; k < n; ++k) {
        int p = k;
        double best = std::fabs(lu.re[k][k]) + std::fabs(lu.im[k][k]);
        for (int i = k + 1; i < n; ++i) {
            const double s = std::fabs(lu.re[i][k]) + std::fabs(lu.im[i][k]);
            if (s > best) {
                best = s;
                p = i;
            }
        }
        lu.swap_row[k] = p;
        if (p != k)
            for (int j = 0; j < n; ++j) {
                std::swap(lu.re[k][j], lu.re[p][j]);
                std::swap(lu.im[k][j], lu.im[p][j]);
            }
        if (!(best > 0)) {  // zero (or NaN) pivot: singular
            lu.zero_pivot = true;
            lu.inv_re[k] = lu.inv_im[k] = 0;
            continue;
        }
        double ir, ii;
        reciprocal(lu.re[k][k], lu.im[k][k], ir, ii);
        lu.inv_re[k] = ir;
        lu.inv_im[k] = ii;
        for (int i = k + 1; i < n; ++i) {
            const double lr = lu.re[i][k] * ir - lu.im[i][k] * ii;
            const double li = lu.re[i][k] * ii + lu.im[i][k] * ir;
            lu.re[i][k] = lr;
            lu.im[i][k] = li;
            for (int j = k + 1; j < n; ++j) {
                lu.re[i][j] -= lr * lu.re[k][j] - li * lu.im[k][j];
                lu.im[i][j] -= lr * lu.im[k][j] + li * lu.re[k][j];
            }
        }
    }
}

/// Solves Z x = b in place for `nrhs` right-hand sides stored as xr[i][r], xi[i][r].
template <int nrhs>
inline void solve(const SplitLu9& lu, double (&xr)[9][nrhs], double (&xi)[9][nrhs]) {
    constexpr int n = SplitLu9::n;
    for (int k = 0; k < n; ++k)
        if (lu.swap_row[k] != k)
            for (int r = 0; r < nrhs; ++r) {
                std::swap(xr[k][r], xr[lu.swap_row[k]][r]);
                std::swap(xi[k][r], xi[lu.swap_row[k]][r]);
            }
    for (int i = 1; i < n; ++i)  // L y = P b, unit diagonal
        for (int j = 0; j < i; ++j)
            for (int r = 0; r < nrhs; ++r) {
                const double lr = lu.re[i][j], li = lu.im[i][j];
                xr[i][r] -= lr * xr[j][r] - li * xi[j][r];
                xi[i][r] -= lr * xi[j][r] + li * xr[j][r];
            }
    for (int i = n - 1; i >= 0; --i) {  // U x = y
        for (int j = i + 1; j < n; ++j)
            for (int r = 0; r < nrhs; ++r) {
                const double ur = lu.re[i][j], ui = lu.im[i][j];
                xr[i][r] -= ur * xr[j][r] - ui * xi[j][r];
                xi[i][r] -= ur * xi[j][r] + ui * xr[j][r];
            }
        for (int r = 0; r < nrhs; ++r) {
            const double a = xr[i][r], b = xi[i][r];
            xr[i][r] = a * lu.inv_re[i] - b * lu.inv_im[i];
            xi[i][r] = a * lu.inv_im[i] + b * lu.inv_re[i];
        }
    }
}

/// Solves Z^H x = b in place (one right-hand side): U^H y = b, L^H z = y, x = P^T z.
inline void solve_adjoint(const SplitLu9& lu, double (&xr)[9][1], double (&xi)[9][1]) {
    constexpr int n = SplitLu9::n;
    for (int i = 0; i < n; ++i) {  // U^H: lower, conj entries, diagonal conj(u_ii)
        double ar = xr[i][0], ai = xi[i][0];
        for (int j = 0; j < i; ++j) {  // conj(u_ji) y_j
            const double ur = lu.re[j][i], ui = -lu.im[j][i];
            ar -= ur * xr[j][0] - ui * xi[j][0];
            ai -= ur * xi[j][0] + ui * xr[j][0];
        }
        const double vr = lu.inv_re[i], vi = -lu.inv_im[i];  // 1/conj(u) = conj(1/u)
        xr[i][0] = ar * vr - ai * vi;
        xi[i][0] = ar * vi + ai * vr;
    }
    for (int i = n - 1; i >= 0; --i)  // L^H: upper, unit diagonal
        for (int j = i + 1; j < n; ++j) {
            const double lr = lu.re[j][i], li = -lu.im[j][i];
            xr[i][0] -= lr * xr[j][0] - li * xi[j][0];
            xi[i][0] -= lr * xi[j][0] + li * xr[j][0];
        }
    for (int k = n - 1; k >= 0; --k)
        if (lu.swap_row[k] != k) {
            std::swap(xr[k][0], xr[lu.swap_row[k]][0]);
            std::swap(xi[k][0], xi[lu.swap_row[k]][0]);
        }
}

inline double norm1(const double (&xr)[9][1], const double (&xi)[9][1]) {
    double s = 0;
    for (int i = 0; i < 9; ++i) s += std::sqrt(xr[i][0] * xr[i][0] + xi[i][0] * xi[i][0]);
    return s;
}

/// Reciprocal condition number in the 1-norm: Eigen's rcond_invmatrix_L1_norm_estimate
/// (Hager's ascent with Higham's alternating vector), step for step, on this LU.
/// v0 = Z^-1 (ones / n) and v_alt = Z^-1 (Higham's alternating vector) come in solved
/// (they do not depend on the iteration, so they ride along with the right-hand sides).
inline double rcond(const SplitLu9& lu, double (&vr)[9][1], double (&vi)[9][1],
                    double alternate_norm1) {
    constexpr int n = SplitLu9::n;
    if (lu.zero_pivot || !(lu.norm1 > 0)) return 0;
    double lower = norm1(vr, vi);
    double old_lower = lower;
    int old_index = -1;
    for (int it = 0; it < 4; ++it) {
        for (int i = 0; i < n; ++i) {  // complex sign v / |v| (1 where v = 0)
            const double a = std::sqrt(vr[i][0] * vr[i][0] + vi[i][0] * vi[i][0]);
            if (a == 0) {
                vr[i][0] = 1;
                vi[i][0] = 0;
            } else {
                vr[i][0] /= a;
                vi[i][0] /= a;
            }
        }
        solve_adjoint(lu, vr, vi);
        int index = 0;
        double biggest = std::fabs(vr[0][0]);
        for (int i = 1; i < n; ++i)
            if (std::fabs(vr[i][0]) > biggest) {
                biggest = std::fabs(vr[i][0]);
                index = i;
            }
        if (index == old_index) break;
        for (int i = 0; i < n; ++i) vr[i][0] = vi[i][0] = 0;
        vr[index][0] = 1;
        solve<1>(lu, vr, vi);
        lower = norm1(vr, vi);
        if (lower <= old_lower) break;
        old_index = index;
        old_lower = lower;
    }
    const double alternate = 2 * alternate_norm1 / (3.0 * n);
    const double inv_norm = alternate > old_lower ? alternate : old_lower;
    return inv_norm == 0 ? 0 : (1 / inv_norm) / lu.norm1;
}

/// Transfer functions of both inputs at w, as TransferSolver::solve computes them.
struct Point {
    fr9dof::Vector9c alignment, crosslevel;
    double rcond = 0;
};

template <bool with_rcond>
inline Point transfer(const fr9dof::VehicleModel& m, double w) {
    SplitLu9 lu;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) {
            lu.re[i][j] = m.stiffness(i, j) - w * w * m.mass(i, j);
            lu.im[i][j] = w * m.damping(i, j);
        }
    factor(lu);
    // Right-hand sides b = (B0 + j w B1) U, from the delays exp(+-j w l / V).
    const double sgn = m.options.corrections.delay_lags ? -1.0 : 1.0;
    double ur[4], ui[4];
    for (int a = 0; a < 4; ++a) {
        const double ph = sgn * w * m.axle_delay_distance[a] / m.speed;
        ur[a] = std::cos(ph);
        ui[a] = std::sin(ph);
    }
    double xr[9][2], xi[9][2];
    for (int i = 0; i < 9; ++i) {
        double c0r = 0, c0i = 0, c1r = 0, c1i = 0, a0r = 0, a0i = 0, a1r = 0, a1i = 0;
        for (int a = 0; a < 4; ++a) {
            const double b0 = m.alignment_constant(i, 2 * a) + m.alignment_constant(i, 2 * a + 1);
            const double b1 = m.alignment_rate(i, 2 * a) + m.alignment_rate(i, 2 * a + 1);
            a0r += b0 * ur[a];
            a0i += b0 * ui[a];
            a1r += b1 * ur[a];
            a1i += b1 * ui[a];
            c0r += m.crosslevel_constant(i, a) * ur[a];
            c0i += m.crosslevel_constant(i, a) * ui[a];
            c1r += m.crosslevel_rate(i, a) * ur[a];
            c1i += m.crosslevel_rate(i, a) * ui[a];
        }
        xr[i][0] = a0r - w * a1i;  // (B0 U) + j w (B1 U)
        xi[i][0] = a0i + w * a1r;
        xr[i][1] = c0r - w * c1i;
        xi[i][1] = c0i + w * c1r;
    }
    Point p;
    if constexpr (with_rcond) {
        // Columns 2 and 3: the estimator's two fixed vectors, solved with the RHS.
        double yr[9][4], yi[9][4];
        double sign = 1;
        for (int i = 0; i < 9; ++i) {
            yr[i][0] = xr[i][0], yi[i][0] = xi[i][0];
            yr[i][1] = xr[i][1], yi[i][1] = xi[i][1];
            yr[i][2] = 1.0 / 9, yi[i][2] = 0;
            yr[i][3] = sign * (1.0 + double(i) / 8.0), yi[i][3] = 0;
            sign = -sign;
        }
        solve<4>(lu, yr, yi);
        double vr[9][1], vi[9][1], ar[9][1], ai[9][1];
        for (int i = 0; i < 9; ++i) {
            p.alignment(i) = {yr[i][0], yi[i][0]};
            p.crosslevel(i) = {yr[i][1], yi[i][1]};
            vr[i][0] = yr[i][2], vi[i][0] = yi[i][2];
            ar[i][0] = yr[i][3], ai[i][0] = yi[i][3];
        }
        p.rcond = rcond(lu, vr, vi, norm1(ar, ai));
    } else {
        solve<2>(lu, xr, xi);
        for (int i = 0; i < 9; ++i) {
            p.alignment(i) = {xr[i][0], xi[i][0]};
            p.crosslevel(i) = {xr[i][1], xi[i][1]};
        }
        p.rcond = 1.0;
    }
    return p;
}

/// L frequencies at once, one per SIMD lane (the lane index innermost), LU *without*
/// pivoting: every lane runs the same instructions, so the compiler vectorises across
/// frequencies (8 doubles per AVX-512 register). A production version must check each
/// lane's pivot growth and redo a lane that fails with SplitLu9; this prototype only
/// measures the rate and checks the accuracy on the benchmark grid.
template <int L>
struct BatchedPoints {
    double xr[2][9][L], xi[2][9][L];  ///< alignment, crosslevel transfer
};

template <int L>
inline void transfer_batched(const fr9dof::VehicleModel& m, const double* w,
                             BatchedPoints<L>& out) {
    constexpr int n = 9;
    alignas(64) double zr[n][n][L], zi[n][n][L];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double k = m.stiffness(i, j), ms = m.mass(i, j), c = m.damping(i, j);
            for (int l = 0; l < L; ++l) {
                zr[i][j][l] = k - w[l] * w[l] * ms;
                zi[i][j][l] = w[l] * c;
            }
        }
    // Delays and right-hand sides.
    const double sgn = m.options.corrections.delay_lags ? -1.0 : 1.0;
    alignas(64) double ur[4][L], ui[4][L];
    for (int a = 0; a < 4; ++a)
        for (int l = 0; l < L; ++l) {
            const double ph = sgn * w[l] * m.axle_delay_distance[a] / m.speed;
            ur[a][l] = std::cos(ph);
            ui[a][l] = std::sin(ph);
        }
    auto& br = out.xr;
    auto& bi = out.xi;
    for (int i = 0; i < n; ++i) {
        double b0[4], b1[4], c0[4], c1[4];
        for (int a = 0; a < 4; ++a) {
            b0[a] = m.alignment_constant(i, 2 * a) + m.alignment_constant(i, 2 * a + 1);
            b1[a] = m.alignment_rate(i, 2 * a) + m.alignment_rate(i, 2 * a + 1);
            c0[a] = m.crosslevel_constant(i, a);
            c1[a] = m.crosslevel_rate(i, a);
        }
        for (int l = 0; l < L; ++l) {
            double a0r = 0, a0i = 0, a1r = 0, a1i = 0, k0r = 0, k0i = 0, k1r = 0, k1i = 0;
            for (int a = 0; a < 4; ++a) {
                a0r += b0[a] * ur[a][l];
                a0i += b0[a] * ui[a][l];
                a1r += b1[a] * ur[a][l];
                a1i += b1[a] * ui[a][l];
                k0r += c0[a] * ur[a][l];
                k0i += c0[a] * ui[a][l];
                k1r += c1[a] * ur[a][l];
                k1i += c1[a] * ui[a][l];
            }
            br[0][i][l] = a0r - w[l] * a1i;
            bi[0][i][l] = a0i + w[l] * a1r;
            br[1][i][l] = k0r - w[l] * k1i;
            bi[1][i][l] = k0i + w[l] * k1r;
        }
    }
    // LU without pivoting, reciprocal of each pivot, per lane.
    alignas(64) double invr[n][L], invi[n][L];
    for (int k = 0; k < n; ++k) {
        for (int l = 0; l < L; ++l) {
            const double a = zr[k][k][l], b = zi[k][k][l];
            const double d = 1.0 / (a * a + b * b);
            invr[k][l] = a * d;
            invi[k][l] = -b * d;
        }
        for (int i = k + 1; i < n; ++i) {
            alignas(64) double lr[L], li[L];
            for (int l = 0; l < L; ++l) {
                lr[l] = zr[i][k][l] * invr[k][l] - zi[i][k][l] * invi[k][l];
                li[l] = zr[i][k][l] * invi[k][l] + zi[i][k][l] * invr[k][l];
                zr[i][k][l] = lr[l];
                zi[i][k][l] = li[l];
            }
            for (int j = k + 1; j < n; ++j)
                for (int l = 0; l < L; ++l) {
                    zr[i][j][l] -= lr[l] * zr[k][j][l] - li[l] * zi[k][j][l];
                    zi[i][j][l] -= lr[l] * zi[k][j][l] + li[l] * zr[k][j][l];
                }
        }
    }
    for (int r = 0; r < 2; ++r) {
        for (int i = 1; i < n; ++i)
            for (int j = 0; j < i; ++j)
                for (int l = 0; l < L; ++l) {
                    const double a = zr[i][j][l], b = zi[i][j][l];
                    br[r][i][l] -= a * br[r][j][l] - b * bi[r][j][l];
                    bi[r][i][l] -= a * bi[r][j][l] + b * br[r][j][l];
                }
        for (int i = n - 1; i >= 0; --i) {
            for (int j = i + 1; j < n; ++j)
                for (int l = 0; l < L; ++l) {
                    const double a = zr[i][j][l], b = zi[i][j][l];
                    br[r][i][l] -= a * br[r][j][l] - b * bi[r][j][l];
                    bi[r][i][l] -= a * bi[r][j][l] + b * br[r][j][l];
                }
            for (int l = 0; l < L; ++l) {
                const double a = br[r][i][l], b = bi[r][i][l];
                br[r][i][l] = a * invr[i][l] - b * invi[i][l];
                bi[r][i][l] = a * invi[i][l] + b * invr[i][l];
            }
        }
    }
}

}  // namespace proposal

namespace {

using namespace fr9dof;

const VehicleModel& sample_model() {
    static const VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    return m;
}

const std::vector<double>& grid() {
    static const std::vector<double> g = log_grid(0.1, 20.0, 1000);
    return g;
}

/// Aborts unless the proposal matches TransferSolver on the whole grid (x to 1e-11 of the
/// vector's size, rcond to 1e-6 relative: the estimator is the same, rounding differs).
void check_proposal() {
    static bool done = false;
    if (done) return;
    done = true;
    const TransferSolver solver(sample_model());
    double worst_x = 0, worst_rcond = 0;
    for (double f : grid()) {
        const TransferPoint ref = solver.solve(f);
        const proposal::Point p = proposal::transfer<true>(sample_model(), ref.omega);
        worst_x = std::max(worst_x, (p.alignment - ref.alignment).norm() / ref.alignment.norm());
        worst_x = std::max(worst_x, (p.crosslevel - ref.crosslevel).norm() / ref.crosslevel.norm());
        worst_rcond = std::max(worst_rcond, std::fabs(p.rcond - ref.rcond) / ref.rcond);
    }
    std::fprintf(stderr, "split kernel vs TransferSolver: max rel. error x %.2e, rcond %.2e\n",
                 worst_x, worst_rcond);
    if (!(worst_x < 1e-11 && worst_rcond < 1e-6)) {
        std::fprintf(stderr, "split kernel disagrees with TransferSolver\n");
        std::abort();
    }
}

void set_counters(benchmark::State& state, double flops) {
    const auto n = double(state.iterations());
    state.counters["points_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["flop_per_s"] = benchmark::Counter(n * flops, benchmark::Counter::kIsRate);
    state.counters["frac_peak_avx512"] =
        benchmark::Counter(n * flops / bench::kPeakAvx512, benchmark::Counter::kIsRate);
    state.counters["frac_peak_sse2"] =
        benchmark::Counter(n * flops / bench::kPeakSse2, benchmark::Counter::kIsRate);
}

void BM_kernel_eigen_rcond(benchmark::State& state) {  // = TransferSolver::solve
    const TransferSolver solver(sample_model());
    const auto& f = grid();
    std::size_t k = 0;
    for (auto _ : state) {
        TransferPoint p = solver.solve(f[k]);
        benchmark::DoNotOptimize(p);
        if (++k == f.size()) k = 0;
    }
    set_counters(state, bench::kFlopsKernel);
}
BENCHMARK(BM_kernel_eigen_rcond);

template <bool with_rcond>
void BM_kernel_split(benchmark::State& state) {
    check_proposal();
    const VehicleModel& m = sample_model();
    const auto& f = grid();
    std::size_t k = 0;
    for (auto _ : state) {
        proposal::Point p = proposal::transfer<with_rcond>(m, 6.283185307179586 * f[k]);
        benchmark::DoNotOptimize(p);
        if (++k == f.size()) k = 0;
    }
    set_counters(state, bench::kFlopsKernel);
}
BENCHMARK_TEMPLATE(BM_kernel_split, false)->Name("BM_kernel_split");

/// Largest relative error of the batched no-pivot kernel against TransferSolver on the grid.
template <int L>
double batched_error() {
    const TransferSolver solver(sample_model());
    const auto& f = grid();
    double worst = 0;
    for (std::size_t k0 = 0; k0 + L <= f.size(); k0 += L) {
        double w[L];
        for (int l = 0; l < L; ++l) w[l] = solver.omega_of(f[k0 + l]);
        proposal::BatchedPoints<L> out;
        proposal::transfer_batched<L>(sample_model(), w, out);
        for (int l = 0; l < L; ++l) {
            const TransferPoint ref = solver.solve(f[k0 + l]);
            Vector9c xa, xc;
            for (int i = 0; i < 9; ++i) {
                xa(i) = {out.xr[0][i][l], out.xi[0][i][l]};
                xc(i) = {out.xr[1][i][l], out.xi[1][i][l]};
            }
            worst = std::max(worst, (xa - ref.alignment).norm() / ref.alignment.norm());
            worst = std::max(worst, (xc - ref.crosslevel).norm() / ref.crosslevel.norm());
        }
    }
    return worst;
}

template <int L>
void BM_kernel_batched_nopivot(benchmark::State& state) {
    static const double err = batched_error<L>();
    state.counters["max_rel_error"] = err;
    const VehicleModel& m = sample_model();
    const auto& f = grid();
    std::size_t k = 0;
    proposal::BatchedPoints<L> out;
    for (auto _ : state) {
        double w[L];
        for (int l = 0; l < L; ++l) w[l] = 6.283185307179586 * f[(k + l) % f.size()];
        proposal::transfer_batched<L>(m, w, out);
        benchmark::DoNotOptimize(out);
        k = (k + L) % f.size();
    }
    const auto n = double(state.iterations()) * L;
    state.counters["points_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["flop_per_s"] =
        benchmark::Counter(n * bench::kFlopsKernel, benchmark::Counter::kIsRate);
    state.counters["frac_peak_avx512"] = benchmark::Counter(
        n * bench::kFlopsKernel / bench::kPeakAvx512, benchmark::Counter::kIsRate);
    state.counters["frac_peak_sse2"] =
        benchmark::Counter(n * bench::kFlopsKernel / bench::kPeakSse2, benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_kernel_batched_nopivot, 2)->Name("BM_kernel_batched2_nopivot");
BENCHMARK_TEMPLATE(BM_kernel_batched_nopivot, 8)->Name("BM_kernel_batched8_nopivot");
BENCHMARK_TEMPLATE(BM_kernel_split, true)->Name("BM_kernel_split_rcond");

}  // namespace
