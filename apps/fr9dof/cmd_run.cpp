// `fr9dof run CONFIG [-o OUTDIR] [--formulation fr9dof|corrected] [--speed V ...]
//                    [--outputs LIST] [--no-stability-check] [--force]`
// The files are the I/O library's (io::render_run_outputs); this side writes them.
//
// Order of work, so that a failure leaves nothing behind: read and check the config,
// apply the overrides, check and lock OUTDIR (not a file, not the input, no foreign files
// unless --force), compute every speed, render every file in memory, write them into a
// private temporary folder and swap it in as one unit (io::OutputFolder).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>

#include "cli.hpp"
#include "fr9dof/io/console.hpp"
#include "fr9dof/io/track.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;

namespace {

struct RunOptions {
    std::string config;
    std::string outdir;
    std::string formulation;
    std::vector<double> speeds;  // [config units]
    bool no_stability_check = false;
    bool force = false;
    std::vector<std::string> outputs;  // --outputs LIST
};

void run(const RunOptions& o) {
    // 1. The config, before anything else (its errors leave nothing behind).
    io::Study config = io::load_study(o.config);
    const UnitSystem s = config.unit_system;

    // 2. Overrides of the command line.
    config.analysis.model = io::model_options_with_override(config, o.formulation);
    if (!o.speeds.empty()) config.speeds = command_line_speeds(o.speeds, s, config.f_hz.size());
    if (o.no_stability_check) config.analysis.check_stability = false;
    if (!o.outputs.empty()) config.outputs = io::output_selection_from_names(o.outputs);
    if (config.speeds.empty()) throw CliError(data_error, o.config, "no speed to compute");
    if (!o.speeds.empty())  // the ride body points' memory at these speeds
        if (auto m = io::check_evaluation_count(config.speeds.size(), config.f_hz.size(),
                                                config.ride ? config.ride->body_points.size() : 0);
            !m.empty())
            throw CliError(usage, "--speed", m);

    // 3. The output folder, checked before the (possibly long) computation.
    const fs::path outdir =
        o.outdir.empty() ? fs::path("out") / fs::path(o.config).stem() : fs::path(o.outdir);
    if (config.source.empty()) config.source = o.config;
    io::OutputFolder folder = output_folder(outdir, {fs::path(o.config), config.source}, o.force);

    // The input side's warnings carry their location already ("FILE: /pointer: ...").
    print_input_warnings(config);

    // 4. The computation, with a progress line on a terminal when the run is long.
    const auto started_at = std::chrono::steady_clock::now();
    ProgressLine progress(config.speeds.size() > 3);
    io::StudyProgress report;
    if (progress.shown())
        report = [&](std::size_t done, std::size_t n, double v) {
            progress.update(fmt::format("speed {}/{}: {}", done, n, io::speed_text(v, s)), true);
        };
    const std::vector<SpeedResult> results =
        io::analyse_study(config, config.speeds, usable_cpus(), report);
    progress.clear();

    // 5. What the user must see, then the files.
    if (!quiet())
        for (const auto& m : io::run_console_messages(results, s))
            fmt::print(stderr, "fr9dof: {}\n", m);
    const auto rendered_at = std::chrono::steady_clock::now();
    const io::RunOutputs outputs = io::render_run_outputs(config, results);
    if (!quiet())
        for (const auto& w : outputs.warnings) fmt::print(stderr, "fr9dof: warning: {}\n", w);
    const auto writing_at = std::chrono::steady_clock::now();
    folder.write(outputs.files);
    folder.commit();
    const auto done_at = std::chrono::steady_clock::now();
    if (!quiet())
        fmt::print(stderr, "fr9dof: results of {} speed{} in {}\n", results.size(),
                   results.size() == 1 ? "" : "s", outdir.string());
    if (verbose()) {
        auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
        std::size_t bytes = 0;
        for (const auto& f : outputs.files) bytes += f.content.size();
        const io::RunTiming timing{ms(started_at, rendered_at), results.size(),
                                   config.f_hz.size(),          ms(rendered_at, writing_at),
                                   outputs.files.size(),        bytes,
                                   ms(writing_at, done_at)};
        fmt::print(stderr, "fr9dof: {}\n", io::run_timing_text(timing));
    }
}

}  // namespace

void register_run_command(CLI::App& app) {
    auto o = std::make_shared<RunOptions>();
    auto speed_texts = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "run",
        "Compute the forced response at every speed of a config or deck and write report.txt,\n"
        "CSV tables, results.json and SVG plots into OUTDIR");
    add_config_argument(*cmd, o->config);
    add_output_option(*cmd, "-o,--output", o->outdir,
                    "output folder (created if needed; default out/<config stem>)");
    add_formulation_option(*cmd, o->formulation);
    add_speeds_option(*cmd, *speed_texts,
                      "speed in the config's unit system (ft/s for US, m/s for SI); repeat it or "
                      "give a comma-separated list for several; replaces the config's speeds");
    cmd->add_option("--outputs", o->outputs,
                    "write exactly these outputs (comma-separated): report, csv (per-speed "
                    "tables), rms (rms.csv), plots, results_json, transfer (per-frequency "
                    "transfer tables), tables (the report's PSD tables; by default both only "
                    "for runs of at most 3 speeds), extended (velocities, accelerations, "
                    "suspension deflections, body points in results.json and "
                    "extended_psd_v<speed>.csv, and the ride files of a \"ride\" object), all, "
                    "none; replaces the config's "
                    "\"outputs\"")
        ->delimiter(',');
    cmd->add_flag("--no-stability-check", o->no_stability_check,
                  "do not compute the eigenvalues at each speed (no unstable-speed flag)");
    cmd->add_flag("--force", o->force,
                  "write into an existing OUTDIR even when it holds files fr9dof did not write "
                  "(the input is never overwritten)");
    cmd->callback([o, speed_texts] {
        o->speeds = parse_number_list("--speed", *speed_texts);  // "40,,60", "0x10": 64
        run(*o);
    });
}

}  // namespace fr9dof::cli
