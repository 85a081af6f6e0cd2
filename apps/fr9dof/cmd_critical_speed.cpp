// `fr9dof critical-speed CONFIG --from V1 --to V2 [--tol T] [--steps N]
//                        [--formulation fr9dof|corrected] [--json] [--loci] [--plot FILE.svg]`
//
// The lowest speed in [V1, V2] (config units) at which a mode's damping ratio crosses
// zero (fr9dof::critical_speed, docs/stability.md), the mode that goes unstable, and with
// --plot the SVG of the tracked modes (io::render_critical_speed_svg): damping ratio and damped frequency
// against speed. With --json exactly one JSON object goes to stdout.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/plot.hpp"
#include "fr9dof/stability.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct CriticalOptions {
    std::string config;
    double from = kNaN;  // [config units]
    double to = kNaN;    // [config units]
    double tol = 0.01;   // [config units]
    int steps = 100;
    std::string formulation;
    bool json = false;
    bool loci = false;
    std::string plot;
};

/// Speed [m/s] -> config units, 12 significant digits (results_json.cpp).
constexpr auto in_units = io::speed_in_units;

// ---------------------------------------------------------------------------------------

void run_critical_speed(const CriticalOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem units = config.unit_system;
    const std::string unit(unit_label(Dimension::speed, units));
    const ModelOptions options = io::model_options_with_override(config, o.formulation);

    if (!std::isfinite(o.from) || o.from <= 0)
        throw CliError(usage, "--from", fmt::format("speed {:g} {} must be > 0", o.from, unit));
    if (!std::isfinite(o.to) || o.to <= o.from)
        throw CliError(usage, "--to",
                       fmt::format("speed {:g} {} must be greater than --from {:g} {}", o.to, unit,
                                   o.from, unit));
    if (!std::isfinite(o.tol) || o.tol <= 0)
        throw CliError(usage, "--tol", fmt::format("tolerance {:g} {} must be > 0", o.tol, unit));
    if (o.steps < 1 || o.steps > 100000)
        throw CliError(usage, "--steps", fmt::format("{} must be in 1 .. 100000", o.steps));
    // The plausible speed range bounds the coarse scan's step (at most 1000 m/s / steps)
    // and keeps the eigenvalue problem within the model's validity.
    if (auto m = io::check_speed_range(to_si(o.from, Dimension::speed, units), units); !m.empty())
        throw CliError(usage, "--from", m);
    if (auto m = io::check_speed_range(to_si(o.to, Dimension::speed, units), units); !m.empty())
        throw CliError(usage, "--to", m);
    if (!o.plot.empty()) {
        // Before the computation: never over an input, and into a folder that exists.
        io::refuse_output_is_input(o.plot, {fs::path(o.config), config.source});
        std::error_code ec;
        const fs::path dir = fs::path(o.plot).parent_path();
        if (!dir.empty() && !fs::is_directory(dir, ec))
            throw CliError(cant_create, o.plot,
                           fmt::format("cannot create file: the folder {} does not exist",
                                       dir.string()));
        if (fs::is_directory(o.plot, ec))
            throw CliError(cant_create, o.plot, "is a folder; --plot needs a file name");
    }
    print_input_warnings(config);

    // Progress on a terminal (as sweep): the scan speed, at most 5 updates a second.
    const bool show_progress = !quiet() && ::isatty(STDERR_FILENO) == 1;
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    CriticalSpeedProgress progress;
    if (show_progress) {
        progress = [&](double v, double, double, int evaluations) {
            const auto now = std::chrono::steady_clock::now();
            if (now - last < std::chrono::milliseconds(200)) return;
            last = now;
            fmt::print(stderr, "\rcritical-speed: scan at {:.6g} of {:g} .. {:g} {}, {} eigenvalue problems\x1b[K",
                       in_units(v, units), o.from, o.to, unit, evaluations);
            std::fflush(stderr);
        };
    }
    CriticalSpeedOptions search;
    search.model = options;
    search.tolerance_m_per_s = to_si(o.tol, Dimension::speed, units);
    search.coarse_steps = o.steps;
    search.progress = progress;
    const CriticalSpeedResult r = critical_speed(config.vehicle, to_si(o.from, Dimension::speed, units),
                                                 to_si(o.to, Dimension::speed, units), search);
    if (show_progress) fmt::print(stderr, "\r\x1b[K");

    const std::string formulation(to_string(options.formulation));
    io::CriticalSpeedRequest request;
    request.from = o.from;
    request.to = o.to;
    request.tolerance = o.tol;
    request.steps = o.steps;
    request.loci = o.loci;
    if (!o.plot.empty())
        write_output_file(o.plot, io::render_critical_speed_svg(config, options, r, request));

    if (o.json) {
        fmt::print("{}", io::critical_speed_json(config, options, r, request));
    } else {
        fmt::print(
            "fr9dof critical-speed: {}{}formulation {}, {:g} .. {:g} {}, tolerance {:g} {}\n",
            config.label, config.label.empty() ? "" : ", ", formulation, o.from, o.to, unit, o.tol,
            unit);
        switch (r.status) {
            case CriticalSpeedStatus::found:
                fmt::print("critical speed: {:.6g} {} ({:.6g} m/s), bracket {:.6g} .. {:.6g} {}\n",
                           in_units(*r.critical_speed, units), unit, *r.critical_speed,
                           in_units(r.bracket_low, units), in_units(r.bracket_high, units), unit);
                fmt::print("unstable mode: {}, {:.4g} Hz\n", r.mode->description,
                           r.mode->damped_frequency_hz);
                break;
            case CriticalSpeedStatus::none_in_range:
                fmt::print("critical speed: none in the range (stable from {:g} to {:g} {})\n",
                           o.from, o.to, unit);
                break;
            case CriticalSpeedStatus::unstable_at_start:
                fmt::print("critical speed: below the range, already unstable at {:g} {}\n", o.from,
                           unit);
                fmt::print("least damped mode there: {}, {:.4g} Hz, damping ratio {:.4g}\n",
                           r.mode->description, r.mode->damped_frequency_hz, r.mode->damping_ratio);
                break;
        }
        fmt::print("{} eigenvalue problems, {} tracked modes, worst tracking MAC {:.3f}\n",
                   r.evaluations, r.loci.size(), r.min_tracking_mac);
    }
    if (r.status == CriticalSpeedStatus::unstable_at_start) {
        fmt::print(stderr,
                   "fr9dof: note: the car is already unstable at --from {:g} {}; lower --from to "
                   "find the critical speed\n",
                   o.from, unit);
    }
    if (!o.plot.empty()) fmt::print(stderr, "fr9dof: plot in {}\n", o.plot);
}

}  // namespace

