// `fr9dof simulate CONFIG --speed V --duration T [--seed S | --profile PROFILE.csv]
//  [--step H] [--transient T0] -o OUTDIR`: time histories of the linear 9-DOF equations on a
// track (docs/cli.md "simulate", docs/model.md section 11): the DOFs, the axle lateral
// forces and the centerplate quantities, their rms after the transient with a statistical
// error. The library integrates (fr9dof/time_domain.hpp) and formats the files
// (fr9dof/io/time_history.hpp); this file picks the profile and writes the files through
// the atomic output folder.
#include <fmt/core.h>
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/time_history.hpp"
#include "fr9dof/io/track.hpp"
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
    double transient = -1;  // [s], < 0: duration / 5
    std::size_t every = 1;  // write every n-th sample to time_history.csv
    std::uint64_t seed = 1;
    bool seed_given = false;
    std::string profile;
    std::string output;
    std::string formulation;
    bool force = false;
};

/// A sampled profile, linear between its samples and zero outside them (the car starts on
/// perfect track).
struct Sampled {
    double s0 = 0, ds = 1;
    const std::vector<double>* y = nullptr;
    double operator()(double s) const {
        const double x = (s - s0) / ds;
        if (!(x >= 0) || x > double(y->size() - 1)) return 0.0;
        const auto i = std::min<std::size_t>(std::size_t(x), y->size() - 2);
        const double f = x - double(i);
        return (*y)[i] * (1 - f) + (*y)[i + 1] * f;
    }
};

/// The unit of quantity q in the CSV headers: the dimensionless ones are the angles, in rad.
std::string csv_unit(int q, UnitSystem s) { return io::time_history_unit(q, s); }

