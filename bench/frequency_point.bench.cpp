// One frequency point: the transfer solve for both inputs and the 15 response quantities,
// the unit of work of every analysis (docs/performance.md). Counters:
//   points_per_s   frequency points per second on one core
//   flop_per_s     points_per_s x the FLOP estimate of bench_common.hpp
//   frac_peak_avx512 fraction of this core's FP64 peak with AVX-512 FMA (the machine's peak)
//   frac_peak_sse2   fraction of the peak of the baseline ISA the default build targets
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cstddef>
#include <string>
#include <vector>

#include "../lib/detail/analysis_work.hpp"    // analyse_speed_work (issue 22)
#include "../lib/detail/certified_solve.hpp"  // the kernel plans (issue 22)
#include "bench_common.hpp"
#include "../lib/detail/kernel.hpp"
#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"

namespace {

using namespace fr9dof;
using cd = std::complex<double>;
using Matrix9c = Eigen::Matrix<cd, 9, 9>;
using detail::select_transfer_kernel;
using detail::transfer_kernel_versions;

constexpr double kSampleSpeed = 12.192;  // [m/s] = 40 ft/s, the manual's sample run

const VehicleModel& sample_model() {
    static const VehicleModel m = build_model(sample_hopper_car(), kSampleSpeed, ModelOptions{});
    return m;
}

/// 1,000 frequencies 0.1-20 Hz; the benchmarks cycle through them.
const std::vector<double>& grid() {
    static const std::vector<double> g = log_grid(0.1, 20.0, 1000);
    return g;
}

/// Counters per point for a benchmark that handles `per_iteration` points per iteration.
void set_block_counters(benchmark::State& state, double flops_per_point, int per_iteration) {
    const auto n = double(state.iterations()) * per_iteration;
    state.counters["points_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["flop_per_s"] =
        benchmark::Counter(n * flops_per_point, benchmark::Counter::kIsRate);
    state.counters["frac_peak_avx512"] =
        benchmark::Counter(n * flops_per_point / bench::kPeakAvx512, benchmark::Counter::kIsRate);
    state.counters["frac_peak_sse2"] =
        benchmark::Counter(n * flops_per_point / bench::kPeakSse2, benchmark::Counter::kIsRate);
}

/// The full point: TransferSolver::solve on a block of kTransferBlock frequencies (Z, LU,
/// both RHS, both solves, the condition estimate) and response_quantities for both inputs,
/// as analyse_speed does it. FLOPs counted: kernel + response (rcond not counted).
void BM_frequency_point(benchmark::State& state) {
    const TransferSolver solver(sample_model());
    const ResponseEvaluator response(sample_model());
    const auto& f = grid();  // 1,000 = 125 blocks
    std::size_t k = 0;
    TransferPoint p[kTransferBlock];
    for (auto _ : state) {
        solver.solve(f.data() + k, kTransferBlock, p);
        for (const TransferPoint& t : p) {
            QuantityVector qa = response(t.omega, t.alignment, TrackInput::alignment);
            QuantityVector qc = response(t.omega, t.crosslevel, TrackInput::crosslevel);
            benchmark::DoNotOptimize(qa);
            benchmark::DoNotOptimize(qc);
        }
        k += kTransferBlock;
        if (k + kTransferBlock > f.size()) k = 0;
    }
    set_block_counters(state, bench::kFlopsKernel + bench::kFlopsResponse, kTransferBlock);
}
BENCHMARK(BM_frequency_point);

/// The block solve loop of BM_transfer_solve and BM_transfer_solve_version.
void transfer_solve_loop(benchmark::State& state) {
    const TransferSolver solver(sample_model());
    const auto& f = grid();
    std::size_t k = 0;
    TransferPoint p[kTransferBlock];
    for (auto _ : state) {
        solver.solve(f.data() + k, kTransferBlock, p);
        benchmark::DoNotOptimize(p);
        k += kTransferBlock;
        if (k + kTransferBlock > f.size()) k = 0;
    }
    set_block_counters(state, bench::kFlopsKernel, kTransferBlock);
}

/// Counters per point for a benchmark that handles one point per iteration.
void set_counters(benchmark::State& state, double flops_per_point) {
    set_block_counters(state, flops_per_point, 1);
}

/// TransferSolver::solve alone on blocks of kTransferBlock frequencies (the condition
/// estimate included, not counted as FLOPs).
void BM_transfer_solve(benchmark::State& state) { transfer_solve_loop(state); }
BENCHMARK(BM_transfer_solve);

/// BM_transfer_solve on each instruction-set version of the kernel this CPU runs.
void BM_transfer_solve_version(benchmark::State& state, const std::string& version) {
    if (!select_transfer_kernel(version)) {
        state.SkipWithError("kernel version not available");
        return;
    }
    transfer_solve_loop(state);
    select_transfer_kernel("auto");
}
const int kRegisterVersions = [] {
    for (const std::string& v : transfer_kernel_versions())
        benchmark::RegisterBenchmark(("BM_transfer_solve_version/" + v).c_str(),
                                     BM_transfer_solve_version, v);
    return 0;
}();

/// The kernel's variants side by side in one run (issue 22), per version the CPU runs:
/// the estimate everywhere with the dense LU (TransferSolver::solve before), the
/// certified guard (threshold 1e-10, analyse_speed's ill-conditioned default) with the
/// dense LU, and the certified guard with the arrowhead LU (what a sweep runs).
void BM_kernel_variant(benchmark::State& state, const std::string& version, double certify,
                       bool arrowhead) {
    if (!select_transfer_kernel(version)) {
        state.SkipWithError("kernel version not available");
        return;
    }
    const TransferSolver solver(sample_model());
    detail::KernelPlan plan;
    plan.certify_rcond = certify;
    plan.arrowhead = arrowhead;
    const auto& f = grid();
    std::size_t k = 0;
    TransferPoint p[kTransferBlock];
    for (auto _ : state) {
        detail::solve_certified(solver, f.data() + k, kTransferBlock, plan, p);
        benchmark::DoNotOptimize(p);
        k += kTransferBlock;
        if (k + kTransferBlock > f.size()) k = 0;
    }
    set_block_counters(state, bench::kFlopsKernel, kTransferBlock);
    select_transfer_kernel("auto");
}
const int kRegisterVariants = [] {
    for (const std::string& v : transfer_kernel_versions()) {
        benchmark::RegisterBenchmark(("BM_kernel_variant/" + v + "/estimate_dense").c_str(),
                                     BM_kernel_variant, v, 0.0, false);
        benchmark::RegisterBenchmark(("BM_kernel_variant/" + v + "/certified_dense").c_str(),
                                     BM_kernel_variant, v, 1e-10, false);
        benchmark::RegisterBenchmark(("BM_kernel_variant/" + v + "/certified_arrowhead").c_str(),
                                     BM_kernel_variant, v, 1e-10, true);
    }
    return 0;
}();

/// A sweep case's band loop over the 1,000-point grid, per kernel version, before and after
/// the fused lane case (issue 22), side by side in one run: "unfused" is solve_certified
/// into TransferPoints, ResponseEvaluator for both inputs, |q|^2 S and the trapezoid adds,
/// as analyse_speed's loop; "fused" is solve_fused (the same bits, fused_lanes.hpp). The
/// track PSDs are precomputed (the same for both). Certified at 1e-10, dense or arrowhead LU.
void BM_band_loop(benchmark::State& state, const std::string& version, bool fused,
                  bool arrowhead) {
    if (!select_transfer_kernel(version)) {
        state.SkipWithError("kernel version not available");
        return;
    }
    const VehicleModel& m = sample_model();
    const TransferSolver solver(m);
    const ResponseEvaluator response(m);
    detail::FusedPlan plan = detail::plan_fused(m, 1e-10);
    plan.kernel.arrowhead = arrowhead;
    const auto& f = grid();
    const TrackSpectra track(sample_track());
    std::vector<double> sa(f.size()), sc(f.size()), rcond(f.size());
    std::vector<unsigned char> singular(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
        sa[k] = alignment_temporal_psd(track, kSampleSpeed, f[k]);
        sc[k] = crosslevel_temporal_psd(track, kSampleSpeed, f[k], 1.28);
    }
    for (auto _ : state) {
        detail::PsdSums a, c;
        if (fused) {
            detail::solve_fused(solver, plan, f.data(), sa.data(), sc.data(), f.size(),
                                rcond.data(), singular.data(), a, c);
        } else {
            TransferPoint block[kTransferBlock];
            QuantityVector qa, qc;
            for (std::size_t k = 0; k < f.size(); ++k) {
                const std::size_t lane = k % kTransferBlock;
                if (lane == 0)
                    detail::solve_certified(solver, f.data() + k,
                                            std::min<std::size_t>(kTransferBlock, f.size() - k),
                                            plan.kernel, block);
                const TransferPoint& tp = block[lane];
                rcond[k] = tp.rcond;
                if (tp.singular) continue;
                response.evaluate(tp.omega, tp.alignment, TrackInput::alignment, qa);
                response.evaluate(tp.omega, tp.crosslevel, TrackInput::crosslevel, qc);
                detail::PsdSums::Row ra, rc;
                for (int q = 0; q < kQuantities; ++q) {
                    ra[q] = (qa(q).real() * qa(q).real() + qa(q).imag() * qa(q).imag()) * sa[k];
                    rc[q] = (qc(q).real() * qc(q).real() + qc(q).imag() * qc(q).imag()) * sc[k];
                }
                ra[kTrackInputColumn] = sa[k];
                rc[kTrackInputColumn] = sc[k];
                a.add(f[k], ra);
                c.add(f[k], rc);
            }
        }
        benchmark::DoNotOptimize(a);
        benchmark::DoNotOptimize(c);
    }
    set_block_counters(state, bench::kFlopsKernel, int(f.size()));
    select_transfer_kernel("auto");
}

/// analyse_speed_work of a sweep case (no tables, certified guard, 1,000 frequencies,
/// stability off) with the fused lane case on or off: the whole case, side by side.
void BM_sweep_case(benchmark::State& state, bool fused) {
    const VehicleParams car = sample_hopper_car();
    const TrackSpectra track(sample_track());
    AnalysisOptions opt;
    opt.check_stability = false;
    detail::SpeedWork work;
    work.tables = false;
    work.certify_guard = true;
    work.fused = fused;
    SpeedResult r;
    for (auto _ : state) {
        detail::analyse_speed_work(car, track, kSampleSpeed, grid(), opt, r, work);
        benchmark::DoNotOptimize(r.alignment.rms);
    }
    set_block_counters(state, bench::kFlopsKernel, int(grid().size()));
}

const int kRegisterBandLoops = [] {
    for (const std::string& v : transfer_kernel_versions())
        for (const bool arrow : {false, true}) {
            const std::string lu = arrow ? "/arrowhead" : "/dense";
            benchmark::RegisterBenchmark(("BM_band_loop/" + v + "/unfused" + lu).c_str(),
                                         BM_band_loop, v, false, arrow);
            benchmark::RegisterBenchmark(("BM_band_loop/" + v + "/fused" + lu).c_str(),
                                         BM_band_loop, v, true, arrow);
        }
    benchmark::RegisterBenchmark("BM_sweep_case/unfused", BM_sweep_case, false);
    benchmark::RegisterBenchmark("BM_sweep_case/fused", BM_sweep_case, true);
    return 0;
}();

/// The exact sensitivities' per-frequency work (issue 25): one LU of Z and 40 right-hand
/// sides (2 P, P = 20 parameters), with the lane kernel's kept factors (factor_block +
/// solve_block, 8 frequencies per call) against Eigen's scalar PartialPivLU and its solve
/// (lib/sensitivity.cpp today); per frequency point.
void BM_sensitivity_solves(benchmark::State& state, bool lanes) {
    const VehicleModel& m = sample_model();
    const TransferSolver solver(m);
    constexpr int kRhs = 40;
    const auto& f = grid();
    std::vector<cd> b(std::size_t(kTransferBlock * kRhs * 9), cd(0.5, -0.25));
    std::size_t k = 0;
    for (auto _ : state) {
        double w[kTransferBlock];
        for (int l = 0; l < kTransferBlock; ++l) w[l] = solver.omega_of(f[k + std::size_t(l)]);
        if (lanes) {
            detail::BlockFactors lu;
            detail::factor_block(m, w, kTransferBlock, lu);
            detail::solve_block(lu, kRhs, b.data());
        } else {
            for (int l = 0; l < kTransferBlock; ++l) {
                Matrix9c z;
                z.real() = as_eigen(m.stiffness) - w[l] * w[l] * as_eigen(m.mass);
                z.imag() = w[l] * as_eigen(m.damping);
                const Eigen::PartialPivLU<Matrix9c> lu(z);
                for (int r = 0; r < kRhs; ++r) {
                    Eigen::Map<Eigen::Matrix<cd, 9, 1>> x(b.data() + (l * kRhs + r) * 9);
                    x = lu.solve(x);
                }
            }
        }
        benchmark::DoNotOptimize(b.data());
        benchmark::ClobberMemory();
        k += kTransferBlock;
        if (k + kTransferBlock > f.size()) k = 0;
        std::fill(b.begin(), b.end(), cd(0.5, -0.25));
    }
    state.counters["points_per_s"] = benchmark::Counter(
        double(state.iterations()) * kTransferBlock, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_sensitivity_solves, eigen_lu, false);
BENCHMARK_CAPTURE(BM_sensitivity_solves, lane_factors, true);

/// TransferSolver::solve(f) of one frequency at a time: a whole block's work for one point.
void BM_transfer_solve_single(benchmark::State& state) {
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
BENCHMARK(BM_transfer_solve_single);

/// Before the lane kernel (for comparison): Eigen's fixed-size complex PartialPivLU, one
/// frequency per call, both right-hand sides (input_vector) and both solves, with or
/// without its rcond() estimate (with it: what TransferSolver::solve did until then).
template <bool with_rcond>
void eigen_solve_loop(benchmark::State& state) {
    const VehicleModel& m = sample_model();
    const TransferSolver solver(m);
    const auto& f = grid();
    std::size_t k = 0;
    for (auto _ : state) {
        const double w = solver.omega_of(f[k]);
        Matrix9c Z;
        Z.real() = as_eigen(m.stiffness) - w * w * as_eigen(m.mass);
        Z.imag() = w * as_eigen(m.damping);
        const Eigen::PartialPivLU<Matrix9c> lu(Z);
        if constexpr (with_rcond) {
            double rcond = lu.rcond();
            benchmark::DoNotOptimize(rcond);
        }
        Vector9c xa = to_fixed(lu.solve(as_eigen(input_vector(m, TrackInput::alignment, w))));
        Vector9c xc = to_fixed(lu.solve(as_eigen(input_vector(m, TrackInput::crosslevel, w))));
        benchmark::DoNotOptimize(xa);
        benchmark::DoNotOptimize(xc);
        if (++k == f.size()) k = 0;
    }
    set_counters(state, bench::kFlopsKernel);
}
void BM_solve_kernel(benchmark::State& state) { eigen_solve_loop<false>(state); }
BENCHMARK(BM_solve_kernel);
void BM_eigen_solve_rcond(benchmark::State& state) { eigen_solve_loop<true>(state); }
BENCHMARK(BM_eigen_solve_rcond);

/// The 9x9 complex LU alone on a prebuilt Z (the O(n^3) part), Eigen's.
void BM_lu_only(benchmark::State& state) {
    const VehicleModel& m = sample_model();
    const double w = 2 * 3.14159265358979 * 1.3;
    Matrix9c Z;
    Z.real() = as_eigen(m.stiffness) - w * w * as_eigen(m.mass);
    Z.imag() = w * as_eigen(m.damping);
    for (auto _ : state) {
        benchmark::DoNotOptimize(Z.data());
        Eigen::PartialPivLU<Matrix9c> lu(Z);
        benchmark::DoNotOptimize(lu.matrixLU().data());
    }
    set_counters(state, bench::kFlopsLu);
}
BENCHMARK(BM_lu_only);

/// ResponseEvaluator (response_quantities with its coefficients set up once) for both
/// inputs on a fixed transfer.
void BM_response_quantities(benchmark::State& state) {
    const TransferSolver solver(sample_model());
    const ResponseEvaluator response(sample_model());
    const TransferPoint p = solver.solve(1.3);
    for (auto _ : state) {
        benchmark::DoNotOptimize(p);
        QuantityVector qa = response(p.omega, p.alignment, TrackInput::alignment);
        QuantityVector qc = response(p.omega, p.crosslevel, TrackInput::crosslevel);
        benchmark::DoNotOptimize(qa);
        benchmark::DoNotOptimize(qc);
    }
    set_counters(state, bench::kFlopsResponse);
}
BENCHMARK(BM_response_quantities);

}  // namespace
