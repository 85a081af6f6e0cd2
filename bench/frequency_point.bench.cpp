// One frequency point: the transfer solve for both inputs and the 15 response quantities,
// the unit of work of every analysis (docs/performance.md). Counters:
//   points_per_s   frequency points per second on one core
//   flop_per_s     points_per_s x the FLOP estimate of bench_common.hpp
//   frac_peak_avx512 fraction of this core's FP64 peak with AVX-512 FMA (the machine's peak)
//   frac_peak_sse2   fraction of the peak of the baseline ISA the default build targets
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cstddef>
#include <vector>

#include "bench_common.hpp"
#include "fr9dof/fr9dof.hpp"

namespace {

using namespace fr9dof;
using cd = std::complex<double>;
using Matrix9c = Eigen::Matrix<cd, 9, 9>;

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

void set_counters(benchmark::State& state, double flops_per_point) {
    const auto n = double(state.iterations());
    state.counters["points_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["flop_per_s"] =
        benchmark::Counter(n * flops_per_point, benchmark::Counter::kIsRate);
    state.counters["frac_peak_avx512"] =
        benchmark::Counter(n * flops_per_point / bench::kPeakAvx512, benchmark::Counter::kIsRate);
    state.counters["frac_peak_sse2"] =
        benchmark::Counter(n * flops_per_point / bench::kPeakSse2, benchmark::Counter::kIsRate);
}

/// The full point: TransferSolver::solve (Z, LU, rcond, both RHS, both solves) and
/// response_quantities for both inputs. FLOPs counted: kernel + response (rcond not counted).
void BM_frequency_point(benchmark::State& state) {
    const TransferSolver solver(sample_model());
    const auto& f = grid();
    std::size_t k = 0;
    for (auto _ : state) {
        const TransferPoint p = solver.solve(f[k]);
        QuantityVector qa = response_quantities(solver.model(), p.omega, p.alignment);
        QuantityVector qc =
            response_quantities(solver.model(), p.omega, p.crosslevel, TrackInput::crosslevel);
        benchmark::DoNotOptimize(qa);
        benchmark::DoNotOptimize(qc);
        if (++k == f.size()) k = 0;
    }
    set_counters(state, bench::kFlopsKernel + bench::kFlopsResponse);
}
BENCHMARK(BM_frequency_point);

/// TransferSolver::solve alone (includes Eigen's rcond estimate, which is not counted).
void BM_transfer_solve(benchmark::State& state) {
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
BENCHMARK(BM_transfer_solve);

/// The solve kernel without the condition estimate: Z, Eigen's fixed-size PartialPivLU,
/// both right-hand sides (input_vector) and both solves. This is the FLOP-counted work.
void BM_solve_kernel(benchmark::State& state) {
    const VehicleModel& m = sample_model();
    const TransferSolver solver(m);
    const auto& f = grid();
    std::size_t k = 0;
    for (auto _ : state) {
        const double w = solver.omega_of(f[k]);
        Matrix9c Z;
        Z.real() = m.stiffness - w * w * m.mass;
        Z.imag() = w * m.damping;
        const Eigen::PartialPivLU<Matrix9c> lu(Z);
        Vector9c xa = lu.solve(input_vector(m, TrackInput::alignment, w));
        Vector9c xc = lu.solve(input_vector(m, TrackInput::crosslevel, w));
        benchmark::DoNotOptimize(xa);
        benchmark::DoNotOptimize(xc);
        if (++k == f.size()) k = 0;
    }
    set_counters(state, bench::kFlopsKernel);
}
BENCHMARK(BM_solve_kernel);

/// The 9x9 complex LU alone on a prebuilt Z (the O(n^3) part).
void BM_lu_only(benchmark::State& state) {
    const VehicleModel& m = sample_model();
    const double w = 2 * 3.14159265358979 * 1.3;
    Matrix9c Z;
    Z.real() = m.stiffness - w * w * m.mass;
    Z.imag() = w * m.damping;
    for (auto _ : state) {
        benchmark::DoNotOptimize(Z.data());
        Eigen::PartialPivLU<Matrix9c> lu(Z);
        benchmark::DoNotOptimize(lu.matrixLU().data());
    }
    set_counters(state, bench::kFlopsLu);
}
BENCHMARK(BM_lu_only);

/// response_quantities for both inputs on a fixed transfer.
void BM_response_quantities(benchmark::State& state) {
    const TransferSolver solver(sample_model());
    const TransferPoint p = solver.solve(1.3);
    for (auto _ : state) {
        QuantityVector qa = response_quantities(solver.model(), p.omega, p.alignment);
        QuantityVector qc =
            response_quantities(solver.model(), p.omega, p.crosslevel, TrackInput::crosslevel);
        benchmark::DoNotOptimize(qa);
        benchmark::DoNotOptimize(qc);
    }
    set_counters(state, bench::kFlopsResponse);
}
BENCHMARK(BM_response_quantities);

}  // namespace
