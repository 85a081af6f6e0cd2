// Exact sensitivities (fr9dof/sensitivity.hpp) against central finite differences of the
// library's own results: relative step 1e-5, both formulations, two speeds, every parameter.
// Agreement 1e-6 relative where the quantity is not near zero (|elasticity| >= 1e-2);
// below that the elasticities agree to 1e-8 absolute: the differences' rounding is about
// 1e-13 (an rms's relative rounding) / 2e-5 = 5e-9 in the elasticity, which at an
// elasticity of 1e-4 is already 5e-5 relative.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "fr9dof/analysis.hpp"
#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/sensitivity.hpp"
#include "fr9dof/stability.hpp"
#include "fr9dof/statistics.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::within_rel;

namespace {

constexpr double kStep = 1e-5;      // relative step of the central differences
constexpr double kRel = 1e-6;       // agreement where the quantity is not near zero
constexpr double kSmall = 1e-2;     // |elasticity| below this: "near zero"
constexpr double kAbsElast = 1e-8;  // agreement of the elasticities there

AnalysisOptions analysis_of(Formulation f) {
    AnalysisOptions o;
    o.model = ModelOptions::for_formulation(f);
    o.check_stability = false;
    return o;
}

/// The car, track and speed with parameter p moved to value v [SI] (creep/scale: a factor).
struct Case {
    VehicleParams car;
    TrackPsdParams track;
    double speed;
};

Case moved(const Case& base, const SensitivityParameter& p, double v) {
    Case c = base;
    switch (p.kind) {
        case SensitivityKind::vehicle: parameter_fields()[std::size_t(p.field)].ref(c.car) = v; break;
        case SensitivityKind::track: track_fields()[std::size_t(p.field)].ref(c.track) = v; break;
        case SensitivityKind::speed: c.speed = v; break;
        case SensitivityKind::creep_scale:
            c.car.creep.lateral *= v;
            c.car.creep.lateral_spin *= v;
            c.car.creep.spin *= v;
            c.car.creep.longitudinal *= v;
            break;
    }
    return c;
}

/// Every parameter whose value is not zero (a relative step of zero is no step).
std::vector<SensitivityParameter> nonzero_parameters(const Case& c) {
    std::vector<SensitivityParameter> out;
    for (const auto& path : sensitivity_parameter_paths()) {
        const auto p = *find_sensitivity_parameter(path);
        if (p.value(c.car, c.track, c.speed) != 0) out.push_back(p);
    }
    return out;
}

fr9dof::test::CloseResult agrees(double exact, double fd, double p, double y) {
    const double e_exact = p / y * exact, e_fd = p / y * fd;
    std::ostringstream os;
    os.precision(12);
    os << "exact " << exact << " fd " << fd << " elasticity " << e_exact << " vs " << e_fd;
    const bool ok = std::fabs(e_fd) >= kSmall ? std::fabs(exact - fd) <= kRel * std::fabs(fd)
                                              : std::fabs(e_exact - e_fd) <= kAbsElast;
    return {ok, os.str()};
}

}  // namespace

TEST_CASE("sensitivity: parameter paths, unknown and repeated ones", "[sensitivity]") {
    const auto paths = sensitivity_parameter_paths();
    CHECK(paths.size() == parameter_fields().size() + track_fields().size() + 2);
    const auto p = sensitivity_parameters({"car_body/mass", "/front_suspension/lateral_stiffness",
                                           "creep/scale", "speed", "track/alignment_constant"});
    REQUIRE(p.size() == 5);
    CHECK(p[0].kind == SensitivityKind::vehicle);
    CHECK(p[0].dimension == Dimension::mass);
    CHECK(p[1].path == "front_suspension/lateral_stiffness");
    CHECK(p[2].kind == SensitivityKind::creep_scale);
    CHECK(p[3].kind == SensitivityKind::speed);
    CHECK(p[4].kind == SensitivityKind::track);
    try {
        (void)sensitivity_parameters({"car_body/mas", "speed", "speed"});
        FAIL("no exception");
    } catch (const InvalidParameter& e) {
        REQUIRE(e.problems().size() == 2);
        CHECK(e.problems()[0].field == "car_body/mas");
        CHECK(e.problems()[1].rule == "is given twice");
    }
}

