// `fr9dof run CONFIG [-o OUTDIR] [--formulation fr9dof|corrected] [--speed V ...]
//                    [--no-stability-check] [--force]`
// The files are the I/O library's (io::render_run_outputs); this side writes them.
//
// Order of work, so that a failure leaves nothing behind: read and check the config,
// apply the overrides, check and lock OUTDIR (not a file, not the input, no foreign files
// unless --force), compute every speed, render every file in memory, write them into a
// private temporary folder and swap it in as one unit (atomic_file.cpp, output_dir.hpp).
#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli.hpp"
#include "output_dir.hpp"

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
};

std::string speed_text(double v_si, UnitSystem s) {
    return fmt::format("{:g} {}", io::speed_in_units(v_si, s), unit_label(Dimension::speed, s));
}

void run(const RunOptions& o) {
    // 1. The config, before anything else (its errors leave nothing behind).
    io::Study config = io::load_study(o.config);
    const UnitSystem s = config.unit_system;

    // 2. Overrides of the command line.
    config.analysis.model = io::model_options_with_override(config, o.formulation);
    if (!o.speeds.empty()) config.speeds = command_line_speeds(o.speeds, s, config.f_hz.size());
    if (o.no_stability_check) config.analysis.check_stability = false;
    if (config.speeds.empty()) throw CliError(data_error, o.config, "no speed to compute");

    // 3. The output folder, checked before the (possibly long) computation.
    const fs::path outdir =
        o.outdir.empty() ? fs::path("out") / fs::path(o.config).stem() : fs::path(o.outdir);
    if (config.source.empty()) config.source = o.config;
    detail::OutputFolder folder(outdir, {fs::path(o.config), config.source}, o.force,
                                detail::Keep::foreign);

    // The input side's warnings carry their location already ("FILE: /pointer: ...").
    print_input_warnings(config);

    // 4. The computation, with a progress line on a terminal when the run is long.
    std::vector<SpeedResult> results;
    const std::size_t n = config.speeds.size();
    const bool progress = n > 3 && ::isatty(STDERR_FILENO) == 1;
    if (progress) {
        results.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            fmt::print(stderr, "\rspeed {}/{}: {}\x1b[K", i + 1, n,
                       speed_text(config.speeds[i], s));
            std::fflush(stderr);
            results.push_back(analyse_speed(config.vehicle, config.track, config.speeds[i],
                                            config.f_hz, config.analysis));
        }
        fmt::print(stderr, "\r\x1b[K");
    } else {
        results = analyse_speeds(config.vehicle, config.track, config.speeds, config.f_hz,
                                 config.analysis);
    }

    // 5. What the user must see, then the files.
    for (const auto& r : results) {
        for (const auto& w : io::effective_warnings(r)) {
            fmt::print(stderr, "fr9dof: warning: speed {}: {}\n", speed_text(r.speed, s),
                       w.message);
        }
        if (r.stability.checked && !r.stability.stable) {
            fmt::print(stderr,
                       "fr9dof: note: speed {}: the car is unstable at this speed; its forced "
                       "response is written anyway, flagged \"stable\": false in results.json "
                       "and marked in report.txt, rms.csv and the plots (it is not a stationary "
                       "response); --no-stability-check skips the check\n",
                       speed_text(r.speed, s));
        }
    }
    const io::RunOutputs outputs = io::render_run_outputs(config, results);
    for (const auto& w : outputs.warnings) fmt::print(stderr, "fr9dof: warning: {}\n", w);
    std::vector<std::string> names;
    for (const auto& f : outputs.files) names.push_back(f.name);
    folder.refuse_replacing_inputs(names);
    folder.write(outputs.files);
    folder.commit();
    fmt::print(stderr, "fr9dof: results of {} speed{} in {}\n", results.size(),
               results.size() == 1 ? "" : "s", outdir.string());
}

}  // namespace

void register_run_command(CLI::App& app) {
    auto o = std::make_shared<RunOptions>();
    auto speed_texts = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "run",
        "Compute the forced response at every speed of a config or deck and write report.txt,\n"
        "CSV tables, results.json and SVG plots into OUTDIR");
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("-o,--output", o->outdir,
                    "output folder (created if needed; default out/<config stem>)");
    cmd->add_option("--formulation", o->formulation,
                    "override the config's formulation (resets the corrections to its defaults)")
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
    cmd->add_option("--speed", *speed_texts,
                    "speed in the config's unit system (ft/s for US, m/s for SI); repeat it or "
                    "give a comma-separated list for several; replaces the config's speeds")
        ->allow_extra_args(false);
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
