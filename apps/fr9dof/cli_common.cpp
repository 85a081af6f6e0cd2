// Command-line values shared by run, modes and critical-speed (cli.hpp).
#include <fmt/core.h>

#include <cmath>
#include <cstdio>

#include "cli.hpp"

namespace fr9dof::cli {

std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system,
                                        std::size_t frequencies) {
    if (speeds.size() > io::kMaxSpeeds)
        throw CliError(usage, "--speed",
                       fmt::format("{} speeds, more than the limit of {}", speeds.size(),
                                   io::kMaxSpeeds));
    if (frequencies > 0)
        if (auto m = io::check_evaluation_count(speeds.size(), frequencies); !m.empty())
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

void print_input_warnings(const io::Study& study) {
    if (quiet()) return;
    for (const auto& w : study.warnings) fmt::print(stderr, "fr9dof: warning: {}\n", w);
}

}  // namespace fr9dof::cli