TEST_CASE("sensitivity: dM, dC, dK and the input matrices against central differences",
          "[sensitivity][matrices]") {
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        const ModelOptions mo = ModelOptions::for_formulation(form);
        const Case base{sample_hopper_car(), sample_track(), 20.0};
        const auto params = nonzero_parameters(base);
        const auto d = model_derivatives(base.car, base.speed, params, mo);
        REQUIRE(d.size() == params.size());
        for (std::size_t i = 0; i < params.size(); ++i) {
            const double v = params[i].value(base.car, base.track, base.speed);
            const double h = kStep * std::fabs(v);
            const Case up = moved(base, params[i], v + h), dn = moved(base, params[i], v - h);
            const VehicleModel mu = build_model(up.car, up.speed, mo);
            const VehicleModel md = build_model(dn.car, dn.speed, mo);
            const auto fd = [&](const auto& a, const auto& b) {
                return ((as_eigen(a) - as_eigen(b)) / (2 * h)).eval();
            };
            INFO(params[i].path << " " << to_string(form));
            // Entries are polynomials or ratios of low degree: the differences' truncation is
            // about 1e-10 of the derivative's scale, held to 1e-7 of it; their rounding is
            // eps |A| / h per entry (a small parameter added to a large entry), allowed 8 x.
            const auto close = [&](const auto& exact, const auto& approx, const auto& value) {
                const double scale = std::max(approx.cwiseAbs().maxCoeff(), exact.cwiseAbs().maxCoeff());
                const double rounding = 8 * 2.2e-16 * as_eigen(value).cwiseAbs().maxCoeff() / h;
                return (exact - approx).cwiseAbs().maxCoeff() <= 1e-7 * scale + rounding;
            };
            CHECK(close(as_eigen(d[i].mass), fd(mu.mass, md.mass), mu.mass));
            CHECK(close(as_eigen(d[i].damping), fd(mu.damping, md.damping), mu.damping));
            CHECK(close(as_eigen(d[i].stiffness), fd(mu.stiffness, md.stiffness), mu.stiffness));
            CHECK(close(as_eigen(d[i].alignment_constant), fd(mu.alignment_constant, md.alignment_constant), mu.alignment_constant));
            CHECK(close(as_eigen(d[i].alignment_rate), fd(mu.alignment_rate, md.alignment_rate), mu.alignment_rate));
            CHECK(close(as_eigen(d[i].crosslevel_constant), fd(mu.crosslevel_constant, md.crosslevel_constant), mu.crosslevel_constant));
            CHECK(close(as_eigen(d[i].crosslevel_rate), fd(mu.crosslevel_rate, md.crosslevel_rate), mu.crosslevel_rate));
        }
        // One entry by hand: K(7,7) = 2 (KXF + KXR), so dK(7,7)/dKXF = 2 exactly.
        const auto k = sensitivity_parameters({"front_suspension/lateral_stiffness"});
        CHECK(model_derivatives(base.car, 20.0, k, mo)[0].stiffness(6, 6) == 2.0);
    }
}

