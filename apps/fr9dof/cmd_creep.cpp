// `fr9dof creep CONFIG [--json]`: where the config's creep coefficients F11..F33 come from
// (the four numbers, the manual's eqs. 9-12 or Kalker's linear theory), the contact ellipse
// (semi-axes, aspect ratio, G) and the four coefficients in the config's units, beside the
// manual's eqs. 9-12 at the car's static wheel load. Computes no response.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli.hpp"

namespace fr9dof::cli {

void register_creep_command(CLI::App& app) {
    struct Options {
        std::string config;
        bool json = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "creep", "Show the creep coefficients of a config and the wheel/rail contact they come from");
    add_config_argument(*cmd, o->config);
    cmd->add_flag("--json", o->json, "print one JSON object on stdout");
    cmd->callback([o] {
        const io::Study study = io::load_study(o->config);
        print_input_warnings(study);
        fmt::print("{}", o->json ? io::creep_json(study) : io::creep_text(study));
    });
}

}  // namespace fr9dof::cli