void register_critical_speed_command(CLI::App& app) {
    auto o = std::make_shared<CriticalOptions>();
    CLI::App* cmd = app.add_subcommand(
        "critical-speed",
        "The lowest speed in a range at which a mode of the car becomes unstable (its damping\n"
        "ratio crosses zero), found by tracking the modes across speed and bisection");
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("--from", o->from,
                    "lowest speed of the range, in the config's unit system (ft/s for US, m/s "
                    "for SI)")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--to", o->to, "highest speed of the range, in the config's unit system")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--tol", o->tol,
                    "width of the final bracket, in the config's unit system (default 0.01)")
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--steps", o->steps,
                    "least number of coarse speed steps, equal in log speed (default 100; at "
                    "least 100 per decade); a step is halved where the damping approaches zero "
                    "or the mode tracking needs it");
    cmd->add_option("--formulation", o->formulation,
                    "override the config's formulation (resets the corrections to its defaults)")
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
    cmd->add_flag("--json", o->json, "print one JSON object on stdout");
    cmd->add_flag("--loci", o->loci, "with --json: add the tracked modes at every speed");
    cmd->add_option("--plot", o->plot,
                    "write an SVG plot of damping ratio and damped frequency against speed");
    cmd->callback([o] { run_critical_speed(*o); });
}

}  // namespace fr9dof::cli