TEST_CASE("sensitivity: every rms derivative against central differences of analyse_speed",
          "[sensitivity][rms]") {
    const std::vector<double> f = log_grid(0.1, 20.0, 160);
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (const double speed : {12.192, 21.336}) {  // 40 and 70 ft/s
            const Case base{sample_hopper_car(), sample_track(), speed};
            const auto params = nonzero_parameters(base);
            SensitivityOptions opt;
            opt.analysis = analysis_of(form);
            opt.coherence = 0.3;
            const SpeedSensitivity s =
                speed_sensitivity(base.car, TrackSpectra(base.track), speed, f, params, opt);
            REQUIRE(s.alignment.derivative.size() == params.size());
            int compared = 0, large = 0;
            for (std::size_t i = 0; i < params.size(); ++i) {
                const double v = s.values[i];
                const double h = kStep * std::fabs(v);
                const Case up = moved(base, params[i], v + h), dn = moved(base, params[i], v - h);
                const SpeedResult ru =
                    analyse_speed(up.car, TrackSpectra(up.track), up.speed, f, opt.analysis);
                const SpeedResult rd =
                    analyse_speed(dn.car, TrackSpectra(dn.track), dn.speed, f, opt.analysis);
                for (int q = 0; q < kSpectra; ++q) {
                    for (int in = 0; in < 2; ++in) {
                        const RmsSensitivity& rs = in == 0 ? s.alignment : s.crosslevel;
                        const double yu = in == 0 ? ru.alignment.rms[q] : ru.crosslevel.rms[q];
                        const double yd = in == 0 ? rd.alignment.rms[q] : rd.crosslevel.rms[q];
                        const double y = rs.rms[q];
                        if (!(y > 0)) continue;
                        const double fd = (yu - yd) / (2 * h);
                        INFO(to_string(form) << " V " << speed << " " << params[i].path << " input "
                                             << in << " column " << q);
                        CHECK(agrees(rs.derivative[i][q], fd, v, y));
                        CHECK(rs.elasticity[i][q] == Approx(v / y * rs.derivative[i][q]).epsilon(1e-12));
                        ++compared;
                        if (std::fabs(v / y * fd) >= kSmall) ++large;
                    }
                    if (q == kTrackInputColumn) continue;
                    // Combined: var = var_a + var_c + 2 gamma cross term (statistics.hpp).
                    const auto comb = [&](const SpeedResult& r) {
                        double sum = 0, prev = 0;
                        for (std::size_t k = 0; k < f.size(); ++k) {
                            const auto kk = Eigen::Index(k);
                            const double g = combined_psd(r.alignment.transfer(kk, q),
                                                          r.crosslevel.transfer(kk, q),
                                                          r.alignment.psd(kk, kTrackInputColumn),
                                                          r.crosslevel.psd(kk, kTrackInputColumn),
                                                          opt.coherence);
                            if (k > 0) sum += (f[k] - f[k - 1]) / 2 * (prev + g);
                            prev = g;
                        }
                        return std::sqrt(sum);
                    };
                    const double y = s.combined.rms[q];
                    const double fd = (comb(ru) - comb(rd)) / (2 * h);
                    INFO(to_string(form) << " V " << speed << " " << params[i].path
                                         << " combined column " << q);
                    CHECK(agrees(s.combined.derivative[i][q], fd, v, y));
                }
            }
            // The comparison is not empty: hundreds of derivatives per case (about 40 %) are
            // well above "near zero" and held to 1e-6 relative.
            CHECK(large > compared / 4);
        }
    }
}

