// `fr9dof modes CONFIG [--speed V ...] [--formulation fr9dof|corrected] [--json] [--shapes]`
//
// The modes of the car at each speed of the config (or of --speed, in the config's unit
// system): natural and damped frequency [Hz], damping ratio, stability and a description
// in words (fr9dof/stability.hpp, docs/stability.md). A table on stdout, or with --json
// one JSON object. No physics here: the library computes, this file prints.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/stability.hpp"

namespace fr9dof::cli {
namespace {

struct ModesOptions {
    std::string config;
    std::vector<double> speeds;  // [config units]
    std::string formulation;
    bool json = false;
    bool shapes = false;
};

std::string dominant_text(const Mode& m) {
    std::string text;
    for (const ModeComponent& c : m.dominant) {
        if (!text.empty()) text += ", ";
        text += fmt::format("{} {:.2f} at {:.0f} deg", dof_names()[static_cast<std::size_t>(c.dof)],
                            c.amplitude, c.phase_deg);
    }
    return text;
}

void run_modes(const ModesOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem units = config.unit_system;
    const std::string speed_unit(unit_label(Dimension::speed, units));
    const std::string length_unit(unit_label(Dimension::length, units));
    const ModelOptions options = io::model_options_with_override(config, o.formulation);

    const std::vector<double> speeds =  // [m/s]
        o.speeds.empty() ? config.speeds : command_line_speeds(o.speeds, units);
    if (speeds.empty()) {
        throw CliError(data_error, o.config, "no speed to compute: give --speed");
    }
    print_input_warnings(config);

    const double length_scale = mode_length_scale(config.vehicle);
    std::string text = fmt::format(
        "fr9dof modes: {}{}formulation {}\n"
        "shapes: lateral DOFs divided by the semi gauge a = {:.4g} {}; amplitude relative to "
        "the largest component, phase in deg\n",
        config.label, config.label.empty() ? "" : ", ", to_string(options.formulation),
        from_si(length_scale, Dimension::length, units), length_unit);

    std::vector<io::ModesAtSpeed> all;
    for (double v : speeds) {
        io::ModesAtSpeed s = io::modes_at_speed(config, options, v);
        text += fmt::format(
            "\nspeed {:g} {}{}: {}, max Re(s) = {:.4g} 1/s; kinematic frequency "
            "{:.4g} Hz (rigid truck), {:.4g} Hz (wheelset)\n",
            io::speed_in_units(v, units), speed_unit,
            units == UnitSystem::SI ? std::string() : fmt::format(" ({:.6g} m/s)", v),
            s.stable ? "stable" : "UNSTABLE", s.max_real_part, s.truck_kinematic_hz,
            s.wheelset_kinematic_hz);
        text += fmt::format("  {:>2}  {:>9}  {:>9}  {:>8}  {:>10}  {:>10}  {:<6}  {}\n", "#",
                            "f_n [Hz]", "f_d [Hz]", "damping", "Re(s) 1/s", "Im(s) 1/s", "stable",
                            "description");
        int index = 0;
        for (const Mode& m : s.modes) {
            text += fmt::format(
                "  {:>2}  {:>9.4f}  {:>9.4f}  {:>8.4f}  {:>10.4g}  {:>10.4g}  {:<6}  {}\n", ++index,
                m.natural_frequency_hz, m.damped_frequency_hz, m.damping_ratio, m.eigenvalue.real(),
                m.eigenvalue.imag(), m.stable ? "yes" : "NO", m.description);
            if (o.shapes) text += fmt::format("  {:>2}  {}\n", "", dominant_text(m));
        }
        if (!s.stable) {
            fmt::print(stderr,
                       "fr9dof: note: speed {:g} {}: the car is unstable (a mode has a damping "
                       "ratio <= 0); a forced response at this speed is not a stationary "
                       "response\n",
                       io::speed_in_units(v, units), speed_unit);
        }
        all.push_back(std::move(s));
    }
    if (o.json) {
        fmt::print("{}", io::modes_json(config, options, all));
    } else {
        fmt::print("{}", text);
    }
}

}  // namespace

void register_modes_command(CLI::App& app) {
    auto o = std::make_shared<ModesOptions>();
    auto speed_texts = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "modes",
        "Eigenvalues and modes of the car at each speed: natural and damped frequency, damping\n"
        "ratio, stability and a description of each mode (docs/stability.md)");
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("--speed", *speed_texts,
                    "speed in the config's unit system (ft/s for US, m/s for SI); repeat it or "
                    "give a comma-separated list; replaces the config's speeds")
        ->allow_extra_args(false);
    cmd->add_option("--formulation", o->formulation,
                    "override the config's formulation (resets the corrections to its defaults)")
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
    cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
    cmd->add_flag("--shapes", o->shapes,
                  "print the dominant components of each mode shape under its row");
    cmd->callback([o, speed_texts] {
        o->speeds = parse_number_list("--speed", *speed_texts);  // "40,,60", "0x10": 64
        run_modes(*o);
    });
}

}  // namespace fr9dof::cli
