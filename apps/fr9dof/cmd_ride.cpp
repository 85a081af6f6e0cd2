// `fr9dof ride CONFIG [--speed V ...] [--json]`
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
#include "fr9dof/io/track.hpp"
#include "fr9dof/io/ride.hpp"

namespace fr9dof::cli {
namespace {

struct RideOptions {
    std::string config;
    std::vector<double> speeds;  // [config units]
    bool json = false;
};

void run_ride(const RideOptions& o) {
    const io::Study study = io::load_study(o.config);
    const UnitSystem units = study.unit_system;
    const std::vector<double> speeds =  // [m/s]
        o.speeds.empty() ? study.speeds : command_line_speeds(o.speeds, units, study.f_hz.size());
    if (speeds.empty()) throw CliError(data_error, o.config, "no speed to compute: give --speed");
    if (!quiet()) print_input_warnings(study);
    const std::vector<SpeedResult> results =
        analyse_speeds(study.vehicle, study.track, speeds, study.f_hz,
                       study.analysis, usable_cpus());
    const std::vector<ExtendedResponses> extended = io::compute_extended(study, results);
    if (!quiet()) {
        for (const SpeedResult& r : results)
            for (const Warning& w : io::effective_warnings(r))
                if (w.code == "unstable_speed" || w.code == "singular_frequency")
                    fmt::print(stderr, "fr9dof: warning: speed {:g} {}: {}\n",
                               io::speed_in_units(r.speed, units),
                               unit_label(Dimension::speed, units), w.message);
        // Once per kind: the ride band warning is the same at every speed.
        std::vector<std::string> seen;
        for (const ExtendedResponses& x : extended)
            for (const Warning& w : x.warnings) {
                bool dup = false;
                for (const auto& s : seen) dup = dup || s == w.code;
                if (dup) continue;
                seen.push_back(w.code);
                fmt::print(stderr, "fr9dof: warning: {}\n", w.message);
            }
    }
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
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("--speed", *speed_texts,
                    "speed in the config's unit system (ft/s for US, m/s for SI); repeat it or "
                    "give a comma-separated list; replaces the config's speeds")
        ->allow_extra_args(false);
    cmd->add_flag("--json", o->json,
                  "print the ride document (per speed, point and input: f_hz, acceleration_psd, "
                  "acceleration_rms, sperling_wz, iso2631_wd_rms; units stated)");
    cmd->callback([o, speed_texts] {
        o->speeds = parse_number_list("--speed", *speed_texts);
        run_ride(*o);
    });
}

}  // namespace fr9dof::cli
