// A sweep of 1,000 speeds x 1,000 frequencies through run_sweep (sweep.hpp), stability on,
// with 1 and 2 worker threads (and one per core of the machine when it has more). Counters
// are computed from wall-clock time, the sweep running its own threads:
//   points_per_s           frequency points per second, all threads
//   points_per_s_per_core  the same divided by the thread count
//   cases_per_s            speeds (cases) per second
//   points_per_cpu_s       points per CPU-second of the whole process (all threads;
//                          getrusage), the per-core rate that a loaded machine distorts least
// The 2-thread speedup is the ratio of the two runs' real times (docs/performance.md).
#include "fr9dof/sweep.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <thread>
#include <vector>

#include "bench_common.hpp"
#include "fr9dof/fr9dof.hpp"

namespace {

using namespace fr9dof;

/// User + system CPU time of the process, all threads [s].
double process_cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_sweep(benchmark::State& state) {
    const std::size_t n_speeds = std::size_t(state.range(0));
    const std::size_t n_freq = std::size_t(state.range(1));
    const unsigned threads = unsigned(state.range(2));
    SweepDefinition sweep;
    sweep.speeds = linear_grid(5.0, 45.0, n_speeds);  // [m/s], 11-100 mph
    const std::vector<double> f = log_grid(0.1, 20.0, n_freq);
    SweepOptions options;
    options.analysis.check_stability = true;
    options.threads = threads;

    double seconds = 0, cpu_seconds = 0;
    std::size_t cases = 0;
    double checksum = 0;
    for (auto _ : state) {
        const double c0 = process_cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        const SweepSummary s =
            run_sweep(sample_hopper_car(), TrackSpectra(sample_track()), f, sweep, options,
                      [&](const SweepCaseResult& r) { checksum += r.alignment_rms[0]; });
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        cpu_seconds += process_cpu_seconds() - c0;
        cases += s.cases_run;
        benchmark::DoNotOptimize(checksum);
    }
    const double points = double(cases) * double(n_freq);
    state.counters["threads"] = threads;
    state.counters["points_per_s"] = points / seconds;
    state.counters["points_per_s_per_core"] = points / seconds / threads;
    state.counters["cases_per_s"] = double(cases) / seconds;
    state.counters["points_per_cpu_s"] = points / cpu_seconds;
    state.counters["frac_peak_avx512"] =
        points / seconds / threads * bench::kFlopsPoint / bench::kPeakAvx512;
}

void sweep_args(benchmark::internal::Benchmark* b) {
    b->Args({1000, 1000, 1})->Args({1000, 1000, 2});
    const unsigned cores = std::thread::hardware_concurrency();
    if (cores > 2) b->Args({1000, 1000, long(cores)});
    b->ArgNames({"speeds", "freqs", "threads"});
    b->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(3);
    b->ReportAggregatesOnly(false);
}
BENCHMARK(BM_sweep)->Apply(sweep_args);

}  // namespace
