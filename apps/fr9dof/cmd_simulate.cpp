// `fr9dof simulate CONFIG --speed V --duration T [--seed S | --profile PROFILE.csv]
//  [--step H] [--transient T0] -o OUTDIR`: time histories of the linear 9-DOF equations on a
// track (docs/cli.md "simulate", docs/model.md section 11): the DOFs, the axle lateral
// forces and the centerplate quantities, their rms after the transient with a statistical
// error. The library integrates (fr9dof/time_domain.hpp) and formats the files
// (fr9dof/io/time_history.hpp); this file picks the profile and writes the files through
// the atomic output folder.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/time_history.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/io/track_profile.hpp"
#include "fr9dof/time_domain.hpp"
#include "fr9dof/track_estimate.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;
constexpr int kBatches = io::kSimulateRmsBatches;

struct SimulateOptions {
    std::string config;
    std::vector<std::string> speed_texts;
    double duration = 0;   // [s]
    double step = 2e-3;    // [s]
    double transient = 0;  // [s], when transient_given; else duration / 5
    bool transient_given = false;
    std::size_t every = 1;  // write every n-th sample to time_history.csv
    std::uint64_t seed = 1;
    bool seed_given = false;
    std::string profile;
    std::string output;
    std::string formulation;
    bool force = false;
};

void run_simulate(const SimulateOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem s = config.unit_system;
    const auto speeds = parse_number_list("--speed", o.speed_texts);
    if (speeds.size() != 1) throw CliError(usage, "", "--speed needs one speed");
    const double V = command_line_speeds(speeds, s).front();
    if (!(o.duration > 0) || !(o.step > 0) || o.duration / o.step > 1e7)
        throw CliError(usage, "", "--duration T > 0 and --step H > 0 with T / H <= 1e7 are needed");
    if (o.transient_given && !(o.transient >= 0 && o.transient < o.duration))
        throw CliError(usage, "--transient",
                       fmt::format("value {} s must be in [0, T) with T = --duration {} s",
                                   io::format_number(o.transient), io::format_number(o.duration)));
    // The memory, bounded before the work: every sample's histories, the CSV and the plot.
    if (auto m = io::simulate_memory_problem(o.duration, o.step, o.every); !m.empty())
        throw CliError(usage, "--duration", m);
    if (o.seed_given && !o.profile.empty())
        throw CliError(usage, "", "give --seed or --profile, not both");
    const ModelOptions mo = io::model_options_with_override(config, o.formulation);
    const VehicleModel model = build_model(config.vehicle, V, mo);
    const StabilityFlag st = stability_flag(model);
    if (!st.stable)
        throw CliError(data_error, o.config,
                       io::simulate_unstable_problem(V, st.max_real_part, s));

    // The track: a profile CSV, or one synthesized at ds = V h.
    io::TrackProfileData prof;
    const double longest = *std::max_element(model.axle_delay_distance.begin(),
                                             model.axle_delay_distance.end());
    if (!o.profile.empty()) {
        prof = io::read_profile_csv(o.profile);
        if (auto m = io::profile_length_problem(prof, V * o.duration + longest, s); !m.empty())
            throw CliError(data_error, o.profile, m);
    } else {
        // Each axle on samples of its own (the same track between the samples), so that
        // none sees a linearly interpolated input (issue 23).
        const double sign = model.options.corrections.delay_lags ? -1.0 : 1.0;
        std::vector<double> offsets;
        for (double l : model.axle_delay_distance) offsets.push_back(sign * l);
        try {
            prof = io::synthesize_track_profile(
                config.track, io::simulate_synthesis(V, o.duration, o.step, longest, o.seed),
                offsets);
        } catch (const InvalidParameter& e) {
            throw_located(e, o.config);  // the spectra are the config's
        }
    }
    const io::SampledProfile ya = io::alignment_of(prof), yc = io::crosslevel_of(prof);

    // docs/cli.md's one rule: out/<input stem>[-<command>] under the current folder.
    const fs::path outdir = o.output.empty()
                                ? fs::path("out") / (fs::path(o.config).stem().string() + "-simulate")
                                : fs::path(o.output);
    std::vector<fs::path> inputs{fs::path(o.config)};
    if (!o.profile.empty()) inputs.emplace_back(o.profile);
    io::OutputFolder folder = output_folder(outdir, inputs, o.force);

    SimulationOptions so;
    so.time_step = o.step;
    so.duration = o.duration;
    const SimulationResult ra = simulate(model, TrackInput::alignment, ya, so);
    const SimulationResult rc = simulate(model, TrackInput::crosslevel, yc, so);
    const auto qa = response_histories(model, TrackInput::alignment, ya, ra);
    const auto qc = response_histories(model, TrackInput::crosslevel, yc, rc);

    const double t0 = o.transient_given ? o.transient : o.duration / 5;
    const io::CombinedHistories h = io::combine_histories(ra.t, V, qa, qc, ya, yc);
    // The rms after the transient, with batch-means errors.
    io::TimeHistoryRms stats;
    try {
        stats = io::time_history_rms(ra.t, h.quantities, t0, kBatches);
    } catch (const InvalidParameter&) {
        throw CliError(usage, "", "--transient leaves fewer than 100 samples for the rms");
    }
    // On the synthesized track the spectrum is known: the rms's error from its equivalent
    // bandwidth over the synthesis band (a profile's spectrum is not: batch means, said so).
    if (o.profile.empty()) {
        const double record = ra.t.back() - t0;
        const double n = double(prof.distance.size());
        stats = io::with_bandwidth_errors(
            stats, io::simulate_bandwidth_errors(config, mo, V, 1 / (n * o.step), 0.5 / o.step, record));
    }
    const std::string csv = io::render_time_history_csv(ra.t, h.quantities, h.alignment_m, h.crosslevel_rad, s, o.every);
    const std::string rms = io::render_simulate_rms_csv(stats, s);
    io::SimulateDescription run;
    run.config = o.config;
    run.label = config.label;
    run.unit_system = s;
    run.formulation = std::string(to_string(mo.formulation()));
    run.speed_m_per_s = V;
    run.duration_s = o.duration;
    run.step_s = o.step;
    run.transient_s = t0;
    run.profile = o.profile;
    run.seed = o.seed;
    run.batches = kBatches;
    // The frequency domain over the band the sampled track holds (docs/cli.md): like with like.
    const io::SimulateBand band = io::simulate_band(V, prof.distance.size(),
                                                    prof.distance[1] - prof.distance[0]);
    AnalysisOptions fo = config.analysis;
    fo.model = mo;
    fo.check_stability = false;  // checked above
    const SpeedResult fd =
        analyse_speed(config.vehicle, config.track, V, io::simulate_band_grid(band), fo);
    const std::string text = io::render_simulate_summary(run, stats) +
                             io::render_simulate_band_comparison(run, stats, band, fd);
    const std::string svg = io::render_simulate_svg(run, ra.t, h.quantities, h.alignment_m, h.crosslevel_rad, o.every);
    folder.write({{"time_history.csv", csv}, {"simulate_rms.csv", rms}, {"time_history.svg", svg}});
    folder.commit();
    fmt::print("{}", text);
    if (!quiet()) fmt::print(stderr, "fr9dof: simulate: written to {}\n", outdir.string());
}

}  // namespace

