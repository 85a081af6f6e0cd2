// Tests of include/fr9dof/track_estimate.hpp (docs/model.md section 15): the synthesis's
// exact mean square, Welch's estimate of a known spectrum, and the fit of eqs. 15-16
// giving back the constants a profile was synthesized from.
#include "fr9dof/track_estimate.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "support/approx.hpp"

namespace {
using namespace fr9dof;
using fr9dof::test::within_rel;
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

TEST_CASE("a synthesized profile has the spectrum's integral as mean square, exactly",
          "[track_estimate]") {
    const TrackSpectra t(sample_track());
    const double ds = 0.25;
    const std::size_t n = 1u << 14;
    const auto y = synthesize_sampled_profile(&alignment_spatial_psd, t, {ds, n, 0.01, 10.0, 7});
    const double dW = kTwoPi / (double(n) * ds);
    double expected = 0, ms = 0;
    for (std::size_t k = 1; k < n / 2; ++k)
        if (k * dW >= 0.01 && k * dW <= 10.0) expected += alignment_spatial_psd(t, k * dW) * dW;
    for (double v : y) ms += v * v / double(n);
    CHECK(within_rel(ms, expected, 1e-12, 0.0));
    // Seeded: the same seed gives the same profile, another seed another one.
    CHECK(synthesize_sampled_profile(&alignment_spatial_psd, t, {ds, n, 0.01, 10.0, 7}) == y);
    CHECK(synthesize_sampled_profile(&alignment_spatial_psd, t, {ds, n, 0.01, 10.0, 8}) != y);
}

TEST_CASE("a profile synthesized from known constants gives them back within the estimator's "
          "statistical error",
          "[track_estimate]") {
    // The sample track (SI: AX = 3.365e-8 m rad, OMGC = 0.8245 rad/m; APHI = 3.622e-7
    // rad^3/m, OMGS = 0.4396 rad/m) synthesized at ds = 0.25 m over 2^17 samples (32.8 km),
    // band 0.005-12 rad/m. Welch: L = 2048 (512 m), 50 % overlap, K = 127 segments, relative
    // ordinate error 0.0911 (Welch's rho(1/2) = (1/6)^2 for Hann; nu = 241 degrees of freedom). Fit band 0.05-5 rad/m (bins 4 to
    // 407). The fitted constants must lie within 3 standard errors of the true ones (the
    // standard errors from the log-chi^2 variance and the Hann neighbour correlation),
    // for each of three seeds; the alignment table itself is within 4 ordinate errors of
    // eq. 15 at every bin of the fit band once averaged over 8 neighbouring bins.
    const TrackPsdParams truth = sample_track();
    const TrackSpectra t(truth);
    const double ds = 0.25;
    const std::size_t n = 1u << 17;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        INFO("seed " << seed);
        const auto ya = synthesize_sampled_profile(&alignment_spatial_psd, t, {ds, n, 0.005, 12.0, seed});
        const auto yc =
            synthesize_sampled_profile(&crosslevel_spatial_psd, t, {ds, n, 0.005, 12.0, seed + 100});
        WelchOptions opt;
        opt.segment_length = 2048;
        const PsdEstimate ea = welch_psd(ya, ds, opt);
        const PsdEstimate ec = welch_psd(yc, ds, opt);
        CHECK(ea.segments == 127);
        CHECK(within_rel(ea.relative_error, 0.09115, 1e-3, 0.0));
        const SpectrumFit fa = fit_alignment(ea, 0.05, 5.0);
        const SpectrumFit fc = fit_crosslevel(ec, fa.rolloff, 0.05, 5.0, fa.rolloff_rel_error);
        CHECK(std::abs(std::log(fa.constant / truth.alignment_constant)) <
              3 * fa.constant_rel_error);
        CHECK(std::abs(std::log(fa.rolloff / truth.rolloff_frequency)) < 3 * fa.rolloff_rel_error);
        CHECK(std::abs(std::log(fc.constant / truth.crosslevel_constant)) <
              3 * fc.constant_rel_error);
        CHECK(std::abs(std::log(fc.rolloff / truth.crosslevel_rolloff)) <
              3 * fc.rolloff_rel_error);
        // The standard errors are those of this record: a few per cent.
        CHECK(fa.constant_rel_error < 0.05);
        CHECK(fa.rolloff_rel_error < 0.05);
        // The fit's error: the rms log residual is at most the scatter of a log-chi^2 with
        // nu dof, sqrt(psi'(nu/2)) = 0.091 (a Gaussian track's). A spectral-representation
        // profile has exact amplitudes, only random phases: its ordinates scatter less
        // (measured 0.026-0.027), so the standard errors above are conservative for it.
        CHECK(fa.rms_log_residual < 0.1);
        CHECK(fc.rms_log_residual < 0.1);
        INFO("seed " << seed << ": AX " << fa.constant << " (" << fa.constant_rel_error
                     << "), OMGC " << fa.rolloff << " (" << fa.rolloff_rel_error << "), APHI "
                     << fc.constant << " (" << fc.constant_rel_error << "), OMGS " << fc.rolloff
                     << " (" << fc.rolloff_rel_error << "), residuals " << fa.rms_log_residual
                     << " " << fc.rms_log_residual);
        for (std::size_t k = 0; k + 8 <= ea.omega.size(); k += 8) {
            if (ea.omega[k] < 0.05 || ea.omega[k + 7] > 5.0) continue;
            double est = 0, exact = 0;
            for (std::size_t j = k; j < k + 8; ++j) {
                est += ea.psd[j];
                exact += alignment_spatial_psd(truth, ea.omega[j]);
            }
            CHECK(std::abs(est / exact - 1) < 4 * ea.relative_error * ea.neighbour_inflation /
                                                  std::sqrt(8.0));
        }
    }
}
