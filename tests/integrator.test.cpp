// The trapezoid integration against analytical integrals.
#include <catch2/catch.hpp>
#include <cmath>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::within_rel;

TEST_CASE("trapezoid rule is exact for a linear psd", "[integrator]") {
    const std::vector<double> f = {0.1, 0.5, 1.7, 2.0, 9.0};
    std::vector<double> s;
    for (double x : f) s.push_back(3.0 + 2.0 * x);
    // integral of 3 + 2 f from 0.1 to 9 = 3 (8.9) + (81 - 0.01)
    CHECK(within_rel(trapezoid_integral(f, s), 3 * 8.9 + 80.99, 1e-14, 0.0));
    CHECK(within_rel(trapezoid_rms(f, s), std::sqrt(3 * 8.9 + 80.99), 1e-14, 0.0));
}

TEST_CASE("variance of a white-noise driven oscillator: S0 / (4 k c)", "[integrator][analytic]") {
    // x'' m + c x' + k x = w(t), one-sided force PSD S0 [N^2/Hz]:
    // var x = int_0^inf S0 |H(2 pi f)|^2 df = S0 / (4 k c)  (closed form).
    const double m = 2.0, k = 800.0, c = 6.0, S0 = 1.5;
    const auto f = log_grid(1e-4, 1e4, 200001);
    std::vector<double> s(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double w = 2 * M_PI * f[i];
        s[i] = S0 / (std::pow(k - m * w * w, 2) + std::pow(c * w, 2));
    }
    CHECK(within_rel(trapezoid_integral(f, s), S0 / (4 * k * c), 1e-4, 0.0));
    // The tails outside 1e-4..1e4 Hz hold almost nothing:
    CHECK(band_cutoff_share(f, s) < 1e-5);
}

TEST_CASE("alignment track rms over a band against its closed form", "[integrator][analytic][track]") {
    // int_{f1}^{f2} 2 pi A V / (w^2 (1 + w^2/a^2)) df, a = V Omega_c, w = 2 pi f
    //   = A V [ -1/w - atan(w/a)/a ]_{w1}^{w2}
    const auto t = sample_track();
    const double V = 12.192;
    const double a = V * t.rolloff_frequency;
    auto F = [&](double w) { return t.alignment_constant * V * (-1.0 / w - std::atan(w / a) / a); };
    const double f1 = 0.1, f2 = 20.0;
    const double exact = F(2 * M_PI * f2) - F(2 * M_PI * f1);
    const auto f = log_grid(f1, f2, 20001);
    std::vector<double> s;
    for (double x : f) s.push_back(alignment_temporal_psd(t, V, x));
    CHECK(within_rel(trapezoid_integral(f, s), exact, 1e-6, 0.0));
    // FR9DOF's own grid gives the printed RMS(10) = 0.253E-02 ft to the printed digits.
    const auto g = fr9dof_grid(0.1, 40, 20);
    std::vector<double> sg;
    for (double x : g) sg.push_back(alignment_temporal_psd(t, V, x));
    CHECK(within_rel(trapezoid_rms(g, sg) / us::foot_m, 2.53e-3, 2.0e-3, 0.0));
}

TEST_CASE("band cut-off share: power-law tails, unbounded ones flagged", "[integrator]") {
    // Flat at the bottom (tail S1 f1 / (0 + 1) = 1), f^-3 at the top (tail Sn fn / 2 = 1/64).
    const std::vector<double> f = {1, 1.5, 2, 4, 8, 16};
    const std::vector<double> s = {1, 1, 1, 0.125, 0.015625, 0.001953125};
    const double band = 0.5 + 0.5 + 1.125 + 0.28125 + 0.0703125;
    CHECK(within_rel(trapezoid_integral(f, s), band, 1e-15, 0.0));
    CHECK(within_rel(band_cutoff_share(f, s), (1 + 1.0 / 64) / (band + 1 + 1.0 / 64), 1e-12, 0.0));
    // A psd rising toward 0 Hz as f^-2 (the alignment track itself): unbounded below.
    std::vector<double> s2;
    for (double x : f) s2.push_back(1.0 / (x * x));
    CHECK(band_cutoff_share(f, s2) == 1.0);
    // Flat at the top: unbounded above.
    CHECK(band_cutoff_share({1.0, 1.5, 2.0}, {1.0, 1.0, 1.0}) == 1.0);
}
