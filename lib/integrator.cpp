// RMS by the trapezoid rule over the grid (listing 00262000-00270000), and a band check.
#include "fr9dof/integrator.hpp"

#include <cmath>

#include "fr9dof/error.hpp"

namespace fr9dof {

double trapezoid_integral(const std::vector<double>& f, const std::vector<double>& s) {
    FR9DOF_CHECK(f.size() == s.size(), "trapezoid_integral: grid and psd sizes differ");
    FR9DOF_CHECK(f.size() >= 2, "trapezoid_integral: needs at least 2 points");
    TrapezoidAccumulator<1> sum;
    for (std::size_t k = 0; k < f.size(); ++k) sum.add(f[k], {s[k]});
    return sum.sums()[0];
}

double trapezoid_rms(const std::vector<double>& f, const std::vector<double>& s) {
    return std::sqrt(trapezoid_integral(f, s));
}

double band_cutoff_share(const std::vector<double>& f, const std::vector<double>& s) {
    const std::size_t n = f.size();
    const double band = trapezoid_integral(f, s);
    // Log-log slope between the end point and the first point at least 1.5x away.
    auto slope = [&](std::size_t a, bool low) -> double {
        std::size_t b = a;
        if (low) {
            while (b + 1 < n && f[b] < 1.5 * f[a]) ++b;
        } else {
            while (b > 0 && f[b] > f[a] / 1.5) --b;
        }
        if (b == a || !(s[a] > 0) || !(s[b] > 0)) return std::nan("");
        return std::log(s[b] / s[a]) / std::log(f[b] / f[a]);
    };
    double tails = 0;
    if (s.front() > 0) {
        const double p = slope(0, true);
        if (std::isnan(p)) tails += s.front() * f.front();            // flat, 2 points only
        else if (p > -1) tails += s.front() * f.front() / (p + 1);
        else return 1.0;                                               // unbounded below f_1
    }
    if (s.back() > 0) {
        const double p = slope(n - 1, false);
        if (std::isnan(p)) tails += s.back() * f.back();               // as f^-2
        else if (p < -1) tails += s.back() * f.back() / (-p - 1);
        else return 1.0;                                               // unbounded above f_n
    }
    return cutoff_share(band, tails);
}

}  // namespace fr9dof
