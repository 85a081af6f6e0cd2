// The output side of `fr9dof run`: the time to render each file of the sample run (one
// speed, all outputs) and of a 100-speed run (2..200 ft/s, the lean default), against the
// analysis itself. Issue 12's targets are wall-time ratios of whole commands (measured by
// bench/time_to_results.sh); these pieces say where the rendering time goes.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "../lib/io/plot/plot_detail.hpp"
#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/ride.hpp"
#include "fr9dof/io/track.hpp"

namespace {

using namespace fr9dof;

/// The shipped sample config at its own speed (1), or at 2, 4, ..., 200 ft/s (100).
struct Case {
    io::Study study;
    std::vector<SpeedResult> results;
    explicit Case(int speeds, bool ride = false)
        : study(io::load_study(FR9DOF_SOURCE_DIR "/examples/hopper.json")) {
        if (ride) study.ride = ExtendedOptions{};  // a "ride": {} object: the default points
        if (speeds > 1) {
            study.speeds.clear();
            for (int k = 1; k <= speeds; ++k) study.speeds.push_back(2.0 * k * 0.3048);
        }
        results = analyse_speeds(study.vehicle, study.track, study.speeds,
                                 study.f_hz, study.analysis);
    }
};

const Case& sample() { static const Case c(1); return c; }
const Case& hundred() { static const Case c(100); return c; }
const Case& pick(benchmark::State& state) { return state.range(0) == 1 ? sample() : hundred(); }
const Case& ride_sample() { static const Case c(1, true); return c; }
const Case& ride_hundred() { static const Case c(100, true); return c; }
const Case& pick_ride(benchmark::State& state) {
    return state.range(0) == 1 ? ride_sample() : ride_hundred();
}

void BM_analysis(benchmark::State& state) {
    const Case& c = pick(state);
    const TrackSpectra& spectra = c.study.track;
    for (auto _ : state) {
        auto r = analyse_speeds(c.study.vehicle, spectra, c.study.speeds, c.study.f_hz,
                                c.study.analysis);
        benchmark::DoNotOptimize(r.data());
    }
}
void BM_render_run_outputs(benchmark::State& state) {
    const Case& c = pick(state);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const io::RunOutputs out = io::render_run_outputs(c.study, c.results);
        bytes = 0;
        for (const auto& f : out.files) bytes += f.content.size();
    }
    state.counters["bytes"] = double(bytes);
}
void BM_report(benchmark::State& state) {
    const Case& c = pick(state);
    for (auto _ : state) benchmark::DoNotOptimize(io::render_report(c.study, c.results).size());
}
void BM_results_json(benchmark::State& state) {
    const Case& c = pick(state);
    for (auto _ : state) benchmark::DoNotOptimize(io::results_json(c.study, c.results).size());
}
void BM_rms_csv(benchmark::State& state) {
    const Case& c = pick(state);
    for (auto _ : state) benchmark::DoNotOptimize(io::render_rms_csv(c.study, c.results).size());
}
void BM_input_csv(benchmark::State& state) {
    const Case& c = pick(state);
    for (auto _ : state)
        for (const auto& r : c.results)
            for (TrackInput in : {TrackInput::alignment, TrackInput::crosslevel})
                benchmark::DoNotOptimize(io::render_input_csv(c.study, r, in).size());
}
void BM_plots(benchmark::State& state) {
    const Case& c = pick(state);
    for (auto _ : state)
        benchmark::DoNotOptimize(
io::detail::render_plots(io::detail::plot_data(c.study, c.results)).size());
}

/// With a "ride" object: the extended responses, and every file of the run.
void BM_ride_compute_extended(benchmark::State& state) {
    const Case& c = pick_ride(state);
    for (auto _ : state) benchmark::DoNotOptimize(io::compute_extended(c.study, c.results).size());
}
void BM_ride_render_run_outputs(benchmark::State& state) {
    const Case& c = pick_ride(state);
    for (auto _ : state)
        benchmark::DoNotOptimize(io::render_run_outputs(c.study, c.results).files.size());
}
void BM_ride_files(benchmark::State& state) {
    const Case& c = pick_ride(state);
    const auto extended = io::compute_extended(c.study, c.results);
    for (auto _ : state)
        benchmark::DoNotOptimize(io::render_ride_outputs(c.study, c.results, extended).size());
}
void BM_ride_json(benchmark::State& state) {
    const Case& c = pick_ride(state);
    const auto extended = io::compute_extended(c.study, c.results);
    for (auto _ : state) benchmark::DoNotOptimize(io::ride_json(c.study, extended).size());
}

#define FR9DOF_OUTPUT_BENCH(name) \
    BENCHMARK(name)->ArgName("speeds")->Arg(1)->Arg(100)->Unit(benchmark::kMillisecond)
FR9DOF_OUTPUT_BENCH(BM_analysis);
FR9DOF_OUTPUT_BENCH(BM_render_run_outputs);
FR9DOF_OUTPUT_BENCH(BM_report);
FR9DOF_OUTPUT_BENCH(BM_results_json);
FR9DOF_OUTPUT_BENCH(BM_rms_csv);
FR9DOF_OUTPUT_BENCH(BM_input_csv);
FR9DOF_OUTPUT_BENCH(BM_plots);
FR9DOF_OUTPUT_BENCH(BM_ride_compute_extended);
FR9DOF_OUTPUT_BENCH(BM_ride_render_run_outputs);
FR9DOF_OUTPUT_BENCH(BM_ride_files);
FR9DOF_OUTPUT_BENCH(BM_ride_json);

}  // namespace