void register_simulate_command(CLI::App& app) {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "simulate",
        "Time histories of the same linear equations on a synthesized or measured track: DOFs,\n"
        "axle forces, centerplate quantities and their rms (docs/cli.md)");
    add_config_argument(*cmd, o->config);
    cmd->add_option("--speed", o->speed_texts,
                    "the one speed of the time histories, in the config's unit system (ft/s "
                    "for US, m/s for SI)")
        ->required()
        ->option_text("V (required)");
    cmd->add_option("--duration", o->duration, "simulated time T [s]")
        ->required()
        ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--step", o->step, "time step H [s] (0.002)")
        ->check(CLI::Validator(check_number_text, ""));
    auto* transient = cmd->add_option("--transient", o->transient, "rms from this time on [s] (T/5)")
                          ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--every", o->every,
                    "write every N-th sample to time_history.csv (1); the rms uses all")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000000)));
    auto* seed = cmd->add_option("--seed", o->seed, "synthesize the track with this seed (1)")
                     ->check(CLI::Validator(check_seed_text, ""));
    cmd->add_option("--profile", o->profile, "track profile CSV (docs/cli.md track-psd)");
    add_formulation_option(*cmd, o->formulation);
    add_output_option(*cmd, "-o,--output", o->output,
                      "output folder (default out/<config stem>-simulate)");
    cmd->add_flag("--force", o->force, "replace an output folder holding other files");
    cmd->callback([o, seed, transient] {
        o->seed_given = seed->count() > 0;
        o->transient_given = transient->count() > 0;
        run_simulate(*o);
    });
}

}  // namespace fr9dof::cli
