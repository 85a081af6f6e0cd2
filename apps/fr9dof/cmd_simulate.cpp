// `fr9dof simulate CONFIG --speed V --duration T [--seed S | --profile PROFILE.csv]
//  [--step H] [--transient T0] -o OUTDIR`: time histories of the linear 9-DOF equations on a
// track (docs/cli.md "simulate", docs/model.md section 11): the DOFs, the axle lateral
// forces and the centerplate quantities, their rms after the transient with a statistical
// error. The I/O library runs it (fr9dof/io/simulate.hpp: the model, the track, the time
// histories, the statistics, the files); this file checks the options and writes the files
// through the atomic output folder.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/simulate.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct SimulateOptions {
    io::SimulateRequest request;  // the options bound to its fields; speed and t0 below
    std::vector<std::string> speed_texts;
    double transient = 0;  // [s], when transient_given; else duration / 5
    bool transient_given = false;
    bool seed_given = false;
    std::string output;
    bool force = false;
};

void run_simulate(const SimulateOptions& o) {
    io::SimulateRequest request = o.request;
    const io::Study config = io::load_study(request.config);
    const UnitSystem s = config.unit_system;
    const auto speeds = parse_number_list("--speed", o.speed_texts);
    if (speeds.size() != 1) throw CliError(usage, "", "--speed needs one speed");
    request.speed_m_per_s = command_line_speeds(speeds, s).front();
    const double T = request.duration_s, H = request.step_s;
    if (!(T > 0) || !(H > 0) || T / H > 1e7)
        throw CliError(usage, "", "--duration T > 0 and --step H > 0 with T / H <= 1e7 are needed");
    if (o.transient_given && !(o.transient >= 0 && o.transient < T))
        throw CliError(usage, "--transient",
                       fmt::format("value {} s must be in [0, T) with T = --duration {} s",
                                   io::format_number(o.transient), io::format_number(T)));
    if (o.transient_given) request.transient_s = o.transient;
    // The memory, bounded before the work: every sample's histories, the CSV and the plot.
    if (auto m = io::simulate_memory_problem(T, H, request.every); !m.empty())
        throw CliError(usage, "--duration", m);
    if (o.seed_given && !request.profile.empty())
        throw CliError(usage, "", "give --seed or --profile, not both");
    const io::SimulationSetup setup = io::prepare_simulation(config, request);

    // docs/cli.md's one rule: out/<input stem>[-<command>] under the current folder.
    const fs::path outdir =
        o.output.empty() ? fs::path("out") / (fs::path(request.config).stem().string() + "-simulate")
                         : fs::path(o.output);
    std::vector<fs::path> inputs{fs::path(request.config)};
    if (!request.profile.empty()) inputs.emplace_back(request.profile);
    io::OutputFolder folder = output_folder(outdir, inputs, o.force);

    const io::SimulationHistories h = io::simulate_histories(setup);
    io::TimeHistoryRms stats;  // the rms after the transient, with batch-means errors
    try {
        stats = io::time_history_rms(h.t_s, h.combined.quantities, setup.transient_s);
    } catch (const InvalidParameter&) {
        throw CliError(usage, "", "--transient leaves fewer than 100 samples for the rms");
    }
    const io::SimulateOutputs out = io::render_simulate_outputs(config, setup, h, stats);
    folder.write(out.files);
    folder.commit();
    fmt::print("{}", out.text);
    if (!quiet()) fmt::print(stderr, "fr9dof: simulate: written to {}\n", outdir.string());
}

}  // namespace

void register_simulate_command(CLI::App& app) {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "simulate",
        "Time histories of the same linear equations on a synthesized or measured track: DOFs,\n"
        "axle forces, centerplate quantities and their rms (docs/cli.md)");
    add_config_argument(*cmd, o->request.config);
    cmd->add_option("--speed", o->speed_texts,
                    "the one speed of the time histories, in the config's unit system (ft/s "
                    "for US, m/s for SI)")
        ->required()
        ->option_text("V (required)");
    cmd->add_option("--duration", o->request.duration_s, "simulated time T [s]")
        ->required()
        ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--step", o->request.step_s, "time step H [s] (0.002)")
        ->check(CLI::Validator(check_number_text, ""));
    auto* transient = cmd->add_option("--transient", o->transient, "rms from this time on [s] (T/5)")
                          ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--every", o->request.every,
                    "write every N-th sample to time_history.csv (1); the rms uses all")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000000)));
    auto* seed = cmd->add_option("--seed", o->request.seed, "synthesize the track with this seed (1)")
                     ->check(CLI::Validator(check_seed_text, ""));
    cmd->add_option("--profile", o->request.profile, "track profile CSV (docs/cli.md track-psd)");
    add_formulation_option(*cmd, o->request.formulation);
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
