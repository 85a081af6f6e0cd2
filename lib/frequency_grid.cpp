#include "fr9dof/frequency_grid.hpp"

#include <cmath>
#include <string>

#include "fr9dof/error.hpp"

namespace fr9dof {

namespace {
void fail(const char* field, double v, const std::string& rule) {
    throw InvalidParameter({{field, v, rule}});
}
// Arguments of log_grid and linear_grid: 0 < f0 < f1, 2 <= n <= the point limit.
void check_range(double f0, double f1, std::size_t n) {
    if (!std::isfinite(f0) || !(f0 > 0)) fail("frequency_grid/from_hz", f0, "must be > 0");
    if (!std::isfinite(f1) || !(f1 > f0)) fail("frequency_grid/to_hz", f1, "must be finite and > from_hz");
    if (n < 2 || n > kMaxFrequencyPoints)
        fail("frequency_grid/points", double(n),
             "must be between 2 and " + std::to_string(kMaxFrequencyPoints));
}
}  // namespace

std::vector<double> fr9dof_grid(double fstart, int ppd, double fstop, std::size_t max_points) {
    std::vector<ParameterProblem> p;
    if (!std::isfinite(fstart) || !(fstart > 0)) p.push_back({"frequency_grid/fstart_hz", fstart, "must be > 0"});
    if (ppd < 1) p.push_back({"frequency_grid/points_per_decade", double(ppd), "must be >= 1"});
    if (!std::isfinite(fstop) || !(fstop > fstart))
        p.push_back({"frequency_grid/fstop_hz", fstop, "must be finite and > fstart_hz"});
    if (!p.empty()) throw InvalidParameter(std::move(p));
    // Point count known in closed form: ppd + 1 points in the first decade, then steps of
    // 10^(0.5/ppd) up to the first point above fstop (listing 00133000-00146000).
    const double decade_end = fstart * 10.0;
    std::size_t needed = std::size_t(ppd) + 1;
    if (fstop >= decade_end)
        needed += std::size_t(std::floor(2.0 * ppd * std::log10(fstop / decade_end))) + 1;
    if (needed > max_points)
        fail("frequency_grid", double(needed),
             "needs more than the limit of " + std::to_string(max_points) + " frequency points");
    std::vector<double> f;
    f.reserve(needed + 1);
    f.push_back(fstart);
    // Repeated multiplication, as the original (DO 101 / DO 102).
    const double step1 = std::pow(10.0, 1.0 / ppd);
    for (int k = 1; k <= ppd; ++k) f.push_back(f.back() * step1);
    // The test FR(IWN) > FSTOP only starts after the first decade: FR9DOF always keeps
    // the whole first decade.
    const double step2 = std::pow(10.0, 0.5 / ppd);
    while (f.back() <= fstop) {
        if (f.size() >= max_points)
            fail("frequency_grid", double(f.size() + 1),
                 "needs more than the limit of " + std::to_string(max_points) + " frequency points");
        f.push_back(f.back() * step2);
    }
    return f;
}

std::vector<double> log_grid(double f0, double f1, std::size_t n) {
    check_range(f0, f1, n);
    std::vector<double> f(n);
    const double r = std::log(f1 / f0);
    for (std::size_t k = 0; k < n; ++k) f[k] = f0 * std::exp(r * double(k) / double(n - 1));
    f.back() = f1;
    return f;
}

std::vector<double> linear_grid(double f0, double f1, std::size_t n) {
    check_range(f0, f1, n);
    std::vector<double> f(n);
    for (std::size_t k = 0; k < n; ++k) f[k] = f0 + (f1 - f0) * double(k) / double(n - 1);
    f.back() = f1;
    return f;
}

void validate_grid(const std::vector<double>& f) {
    std::vector<ParameterProblem> p;
    if (f.size() < 2) p.push_back({"frequency_grid", double(f.size()), "needs at least 2 points"});
    if (f.size() > kMaxFrequencyPoints)
        p.push_back({"frequency_grid", double(f.size()),
                     "has more than the limit of " + std::to_string(kMaxFrequencyPoints) + " points"});
    for (std::size_t k = 0; k < f.size() && p.size() < 20; ++k) {
        // The JSON pointer is built only for a point that breaks a rule (this runs per call).
        auto where = [k] { return "frequency_grid/" + std::to_string(k); };
        if (!std::isfinite(f[k]) || !(f[k] > 0))
            p.push_back({where(), f[k], "must be a finite frequency > 0"});
        else if (k > 0 && !(f[k] > f[k - 1]))
            p.push_back({where(), f[k], "must be greater than the previous point"});
    }
    if (!p.empty()) throw InvalidParameter(std::move(p));
}

}  // namespace fr9dof
