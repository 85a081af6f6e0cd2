// Command-line overrides shared by run, modes and critical-speed (cli.hpp).
#include <cmath>
#include <fmt/core.h>

#include "cli.hpp"

namespace fr9dof::cli {

ModelOptions model_options_with_override(const RunConfig& config, const std::string& formulation) {
    if (formulation.empty()) return config.analysis.model;
    ModelOptions o = ModelOptions::for_formulation(formulation == "fr9dof" ? Formulation::fr9dof
                                                                           : Formulation::corrected);
    o.gravity = config.analysis.model.gravity;  // a property of the study, not the formulation
    return o;
}

std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system) {
    std::vector<double> out;
    out.reserve(speeds.size());
    for (double v : speeds) {
        if (!std::isfinite(v) || v <= 0)
            throw CliError(usage, "--speed",
                           fmt::format("speed {:g} {} must be > 0", v,
                                       unit_label(Dimension::speed, system)));
        out.push_back(to_si(v, Dimension::speed, system));
    }
    return out;
}

}  // namespace fr9dof::cli