TEST_CASE("sensitivity: least damping ratio against central differences", "[sensitivity][modes]") {
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (const double speed : {12.192, 21.336}) {
            const Case base{sample_hopper_car(), sample_track(), speed};
            const auto params = sensitivity_parameters(
                {"car_body/mass", "front_suspension/lateral_stiffness", "front_suspension/warp_stiffness",
                 "wheel_rail/axles/0/conicity", "creep/scale", "speed", "truck_geometry/semi_wheelbase"});
            SensitivityOptions opt;
            opt.analysis = analysis_of(form);
            const auto f = log_grid(0.1, 20.0, 40);
            const SpeedSensitivity s =
                speed_sensitivity(base.car, TrackSpectra(base.track), speed, f, params, opt);
            const auto zeta = [&](const Case& c) {
                const Vector18c ev = eigenvalues(build_model(c.car, c.speed, opt.analysis.model));
                double z = 1e300;
                for (int i = 0; i < kStates; ++i)
                    if (ev(i).imag() >= 0) z = std::min(z, -ev(i).real() / std::abs(ev(i)));
                return z;
            };
            CHECK(s.least_damping.damping_ratio == Approx(zeta(base)).epsilon(1e-12));
            for (std::size_t i = 0; i < params.size(); ++i) {
                const double v = s.values[i], h = kStep * std::fabs(v);
                const double fd =
                    (zeta(moved(base, params[i], v + h)) - zeta(moved(base, params[i], v - h))) / (2 * h);
                INFO(to_string(form) << " V " << speed << " " << params[i].path);
                CHECK(agrees(s.least_damping.derivative[i], fd, v, s.least_damping.damping_ratio));
            }
        }
    }
}

TEST_CASE("sensitivity: critical speed derivative against central differences",
          "[sensitivity][critical]") {
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        CriticalSpeedOptions opt;
        opt.model = ModelOptions::for_formulation(form);
        const VehicleParams car = sample_hopper_car();
        const auto params = sensitivity_parameters(
            {"car_body/mass", "front_suspension/lateral_stiffness", "rear_suspension/warp_stiffness",
             "front_suspension/warp_damping", "wheel_rail/axles/0/conicity", "creep/scale",
             "truck_geometry/semi_wheelbase", "track/alignment_constant", "speed"});
        const CriticalSpeedSensitivity c = critical_speed_sensitivity(car, 5.0, 200.0, params, opt);
        INFO(to_string(form));
        REQUIRE(c.found);
        // The refined Vc lies in critical_speed()'s final bracket, Re s = 0 there.
        CHECK(c.critical_speed >= c.search.bracket_low - 1e-9);
        CHECK(c.critical_speed <= c.search.bracket_high + 1e-9);
        CHECK(std::fabs(c.eigenvalue.real()) <= 1e-9 * std::abs(c.eigenvalue));
        CHECK(c.derivative[7] == 0.0);       // the track does not enter the stability
        CHECK(std::isnan(c.derivative[8]));  // nor is Vc a function of the run's speed
        for (std::size_t i = 0; i + 2 < params.size(); ++i) {
            const Case base{car, sample_track(), 1.0};
            const double v = params[i].value(car, base.track, 1.0);
            // critical_speed() bisects to a bracket: a step of 1e-4 moves Vc by ~1e-3 m/s,
            // against a bracket of 1e-8 m/s, so the differences hold 1e-4 relative.
            const double h = 1e-4 * std::fabs(v);
            CriticalSpeedOptions tight = opt;
            tight.tolerance_m_per_s = 1e-8;
            const auto vc = [&](double x) {
                const auto r = critical_speed(moved(base, params[i], x).car, 5.0, 200.0, tight);
                REQUIRE(r.critical_speed);
                return *r.critical_speed;
            };
            const double fd = (vc(v + h) - vc(v - h)) / (2 * h);
            INFO(params[i].path << " exact " << c.derivative[i] << " fd " << fd);
            CHECK(within_rel(c.derivative[i], fd, 1e-4, 1e-4 * c.critical_speed / std::fabs(v)));
            // And against differences of the refined Vc itself, to 1e-6.
            const auto vr = [&](double x) {
                return critical_speed_sensitivity(moved(base, params[i], x).car, 5.0, 200.0, {}, opt)
                    .critical_speed;
            };
            const double hr = kStep * std::fabs(v);
            const double fdr = (vr(v + hr) - vr(v - hr)) / (2 * hr);
            CHECK(within_rel(c.derivative[i], fdr, kRel, 1e-8 * c.critical_speed / std::fabs(v)));
        }
    }
}

