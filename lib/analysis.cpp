// The forced response at one speed: grid loop, PSDs, RMS, warnings.
#include "fr9dof/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/stability.hpp"
#include "detail/eigen_view.hpp"

namespace fr9dof {

namespace {

using detail::as_eigen;

/// |z|^2 as re^2 + im^2: libstdc++'s std::norm squares std::abs (a square root per call).
inline double abs2(std::complex<double> z) { return z.real() * z.real() + z.imag() * z.imag(); }

std::string fmt_g(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// The response quantities of both inputs at a frequency from its solve and the temporal
// track PSDs there; false when Z(f) is singular.
bool spectra_at(const ResponseEvaluator& response, const TrackPsdParams& track, double speed,
                double cross_factor, const TransferPoint& tp, QuantityVector& qa,
                QuantityVector& qc, double& sa, double& sc) {
    sa = alignment_temporal_psd(track, speed, tp.f_hz);
    sc = crosslevel_temporal_psd(track, speed, tp.f_hz, cross_factor);
    if (tp.singular) return false;
    response.evaluate(tp.omega, tp.alignment, TrackInput::alignment, qa);
    response.evaluate(tp.omega, tp.crosslevel, TrackInput::crosslevel, qc);
    return true;
}

/// The PSD columns of one input: |q|^2 S for the 15 quantities (eq. 28) and S itself.
std::array<double, kSpectra> psd_row(const QuantityVector& q, double s) {
    std::array<double, kSpectra> p;
    for (int k = 0; k < kQuantities; ++k) p[k] = abs2(q(k)) * s;
    p[kTrackInputColumn] = s;
    return p;
}

/// Trapezoid sums of the PSD columns of both inputs over the points added, in their order
/// (trapezoid_integral's arithmetic), starting from `a`, `c`.
struct TrapezoidSums {
    std::array<double, kSpectra> a{}, c{};
    std::size_t points = 0;

    TrapezoidSums() = default;
    TrapezoidSums(const std::array<double, kSpectra>& a0, const std::array<double, kSpectra>& c0)
        : a(a0), c(c0) {}

    void add(double f, const std::array<double, kSpectra>& pa,
             const std::array<double, kSpectra>& pc) {
        if (points++ > 0) {
            const double half_df = 0.5 * (f - f_prev_);
            for (int q = 0; q < kSpectra; ++q) {
                a[q] += half_df * (pa_prev_[q] + pa[q]);
                c[q] += half_df * (pc_prev_[q] + pc[q]);
            }
        }
        f_prev_ = f;
        pa_prev_ = pa;
        pc_prev_ = pc;
    }

private:
    double f_prev_ = 0;
    std::array<double, kSpectra> pa_prev_{}, pc_prev_{};
};

// Variance of every column outside the band [f_1, f_n], evaluated with the model itself on
// two decades below and one decade above the band (not an extrapolation).
void outside_variance(const TransferSolver& solver, const ResponseEvaluator& response,
                      const TrackPsdParams& track, double speed, double cross_factor, double f1,
                      double fn, std::array<double, kSpectra>& out_a,
                      std::array<double, kSpectra>& out_c) {
    out_a.fill(0.0);
    out_c.fill(0.0);
    for (const auto& g : {log_grid(f1 / 100, f1, 41), log_grid(fn, 10 * fn, 21)}) {
        TrapezoidSums sums(out_a, out_c);  // the second range adds to the first
        QuantityVector qa, qc;
        for (const TransferPoint& tp : solver.solve(g)) {
            double sa, sc;
            if (spectra_at(response, track, speed, cross_factor, tp, qa, qc, sa, sc))
                sums.add(tp.f_hz, psd_row(qa, sa), psd_row(qc, sc));
        }
        out_a = sums.a;
        out_c = sums.c;
    }
}

/// RMS and cutoff shares from the trapezoid sums `band` over `points` valid frequencies.
void integrate(InputResponse& r, const std::vector<double>& f, std::size_t points,
               const std::array<double, kSpectra>& band,
               const std::array<double, kSpectra>& outside, const std::string& input_name,
               const AnalysisOptions& opt, std::vector<Warning>& warnings) {
    for (int q = 0; q < kSpectra; ++q) {
        if (points < 2) {
            r.rms[q] = std::numeric_limits<double>::quiet_NaN();
            r.cutoff_share[q] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        r.rms[q] = std::sqrt(band[q]);
        r.cutoff_share[q] = band[q] + outside[q] > 0 ? outside[q] / (band[q] + outside[q]) : 0.0;
    }
    // One warning per input naming every column whose band misses most of the variance.
    std::string names;
    double worst = 0;
    for (int q = 0; q < kSpectra; ++q)
        if (r.cutoff_share[q] > opt.band_cutoff_warning) {
            names += (names.empty() ? "" : ", ") + (q == kTrackInputColumn
                                                        ? std::string("track_input")
                                                        : std::string(quantity_names()[q]));
            worst = std::max(worst, r.cutoff_share[q]);
        }
    if (!names.empty())
        warnings.push_back({"band_cutoff",
                            input_name + ": up to " + fmt_g(100 * worst) +
                                " % of the variance of " + names + " between " +
                                fmt_g(f.front() / 100) + " and " + fmt_g(10 * f.back()) +
                                " Hz lies outside the band " + fmt_g(f.front()) + "-" +
                                fmt_g(f.back()) + " Hz: their rms values are band values",
                            std::numeric_limits<double>::quiet_NaN()});
}

}  // namespace

SpeedResult analyse_speed(const VehicleParams& car, const TrackPsdParams& track, double speed,
                          const std::vector<double>& f, const AnalysisOptions& opt) {
    SpeedResult r;
    analyse_speed(car, track, speed, f, opt, r);
    return r;
}

void analyse_speed(const VehicleParams& car, const TrackPsdParams& track, double speed,
                   const std::vector<double>& f, const AnalysisOptions& opt, SpeedResult& r) {
    {
        auto problems = track.problems();
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    validate_grid(f);
    r.speed = speed;
    r.model = build_model(car, speed, opt.model);  // validates car and speed
    r.f_hz = f;  // storage of an earlier result is reused from here on
    r.warnings.clear();
    r.stability = StabilityFlag{};
    const Eigen::Index n = Eigen::Index(f.size());
    const Corrections& cor = opt.model.corrections;
    const double cross_factor = cor.crosslevel_psd_two_pi ? 2.0 : 1.28;

    r.alignment.input = TrackInput::alignment;
    r.crosslevel.input = TrackInput::crosslevel;
    for (InputResponse* ir : {&r.alignment, &r.crosslevel}) {
        ir->transfer.resize(n, kQuantities);
        ir->psd.resize(n, kSpectra);
    }
    r.rcond.resize(f.size());

    const TransferSolver solver(r.model);
    const ResponseEvaluator response(r.model);
    std::size_t singular_count = 0;
    double worst_rcond = 1.0, worst_f = 0.0;
    TransferPoint block[kTransferBlock];
    QuantityVector qa, qc;  // out of the loop: std::complex zero-fills on construction
    TrapezoidSums band;
    for (Eigen::Index k = 0; k < n; ++k) {
        const double fk = f[std::size_t(k)];
        const auto lane = std::size_t(k) % kTransferBlock;
        if (lane == 0)
            solver.solve(f.data() + k,
                         std::min<std::size_t>(kTransferBlock, f.size() - std::size_t(k)), block);
        const TransferPoint& tp = block[lane];
        double sa, sc;
        const bool ok = spectra_at(response, track, speed, cross_factor, tp, qa, qc, sa, sc);
        r.rcond[std::size_t(k)] = tp.rcond;
        if (!ok) {
            ++singular_count;
            r.warnings.push_back({"singular_frequency",
                                  "system matrix singular at " + fmt_g(fk) +
                                      " Hz (reciprocal condition " + fmt_g(tp.rcond) +
                                      "): point left out of the psd tables and rms",
                                  fk});
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (InputResponse* ir : {&r.alignment, &r.crosslevel}) {
                as_eigen(ir->transfer).row(k).setConstant({nan, nan});
                as_eigen(ir->psd).row(k).setConstant(nan);
            }
            continue;
        }
        if (tp.rcond < worst_rcond) {
            worst_rcond = tp.rcond;
            worst_f = fk;
        }
        as_eigen(r.alignment.transfer).row(k) = as_eigen(qa).transpose();
        as_eigen(r.crosslevel.transfer).row(k) = as_eigen(qc).transpose();
        const std::array<double, kSpectra> pa = psd_row(qa, sa), pc = psd_row(qc, sc);
        for (int q = 0; q < kSpectra; ++q) {
            r.alignment.psd(k, q) = pa[q];
            r.crosslevel.psd(k, q) = pc[q];
        }
        band.add(fk, pa, pc);  // the trapezoid sums over the valid points
    }
    if (singular_count == 0 && worst_rcond < opt.ill_conditioned_rcond)
        r.warnings.push_back({"ill_conditioned",
                              "system matrix badly conditioned at " + fmt_g(worst_f) +
                                  " Hz (reciprocal condition " + fmt_g(worst_rcond) + ")",
                              worst_f});
    std::array<double, kSpectra> out_a{}, out_c{};
    outside_variance(solver, response, track, speed, cross_factor, f.front(), f.back(), out_a,
                     out_c);
    integrate(r.alignment, f, band.points, band.a, out_a, "alignment", opt, r.warnings);
    integrate(r.crosslevel, f, band.points, band.c, out_c, "crosslevel", opt, r.warnings);

    if (opt.check_stability) {
        r.stability = stability_flag(r.model);
        if (!r.stability.stable) {
            std::string modes;
            for (const auto& d : r.stability.unstable_modes)
                modes += (modes.empty() ? "" : "; ") + d;
            r.warnings.push_back({"unstable_speed",
                                  "the linear model is unstable at this speed (max Re(s) = " +
                                      fmt_g(r.stability.max_real_part) +
                                      " 1/s): the forced response is not valid" +
                                      (modes.empty() ? "" : ": " + modes),
                                  std::numeric_limits<double>::quiet_NaN()});
        }
    }
}

std::vector<SpeedResult> analyse_speeds(const VehicleParams& car, const TrackPsdParams& track,
                                        const std::vector<double>& speeds,
                                        const std::vector<double>& f, const AnalysisOptions& opt) {
    std::vector<SpeedResult> out;
    out.reserve(speeds.size());
    for (double v : speeds) out.push_back(analyse_speed(car, track, v, f, opt));
    return out;
}

}  // namespace fr9dof
