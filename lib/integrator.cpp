// RMS by the trapezoid rule over the grid (listing 00262000-00270000), and a band check.
#include "fr9dof/integrator.hpp"

#include <cmath>

#include "fr9dof/error.hpp"

namespace fr9dof {

double trapezoid_integral(const std::vector<double>& f, const std::vector<double>& s) {
    FR9DOF_CHECK(f.size() == s.size(), "trapezoid_integral: grid and psd sizes differ");
    FR9DOF_CHECK(f.size() >= 2, "trapezoid_integral: needs at least 2 points");
    double sum = 0;
    for (std::size_t k = 1; k < f.size(); ++k) sum += 0.5 * (f[k] - f[k - 1]) * (s[k - 1] + s[k]);
    return sum;
}

double trapezoid_rms(const std::vector<double>& f, const std::vector<double>& s) {
    return std::sqrt(trapezoid_integral(f, s));
}

double band_cutoff_share(const std::vector<double>& f, const std::vector<double>& s) {
    const double band = trapezoid_integral(f, s);
    const double tails = s.front() * f.front() + s.back() * f.back();
    const double total = band + tails;
    if (!(total > 0)) return 0.0;
    return tails / total;
}

}  // namespace fr9dof
