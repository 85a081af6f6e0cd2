// The forced response at one speed: grid loop, PSDs, RMS, warnings.
#include "fr9dof/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/integrator.hpp"
#include "fr9dof/stability.hpp"
#include "detail/analysis_work.hpp"
#include "detail/certified_solve.hpp"
#include "detail/eigen_view.hpp"
#include "detail/parallel.hpp"
#include "detail/text.hpp"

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
bool spectra_at(const ResponseEvaluator& response, const TrackSpectra& track, double speed,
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

/// Trapezoid sums of one input's PSD columns (integrator.hpp).
using ColumnSums = TrapezoidAccumulator<kSpectra>;

// Variance of every column outside the band [f_1, f_n], evaluated with the model itself on
// outside_band_ranges (two decades below and one decade above the band; not an
// extrapolation): V_out of cutoff_share. The fused lane case (certified_solve.hpp): only the
// singular flag is read here, never rcond, so the guard certifies at its threshold.
void outside_variance(const TransferSolver& solver, const detail::FusedPlan& plan,
                      const TrackSpectra& track, double speed, double cross_factor, double f1,
                      double fn, ColumnSums& out_a, ColumnSums& out_c) {
    for (const FrequencyRange& range : outside_band_ranges(f1, fn)) {
        out_a.start_range();  // the second range adds to the first
        out_c.start_range();
        const std::vector<double> grid = log_grid(range.from_hz, range.to_hz, range.points);
        const std::size_t n = grid.size();
        std::vector<double> sa(n), sc(n), rcond(n);
        std::vector<unsigned char> singular(n);
        for (std::size_t k = 0; k < n; ++k) {
            sa[k] = alignment_temporal_psd(track, speed, grid[k]);
            sc[k] = crosslevel_temporal_psd(track, speed, grid[k], cross_factor);
            // Outside a table with an `error` tail the spectrum is undefined: no variance.
            if (std::isnan(sa[k])) sa[k] = 0;
            if (std::isnan(sc[k])) sc[k] = 0;
        }
        detail::solve_fused(solver, plan, grid.data(), sa.data(), sc.data(), n, rcond.data(),
                            singular.data(), out_a, out_c);
    }
}

// outside_variance through TransferPoints and ResponseEvaluator: the same bits
// (SpeedWork::fused = false, for tests and benchmarks).
void outside_variance_scalar(const TransferSolver& solver, const ResponseEvaluator& response,
                             const TrackSpectra& track, double speed, double cross_factor,
                             double f1, double fn, ColumnSums& out_a, ColumnSums& out_c) {
    for (const FrequencyRange& range : outside_band_ranges(f1, fn)) {
        out_a.start_range();
        out_c.start_range();
        QuantityVector qa, qc;
        const std::vector<double> grid = log_grid(range.from_hz, range.to_hz, range.points);
        std::vector<TransferPoint> points(grid.size());
        detail::solve_certified(solver, grid.data(), grid.size(),
                                detail::plan_kernel(solver.model(), kSingularRcond),
                                points.data());
        for (const TransferPoint& tp : points) {
            double sa, sc;
            if (spectra_at(response, track, speed, cross_factor, tp, qa, qc, sa, sc)) {
                if (std::isnan(sa)) sa = 0;
                if (std::isnan(sc)) sc = 0;
                out_a.add(tp.f_hz, psd_row(qa, sa));
                out_c.add(tp.f_hz, psd_row(qc, sc));
            }
        }
    }
}

/// RMS and cutoff shares (integrator.hpp) from the trapezoid sums over the band's valid
/// frequencies and over the ranges outside it.
void integrate(InputResponse& r, double speed, const std::vector<double>& f,
               const ColumnSums& band, const ColumnSums& outside, const AnalysisOptions& opt,
               std::vector<Warning>& warnings) {
    const std::string input_name = r.input == TrackInput::alignment ? "alignment" : "crosslevel";
    for (int q = 0; q < kSpectra; ++q) {
        if (band.points() < 2) {
            r.rms[q] = std::numeric_limits<double>::quiet_NaN();
            r.cutoff_share[q] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        r.rms[q] = band.rms(std::size_t(q));
        r.cutoff_share[q] = cutoff_share(band.sums()[q], outside.sums()[q]);
    }
    // One warning per input naming every column whose band misses most of the variance.
    std::string names;
    double worst = 0;
    // The responses only: the track input's 1/Omega^2 spectrum is band-limited by
    // definition, and saying so at every run tells nothing.
    for (int q = 0; q < kQuantities; ++q)
        if (r.cutoff_share[q] > opt.band_cutoff_warning) {
            names += (names.empty() ? "" : ", ") + std::string(quantity_names()[q]);
            worst = std::max(worst, r.cutoff_share[q]);
        }
    if (!names.empty())
        warnings.push_back({"band_cutoff",
                            input_name + ": up to " + fmt_g(100 * worst) +
                                " % of the variance of " + names + " between " +
                                fmt_g(f.front() / 100) + " and " + fmt_g(10 * f.back()) +
                                " Hz lies outside the band " + fmt_g(f.front()) + "-" +
                                fmt_g(f.back()) + " Hz: their rms values are band values",
                            std::numeric_limits<double>::quiet_NaN(), r.input, speed});
}

}  // namespace

std::vector<ParameterProblem> AnalysisOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (!(band_cutoff_warning >= 0 && band_cutoff_warning <= 1))
        problems.push_back({"band_cutoff_warning", band_cutoff_warning,
                            "must be a share between 0 and 1 (1: never warn)"});
    if (!(ill_conditioned_rcond >= 0 && ill_conditioned_rcond <= 1))
        problems.push_back({"ill_conditioned_rcond", ill_conditioned_rcond,
                            "must be a reciprocal condition between 0 and 1"});
    for (auto& p : model.problems()) {
        p.field = "model." + p.field;
        problems.push_back(std::move(p));
    }
    return problems;
}

