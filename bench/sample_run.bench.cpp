// The manual's sample run: the open hopper car at 40 ft/s (12.192 m/s) on FR9DOF's grid
// fr9dof_grid(0.1, 40, 20), both inputs, all PSDs and RMS values, stability check on.
// Also the same analysis on 1,000 frequencies without the stability check (the work the
// NumPy reference does, bench/numpy_reference.py), and the pieces of a speed's fixed cost.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_common.hpp"
#include "../lib/detail/kernel.hpp"
#include "fr9dof/fr9dof.hpp"
#include "fr9dof/stability.hpp"

namespace {

using namespace fr9dof;

constexpr double kSampleSpeed = 12.192;  // [m/s]

void points_counter(benchmark::State& state, std::size_t points_per_iteration) {
    const double n = double(state.iterations()) * double(points_per_iteration);
    state.counters["points_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["points"] = double(points_per_iteration);
    state.counters["frac_peak_avx512"] = benchmark::Counter(
        n * bench::kFlopsPoint / bench::kPeakAvx512, benchmark::Counter::kIsRate);
}

/// analyse_speed of the sample car at 12.192 m/s on grid `f`: a fresh result per call, or
/// (reuse) one SpeedResult reused from call to call; points counted per second.
void analyse_loop(benchmark::State& state, const std::vector<double>& f, bool check_stability,
                  bool reuse) {
    const VehicleParams car = sample_hopper_car();
    const TrackPsdParams track = sample_track();
    AnalysisOptions options;
    options.check_stability = check_stability;
    SpeedResult reused;
    for (auto _ : state) {
        if (reuse) {
            analyse_speed(car, TrackSpectra(track), kSampleSpeed, f, options, reused);
            benchmark::DoNotOptimize(reused.alignment.rms);
        } else {
            SpeedResult r = analyse_speed(car, TrackSpectra(track), kSampleSpeed, f, options);
            benchmark::DoNotOptimize(r.alignment.rms);
        }
    }
    points_counter(state, f.size());
}

/// analyse_speed at 12.192 m/s on FR9DOF's grid, stability on (the CLI's `run` of the sample).
void BM_sample_run(benchmark::State& state) {
    analyse_loop(state, fr9dof_grid(0.1, 40, 20), true, false);
}
BENCHMARK(BM_sample_run)->Unit(benchmark::kMicrosecond);

/// analyse_speed on log_grid(0.1, 20, N), no stability check: the NumPy reference's work.
void BM_analyse_speed_no_stability(benchmark::State& state) {
    analyse_loop(state, log_grid(0.1, 20, std::size_t(state.range(0))), false, false);
}
BENCHMARK(BM_analyse_speed_no_stability)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// The same into one SpeedResult reused from call to call (analyse_speed(..., out)), as
/// run_sweep's threads do: no large allocation, so no fresh pages to fault in per call.
void BM_analyse_speed_reused(benchmark::State& state) {
    analyse_loop(state, log_grid(0.1, 20, std::size_t(state.range(0))), false, true);
}
BENCHMARK(BM_analyse_speed_reused)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// BM_analyse_speed_reused on each kernel version this CPU runs (what a machine without
/// AVX-512, or without AVX2, would get).
void BM_analyse_speed_version(benchmark::State& state, const std::string& version) {
    if (!detail::select_transfer_kernel(version)) {
        state.SkipWithError("kernel version not available");
        return;
    }
    analyse_loop(state, log_grid(0.1, 20, 1000), false, true);
    detail::select_transfer_kernel("auto");
}
const int kRegisterVersions = [] {
    for (const std::string& v : detail::transfer_kernel_versions())
        benchmark::RegisterBenchmark(("BM_analyse_speed_version/" + v).c_str(),
                                     BM_analyse_speed_version, v)
            ->Unit(benchmark::kMicrosecond);
    return 0;
}();

/// Fixed cost of a speed: building the model.
void BM_build_model(benchmark::State& state) {
    const VehicleParams car = sample_hopper_car();
    const ModelOptions options;
    for (auto _ : state) {
        VehicleModel m = build_model(car, kSampleSpeed, options);
        benchmark::DoNotOptimize(m.stiffness.data.data());
    }
}
BENCHMARK(BM_build_model);

/// Fixed cost of a speed: the stability guard (18x18 real eigenvalues).
void BM_stability_flag(benchmark::State& state) {
    const VehicleModel m = build_model(sample_hopper_car(), kSampleSpeed, ModelOptions{});
    for (auto _ : state) {
        StabilityFlag s = stability_flag(m);
        benchmark::DoNotOptimize(s.max_real_part);
    }
}
BENCHMARK(BM_stability_flag)->Unit(benchmark::kMicrosecond);

}  // namespace
