// Transfer functions, eqs. (18)-(27): one LU factorisation per frequency, two solves, the
// condition estimate; kTransferBlock frequencies at a time in SIMD lanes (lib/detail/lane_lu.hpp).
#include "fr9dof/transfer.hpp"
#include "detail/kernel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

#include "detail/eigen_view.hpp"
#include "detail/lane_lu.hpp"

// The block kernel is compiled for several instruction sets and the best one the CPU has is
// chosen at the first solve (x86-64 with GCC or Clang): x86-64-v4 (AVX-512), x86-64-v3 (AVX2
// with FMA) and the baseline x86-64 (SSE2). FR9DOF_MULTIVERSION=OFF (CMake) and other
// targets build one version, for the compiler's flags. Results agree to rounding between
// versions (FMA rounds once); on one machine they are reproducible bit for bit.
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

/// Transfer functions of both inputs at w[l] [rad/s], l < count <= W, into out[l]
/// (alignment, crosslevel, rcond, singular; f_hz and omega are the caller's). Lanes
/// count..W-1 repeat the last frequency and are not written.
template <int W>
FR9DOF_INLINE void transfer_lanes(const VehicleModel& m, const double* w, int count,
                                  TransferPoint* out) {
    using K = Lanes<W>;
    using V = typename K::V;
    using LaneLu = typename K::LaneLu;
    using LaneVec = typename K::LaneVec;
    V wl = {};
    for (int l = 0; l < W; ++l) wl[l] = w[l < count ? l : count - 1];
    const V w2 = wl * wl;

    LaneLu lu;
    for (int i = 0; i < kN; ++i)
        for (int j = 0; j < kN; ++j) {
            lu.re[i][j] = m.stiffness(i, j) - w2 * m.mass(i, j);
            lu.im[i][j] = wl * m.damping(i, j);
        }
    K::lane_factor(lu);

    // Right-hand sides b = (B0 + j w B1) U: U8 repeats U4 for the two rails of an axle.
    const double sgn = delay_sign(m);
    V ur[4], ui[4];
    for (int a = 0; a < 4; ++a)
        K::vsincos(sgn * wl * m.axle_delay_distance[a] / m.speed, ui[a], ur[a]);
    LaneVec xa, xc, v, alt;
    for (int i = 0; i < kN; ++i) {
        V a0r{}, a0i{}, a1r{}, a1i{}, k0r{}, k0i{}, k1r{}, k1i{};
        for (int a = 0; a < 4; ++a) {
            const double b0 = m.alignment_constant(i, 2 * a) + m.alignment_constant(i, 2 * a + 1);
            const double b1 = m.alignment_rate(i, 2 * a) + m.alignment_rate(i, 2 * a + 1);
            const double c0 = m.crosslevel_constant(i, a), c1 = m.crosslevel_rate(i, a);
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
    K::lane_estimator_starts(v, alt);
    K::template lane_solve_many<4>(lu, {&xa, &xc, &v, &alt});
    const V rcond = K::lane_rcond(lu, v, K::lane_norm1(alt));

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
                                  TransferPoint* out) {
    static_assert(kTransferBlock % W == 0, "whole lane groups per block");
    for (int l0 = 0; l0 < count; l0 += W)
        transfer_lanes<W>(m, w + l0, std::min(W, count - l0), out + l0);
}

using KernelFn = void (*)(const VehicleModel&, const double*, int, TransferPoint*);

FR9DOF_FLATTEN void transfer_block_portable(const VehicleModel& m, const double* w, int count,
                                            TransferPoint* out) {
    transfer_block<2>(m, w, count, out);  // SSE2 registers hold 2 doubles
}
#if FR9DOF_HAVE_KERNEL_VERSIONS
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void transfer_block_v3(
    const VehicleModel& m, const double* w, int count, TransferPoint* out) {
    transfer_block<4>(m, w, count, out);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void transfer_block_v4(
    const VehicleModel& m, const double* w, int count, TransferPoint* out) {
    transfer_block<8>(m, w, count, out);
}
#endif

struct KernelVersion {
    const char* name;
    KernelFn fn;
    bool (*supported)();
};

const KernelVersion kVersions[] = {
#if FR9DOF_HAVE_KERNEL_VERSIONS
    {"x86-64-v4", transfer_block_v4,
     [] {
         return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
     }},
    {"x86-64-v3", transfer_block_v3,
     [] {
         return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                __builtin_cpu_supports("bmi2");
     }},
    {"x86-64", transfer_block_portable, [] { return true; }},
#else
    {"portable", transfer_block_portable, [] { return true; }},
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

void TransferSolver::solve(const double* f_hz, std::size_t count, TransferPoint* out) const {
    const detail::KernelFn kernel = detail::current_version().load(std::memory_order_relaxed)->fn;
    for (std::size_t k0 = 0; k0 < count; k0 += kTransferBlock) {
        const int n = int(std::min<std::size_t>(kTransferBlock, count - k0));
        double w[kTransferBlock];
        for (int l = 0; l < n; ++l) {
            out[k0 + l].f_hz = f_hz[k0 + l];
            out[k0 + l].omega = w[l] = omega_of(f_hz[k0 + l]);
        }
        kernel(model_, w, n, out + k0);
    }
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