SpeedResult analyse_speed(const VehicleParams& car, const TrackSpectra& track, double speed,
                          const std::vector<double>& f, const AnalysisOptions& opt) {
    SpeedResult r;
    analyse_speed(car, track, speed, f, opt, r);
    return r;
}

void analyse_speed(const VehicleParams& car, const TrackSpectra& track, double speed,
                   const std::vector<double>& f, const AnalysisOptions& opt, SpeedResult& r) {
    detail::analyse_speed_work(car, track, speed, f, opt, r, detail::SpeedWork{});
}

namespace detail {

void analyse_speed_work(const VehicleParams& car, const TrackSpectra& track, double speed,
                        const std::vector<double>& f, const AnalysisOptions& opt,
                        SpeedResult& r, const SpeedWork& work) {
    {
        auto problems = track.problems();
        for (auto& p : opt.problems()) problems.push_back(std::move(p));
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    validate_grid(f);
    // A table must define the spectrum over the band's spatial frequencies 2 pi f / V.
    for (const bool crosslevel : {false, true}) {  // the alignment table's problems first
        if (!(std::isfinite(speed) && speed > 0)) break;  // build_model reports the speed
        std::vector<ParameterProblem> problems;
        for (const TableGap& g : table_coverage_gaps(track, {speed}, f))
            if (g.crosslevel == crosslevel) {
                const PsdTable& table = crosslevel ? *track.crosslevel : *track.alignment;
                problems.push_back(
                    {g.table(), g.omega,
                     "spatial frequency 2 pi f / V = " + detail::number_text(g.omega) +
                         " rad/m (f = " + detail::number_text(g.f_hz) + " Hz at V = " +
                         detail::number_text(speed) + " m/s) is outside the table [" +
                         detail::number_text(table.omega.front()) + ", " +
                         detail::number_text(table.omega.back()) +
                         "] rad/m and its tail rule there is error: widen the table or give a "
                         "power-law tail"});
            }
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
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
    const bool tables = work.tables;
    for (InputResponse* ir : {&r.alignment, &r.crosslevel}) {
        ir->transfer.resize(tables ? n : 0, kQuantities);
        ir->psd.resize(tables ? n : 0, kSpectra);
    }
    r.rcond.resize(tables ? f.size() : 0);
    // The rcond that decides something here: the singular flag and the ill-conditioned
    // warning (its threshold when that is finite); certified points need no estimate.
    double certify = 0;
    if (work.certify_guard) {
        certify = std::max(kSingularRcond, opt.ill_conditioned_rcond);  // NaN: the first
        if (!std::isfinite(certify)) certify = 0;
    }

    const TransferSolver solver(r.model);
    const detail::FusedPlan plan = detail::plan_fused(r.model, certify);
    std::size_t singular_count = 0;
    double worst_rcond = 1.0, worst_f = 0.0;
    ColumnSums band_a, band_c;  // the trapezoid sums over the valid points of the band
    // A singular point: its warning (in frequency order), the point left out.
    auto singular_point = [&](double fk, double rcond) {
        ++singular_count;
        r.warnings.push_back({"singular_frequency",
                              "system matrix singular at " + fmt_g(fk) +
                                  " Hz (reciprocal condition " + fmt_g(rcond) +
                                  "): point left out of the psd tables and rms",
                              fk, std::nullopt, speed});
    };
    const bool fused = !tables && work.fused;
    if (fused) {
        // The fused lane case: quantities, PSD rows and trapezoid sums in the kernel's lanes.
        constexpr std::size_t chunk = detail::kFusedChunk;
        double sa[chunk], sc[chunk], rc[chunk];
        unsigned char singular[chunk];
        for (std::size_t k0 = 0; k0 < f.size(); k0 += chunk) {
            const std::size_t m = std::min(chunk, f.size() - k0);
            for (std::size_t l = 0; l < m; ++l) {
                sa[l] = alignment_temporal_psd(track, speed, f[k0 + l]);
                sc[l] = crosslevel_temporal_psd(track, speed, f[k0 + l], cross_factor);
            }
            detail::solve_fused(solver, plan, f.data() + k0, sa, sc, m, rc, singular, band_a,
                                band_c);
            for (std::size_t l = 0; l < m; ++l) {
                if (singular[l]) {
                    singular_point(f[k0 + l], rc[l]);
                } else if (rc[l] < worst_rcond) {
                    worst_rcond = rc[l];
                    worst_f = f[k0 + l];
                }
            }
        }
    }
    const ResponseEvaluator response(r.model);
    TransferPoint block[kTransferBlock];
    QuantityVector qa, qc;  // out of the loop: std::complex zero-fills on construction
    for (Eigen::Index k = 0; !fused && k < n; ++k) {
        const double fk = f[std::size_t(k)];
        const auto lane = std::size_t(k) % kTransferBlock;
        if (lane == 0)
            solve_certified(solver, f.data() + k,
                            std::min<std::size_t>(kTransferBlock, f.size() - std::size_t(k)),
                            plan.kernel, block);
        const TransferPoint& tp = block[lane];
        double sa, sc;
        const bool ok = spectra_at(response, track, speed, cross_factor, tp, qa, qc, sa, sc);
        if (tables) r.rcond[std::size_t(k)] = tp.rcond;
        if (!ok) {
            singular_point(fk, tp.rcond);
            const double nan = std::numeric_limits<double>::quiet_NaN();
            if (tables)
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
        const std::array<double, kSpectra> pa = psd_row(qa, sa), pc = psd_row(qc, sc);
        if (tables) {
            as_eigen(r.alignment.transfer).row(k) = as_eigen(qa).transpose();
            as_eigen(r.crosslevel.transfer).row(k) = as_eigen(qc).transpose();
            for (int q = 0; q < kSpectra; ++q) {
                r.alignment.psd(k, q) = pa[q];
                r.crosslevel.psd(k, q) = pc[q];
            }
        }
        band_a.add(fk, pa);
        band_c.add(fk, pc);
    }
    if (singular_count == 0 && worst_rcond < opt.ill_conditioned_rcond)
        r.warnings.push_back({"ill_conditioned",
                              "system matrix badly conditioned at " + fmt_g(worst_f) +
                                  " Hz (reciprocal condition " + fmt_g(worst_rcond) + ")",
                              worst_f, std::nullopt, speed});
    ColumnSums out_a, out_c;
    // Only the singular flag is read there, never rcond: certified at its threshold.
    const detail::FusedPlan outside{detail::plan_kernel(r.model, kSingularRcond), plan.response};
    if (work.fused)
        outside_variance(solver, outside, track, speed, cross_factor, f.front(), f.back(), out_a,
                         out_c);
    else
        outside_variance_scalar(solver, response, track, speed, cross_factor, f.front(),
                                f.back(), out_a, out_c);
    integrate(r.alignment, speed, f, band_a, out_a, opt, r.warnings);
    integrate(r.crosslevel, speed, f, band_c, out_c, opt, r.warnings);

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
                                  std::numeric_limits<double>::quiet_NaN(), std::nullopt, speed});
        }
    }
}

}  // namespace detail

std::vector<SpeedResult> analyse_speeds(const VehicleParams& car, const TrackSpectra& track,
                                        const std::vector<double>& speeds,
                                        const std::vector<double>& f, const AnalysisOptions& opt) {
    std::vector<SpeedResult> out;
    out.reserve(speeds.size());
    for (double v : speeds) out.push_back(analyse_speed(car, track, v, f, opt));
    return out;
}

std::vector<SpeedResult> analyse_speeds(const VehicleParams& car, const TrackSpectra& track,
                                        const std::vector<double>& speeds,
                                        const std::vector<double>& f, const AnalysisOptions& opt,
                                        unsigned threads) {
    if (threads == 1 || speeds.size() <= 1) return analyse_speeds(car, track, speeds, f, opt);
    std::vector<SpeedResult> out(speeds.size());
    detail::parallel_for(speeds.size(), threads,
                         [&](std::size_t i) { analyse_speed(car, track, speeds[i], f, opt, out[i]); });
    return out;
}

}  // namespace fr9dof
