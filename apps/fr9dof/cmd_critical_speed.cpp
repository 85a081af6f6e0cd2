// `fr9dof critical-speed CONFIG --from V1 --to V2 [--tol T] [--steps N]
//                        [--formulation fr9dof|corrected] [--json] [--loci] [--plot FILE.svg]`
//
// The lowest speed in [V1, V2] (config units) at which a mode's damping ratio crosses
// zero (fr9dof::critical_speed, docs/stability.md), the mode that goes unstable, and with
// --plot the SVG of the tracked modes (io::render_critical_speed_svg): damping ratio and damped frequency
// against speed. With --json exactly one JSON object goes to stdout.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/plot.hpp"
#include "fr9dof/stability.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;
namespace {


struct CriticalOptions {
    std::string config;
    io::CriticalSpeedRequest request{kNaN, kNaN, 0.01, 100, false};  // [config units]
    std::string formulation;
    bool json = false;
    std::string plot;
};

// ---------------------------------------------------------------------------------------

void run_critical_speed(const CriticalOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem units = config.unit_system;
    const ModelOptions options = io::model_options_with_override(config, o.formulation);
    const io::CriticalSpeedRequest& request = o.request;
    io::check_critical_speed_request(request, units);

    // Before the computation: never over an input, a device, a FIFO or a folder, and into a
    // folder that exists and can be written. "--plot -": the SVG alone on stdout.
    const bool plot_to_stdout = o.plot == "-";
    if (plot_to_stdout && o.json)
        throw CliError(usage, "--plot", "'-' (the SVG on stdout) cannot go with --json, which "
                                        "prints its object on stdout: give --plot a file name");
    if (!o.plot.empty()) check_output_file(o.plot, {fs::path(o.config), config.source});
    print_input_warnings(config);

    // Progress on a terminal (as sweep): the scan speed, at most 5 updates a second.
    ProgressLine line;
    CriticalSpeedProgress progress;
    if (line.shown())
        progress = [&](double v, double, double, int evaluations) {
            line.update(io::critical_speed_progress(v, request, units, evaluations));
        };
    const CriticalSpeedResult r = io::find_critical_speed(config, options, request, units, progress);
    line.clear();

    if (!o.plot.empty())
        write_output_file(o.plot, io::render_critical_speed_svg(config, options, r, request));

    if (o.json) {
        fmt::print("{}", io::critical_speed_json(config, options, r, request));
    } else {
        // With the SVG on stdout the report goes to stderr.
        fmt::print(plot_to_stdout ? stderr : stdout, "{}",
                   io::critical_speed_text(config, options, r, request));
    }
    if (auto note = io::critical_speed_note(r, request, units); !note.empty())
        fmt::print(stderr, "fr9dof: {}\n", note);
    if (!o.plot.empty() && !plot_to_stdout) fmt::print(stderr, "fr9dof: plot in {}\n", o.plot);
}

}  // namespace

void register_critical_speed_command(CLI::App& app) {
    auto o = std::make_shared<CriticalOptions>();
    CLI::App* cmd = app.add_subcommand(
        "critical-speed",
        "The lowest speed in a range at which a mode of the car becomes unstable (its damping\n"
        "ratio crosses zero), found by tracking the modes across speed and bisection");
    add_config_argument(*cmd, o->config);
    cmd->add_option("--from", o->request.from,
                    "lowest speed of the range, in the config's unit system (ft/s for US, m/s "
                    "for SI)")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--to", o->request.to, "highest speed of the range, in the config's unit system")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--tol", o->request.tolerance,
                    "width of the final bracket, in the config's unit system (default 0.01)")
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--steps", o->request.steps,
                    "least number of coarse speed steps, equal in log speed (default 100; at "
                    "least 100 per decade); a step is halved where the damping approaches zero "
                    "or the mode tracking needs it");
    add_formulation_option(*cmd, o->formulation);
    cmd->add_flag("--json", o->json, "print one JSON object on stdout");
    cmd->add_flag("--loci", o->request.loci, "with --json: add the tracked modes at every speed");
    add_output_option(*cmd, "--plot", o->plot,
                    "write an SVG plot of damping ratio and damped frequency against speed (- for "
                      "stdout; the report then goes to stderr)");
    cmd->callback([o] { run_critical_speed(*o); });
}

}  // namespace fr9dof::cli
