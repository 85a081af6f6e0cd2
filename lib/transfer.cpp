// Transfer functions, eqs. (18)-(27): one LU factorisation per frequency, two solves, the
// condition estimate; kTransferBlock frequencies at a time in SIMD lanes (lib/detail/lane_lu.hpp).
#include "fr9dof/transfer.hpp"
#include "detail/kernel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <new>
#include <string>

#include "detail/certified_solve.hpp"
#include "detail/eigen_view.hpp"
#include "detail/fused_lanes.hpp"
#include "detail/lane_lu.hpp"
#include "fr9dof/error.hpp"

// The kernel versions (x86-64-v4, -v3, baseline): FR9DOF_HAVE_KERNEL_VERSIONS in
// lib/detail/lane_lu.hpp. Results agree to rounding between versions (FMA rounds once); on
// one machine they are reproducible bit for bit.

namespace fr9dof {

namespace {
constexpr double kTwoPi = 2 * kPi;  // fr9dof/units.hpp
using Vector8c = Eigen::Matrix<std::complex<double>, 8, 1>;
using Vector4c = Eigen::Matrix<std::complex<double>, 4, 1>;

double delay_sign(const VehicleModel& m) {
    // eq. (25): U_i = exp(+- j w l_i / V); FR9DOF's sign (+) advances instead of delays [D9].
    return m.options.corrections.delay_lags ? -1.0 : 1.0;
}

Vector4c delay_vector(const VehicleModel& m, double omega) {
    const double s = delay_sign(m);
    Vector4c u;
    for (int i = 0; i < 4; ++i) {
        const double ph = s * omega * m.axle_delay_distance[i] / m.speed;
        u(i) = {std::cos(ph), std::sin(ph)};
    }
    return u;
}
}  // namespace

namespace detail {

/// The model's input matrices summed per axle (B0 U and B1 U: U8 repeats U4 for the two
/// rails of an axle), worked out once per kernel call instead of once per block: the same
/// sums, so the same right-hand sides.
struct InputSums {
    double b0[kN][4], b1[kN][4], c0[kN][4], c1[kN][4];
    double sgn;

