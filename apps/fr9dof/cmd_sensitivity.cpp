// `fr9dof sensitivity CONFIG [--speed V ...] [--parameters p1,p2,...] [--quantities q1,...]
//  [--from V1 --to V2] [--formulation fr9dof|corrected] [--json] [-o OUTDIR]`: the exact
// derivatives of every rms of the run and of the critical speed with respect to chosen
// parameters (fr9dof/sensitivity.hpp, docs/cli.md "sensitivity"), as a table of
// elasticities or one JSON object on stdout, and with -o the tornado plots.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/sensitivity.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct SensitivityArgs {
    std::string config;
    std::vector<std::string> speed_texts;
    std::vector<std::string> parameters;
    std::vector<std::string> quantities;
    double from = kNaN, to = kNaN;  // [config units]
    std::string formulation;
    bool json = false;
    bool extended = false;
    std::string output;
    bool force = false;
};

void run_sensitivity(const SensitivityArgs& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem s = config.unit_system;
    const ModelOptions mo = io::model_options_with_override(config, o.formulation);
    io::SensitivityRequest request;
    request.parameters = o.parameters;
    request.extended = o.extended;
    (void)io::sensitivity_parameters_of(
        o.parameters.empty() ? io::default_sensitivity_parameters() : o.parameters);  // before the work
    if (!o.speed_texts.empty())
        request.speeds = command_line_speeds(parse_number_list("--speed", o.speed_texts), s,
                                             config.f_hz.size());
    const std::vector<int> quantities = io::tornado_quantities(o.quantities);
    if (!std::isnan(o.from) || !std::isnan(o.to)) {
        io::CriticalSpeedRequest cr{o.from, o.to, 0.01, 100, false};
        if (std::isnan(cr.from)) cr.from = from_si(request.critical_from, Dimension::speed, s);
        if (std::isnan(cr.to)) cr.to = from_si(request.critical_to, Dimension::speed, s);
        io::check_critical_speed_request(cr, s);
        request.critical_from = to_si(cr.from, Dimension::speed, s);
        request.critical_to = to_si(cr.to, Dimension::speed, s);
    }
    const auto print = [&](const io::SensitivityStudy& result) {
        fmt::print("{}", o.json ? io::sensitivity_json(config, result)
                                : io::sensitivity_text(config, result));
        if (quiet()) return;
        for (const auto& m : io::sensitivity_console_messages(result, request, s))
            fmt::print(stderr, "fr9dof: {}\n", m);
    };
    if (o.output.empty()) {
        print_input_warnings(config);
        print(io::compute_sensitivity(config, mo, request));
        return;
    }
    // The folder is checked and locked before the work, filled and swapped in after it.
    io::OutputFolder folder =
        output_folder(fs::path(o.output), {fs::path(o.config), config.source}, o.force);
    print_input_warnings(config);
    const io::SensitivityStudy result = io::compute_sensitivity(config, mo, request);
    folder.write(io::render_sensitivity_outputs(config, result, quantities));
    folder.commit();
    print(result);
    if (!quiet()) fmt::print(stderr, "fr9dof: sensitivity: written to {}\n", o.output);
}

}  // namespace

void register_sensitivity_command(CLI::App& app) {
    auto o = std::make_shared<SensitivityArgs>();
    CLI::App* cmd = app.add_subcommand(
        "sensitivity",
        "Exact derivatives of every rms and of the critical speed with respect to chosen\n"
        "parameters, and their elasticities (docs/cli.md)");
    add_config_argument(*cmd, o->config);
    add_speeds_option(*cmd, o->speed_texts);
    cmd->add_option("--parameters", o->parameters,
                    "comma-separated parameter paths of the config (car_body/mass, "
                    "front_suspension/lateral_stiffness, track/alignment_constant, creep/scale, "
                    "speed, ...); default the suspension, car_body/mass and creep/scale")
        ->delimiter(',');
    cmd->add_option("--quantities", o->quantities,
                    "comma-separated rms names for the tornado plots (default all 15)")
        ->delimiter(',');
    cmd->add_option("--from", o->from,
                    "lowest speed of the critical-speed search, config units (default 1 m/s)")
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--to", o->to,
                    "highest speed of the critical-speed search, config units (default 300 m/s)")
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    add_formulation_option(*cmd, o->formulation);
    cmd->add_flag("--extended", o->extended,
                  "also the derivatives of every extended rms and expected maximum, L/V, and "
                  "Wz and a_w at the body points (the config's \"ride\" options)");
    cmd->add_flag("--json", o->json, "print one JSON object (docs/cli.md) instead of the table");
    cmd->add_option("-o,--output", o->output,
                    "output folder: tornado plots, sensitivity.json and sensitivity.txt");
    cmd->add_flag("--force", o->force, "replace an output folder holding other files");
    cmd->callback([o] { run_sensitivity(*o); });
}

}  // namespace fr9dof::cli