void run_simulate(const SimulateOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem s = config.unit_system;
    const auto speeds = parse_number_list("--speed", o.speed_texts);
    if (speeds.size() != 1) throw CliError(usage, "", "--speed needs one speed");
    const double V = command_line_speeds(speeds, s).front();
    if (!(o.duration > 0) || !(o.step > 0) || o.duration / o.step > 1e7)
        throw CliError(usage, "", "--duration T > 0 and --step H > 0 with T / H <= 1e7 are needed");
    if (o.seed_given && !o.profile.empty())
        throw CliError(usage, "", "give --seed or --profile, not both");
    const ModelOptions mo = io::model_options_with_override(config, o.formulation);
    const VehicleModel model = build_model(config.vehicle, V, mo);
    const StabilityFlag st = stability_flag(model);
    if (!st.stable)
        throw CliError(data_error, o.config,
                       fmt::format("the car is unstable at {:g} {} (max Re(s) = {:.4g} 1/s): a time "
                                   "history grows without bound and is no result; nothing written",
                                   io::speed_in_units(V, s), unit_label(Dimension::speed, s),
                                   st.max_real_part));

    // The track: a profile CSV, or one synthesized at ds = V h.
    io::TrackProfileData prof;
    const double longest = *std::max_element(model.axle_delay_distance.begin(),
                                             model.axle_delay_distance.end());
    if (!o.profile.empty()) {
        prof = io::read_profile_csv(o.profile);
        const double need = V * o.duration + longest;
        if (prof.distance.back() - prof.distance.front() < need)
            throw CliError(data_error, o.profile,
                           fmt::format("the profile is {:g} {} long; the run needs {:g} {} (V T "
                                       "plus the axle spread)",
                                       from_si(prof.distance.back() - prof.distance.front(),
                                               Dimension::length, s),
                                       unit_label(Dimension::length, s),
                                       from_si(need, Dimension::length, s),
                                       unit_label(Dimension::length, s)));
    } else {
        const double ds = V * o.step;
        std::size_t n = 16;
        while (double(n) * ds < V * o.duration + 2 * longest) n *= 2;
        const TrackSpectra& spectra = config.track;
        const double wmin = 6.283185307179586 / (double(n) * ds), wmax = 3.141592653589793 / ds;
        prof.alignment = synthesize_sampled_profile(&alignment_spatial_psd, spectra,
                                                    {ds, n, wmin, wmax, o.seed});
        prof.crosslevel = synthesize_sampled_profile(
            &crosslevel_spatial_psd, spectra, {ds, n, wmin, wmax, o.seed ^ 0x9E3779B97F4A7C15ull});
        for (std::size_t i = 0; i < n; ++i) prof.distance.push_back(double(i) * ds - longest);
    }
    const double s0 = prof.distance.front(), ds = prof.distance[1] - prof.distance[0];
    const Sampled ya{s0, ds, &prof.alignment}, yc{s0, ds, &prof.crosslevel};

    const fs::path outdir = o.output.empty() ? fs::path("simulate") : fs::path(o.output);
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

    // The responses to both inputs together and the track under axle 1 at every sample.
    const double t0 = o.transient >= 0 ? o.transient : o.duration / 5;
    const std::size_t rows = ra.t.size();
    Table<double, kQuantities> q_sum{Index(rows)};
    std::vector<double> track_a(rows), track_c(rows);
    for (std::size_t k = 0; k < rows; ++k) {
        for (int q = 0; q < kQuantities; ++q)
            q_sum(Index(k), q) = qa(Index(k), q) + qc(Index(k), q);
        track_a[k] = ya(V * ra.t[k]);
        track_c[k] = yc(V * ra.t[k]);
    }
    // time_history.svg: the track at axle 1 and a few responses, at the written samples.
    const std::array<int, 4> plotted{kDofs - 3, kDofs - 1, kAxleForce0, kCenterplateForce};
    std::vector<double> plot_t;
    std::vector<io::TimePanel> panels(2 + plotted.size());
    panels[0].title = "Alignment at axle 1";
    panels[0].y_label = fmt::format("[{}]", unit_label(Dimension::length, s));
    panels[1].title = "Crosslevel at axle 1";
    panels[1].y_label = "[rad]";
    for (std::size_t i = 0; i < plotted.size(); ++i) {
        panels[2 + i].title = io::quantity_title(quantity_names()[std::size_t(plotted[i])]);
        panels[2 + i].y_label = fmt::format("[{}]", csv_unit(plotted[i], s));
    }
    for (std::size_t k = 0; k < rows; k += o.every) {
        plot_t.push_back(ra.t[k]);
        panels[0].y.push_back(from_si(track_a[k], Dimension::length, s));
        panels[1].y.push_back(track_c[k]);
        for (std::size_t i = 0; i < plotted.size(); ++i) {
            const int q = plotted[i];
            panels[2 + i].y.push_back(from_si(q_sum(Index(k), q), quantity_dimension(q), s));
        }
    }
    // The rms after the transient, with batch-means errors.
    io::TimeHistoryRms stats;
    try {
        stats = io::time_history_rms(ra.t, q_sum, t0, kBatches);
    } catch (const InvalidParameter&) {
        throw CliError(usage, "", "--transient leaves fewer than 100 samples for the rms");
    }
    const std::string csv = io::render_time_history_csv(ra.t, q_sum, track_a, track_c, s, o.every);
    const std::string rms = io::render_simulate_rms_csv(stats, s);
    std::string text = fmt::format(
        "fr9dof simulate: {} at {:g} {}, {} formulation, {:g} s at step {:g} s ({}), rms over "
        "t >= {:g} s; standard error by batch means ({} batches)\n",
        o.config, io::speed_in_units(V, s), unit_label(Dimension::speed, s),
        to_string(mo.formulation), o.duration, o.step,
        o.profile.empty() ? fmt::format("synthesized track, seed {}", o.seed) : "profile " + o.profile,
        t0, kBatches);
    for (int q = 0; q < kQuantities; ++q) {
        const Dimension d = quantity_dimension(q);
        text += fmt::format("  {:<36} {:>12.5g} +- {:<10.3g} {}\n", quantity_names()[std::size_t(q)],
                            from_si(stats.rms[std::size_t(q)], d, s),
                            from_si(stats.standard_error[std::size_t(q)], d, s), csv_unit(q, s));
    }
    const std::string svg = io::render_time_history_svg(
        "Time histories: alignment and crosslevel together",
        fmt::format("{}  |  {:g} {}, {} formulation, step {:g} s, {}", config.label,
                    io::speed_in_units(V, s), unit_label(Dimension::speed, s),
                    to_string(mo.formulation), o.step,
                    o.profile.empty() ? fmt::format("synthesized track, seed {}", o.seed)
                                      : "profile " + fs::path(o.profile).filename().string()),
        "simulate", plot_t, panels, t0);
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
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("--speed", o->speed_texts, "speed in the config's unit system")->required();
    cmd->add_option("--duration", o->duration, "simulated time T [s]")->required();
    cmd->add_option("--step", o->step, "time step H [s] (0.002)");
    cmd->add_option("--transient", o->transient, "rms from this time on [s] (T/5)");
    cmd->add_option("--every", o->every,
                    "write every N-th sample to time_history.csv (1); the rms uses all")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000000)));
    auto* seed = cmd->add_option("--seed", o->seed, "synthesize the track with this seed (1)");
    cmd->add_option("--profile", o->profile, "track profile CSV (docs/cli.md track-psd)");
    cmd->add_option("--formulation", o->formulation, "override the config's formulation")
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
    cmd->add_option("-o,--output", o->output, "output folder (default simulate)");
    cmd->add_flag("--force", o->force, "replace an output folder holding other files");
    cmd->callback([o, seed] {
        o->seed_given = seed->count() > 0;
        run_simulate(*o);
    });
}

}  // namespace fr9dof::cli