    explicit InputSums(const VehicleModel& m) : sgn(delay_sign(m)) {
        for (int i = 0; i < kN; ++i)
            for (int a = 0; a < 4; ++a) {
                b0[i][a] = m.alignment_constant(i, 2 * a) + m.alignment_constant(i, 2 * a + 1);
                b1[i][a] = m.alignment_rate(i, 2 * a) + m.alignment_rate(i, 2 * a + 1);
                c0[i][a] = m.crosslevel_constant(i, a);
                c1[i][a] = m.crosslevel_rate(i, a);
            }
    }
};

/// The solutions of both inputs at the lanes' w [rad/s] into xa, xc; returns rcond per
/// lane. certify_rcond > 0: rcond is the proven lower bound (lane_rcond_lower_bound) in the
/// lanes where that bound is at least kCertifyMargin certify_rcond, the estimate elsewhere
/// (certified_solve.hpp); 0: the estimate everywhere.
template <int W, bool Arrow>
FR9DOF_INLINE typename Lanes<W>::V solve_lanes(const VehicleModel& m, const InputSums& in,
                                               typename Lanes<W>::V wl, double certify_rcond,
                                               typename Lanes<W>::LaneVec& xa,
                                               typename Lanes<W>::LaneVec& xc) {
    using K = Lanes<W>;
    using V = typename K::V;
    using LaneLu = typename K::LaneLu;
    using LaneVec = typename K::LaneVec;
    const V w2 = wl * wl;

    auto form_z = [&](LaneLu& z) {
        for (int i = 0; i < kN; ++i)
            for (int j = 0; j < kN; ++j) {
                z.re[i][j] = m.stiffness(i, j) - w2 * m.mass(i, j);
                z.im[i][j] = wl * m.damping(i, j);
            }
    };
    LaneLu lu;
    form_z(lu);
    if constexpr (Arrow) {
        // The arrowhead factorisation where its pivots are the dense search's (then its
        // factors are the dense ones bit for bit); the dense one in the other lanes,
        // computed only if there are any.
        K::template lane_factor<true>(lu);
        const auto dense = !((lu.ok != 0) & (lu.same_pivots != 0));
        if (K::any(dense)) {
            LaneLu full;
            form_z(full);
            K::template lane_factor<false>(full);
            K::lane_select(lu, full, dense);
        }
    } else {
        K::template lane_factor<false>(lu);
    }

    // Right-hand sides b = (B0 + j w B1) U.
    V ur[4], ui[4];
    for (int a = 0; a < 4; ++a)
        K::vsincos(in.sgn * wl * m.axle_delay_distance[a] / m.speed, ui[a], ur[a]);
    LaneVec v, alt;
    for (int i = 0; i < kN; ++i) {
        V a0r{}, a0i{}, a1r{}, a1i{}, k0r{}, k0i{}, k1r{}, k1i{};
        for (int a = 0; a < 4; ++a) {
            const double b0 = in.b0[i][a], b1 = in.b1[i][a];
            const double c0 = in.c0[i][a], c1 = in.c1[i][a];
            a0r += b0 * ur[a];
            a0i += b0 * ui[a];
            a1r += b1 * ur[a];
            a1i += b1 * ui[a];
            k0r += c0 * ur[a];
            k0i += c0 * ui[a];
            k1r += c1 * ur[a];
            k1i += c1 * ui[a];
        }
        xa.re[i] = a0r - wl * a1i;  // (B0 U) + j w (B1 U)
        xa.im[i] = a0i + wl * a1r;
        xc.re[i] = k0r - wl * k1i;
        xc.im[i] = k0i + wl * k1r;
    }
    V rcond;
    if (certify_rcond > 0) {
        // Each right-hand side gets exactly the operations it gets in lane_solve_many<4>, so
        // the solutions are bit for bit those of the estimating branch.
        K::template lane_solve_many<2>(lu, {&xa, &xc});
        const V bound = K::lane_rcond_lower_bound(lu);
        const auto certified = bound >= kCertifyMargin * certify_rcond;  // false for NaN
        rcond = bound;
        if (K::any(!certified)) {  // the estimate where the bound does not certify
            K::lane_estimator_starts(v, alt);
            K::template lane_solve_many<2>(lu, {&v, &alt});
            const V estimate = K::lane_rcond(lu, v, K::lane_norm1(alt));
            rcond = certified ? bound : estimate;
        }
    } else {
        K::lane_estimator_starts(v, alt);
        K::template lane_solve_many<4>(lu, {&xa, &xc, &v, &alt});
        rcond = K::lane_rcond(lu, v, K::lane_norm1(alt));
    }
    return rcond;
}

/// w[l], l < count <= W, in lanes; lanes count..W-1 repeat the last frequency.
template <int W>
FR9DOF_INLINE typename Lanes<W>::V lanes_of(const double* w, int count) {
    typename Lanes<W>::V wl = {};
    for (int l = 0; l < W; ++l) wl[l] = w[l < count ? l : count - 1];
    return wl;
}

/// Transfer functions of both inputs at w[l] [rad/s], l < count <= W, into out[l]
/// (alignment, crosslevel, rcond, singular; f_hz and omega are the caller's). Lanes
/// count..W-1 repeat the last frequency and are not written.
template <int W, bool Arrow>
FR9DOF_INLINE void transfer_lanes(const VehicleModel& m, const InputSums& in, const double* w,
                                  int count, double certify_rcond, TransferPoint* out) {
    typename Lanes<W>::LaneVec xa, xc;
    const typename Lanes<W>::V rcond =
        solve_lanes<W, Arrow>(m, in, lanes_of<W>(w, count), certify_rcond, xa, xc);
    for (int l = 0; l < count; ++l) {
        TransferPoint& p = out[l];
        p.rcond = rcond[l];
        bool finite = true;
        for (int i = 0; i < kN; ++i) {
            p.alignment(i) = {xa.re[i][l], xa.im[i][l]};
            p.crosslevel(i) = {xc.re[i][l], xc.im[i][l]};
            finite = finite && std::isfinite(xa.re[i][l]) && std::isfinite(xa.im[i][l]) &&
                     std::isfinite(xc.re[i][l]) && std::isfinite(xc.im[i][l]);
        }
        p.singular = !(p.rcond >= kSingularRcond) || !finite;  // also catches NaN
        if (p.singular) {
            p.alignment.setZero();
            p.crosslevel.setZero();
        }
    }
}

/// A block of kTransferBlock frequencies as kTransferBlock / W kernel calls of W lanes.
template <int W>
FR9DOF_INLINE void transfer_block(const VehicleModel& m, const double* w, int count,
                                  const KernelPlan& plan, TransferPoint* out) {
    static_assert(kTransferBlock % W == 0, "whole lane groups per block");
    const InputSums in(m);
    for (int l0 = 0; l0 < count; l0 += W) {
        const int n = std::min(W, count - l0);
        if (plan.arrowhead)
            transfer_lanes<W, true>(m, in, w + l0, n, plan.certify_rcond, out + l0);
        else
            transfer_lanes<W, false>(m, in, w + l0, n, plan.certify_rcond, out + l0);
    }
}

/// The fused lane case (fused_lanes.hpp): per group of W lanes the solve, the singular
/// flag (as transfer_lanes sets it), then `post` (the quantities, |q|^2 S, the trapezoid
/// rows); the input sums once for the whole chunk. The groups start at multiples of W from
/// the chunk's start, as transfer_block's do from a block's.
template <int W, bool Arrow, class Post>
FR9DOF_INLINE void fused_chunk(const VehicleModel& m, const ResponseLanes& response,
                               double certify_rcond, const FusedChunk& c, Post post) {
    using K = Lanes<W>;
    using V = typename K::V;
    using Mask = typename K::Mask;
    const InputSums in(m);
    for (int l0 = 0; l0 < c.count; l0 += W) {
        const int n = std::min(W, c.count - l0);
        typename K::LaneVec xa, xc;
        const V rcond = solve_lanes<W, Arrow>(m, in, lanes_of<W>(c.w + l0, n), certify_rcond,
                                              xa, xc);
        Mask finite = Mask{} == 0;  // all lanes true
        const V big = K::splat(std::numeric_limits<double>::max());
        for (int i = 0; i < kN; ++i)
            finite &= (K::vabs(xa.re[i]) <= big) & (K::vabs(xa.im[i]) <= big) &
                      (K::vabs(xc.re[i]) <= big) & (K::vabs(xc.im[i]) <= big);
        const Mask singular = (!(rcond >= kSingularRcond)) | ~finite;  // also catches NaN
        for (int l = 0; l < n; ++l) {
            c.rcond[l0 + l] = rcond[l];
            c.singular[l0 + l] = singular[l] != 0;
        }
        const FusedBlock b{c.w + l0, c.f_hz + l0, c.s_alignment + l0, c.s_crosslevel + l0,
                           c.singular + l0, n};
        post(response, xa, xc, b, *c.alignment, *c.crosslevel);
    }
}

template <int W, class Post>
FR9DOF_INLINE void fused_dispatch(const VehicleModel& m, const ResponseLanes& response,
                                  const KernelPlan& plan, const FusedChunk& c, Post post) {
    if (plan.arrowhead)
        fused_chunk<W, true>(m, response, plan.certify_rcond, c, post);
    else
        fused_chunk<W, false>(m, response, plan.certify_rcond, c, post);
}

/// factor_block / solve_block (certified_solve.hpp) in groups of W lanes.
template <int W>
FR9DOF_INLINE void factor_lanes(const VehicleModel& m, const double* omega, int count,
                                BlockFactors& out) {
    using K = Lanes<W>;
    using LaneLu = typename K::LaneLu;
    static_assert(sizeof(LaneLu) * (kTransferBlock / W) <= BlockFactors::kBytes, "storage");
    auto* lu = reinterpret_cast<LaneLu*>(out.storage);
    for (int g = 0; g * W < count; ++g) {
        const int n = std::min(W, count - g * W);
        const typename K::V wl = lanes_of<W>(omega + g * W, n), w2 = wl * wl;
        LaneLu& a = *new (&lu[g]) LaneLu;
        for (int i = 0; i < kN; ++i)
            for (int j = 0; j < kN; ++j) {
                a.re[i][j] = m.stiffness(i, j) - w2 * m.mass(i, j);
                a.im[i][j] = wl * m.damping(i, j);
            }
        K::template lane_factor<false>(a);
        for (int l = 0; l < n; ++l) out.singular[g * W + l] = !(a.ok[l] != 0);
    }
}

template <int W>
FR9DOF_INLINE void solve_lanes_rhs(const BlockFactors& f, int nrhs, std::complex<double>* b) {
    using K = Lanes<W>;
    using LaneLu = typename K::LaneLu;
    using LaneVec = typename K::LaneVec;
    const auto* lu = reinterpret_cast<const LaneLu*>(f.storage);
    for (int g = 0; g * W < f.count; ++g) {
        const int n = std::min(W, f.count - g * W);
        auto at = [&](int l, int r, int i) -> std::complex<double>& {
            return b[(std::size_t(g * W + (l < n ? l : n - 1)) * nrhs + r) * kN + i];
        };
        for (int r0 = 0; r0 < nrhs; r0 += 2) {  // two chains at a time, as the kernel
            const int nr = std::min(2, nrhs - r0);
            LaneVec x[2];
            for (int r = 0; r < nr; ++r)
                for (int i = 0; i < kN; ++i)
                    for (int l = 0; l < W; ++l) {
                        x[r].re[i][l] = at(l, r0 + r, i).real();
                        x[r].im[i][l] = at(l, r0 + r, i).imag();
                    }
            if (nr == 2)
                K::template lane_solve_many<2>(lu[g], {&x[0], &x[1]});
            else
                K::template lane_solve_many<1>(lu[g], {&x[0]});
            for (int r = 0; r < nr; ++r)
                for (int i = 0; i < kN; ++i)
                    for (int l = 0; l < n; ++l) at(l, r0 + r, i) = {x[r].re[i][l], x[r].im[i][l]};
        }
    }
}

/// solve_block_split: the right-hand sides already in lanes (split re/im, kTransferBlock
/// lanes per entry), so each one is W-double loads and stores; the same substitutions.
template <int W>
FR9DOF_INLINE void solve_lanes_split(const BlockFactors& f, int nrhs, double* b) {
    using K = Lanes<W>;
    using LaneLu = typename K::LaneLu;
    using LaneVec = typename K::LaneVec;
    using V = typename K::V;
    constexpr int L = kTransferBlock;
    const auto* lu = reinterpret_cast<const LaneLu*>(f.storage);
    auto load = [&](LaneVec& x, int r, int g) {
        for (int i = 0; i < kN; ++i) {
            const double* at = b + (std::size_t(i) * 2 * std::size_t(nrhs) + std::size_t(r)) * L + g * W;
            std::memcpy(&x.re[i], at, sizeof(V));
            std::memcpy(&x.im[i], at + std::size_t(nrhs) * L, sizeof(V));
        }
    };
    auto store = [&](const LaneVec& x, int r, int g) {
        for (int i = 0; i < kN; ++i) {
            double* at = b + (std::size_t(i) * 2 * std::size_t(nrhs) + std::size_t(r)) * L + g * W;
            std::memcpy(at, &x.re[i], sizeof(V));
            std::memcpy(at + std::size_t(nrhs) * L, &x.im[i], sizeof(V));
        }
    };
    for (int g = 0; g * W < f.count; ++g) {
        int r0 = 0;
        // Four independent substitution chains at a time (a single one is latency-bound);
        // each right-hand side gets the same operations whatever its group.
        for (; r0 + 4 <= nrhs; r0 += 4) {
            LaneVec x[4];
            for (int r = 0; r < 4; ++r) load(x[r], r0 + r, g);
            K::template lane_solve_many<4>(lu[g], {&x[0], &x[1], &x[2], &x[3]});
            for (int r = 0; r < 4; ++r) store(x[r], r0 + r, g);
        }
        for (; r0 < nrhs; ++r0) {
            LaneVec x;
            load(x, r0, g);
            K::template lane_solve_many<1>(lu[g], {&x});
            store(x, r0, g);
        }
    }
}

using FactorFn = void (*)(const VehicleModel&, const double*, int, BlockFactors&);
using SolveRhsFn = void (*)(const BlockFactors&, int, std::complex<double>*);
using SolveSplitFn = void (*)(const BlockFactors&, int, double*);

FR9DOF_FLATTEN void factor_portable(const VehicleModel& m, const double* w, int n,
                                    BlockFactors& f) {
    factor_lanes<2>(m, w, n, f);
}
FR9DOF_FLATTEN void solve_rhs_portable(const BlockFactors& f, int nrhs, std::complex<double>* b) {
    solve_lanes_rhs<2>(f, nrhs, b);
}
FR9DOF_FLATTEN void solve_split_portable(const BlockFactors& f, int nrhs, double* b) {
    solve_lanes_split<2>(f, nrhs, b);
}
#if FR9DOF_HAVE_KERNEL_VERSIONS
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void factor_v3(
    const VehicleModel& m, const double* w, int n, BlockFactors& f) {
    factor_lanes<4>(m, w, n, f);
}
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void solve_rhs_v3(
    const BlockFactors& f, int nrhs, std::complex<double>* b) {
    solve_lanes_rhs<4>(f, nrhs, b);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void factor_v4(
    const VehicleModel& m, const double* w, int n, BlockFactors& f) {
    factor_lanes<8>(m, w, n, f);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void solve_rhs_v4(
    const BlockFactors& f, int nrhs, std::complex<double>* b) {
    solve_lanes_rhs<8>(f, nrhs, b);
}
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void solve_split_v3(
    const BlockFactors& f, int nrhs, double* b) {
    solve_lanes_split<4>(f, nrhs, b);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void solve_split_v4(
    const BlockFactors& f, int nrhs, double* b) {
    solve_lanes_split<8>(f, nrhs, b);
}
#endif

using KernelFn = void (*)(const VehicleModel&, const double*, int, const KernelPlan&,
                          TransferPoint*);
using FusedFn = void (*)(const VehicleModel&, const ResponseLanes&, const KernelPlan&,
                         const FusedChunk&);

FR9DOF_FLATTEN void transfer_block_portable(const VehicleModel& m, const double* w, int count,
                                            const KernelPlan& plan, TransferPoint* out) {
    transfer_block<2>(m, w, count, plan, out);  // SSE2 registers hold 2 doubles
}
FR9DOF_FLATTEN void fused_portable(const VehicleModel& m, const ResponseLanes& r,
                                   const KernelPlan& plan, const FusedChunk& c) {
    fused_dispatch<2>(m, r, plan, c, fused_post_portable);
}
#if FR9DOF_HAVE_KERNEL_VERSIONS
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void transfer_block_v3(
    const VehicleModel& m, const double* w, int count, const KernelPlan& plan,
    TransferPoint* out) {
    transfer_block<4>(m, w, count, plan, out);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void transfer_block_v4(
    const VehicleModel& m, const double* w, int count, const KernelPlan& plan,
    TransferPoint* out) {
    transfer_block<8>(m, w, count, plan, out);
}
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void fused_v3(
    const VehicleModel& m, const ResponseLanes& r, const KernelPlan& plan, const FusedChunk& c) {
    fused_dispatch<4>(m, r, plan, c, fused_post_v3);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void fused_v4(
    const VehicleModel& m, const ResponseLanes& r, const KernelPlan& plan, const FusedChunk& c) {
    fused_dispatch<8>(m, r, plan, c, fused_post_v4);
}
#endif

struct KernelVersion {
    const char* name;
    KernelFn fn;
    FusedFn fused;
    FactorFn factor;
    SolveRhsFn solve_rhs;
    SolveSplitFn solve_split;
    bool (*supported)();
};

const KernelVersion kVersions[] = {
#if FR9DOF_HAVE_KERNEL_VERSIONS
    {"x86-64-v4", transfer_block_v4, fused_v4, factor_v4, solve_rhs_v4, solve_split_v4,
     [] {
         return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
     }},
    {"x86-64-v3", transfer_block_v3, fused_v3, factor_v3, solve_rhs_v3, solve_split_v3,
     [] {
         return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                __builtin_cpu_supports("bmi2");
     }},
    {"x86-64", transfer_block_portable, fused_portable, factor_portable, solve_rhs_portable,
     solve_split_portable,
     [] { return true; }},
#else
    {"portable", transfer_block_portable, fused_portable, factor_portable, solve_rhs_portable,
     solve_split_portable,
     [] { return true; }},
#endif
};

const KernelVersion* best_version() {
    for (const KernelVersion& v : kVersions)
        if (v.supported()) return &v;
    return &kVersions[std::size(kVersions) - 1];
}

std::atomic<const KernelVersion*>& current_version() {
    static std::atomic<const KernelVersion*> v{best_version()};
    return v;
}

std::vector<std::string> transfer_kernel_versions() {
    std::vector<std::string> out;
    for (const KernelVersion& v : kVersions)
        if (v.supported()) out.emplace_back(v.name);
    return out;
}

bool select_transfer_kernel(const std::string& name) {
    const KernelVersion* chosen = name.empty() || name == "auto" ? best_version() : nullptr;
    for (const KernelVersion& v : kVersions)
        if (!chosen && name == v.name && v.supported()) chosen = &v;
    if (!chosen) return false;
    current_version().store(chosen);
    return true;
}

}  // namespace detail

std::string transfer_kernel_version() { return detail::current_version().load()->name; }

Vector9c input_vector(const VehicleModel& m, TrackInput input, double omega) {
    using detail::as_eigen;
    const Vector4c u4 = delay_vector(m, omega);
    const std::complex<double> jw(0.0, omega);
    Vector9c b;
    if (input == TrackInput::crosslevel) {
        as_eigen(b) = (as_eigen(m.crosslevel_constant).cast<std::complex<double>>() +
                       jw * as_eigen(m.crosslevel_rate).cast<std::complex<double>>()) *
                      u4;
        return b;
    }
    Vector8c u8;
    for (int i = 0; i < 4; ++i) u8(2 * i) = u8(2 * i + 1) = u4(i);  // UR(1)=UR(2)=1, ...
    as_eigen(b) = (as_eigen(m.alignment_constant).cast<std::complex<double>>() +
                   jw * as_eigen(m.alignment_rate).cast<std::complex<double>>()) *
                  u8;
    return b;
}

TransferSolver::TransferSolver(const VehicleModel& model) : model_(model) {}

double TransferSolver::omega_of(double f_hz) const noexcept {
    // FR9DOF's transfer loop uses W = FR * 6.2832 [D7].
    return model_.options.corrections.exact_two_pi ? kTwoPi * f_hz : 6.2832 * f_hz;
}

namespace detail {
bool has_arrowhead_structure(const VehicleModel& m) {
    for (int i = 0; i < kN; ++i)
        for (int j = 0; j < kN; ++j)
            if (Lanes<2>::arrow_zero(i, j) &&
                !(m.mass(i, j) == 0.0 && m.damping(i, j) == 0.0 && m.stiffness(i, j) == 0.0))
                return false;
    return true;
}

KernelPlan plan_kernel(const VehicleModel& m, double certify_rcond) {
    FR9DOF_CHECK(certify_rcond >= 0 && std::isfinite(certify_rcond),
                 "internal: the rcond to certify must be finite and >= 0");
    KernelPlan plan;
    plan.certify_rcond = certify_rcond;
    plan.arrowhead = kArrowheadSolve && has_arrowhead_structure(m);
    return plan;
}

void solve_certified(const TransferSolver& solver, const double* f_hz, std::size_t count,
                     double certify_rcond, TransferPoint* out) {
    solve_certified(solver, f_hz, count, plan_kernel(solver.model(), certify_rcond), out);
}

void solve_certified(const TransferSolver& solver, const double* f_hz, std::size_t count,
                     const KernelPlan& plan, TransferPoint* out) {
    const KernelFn kernel = current_version().load(std::memory_order_relaxed)->fn;
    for (std::size_t k0 = 0; k0 < count; k0 += kTransferBlock) {
        const int n = int(std::min<std::size_t>(kTransferBlock, count - k0));
        double w[kTransferBlock];
        for (int l = 0; l < n; ++l) {
            out[k0 + l].f_hz = f_hz[k0 + l];
            out[k0 + l].omega = w[l] = solver.omega_of(f_hz[k0 + l]);
        }
        kernel(solver.model(), w, n, plan, out + k0);
    }
}
void factor_block(const VehicleModel& m, const double* omega, int count, BlockFactors& out) {
    FR9DOF_CHECK(count >= 1 && count <= kTransferBlock,
                 "internal: factor_block takes 1 to 8 frequencies");
    const KernelVersion* v = current_version().load(std::memory_order_relaxed);
    out.count = count;
    out.version = v;
    v->factor(m, omega, count, out);
}

void solve_block(const BlockFactors& f, int nrhs, std::complex<double>* b) {
    const KernelVersion* v = current_version().load(std::memory_order_relaxed);
    FR9DOF_CHECK(nrhs >= 0, "internal: solve_block needs nrhs >= 0");
    FR9DOF_CHECK(f.version == v && f.count >= 1,
                 "internal: solve_block needs factors of the selected kernel version");
    if (nrhs > 0) v->solve_rhs(f, nrhs, b);
}

void solve_block_split(const BlockFactors& f, int nrhs, double* b) {
    const KernelVersion* v = current_version().load(std::memory_order_relaxed);
    FR9DOF_CHECK(nrhs >= 0, "internal: solve_block_split needs nrhs >= 0");
    FR9DOF_CHECK(f.version == v && f.count >= 1,
                 "internal: solve_block_split needs factors of the selected kernel version");
    if (nrhs > 0) v->solve_split(f, nrhs, b);
}

FusedPlan plan_fused(const VehicleModel& m, double certify_rcond) {
    return {plan_kernel(m, certify_rcond), response_lanes(m)};
}

void solve_fused(const TransferSolver& solver, const FusedPlan& plan, const double* f_hz,
                 const double* s_alignment, const double* s_crosslevel, std::size_t count,
                 double* rcond, unsigned char* singular, PsdSums& alignment,
                 PsdSums& crosslevel) {
    const FusedFn kernel = current_version().load(std::memory_order_relaxed)->fused;
    for (std::size_t k0 = 0; k0 < count; k0 += kFusedChunk) {
        const int n = int(std::min<std::size_t>(kFusedChunk, count - k0));
        double w[kFusedChunk];
        for (int l = 0; l < n; ++l) w[l] = solver.omega_of(f_hz[k0 + l]);
        const FusedChunk c{f_hz + k0,   w,           s_alignment + k0, s_crosslevel + k0, n,
                           rcond + k0,  singular + k0, &alignment,      &crosslevel};
        kernel(solver.model(), plan.response, plan.kernel, c);
    }
}
}  // namespace detail

void TransferSolver::solve(const double* f_hz, std::size_t count, TransferPoint* out) const {
    detail::solve_certified(*this, f_hz, count, 0.0, out);
}

std::vector<TransferPoint> TransferSolver::solve(const std::vector<double>& f_hz) const {
    std::vector<TransferPoint> out(f_hz.size());
    solve(f_hz.data(), f_hz.size(), out.data());
    return out;
}

TransferPoint TransferSolver::solve(double f_hz) const {
    TransferPoint p;
    solve(&f_hz, 1, &p);
    return p;
}

}  // namespace fr9dof
