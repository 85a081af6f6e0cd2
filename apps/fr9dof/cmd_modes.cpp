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
#include "fr9dof/io/console.hpp"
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

void run_modes(const ModesOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem units = config.unit_system;
    const ModelOptions options = io::model_options_with_override(config, o.formulation);

    const std::vector<double> speeds =  // [m/s]
        o.speeds.empty() ? config.speeds : command_line_speeds(o.speeds, units);
    if (speeds.empty()) {
        throw CliError(data_error, o.config, "no speed to compute: give --speed");
    }
    print_input_warnings(config);

    std::vector<io::ModesAtSpeed> all;
    for (double v : speeds) {
        all.push_back(io::modes_at_speed(config, options, v));
        if (const std::string note = io::modes_unstable_note(all.back(), units); !note.empty())
            fmt::print(stderr, "fr9dof: {}\n", note);
    }
    if (o.json) {
        fmt::print("{}", io::modes_json(config, options, all));
    } else {
        fmt::print("{}", io::modes_table(config, options, all, o.shapes));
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
    add_config_argument(*cmd, o->config);
    add_speeds_option(*cmd, *speed_texts);
    add_formulation_option(*cmd, o->formulation);
    cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
    cmd->add_flag("--shapes", o->shapes,
                  "print the dominant components of each mode shape under its row");
    cmd->callback([o, speed_texts] {
        o->speeds = parse_number_list("--speed", *speed_texts);  // "40,,60", "0x10": 64
        run_modes(*o);
    });
}

}  // namespace fr9dof::cli
