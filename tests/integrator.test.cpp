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

namespace {

// Closed forms for a power-law PSD S = c f^p (p != -1) on a log grid of ratio r:
//   exact integral over [a, b]:   c (b^(p+1) - a^(p+1)) / (p + 1)
//   trapezoid over one [f, r f]:  c f^(p+1) (r - 1)(1 + r^p) / 2
// so every interval's trapezoid is its exact integral times the same factor
//   tau(r, p) = (p + 1)(r - 1)(1 + r^p) / (2 (r^(p+1) - 1))      (cosh(ln r) for p = -2),
// and the trapezoid sum over a whole log grid is the exact integral times tau: the
// trapezoid error tau - 1 is known in closed form (positive: the rule overestimates a
// convex PSD).
double power_integral(double c, double p, double a, double b) {
    return c * (std::pow(b, p + 1) - std::pow(a, p + 1)) / (p + 1);
}
double trapezoid_factor(double r, double p) {
    return (p + 1) * (r - 1) * (1 + std::pow(r, p)) / (2 * (std::pow(r, p + 1) - 1));
}

// Tolerance of the closed-form checks below: 1e-12 relative. The trapezoid sums are exact
// but for rounding: log_grid's points are geometric to 1-2 ulp, which moves an interval of
// relative width r - 1 >= 0.06 by at most ~4 ulp / 0.06 ~ 1.5e-14 of its value; the
// psd values (pow) are within 1 ulp; a sum of at most 81 positive terms adds 81 ulp
// ~ 2e-14. Observed: below 1e-14. 1e-12 leaves a margin of 50 and is still 1e-9 of the
// smallest trapezoid error checked (tau - 1 = 1.7e-3), so it pins the error term itself.
constexpr double kClosedFormTol = 1e-12;

}  // namespace

TEST_CASE("trapezoid rule on f^-2 and f^-4 log grids: the closed-form error factor",
          "[integrator][analytic]") {
    const double c = 3.0, f1 = 0.1, fn = 20.0;
    const std::size_t n = 93;  // 40 points per decade over log10(200) = 2.3 decades
    const auto f = log_grid(f1, fn, n);
    const double r = std::pow(fn / f1, 1.0 / double(n - 1));
    for (const double p : {-2.0, -4.0}) {
        CAPTURE(p);
        std::vector<double> s;
        for (double x : f) s.push_back(c * std::pow(x, p));
        const double exact = power_integral(c, p, f1, fn);
        const double tau = trapezoid_factor(r, p);
        CHECK(tau > 1.0);
        const double trap = trapezoid_integral(f, s);
        CHECK(within_rel(trap, tau * exact, kClosedFormTol, 0.0));
        CHECK(within_rel(trapezoid_rms(f, s), std::sqrt(tau * exact), kClosedFormTol, 0.0));
        // The error itself, relative to the exact integral: tau - 1 (0.17 % for f^-2,
        // 0.55 % for f^-4 at 40 points per decade).
        CHECK(within_rel(trap / exact - 1, tau - 1, 1e-9, 0.0));
        if (p == -2.0) CHECK(within_rel(tau, std::cosh(std::log(r)), 1e-14, 0.0));
        // Fed point by point, the accumulator is trapezoid_integral bit for bit.
        TrapezoidAccumulator<1> acc;
        for (std::size_t k = 0; k < f.size(); ++k) acc.add(f[k], {s[k]});
        CHECK(acc.sums()[0] == trap);
        CHECK(acc.points() == n);
    }
}

