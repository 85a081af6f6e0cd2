// Extended responses from a SpeedResult (include/fr9dof/extended_response.hpp,
// docs/model.md sec. 13).
#include "fr9dof/extended_response.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "fr9dof/creep.hpp"
#include "fr9dof/suspension.hpp"
#include "fr9dof/transfer.hpp"
#include "detail/text.hpp"

namespace fr9dof {

namespace {


std::string g4(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

inline double abs2(std::complex<double> z) { return z.real() * z.real() + z.imag() * z.imag(); }

// Moments over the finite points (singular frequencies left out, neighbours joined: the
// same trapezoid as the RMS of analyse_speed).
SpectralMoments finite_moments(const std::vector<double>& f, const double* g) {
    SpectralMoments m;
    bool have = false;
    double f0 = 0, g0 = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        if (std::isnan(g[k])) continue;  // a singular frequency (warned about by the analysis)
        FR9DOF_CHECK(std::isfinite(g[k]), "a response PSD overflowed at " +
                                              detail::number_text(f[k]) + " Hz");
        const double f1 = f[k], g1 = g[k];
        if (have) {
            const double h = 0.5 * (f1 - f0);
            m.m0 += h * (g0 + g1);
            m.m1 += h * (f0 * g0 + f1 * g1);
            m.m2 += h * (f0 * f0 * g0 + f1 * f1 * g1);
            m.m4 += h * (f0 * f0 * f0 * f0 * g0 + f1 * f1 * f1 * f1 * g1);
        }
        have = true;
        f0 = f1;
        g0 = g1;
    }
    return m;
}

/// The relative change of nu_0 = sqrt(m2 / m0) if the PSD went on beyond the grid's top as
/// the power law through its last point and the point an octave below (G ~ f^-p: tails
/// G f^{n+1} / (p - n - 1) of m_n); inf where p <= 3 (m2's tail diverges); 0 when the
/// column has no spectrum at the top or m0 is 0.
double upcrossing_tail_change(const std::vector<double>& f, const double* g) {
    const std::size_t n = f.size();
    if (n < 3) return 0;
    const std::size_t top = n - 1;
    std::size_t low = top;
    while (low > 0 && f[low] > 0.5 * f[top]) --low;
    if (low == top || !(g[top] > 0) || !(g[low] > 0) || !std::isfinite(g[top]) || !std::isfinite(g[low]))
        return 0;
    const SpectralMoments mo = finite_moments(f, g);
    if (!(mo.m0 > 0 && mo.m2 > 0)) return 0;
    const double p = -std::log(g[top] / g[low]) / std::log(f[top] / f[low]);
    if (!(p > 3)) return std::numeric_limits<double>::infinity();
    const double ft = f[top], gt = g[top];
    const double t0 = gt * ft / (p - 1), t2 = gt * ft * ft * ft / (p - 3);
    return std::sqrt((mo.m2 + t2) / (mo.m2) * mo.m0 / (mo.m0 + t0)) - 1;
}

}  // namespace

std::vector<BodyPoint> default_body_points(const VehicleParams& car) {
    return {{"floor_front", car.front_truck_distance, -car.cg_height},
            {"floor_mid", 0.0, -car.cg_height},
            {"floor_rear", -car.rear_truck_distance, -car.cg_height}};
}

std::vector<ParameterProblem> ExtendedOptions::problems() const {
    std::vector<ParameterProblem> p;
    if (!(coherence >= -1.0 && coherence <= 1.0))
        p.push_back({"coherence", coherence, "must be in [-1, 1]"});
    if (!(std::isfinite(peak_duration_s) && peak_duration_s > 0))
        p.push_back({"peak_duration_s", peak_duration_s, "must be finite and > 0"});
    if (!(std::isfinite(peak_distance) && peak_distance >= 0))
        p.push_back({"peak_distance", peak_distance, "must be finite and >= 0 (0: use the duration)"});
    for (const BodyPoint& b : body_points) {
        // Within kBodyPointReach of the c.g.: farther, the point's acceleration PSDs
        // (|p H|^2 omega^4 G) overflow, and a ride index or rms would come out wrong or 0.
        const char* reach = "must be finite and within 1e6 m (1000 km) of the body c.g.: a "
                            "point farther is on no car, and its PSDs would overflow";
        if (!(std::abs(b.distance_ahead) <= kBodyPointReachM))
            p.push_back({"body_points/" + b.name + "/distance_ahead", b.distance_ahead, reach});
        if (!(std::abs(b.height_above_cg) <= kBodyPointReachM))
            p.push_back({"body_points/" + b.name + "/height_above_cg", b.height_above_cg, reach});
        if (b.name.empty()) p.push_back({"body_points/name", 0.0, "must not be empty"});
    }
    return p;
}

const char* to_string(ExtendedInput i) noexcept {
    switch (i) {
        case ExtendedInput::alignment: return "alignment";
        case ExtendedInput::crosslevel: return "crosslevel";
        case ExtendedInput::combined: return "combined";
    }
    return "?";
}

int ExtendedResponses::column(const std::string& name) const {
    for (std::size_t q = 0; q < quantities.size(); ++q)
        if (quantities[q].name == name) return int(q);
    return -1;
}

std::string extended_unit(const ExtendedQuantity& q, UnitSystem system) {
    std::string u = q.dimension == Dimension::dimensionless ? "rad"
                                                            : std::string(unit_label(q.dimension, system));
    if (q.per_second == 1) u += "/s";
    if (q.per_second == 2) u += "/s^2";
    return u;
}

double extended_si_to(const ExtendedQuantity& q, UnitSystem system) {
    return 1.0 / si_factor(q.dimension, system);
}

ExtendedResponses extended_responses(const SpeedResult& r, const ExtendedOptions& opt) {
    {
        auto problems = opt.problems();
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    const VehicleModel& m = r.model;
    const std::size_t n = r.f_hz.size();
    const std::vector<BodyPoint> points =
        opt.body_points.empty() ? default_body_points(m.params) : opt.body_points;
    const std::vector<SuspensionElement> elements = suspension_elements(m);
    const double g = m.options.gravity;

    ExtendedResponses x;
    x.speed = r.speed;
    x.frequencies = n;
    x.f_hz = r.f_hz;
    x.coherence = opt.coherence;
    x.peak_duration_s = opt.peak_distance > 0 ? opt.peak_distance / r.speed : opt.peak_duration_s;
    x.static_wheel_load = static_axle_load(m.params, g) / 2;

    // Columns.
    for (int q = 0; q < kQuantities; ++q)
        x.quantities.push_back({std::string(quantity_names()[q]), "fr9dof", quantity_dimension(q), 0});
    const std::size_t vel0 = x.quantities.size();
    for (int i = 0; i < kDofs; ++i)
        x.quantities.push_back({std::string(dof_names()[i]) + "_velocity", "dof_velocity", dof_dimension(i), 1});
    const std::size_t acc0 = x.quantities.size();
    for (int i = 0; i < kDofs; ++i)
        x.quantities.push_back({std::string(dof_names()[i]) + "_acceleration", "dof_acceleration", dof_dimension(i), 2});
    const std::size_t sus0 = x.quantities.size();
    for (const SuspensionElement& e : elements)
        x.quantities.push_back({e.name + "_deflection", "suspension_deflection", e.dimension, 0});
    const std::size_t pt0 = x.quantities.size();
    for (const BodyPoint& p : points) {
        x.quantities.push_back({p.name + "_lateral_displacement", "body_point", Dimension::length, 0});
        x.quantities.push_back({p.name + "_lateral_velocity", "body_point", Dimension::length, 1});
        x.quantities.push_back({p.name + "_track_lateral_acceleration", "body_point", Dimension::length, 2});
        x.quantities.push_back({p.name + "_body_lateral_acceleration", "body_point", Dimension::length, 2});
    }
    const std::size_t nq = x.quantities.size();

    for (auto& in : x.inputs) {
        in.psd.assign(nq * n, kNaN);
        in.rms.assign(nq, kNaN);
    }
    for (int i = 0; i < 2; ++i) x.inputs[std::size_t(i)].transfer.assign(nq * n, {kNaN, kNaN});

    const TransferSolver solver(m);
    const std::complex<double> j(0, 1);
    const InputResponse* ir[2] = {&r.alignment, &r.crosslevel};
    const TrackInput kind[2] = {TrackInput::alignment, TrackInput::crosslevel};
    Vector9c dof;
    for (std::size_t k = 0; k < n; ++k) {
        const double w = solver.omega_of(r.f_hz[k]);
        const double gaa = r.alignment.psd(Index(k), kTrackInputColumn);
        const double gcc = r.crosslevel.psd(Index(k), kTrackInputColumn);
        bool ok = true;
        for (int i = 0; i < 2; ++i) {
            const InputResponse& in = *ir[i];
            auto& T = x.inputs[std::size_t(i)].transfer;
            for (int q = 0; q < kQuantities; ++q) T[std::size_t(q) * n + k] = in.transfer(Index(k), q);
            for (int d = 0; d < kDofs; ++d) dof(d) = in.transfer(Index(k), d);
            if (!std::isfinite(dof(0).real())) {
                ok = false;
                continue;
            }
            for (int d = 0; d < kDofs; ++d) {
                T[(vel0 + std::size_t(d)) * n + k] = j * w * dof(d);
                T[(acc0 + std::size_t(d)) * n + k] = -w * w * dof(d);
            }
            for (std::size_t e = 0; e < elements.size(); ++e)
                T[(sus0 + e) * n + k] = suspension_deflection(elements[e], m, w, dof, kind[i]);
            for (std::size_t p = 0; p < points.size(); ++p) {
                const auto y = dof(6) + points[p].distance_ahead * dof(7) -
                               points[p].height_above_cg * dof(8);
                const std::size_t c = pt0 + 4 * p;
                T[c * n + k] = y;
                T[(c + 1) * n + k] = j * w * y;
                T[(c + 2) * n + k] = -w * w * y;
                T[(c + 3) * n + k] = -w * w * y + g * dof(8);
            }
        }
        if (!ok) continue;  // singular: NaN rows, left out of the integrals
        const auto& Ta = x.inputs[0].transfer;
        const auto& Tc = x.inputs[1].transfer;
        for (std::size_t q = 0; q < nq; ++q) {
            const auto ha = Ta[q * n + k], hc = Tc[q * n + k];
            x.inputs[0].psd[q * n + k] = abs2(ha) * gaa;
            x.inputs[1].psd[q * n + k] = abs2(hc) * gcc;
            x.inputs[2].psd[q * n + k] = combined_psd(ha, hc, gaa, gcc, opt.coherence);
        }
    }

    // RMS and peaks.
    std::size_t few_crossings = 0;
    for (auto& in : x.inputs) {
        in.peaks.resize(nq);
        for (std::size_t q = 0; q < nq; ++q) {
            const SpectralMoments mo = finite_moments(r.f_hz, in.psd.data() + q * n);
            in.rms[q] = std::sqrt(mo.m0);
            if (mo.m0 > 0) {
                in.peaks[q] = peak_statistics(mo, x.peak_duration_s);
                if (!in.peaks[q].valid) ++few_crossings;
            } else {
                in.peaks[q].duration_s = x.peak_duration_s;
            }
        }
    }
    // Issue 23: nu_0 = sqrt(m2 / m0) weighs the top of the grid by f^2; where the PSD falls
    // slower than f^-3 there, or its power-law tail beyond the top still adds more than 1 %
    // to nu_0, the expected maximum (and L/V) rests on a rate the grid does not resolve.
    {
        std::size_t unresolved = 0;
        double worst = 0;
        std::string worst_name;
        for (std::size_t q = 0; q < nq; ++q) {
            const double change = upcrossing_tail_change(r.f_hz, x.inputs[2].psd.data() + q * n);
            if (change > 0.01) {
                ++unresolved;
                if (change > worst) worst = change, worst_name = x.quantities[q].name;
            }
        }
        if (unresolved > 0)
            x.warnings.push_back(
                {"upcrossing_unresolved",
                 detail::number_text(unresolved) + " columns' zero up-crossing rates rest on the "
                 "top of the frequency grid (" + g4(r.f_hz.back()) + " Hz): the spectrum's "
                 "power-law tail beyond it would raise them by more than 1 % (" + worst_name +
                     (std::isfinite(worst) ? " by " + g4(100 * worst) + " %"
                                           : ": its tail falls slower than f^-3, no finite rate") +
                     "), so their expected maxima and L/V are not converged: extend the grid",
                 r.f_hz.back(), std::nullopt, r.speed});
    }
    for (int i = 0; i < kExtendedInputs; ++i)
        for (int a = 0; a < kAxles; ++a)
            x.lateral_to_vertical[std::size_t(i)][std::size_t(a)] =
                x.inputs[std::size_t(i)].peaks[std::size_t(kAxleForce0 + a)].expected_maximum /
                x.static_wheel_load;
    if (few_crossings > 0)
        x.warnings.push_back({"few_crossings",
                              detail::number_text(few_crossings) +
                                  " columns cross zero fewer than e times over " +
                                  g4(x.peak_duration_s) +
                                  " s: their expected maximum is the rms (peak factor 1)",
                              kNaN, std::nullopt, r.speed});

    // Ride at the body points (body-fixed acceleration).
    bool cut = false;
    for (std::size_t p = 0; p < points.size(); ++p) {
        BodyPointRide b;
        b.point = points[p];
        b.acceleration_column = int(pt0 + 4 * p + 3);
        for (int i = 0; i < kExtendedInputs; ++i) {
            const double* psd = x.inputs[std::size_t(i)].psd.data() + std::size_t(b.acceleration_column) * n;
            b.acceleration_rms[std::size_t(i)] = x.inputs[std::size_t(i)].rms[std::size_t(b.acceleration_column)];
            b.sperling_wz[std::size_t(i)] = sperling_wz(r.f_hz, psd);
            b.iso2631_wd_rms[std::size_t(i)] = iso2631_wd_rms(r.f_hz, psd);
            cut = cut || !b.sperling_wz[std::size_t(i)].band_complete ||
                  !b.iso2631_wd_rms[std::size_t(i)].band_complete;
        }
        x.body_points.push_back(b);
    }
    if (cut && !r.f_hz.empty())
        x.warnings.push_back({"ride_band_cut",
                              "the grid " + g4(r.f_hz.front()) + "-" + g4(r.f_hz.back()) +
                                  " Hz does not cover the ride-index bands (Sperling 0.5-30 Hz, "
                                  "ISO 2631-1 0.5-80 Hz): Wz and a_w are over the covered part",
                              kNaN, std::nullopt, r.speed});
    return x;
}

}  // namespace fr9dof
