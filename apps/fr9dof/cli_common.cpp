// Command-line overrides shared by run, modes and critical-speed (cli.hpp).
#include <cmath>
#include <fmt/core.h>

#include "cli.hpp"
#include "input_detail.hpp"

namespace fr9dof::cli {

ModelOptions model_options_with_override(const RunConfig& config, const std::string& formulation) {
    if (formulation.empty()) return config.analysis.model;
    ModelOptions o = ModelOptions::for_formulation(formulation == "fr9dof" ? Formulation::fr9dof
                                                                           : Formulation::corrected);
    o.gravity = config.analysis.model.gravity;  // a property of the study, not the formulation
    return o;
}

std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system,
                                        std::size_t frequencies) {
    if (speeds.size() > detail::kMaxSpeeds)
        throw CliError(usage, "--speed",
                       fmt::format("{} speeds, more than the limit of {}", speeds.size(),
                                   detail::kMaxSpeeds));
    if (frequencies > 0)
        if (auto m = detail::check_evaluation_count(speeds.size(), frequencies); !m.empty())
            throw CliError(usage, "--speed", m);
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