TEST_CASE("sensitivity: extended rms, expected maxima, L/V, Wz and a_w against central "
          "differences of extended_responses",
          "[sensitivity][extended]") {
    // 0.1-40 Hz: Sperling's band (0.5-30 Hz) is clipped inside a segment at both ends, ISO's
    // (0.5-80 Hz) at its low end; T = 20 km / V, so the speed moves the peak duration too.
    const std::vector<double> f = log_grid(0.1, 40.0, 160);
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (const double speed : {12.192, 21.336}) {  // 40 and 70 ft/s
            const Case base{sample_hopper_car(), sample_track(), speed};
            const auto params = nonzero_parameters(base);
            ExtendedSensitivityOptions opt;
            opt.analysis = analysis_of(form);
            opt.extended.coherence = 0.3;
            opt.extended.peak_distance = 20000;
            const ExtendedSensitivity s =
                extended_sensitivity(base.car, TrackSpectra(base.track), speed, f, params, opt);
            const std::size_t nq = s.quantities.size();
            REQUIRE(nq > std::size_t(kQuantities) + 2 * kDofs + 12);
            REQUIRE(s.body_points.size() == 3);
            // The rms columns of the 15 are speed_sensitivity()'s, to rounding.
            {
                SensitivityOptions so;
                so.analysis = opt.analysis;
                so.coherence = 0.3;
                const SpeedSensitivity r =
                    speed_sensitivity(base.car, TrackSpectra(base.track), speed, f, params, so);
                for (std::size_t i = 0; i < params.size(); ++i)
                    for (int q = 0; q < kQuantities; ++q) {
                        const double a = r.combined.derivative[i][std::size_t(q)];
                        const double b = s.columns[2][std::size_t(q)].rms.derivative[i];
                        CHECK(std::fabs(a - b) <= 1e-9 * std::fabs(a) + 1e-300);
                    }
            }
            int compared = 0, large = 0;
            for (std::size_t i = 0; i < params.size(); ++i) {
                const double v = s.values[i];
                const double h = kStep * std::fabs(v);
                // Central differences at h and h/2, extrapolated (4 D(h/2) - D(h)) / 3
                // (Richardson): the speed moves the delay phases w l / V by up to 2e-3 rad per
                // step at 40 Hz and 40 ft/s, whose h^2 truncation (~1e-6 of the accelerations'
                // derivatives, dominated by the top of the grid) the plain difference keeps.
                const auto at = [&](double x) {
                    const Case c = moved(base, params[i], x);
                    return extended_responses(
                        analyse_speed(c.car, TrackSpectra(c.track), c.speed, f, opt.analysis), opt.extended);
                };
                const ExtendedResponses xu = at(v + h), xd = at(v - h), xu2 = at(v + h / 2), xd2 = at(v - h / 2);
                std::size_t seen = 0;  // the order of check() calls: the same value in the 4 results
                std::vector<double> half;
                auto check = [&](const ScalarSensitivity& e, double yu, double yd, const std::string& what) {
                    const double fd2 = half[seen++];
                    if (!(e.value > 0)) return;
                    const double fd = (4 * fd2 - (yu - yd) / (2 * h)) / 3;
                    INFO(to_string(form) << " V " << speed << " " << params[i].path << " " << what);
                    CHECK(agrees(e.derivative[i], fd, v, e.value));
                    ++compared;
                    if (std::fabs(v / e.value * fd) >= kSmall) ++large;
                };
                // Every compared value of two results, in one order.
                const auto values = [&](const ExtendedResponses& x) {
                    std::vector<double> out;
                    for (int in = 0; in < kExtendedInputs; ++in) {
                        const auto I = std::size_t(in);
                        for (std::size_t q = 0; q < nq; ++q) {
                            out.push_back(x.inputs[I].rms[q]);
                            out.push_back(x.inputs[I].peaks[q].expected_maximum);
                        }
                        for (int a = 0; a < kAxles; ++a) out.push_back(x.lateral_to_vertical[I][std::size_t(a)]);
                        for (std::size_t p = 0; p < 3; ++p) {
                            out.push_back(x.body_points[p].sperling_wz[I].value);
                            out.push_back(x.body_points[p].iso2631_wd_rms[I].value);
                        }
                    }
                    return out;
                };
                const std::vector<double> u = values(xu), d = values(xd), u2 = values(xu2), d2 = values(xd2);
                for (std::size_t k = 0; k < u2.size(); ++k) half.push_back((u2[k] - d2[k]) / h);
                std::size_t k = 0;
                for (int in = 0; in < kExtendedInputs; ++in) {
                    const auto I = std::size_t(in);
                    for (std::size_t q = 0; q < nq; ++q) {
                        const std::string name = std::string(to_string(ExtendedInput(in))) + " " +
                                                 s.quantities[q].name;
                        check(s.columns[I][q].rms, u[k], d[k], name + " rms");
                        ++k;
                        check(s.columns[I][q].expected_maximum, u[k], d[k], name + " expected maximum");
                        ++k;
                    }
                    for (int a = 0; a < kAxles; ++a, ++k)
                        check(s.lateral_to_vertical[I][std::size_t(a)], u[k], d[k], "L/V axle " + std::to_string(a));
                    for (std::size_t p = 0; p < 3; ++p) {
                        check(s.body_points[p].sperling_wz[I], u[k], d[k], s.body_points[p].point.name + " Wz");
                        ++k;
                        check(s.body_points[p].iso2631_wd_rms[I], u[k], d[k], s.body_points[p].point.name + " a_w");
                        ++k;
                    }
                }
                REQUIRE(seen == u.size());
            }
            CHECK(large > compared / 4);
        }
    }
}

