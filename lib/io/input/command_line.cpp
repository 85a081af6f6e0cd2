// Values a program takes from its command line rather than from a config, checked by the
// config's rules (io/study.hpp speeds_to_si).
#include <fmt/core.h>

#include <cmath>
#include <string>
#include <vector>

#include "fr9dof/io/error.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io {

std::vector<double> speeds_to_si(const std::vector<double>& speeds, UnitSystem system,
                                 std::size_t frequencies, const std::string& where) {
    if (speeds.size() > kMaxSpeeds)
        throw IoError(usage, where,
                      fmt::format("{} speeds, more than the limit of {}", speeds.size(),
                                  kMaxSpeeds));
    if (frequencies > 0)
        if (auto m = check_evaluation_count(speeds.size(), frequencies); !m.empty())
            throw IoError(usage, where, m);
    std::vector<double> out;
    out.reserve(speeds.size());
    for (double v : speeds) {
        if (!std::isfinite(v) || v <= 0)
            throw IoError(usage, where,
                          fmt::format("speed {:g} {} must be > 0", v,
                                      unit_label(Dimension::speed, system)));
        const double si = to_si(v, Dimension::speed, system);
        if (auto m = check_speed_range(si, system); !m.empty()) throw IoError(usage, where, m);
        out.push_back(si);
    }
    return out;
}

}  // namespace fr9dof::io
