// Tests of include/fr9dof/statistics.hpp against closed forms and independent arithmetic.
#include "fr9dof/statistics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

namespace {
using namespace fr9dof;
using fr9dof::test::within_rel;
using C = std::complex<double>;
}  // namespace

TEST_CASE("combined inputs: independent, partly and fully correlated", "[statistics]") {
    const C ha(1.5, -2.0), hc(-0.4, 0.7);  // |ha|^2 = 6.25, |hc|^2 = 0.65
    const double gaa = 2.0, gcc = 3.0;
    // gamma = 0: the PSDs add.
    CHECK(within_rel(combined_psd(ha, hc, gaa, gcc, 0.0), 6.25 * 2.0 + 0.65 * 3.0, 1e-15, 0.0));
    // gamma = 0.5: + 2 Re(conj(ha) hc) 0.5 sqrt(6); conj(ha) hc = (1.5 + 2j)(-0.4 + 0.7j)
    // = -0.6 - 1.4 + (1.05 - 0.8) j = -2.0 + 0.25 j.
    CHECK(within_rel(combined_psd(ha, hc, gaa, gcc, 0.5),
                     6.25 * 2.0 + 0.65 * 3.0 + 2 * (-2.0) * 0.5 * std::sqrt(6.0), 1e-15, 0.0));
    // gamma = -1: |ha sqrt(gaa) - hc sqrt(gcc)|^2.
    CHECK(within_rel(combined_psd(ha, hc, gaa, gcc, -1.0),
                     std::norm(ha * std::sqrt(gaa) - hc * std::sqrt(gcc)), 1e-14, 0.0));
    CHECK(within_rel(combined_psd(ha, hc, gaa, gcc, 1.0),
                     std::norm(ha * std::sqrt(gaa) + hc * std::sqrt(gcc)), 1e-14, 0.0));
    CHECK_THROWS_AS(combined_psd(ha, hc, gaa, gcc, 1.5), InvalidParameter);
    CHECK_THROWS_AS(combined_psd(ha, hc, -1.0, gcc, 0.0), InvalidParameter);
}

TEST_CASE("spectral moments and peaks of a flat band: closed forms", "[statistics]") {
    // G = G0 on [f1, f2]: m0 = G0 (f2 - f1), m1 = G0 (f2^2 - f1^2)/2, m2 = G0 (f2^3 - f1^3)/3,
    // m4 = G0 (f2^5 - f1^5)/5. The trapezoid on 20001 points: error of order (df)^2 f^(n-2),
    // below 1e-8 relative here.
    const double g0 = 0.25, f1 = 0.5, f2 = 20.0;
    std::vector<double> f, g;
    for (int k = 0; k <= 20000; ++k) {
        f.push_back(f1 + (f2 - f1) * k / 20000.0);
        g.push_back(g0);
    }
    const SpectralMoments m = spectral_moments(f, g.data());
    CHECK(within_rel(m.m0, g0 * (f2 - f1), 1e-12, 0.0));
    CHECK(within_rel(m.m1, g0 * (f2 * f2 - f1 * f1) / 2, 1e-12, 0.0));
    CHECK(within_rel(m.m2, g0 * (std::pow(f2, 3) - std::pow(f1, 3)) / 3, 1e-8, 0.0));
    CHECK(within_rel(m.m4, g0 * (std::pow(f2, 5) - std::pow(f1, 5)) / 5, 1e-8, 0.0));

    // One hour: nu0 T crossings, Davenport's k.
    const PeakStatistics p = peak_statistics(m, 3600.0);
    const double nu0 = std::sqrt((std::pow(f2, 3) - std::pow(f1, 3)) / 3 / (f2 - f1));
    CHECK(within_rel(p.zero_upcrossing_rate_hz, nu0, 1e-8, 0.0));
    const double r = std::sqrt(2 * std::log(nu0 * 3600.0));
    CHECK(within_rel(p.peak_factor, r + 0.5772156649 / r, 1e-8, 0.0));
    CHECK(within_rel(p.expected_maximum, p.peak_factor * std::sqrt(g0 * (f2 - f1)), 1e-12, 0.0));
    CHECK(p.valid);
    // A record too short for the asymptotic formula says so.
    CHECK_FALSE(peak_statistics(m, 0.01).valid);
}

TEST_CASE("a narrow band crosses zero at its own frequency", "[statistics]") {
    // A PSD of width 0.002 Hz at 3 Hz: nu0 -> 3 Hz, Vanmarcke's bandwidth -> 0.
    std::vector<double> f, g;
    for (int k = 0; k <= 200; ++k) {
        f.push_back(2.999 + 0.002 * k / 200.0);
        g.push_back(1.0);
    }
    const PeakStatistics p = peak_statistics(spectral_moments(f, g.data()), 600.0);
    CHECK(within_rel(p.zero_upcrossing_rate_hz, 3.0, 1e-6, 0.0));
    CHECK(p.bandwidth < 1e-3);
}

TEST_CASE("the sample car: crossing rate of the front truck's lateral displacement lies in the "
          "band of its PSD",
          "[statistics]") {
    // A property on the real model: nu0 between the grid's ends, and k sigma above sigma.
    const auto grid = fr9dof_grid(0.1, 40, 20.0);
    const SpeedResult r =
        analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()), 12.192, grid, AnalysisOptions{});
    const SpectralMoments m = spectral_moments(r.f_hz, r.alignment.psd.col(0).data());
    CHECK(within_rel(std::sqrt(m.m0), r.alignment.rms[0], 1e-12, 0.0));  // the same trapezoid
    const PeakStatistics p = peak_statistics(m, 3600.0);
    CHECK(p.zero_upcrossing_rate_hz > grid.front());
    CHECK(p.zero_upcrossing_rate_hz < grid.back());
    CHECK(p.expected_maximum > 3 * p.rms);
}