TEST_CASE("sensitivity: extended Wz derivative at a given body point (speed, creep scale, "
          "HCG among the parameters) and bad options",
          "[sensitivity][extended]") {
    const std::vector<double> f = log_grid(0.2, 30.0, 120);
    const Case base{sample_hopper_car(), sample_track(), 18.0};
    const auto params = sensitivity_parameters(
        {"car_body/mass", "front_suspension/lateral_stiffness", "creep/scale", "speed", "car_body/cg_height"});
    ExtendedSensitivityOptions opt;
    opt.analysis = analysis_of(Formulation::corrected);
    opt.extended.body_points = {{"roof", 1.0, 2.0}};
    const ExtendedSensitivity s = extended_sensitivity(base.car, TrackSpectra(base.track), 18.0, f, params, opt);
    REQUIRE(s.body_points.size() == 1);
    for (std::size_t i = 0; i < params.size(); ++i) {
        const double v = s.values[i];
        const double h = kStep * std::fabs(v);
        const Case up = moved(base, params[i], v + h), dn = moved(base, params[i], v - h);
        const auto xu = extended_responses(analyse_speed(up.car, TrackSpectra(up.track), up.speed, f, opt.analysis), opt.extended);
        const auto xd = extended_responses(analyse_speed(dn.car, TrackSpectra(dn.track), dn.speed, f, opt.analysis), opt.extended);
        INFO(params[i].path);
        const double wz = s.body_points[0].sperling_wz[2].value;
        REQUIRE(wz > 0);
        CHECK(agrees(s.body_points[0].sperling_wz[2].derivative[i],
                     (xu.body_points[0].sperling_wz[2].value - xd.body_points[0].sperling_wz[2].value) / (2 * h), v, wz));
        CHECK(s.body_points[0].sperling_wz[2].elasticity[i] ==
              Approx(v / wz * s.body_points[0].sperling_wz[2].derivative[i]).epsilon(1e-12));
    }
    ExtendedSensitivityOptions bad = opt;
    bad.extended.coherence = 2;
    CHECK_THROWS_AS(extended_sensitivity(base.car, TrackSpectra(base.track), 18.0, f, params, bad),
                    InvalidParameter);
}
