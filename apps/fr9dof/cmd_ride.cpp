// `fr9dof ride CONFIG [--speed V ...] [--formulation fr9dof|corrected] [--json]`
//
// Ride at the car body points: per speed and point the body-fixed lateral acceleration RMS,
// Sperling's Wz and the ISO 2631-1 Wd-weighted RMS for alignment, crosslevel and the two
// combined (the config's "ride" object: body points, coherence; docs/cli.md). A table on
// stdout, or with --json the ride document of io/ride.hpp. No physics and no serialisation
// here: the library computes, the I/O library writes.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/console.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/io/ride.hpp"

namespace fr9dof::cli {
namespace {

struct RideOptions {
    std::string config;
    std::vector<double> speeds;  // [config units]
    std::string formulation;
    bool json = false;
};

void run_ride(const RideOptions& o) {
    io::Study study = io::load_study(o.config);
    study.analysis.model = io::model_options_with_override(study, o.formulation);  // as run
    const UnitSystem units = study.unit_system;
    const std::vector<double> speeds =  // [m/s]
        o.speeds.empty() ? study.speeds : command_line_speeds(o.speeds, units, study.f_hz.size());
    if (speeds.empty()) throw CliError(data_error, o.config, "no speed to compute: give --speed");
    // The body points' memory at the speeds asked for (a config's own are checked on reading).
    if (auto m = io::check_evaluation_count(speeds.size(), study.f_hz.size(),
                                            study.ride ? study.ride->body_points.size() : 0);
        !m.empty())
        throw CliError(usage, "--speed", m);
    if (!quiet()) print_input_warnings(study);
    const std::vector<SpeedResult> results = io::analyse_study(study, speeds, usable_cpus());
    const std::vector<ExtendedResponses> extended = io::compute_extended(study, results);
    if (!quiet())
        for (const auto& m : io::ride_console_messages(results, extended, units))
            fmt::print(stderr, "fr9dof: {}\n", m);
    fmt::print("{}", o.json ? io::ride_json(study, extended) : io::render_ride_text(study, extended));
}

}  // namespace

void register_ride_command(CLI::App& app) {
    auto o = std::make_shared<RideOptions>();
    auto speed_texts = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "ride",
        "Ride at the car body points: lateral acceleration RMS, Sperling's Wz and the ISO\n"
        "2631-1 Wd-weighted RMS for alignment, crosslevel and combined (docs/cli.md)");
    add_config_argument(*cmd, o->config);
    add_speeds_option(*cmd, *speed_texts);
    add_formulation_option(*cmd, o->formulation);
    cmd->add_flag("--json", o->json,
                  "print the ride document (per speed, point and input: f_hz, acceleration_psd, "
                  "acceleration_rms, sperling_wz, iso2631_wd_rms; units stated)");
    cmd->callback([o, speed_texts] {
        o->speeds = parse_number_list("--speed", *speed_texts);
        run_ride(*o);
    });
}

}  // namespace fr9dof::cli