TEST_CASE("band cut-off share between f_1/100 and 10 f_n of f^-2 and f^-4: closed form",
          "[integrator][analytic]") {
    // analyse_speed's definition (cutoff_share, outside_band_ranges): V_band on the band's
    // grid, V_out on [f_1/100, f_1] (41 points) and [f_n, 10 f_n] (21 points), trapezoids
    // throughout, the two outside ranges summed into one accumulator. Two columns at once,
    // S = f^-2 and S = 5 f^-4, as analyse_speed feeds its 16 columns.
    const double f1 = 0.1, fn = 20.0;
    const std::size_t nb = 93;
    const auto band_f = log_grid(f1, fn, nb);
    const std::array<double, 2> c = {1.0, 5.0}, p = {-2.0, -4.0};
    auto row = [&](double x) {
        return std::array<double, 2>{c[0] * std::pow(x, p[0]), c[1] * std::pow(x, p[1])};
    };
    TrapezoidAccumulator<2> band, outside;
    for (double x : band_f) band.add(x, row(x));
    const auto ranges = outside_band_ranges(f1, fn);
    CHECK(ranges[0].from_hz == f1 / 100);
    CHECK(ranges[0].to_hz == f1);
    CHECK(ranges[1].from_hz == fn);
    CHECK(ranges[1].to_hz == 10 * fn);
    for (const FrequencyRange& range : ranges) {
        outside.start_range();
        for (double x : log_grid(range.from_hz, range.to_hz, range.points)) outside.add(x, row(x));
    }
    CHECK(band.points() == nb);
    CHECK(outside.points() == 41 + 21);
    const double r_band = std::pow(fn / f1, 1.0 / double(nb - 1));
    const double r_below = std::pow(100.0, 1.0 / 40), r_above = std::pow(10.0, 1.0 / 20);
    for (int q = 0; q < 2; ++q) {
        CAPTURE(p[q]);
        const double S1 = c[q] * std::pow(f1, p[q]), Sn = c[q] * std::pow(fn, p[q]);
        // The power-law tails cut at f_1/100 and 10 f_n (integrator.hpp, cutoff_share).
        const double below = S1 * f1 * (1 - std::pow(100.0, -(p[q] + 1))) / (p[q] + 1);
        const double above = Sn * fn * (1 - std::pow(10.0, p[q] + 1)) / (-p[q] - 1);
        CHECK(within_rel(below, power_integral(c[q], p[q], f1 / 100, f1), 1e-14, 0.0));
        CHECK(within_rel(above, power_integral(c[q], p[q], fn, 10 * fn), 1e-14, 0.0));
        const double v_band = trapezoid_factor(r_band, p[q]) * power_integral(c[q], p[q], f1, fn);
        const double v_out =
            trapezoid_factor(r_below, p[q]) * below + trapezoid_factor(r_above, p[q]) * above;
        CHECK(within_rel(band.sums()[q], v_band, kClosedFormTol, 0.0));
        CHECK(within_rel(outside.sums()[q], v_out, kClosedFormTol, 0.0));
        const double share = cutoff_share(band.sums()[q], outside.sums()[q]);
        CHECK(within_rel(share, v_out / (v_band + v_out), kClosedFormTol, 0.0));
        // The band's own share, 1 - share, is small (0.99 % for f^-2, 1e-6 for f^-4):
        // held to the same relative tolerance.
        CHECK(within_rel(band.sums()[q] / (band.sums()[q] + outside.sums()[q]),
                         v_band / (v_band + v_out), kClosedFormTol, 0.0));
    }
    // No variance, no share.
    CHECK(cutoff_share(0.0, 0.0) == 0.0);
}

TEST_CASE("band_cutoff_share of a flat-then-f^-4 psd: the extrapolated tails in closed form",
          "[integrator][analytic]") {
    // S = 1 up to 10 Hz, (f/10)^-4 above, on log_grid(1, 100, 81) (40 points per decade,
    // 10 Hz a grid point). Fitted slopes: 0 at the bottom, -4 at the top, so the tails are
    // S_1 f_1 = 1 (the exact integral of S = 1 over [0, 1]) and S_n f_n / 3 = 1/300 (the
    // exact integral over [100, inf)); the band holds 9 (the flat part: the trapezoid rule
    // is exact) + tau(r, -4) 10/3 (1 - 1e-3). Tolerance kClosedFormTol as above (the fitted
    // slope adds ~1e-15).
    const auto f = log_grid(1.0, 100.0, 81);
    std::vector<double> s;
    for (double x : f) s.push_back(x <= 10.0 ? 1.0 : std::pow(x / 10.0, -4.0));
    const double r = std::pow(100.0, 1.0 / 80);
    const double band = 9.0 + trapezoid_factor(r, -4.0) * 10.0 / 3.0 * (1 - 1e-3);
    CHECK(within_rel(trapezoid_integral(f, s), band, kClosedFormTol, 0.0));
    const double tails = 1.0 + 1.0 / 300;
    CHECK(within_rel(band_cutoff_share(f, s), tails / (band + tails), kClosedFormTol, 0.0));
    CHECK(within_rel(band_cutoff_share(f, s), cutoff_share(band, tails), kClosedFormTol, 0.0));
}
