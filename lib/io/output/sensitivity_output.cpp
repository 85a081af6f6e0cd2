// `fr9dof sensitivity`: compute, JSON and table (fr9dof/io/sensitivity.hpp).
#include "fr9dof/io/sensitivity.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "../input/input.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/units.hpp"
#include "json_dom.hpp"
#include "output_detail.hpp"

namespace fr9dof::io {
namespace {

using json = nlohmann::ordered_json;
using detail::column_name;
using detail::number_or_null;

/// Unit label of a parameter in the study's system ("-" for the creep scale).
std::string parameter_unit(const SensitivityParameter& p, UnitSystem s) {
    if (p.kind == SensitivityKind::creep_scale) return "-";
    if (p.kind == SensitivityKind::vehicle && p.dimension == Dimension::dimensionless) return "-";
    return output_unit(p.dimension, s);
}

/// SI -> study factor of a parameter's unit: p_study = p_SI / f.
double parameter_factor(const SensitivityParameter& p, UnitSystem s) {
    return si_factor(p.dimension, s);
}

/// "alignment", "crosslevel", "combined" for in = 0, 1, 2.
const char* input_name(int in) { return to_string(ExtendedInput(in)); }

const RmsSensitivity& of(const SpeedSensitivity& r, int in) {
    return in == 0 ? r.alignment : in == 1 ? r.crosslevel : r.combined;
}

TrackInput unit_input(int in) { return in == 1 ? TrackInput::crosslevel : TrackInput::alignment; }

int columns_of(int in) { return in == 2 ? kQuantities : kSpectra; }

/// {"value", "derivative": {PARAMETER: d}, "elasticity": {...}}, y in the study's units
/// (y_SI * fy), d per the parameter's study unit.
json scalar_json(const ScalarSensitivity& v, const std::vector<SensitivityParameter>& params,
                 double fy, UnitSystem us, const char* value_key = "value",
                 const std::string& prefix = "") {
    json o;
    o[value_key] = number_or_null(v.value * fy);
    json d = json::object(), e = json::object();
    for (std::size_t i = 0; i < params.size(); ++i) {
        d[params[i].path] = number_or_null(v.derivative[i] * fy * parameter_factor(params[i], us));
        e[params[i].path] = number_or_null(v.elasticity[i]);
    }
    o[prefix + "derivative"] = d;
    o[prefix + "elasticity"] = e;
    return o;
}

/// A run's "extended" object (io/sensitivity.hpp).
json extended_json(const ExtendedSensitivity& x, const std::vector<SensitivityParameter>& params,
                   UnitSystem us) {
    json out;
    json cols;
    for (int in = 0; in < kExtendedInputs; ++in) {
        json c;
        for (std::size_t q = 0; q < x.quantities.size(); ++q) {
            const ExtendedQuantity& eq = x.quantities[q];
            const double fy = extended_si_to(eq, us);
            json o;
            o["unit"] = extended_unit(eq, us);
            const ColumnSensitivity& cs = x.columns[std::size_t(in)][q];
            const json rms = scalar_json(cs.rms, params, fy, us, "rms");
            const json peak = scalar_json(cs.expected_maximum, params, fy, us, "expected_maximum",
                                          "expected_maximum_");
            for (const auto& item : rms.items()) o[item.key()] = item.value();
            for (const auto& item : peak.items()) o[item.key()] = item.value();
            c[eq.name] = o;
        }
        cols[input_name(in)] = c;
    }
    out["columns"] = cols;
    json lv;
    for (int in = 0; in < kExtendedInputs; ++in) {
        json l;
        for (int a = 0; a < kAxles; ++a)
            l[fmt::format("axle_{}", a + 1)] =
                scalar_json(x.lateral_to_vertical[std::size_t(in)][std::size_t(a)], params, 1.0, us);
        lv[input_name(in)] = l;
    }
    out["lateral_to_vertical"] = lv;
    json pts;
    const double fa = 1.0;  // a_w in m/s^2 in either system, ISO 2631-1's unit (as results.json)
    for (const BodyPointSensitivity& b : x.body_points) {
        json p, wz, aw;
        for (int in = 0; in < kExtendedInputs; ++in) {
            wz[input_name(in)] = scalar_json(b.sperling_wz[std::size_t(in)], params, 1.0, us);
            aw[input_name(in)] = scalar_json(b.iso2631_wd_rms[std::size_t(in)], params, fa, us);
        }
        p["sperling_wz"] = wz;
        p["iso2631_wd_rms"] = aw;
        p["iso2631_wd_rms_unit"] = "m/s^2";
        pts[b.point.name] = p;
    }
    out["body_points"] = pts;
    return out;
}

}  // namespace

std::vector<std::string> default_sensitivity_parameters() {
    std::vector<std::string> out;
    for (const auto& f : parameter_fields())
        if (f.dimension == Dimension::linear_stiffness || f.dimension == Dimension::angular_stiffness ||
            f.dimension == Dimension::linear_damping || f.dimension == Dimension::angular_damping)
            out.emplace_back(f.path);
    out.emplace_back("car_body/mass");
    out.emplace_back("creep/scale");
    return out;
}

std::vector<SensitivityParameter> sensitivity_parameters_of(const std::vector<std::string>& paths,
                                                            const std::string& option) {
    std::vector<IoError> errors;
    std::vector<SensitivityParameter> out;
    const std::vector<std::string> known = sensitivity_parameter_paths();
    for (const auto& s : paths) {
        const auto p = find_sensitivity_parameter(s);
        if (!p) {
            errors.emplace_back(usage, option,
                                fmt::format("'{}' is not a parameter path{}", detail::printable(s),
                                            did_you_mean(s, known)));
            continue;
        }
        if (std::any_of(out.begin(), out.end(), [&](const auto& q) { return q.path == p->path; })) {
            errors.emplace_back(usage, option,
                                fmt::format("'{}' is given twice", detail::printable(s)));
            continue;
        }
        out.push_back(*p);
    }
    // One usage error (64) naming every bad path (IoErrors would be a data error, 65).
    if (errors.size() == 1) throw errors.front();
    if (!errors.empty()) {
        std::string all;
        for (const auto& e : errors) all += (all.empty() ? "" : "; ") + std::string(e.what());
        throw IoError(usage, option, all);
    }
    return out;
}

std::vector<int> tornado_quantities(const std::vector<std::string>& names) {
    std::vector<int> out;
    std::vector<std::string> known;
    for (const auto& n : quantity_names()) known.emplace_back(n);
    if (names.empty()) {
        for (int q = 0; q < kQuantities; ++q) out.push_back(q);
        return out;
    }
    for (const auto& n : names) {
        const auto it = std::find(known.begin(), known.end(), n);
        if (it == known.end())
            throw IoError(usage, "--quantities",
                          fmt::format("'{}' is not an rms name of results.json{}",
                                      detail::printable(n), did_you_mean(n, known)));
        out.push_back(int(it - known.begin()));
    }
    return out;
}

SensitivityStudy compute_sensitivity(const Study& study, const ModelOptions& model,
                                     const SensitivityRequest& request) {
    SensitivityStudy out;
    out.model = model;
    out.parameters = sensitivity_parameters_of(
        request.parameters.empty() ? default_sensitivity_parameters() : request.parameters);
    SensitivityOptions opt;
    opt.analysis = study.analysis;
    opt.analysis.model = model;
    if (study.ride) opt.coherence = study.ride->coherence;
    const std::vector<double>& speeds = request.speeds.empty() ? study.speeds : request.speeds;
    for (double v : speeds)
        out.runs.push_back(speed_sensitivity(study.vehicle, study.track, v, study.f_hz,
                                             out.parameters, opt));
    if (request.extended) {
        ExtendedSensitivityOptions xo;
        xo.analysis = opt.analysis;
        if (study.ride) xo.extended = *study.ride;
        for (double v : speeds)
            out.extended.push_back(extended_sensitivity(study.vehicle, study.track, v, study.f_hz,
                                                        out.parameters, xo));
    }
    CriticalSpeedOptions c;
    c.model = model;
    out.critical = critical_speed_sensitivity(study.vehicle, request.critical_from,
                                              request.critical_to, out.parameters, c);
    return out;
}

std::string sensitivity_json(const Study& study, const SensitivityStudy& s) {
    const UnitSystem us = study.unit_system;
    const double fv = si_factor(Dimension::speed, us);
    json doc;
    json names = json::array();
    for (const auto& p : s.parameters) names.push_back(p.path);
    doc["parameters"] = names;
    json runs = json::array();
    for (const SpeedSensitivity& r : s.runs) {
        json run;
        run["speed"] = speed_in_units(r.speed, us);
        json der, ela, rms;
        for (int in = 0; in < 3; ++in) {
            const RmsSensitivity& rs = of(r, in);
            json d_in, e_in, y_in;
            for (int q = 0; q < columns_of(in); ++q) {
                const double fq = rms_from_si_multiplier(q, unit_input(in), us);  // y_study = y_SI fq
                json dq, eq;
                for (std::size_t i = 0; i < s.parameters.size(); ++i) {
                    const double fp = parameter_factor(s.parameters[i], us);
                    dq[s.parameters[i].path] = number_or_null(rs.derivative[i][q] * fq * fp);
                    eq[s.parameters[i].path] = number_or_null(rs.elasticity[i][q]);
                }
                d_in[column_name(q)] = dq;
                e_in[column_name(q)] = eq;
                y_in[column_name(q)] = number_or_null(rs.rms[q] * fq);
            }
            der[input_name(in)] = d_in;
            ela[input_name(in)] = e_in;
            rms[input_name(in)] = y_in;
        }
        run["derivative"] = der;
        run["elasticity"] = ela;
        run["rms"] = rms;
        json ld;
        ld["damping_ratio"] = number_or_null(r.least_damping.damping_ratio);
        ld["eigenvalue"] = {{"re", r.least_damping.eigenvalue.real()},
                            {"im", r.least_damping.eigenvalue.imag()}};
        json dz;
        for (std::size_t i = 0; i < s.parameters.size(); ++i)
            dz[s.parameters[i].path] = number_or_null(
                r.least_damping.derivative[i] * parameter_factor(s.parameters[i], us));
        ld["derivative"] = dz;
        run["least_damping"] = ld;
        json warnings = json::array();
        for (const Warning& w : r.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
        run["warnings"] = warnings;
        const std::size_t at = runs.size();
        if (at < s.extended.size()) run["extended"] = extended_json(s.extended[at], s.parameters, us);
        runs.push_back(run);
    }
    doc["runs"] = runs;
    json cs;
    const CriticalSpeedSensitivity& c = s.critical;
    cs["status"] = std::string(to_string(c.search.status));
    cs["value"] = c.found ? json(c.critical_speed / fv) : json(nullptr);
    json cd = json::object(), ce = json::object();
    for (std::size_t i = 0; i < s.parameters.size(); ++i) {
        const double fp = parameter_factor(s.parameters[i], us);
        cd[s.parameters[i].path] = number_or_null(c.derivative[i] * fp / fv);
        ce[s.parameters[i].path] = number_or_null(c.elasticity[i]);
    }
    cs["derivative"] = cd;
    cs["elasticity"] = ce;
    cs["from"] = speed_in_units(c.search.speeds.empty() ? 0.0 : c.search.speeds.front(), us);
    cs["to"] = speed_in_units(c.search.speeds.empty() ? 0.0 : c.search.speeds.back(), us);
    doc["critical_speed"] = cs;
    doc["unit_system"] = us == UnitSystem::US ? "US" : "SI";
    json units;
    units["speed"] = output_unit(Dimension::speed, us);
    json pu;
    for (const auto& p : s.parameters) pu[p.path] = parameter_unit(p, us);
    units["parameters"] = pu;
    json qu;
    for (int in = 0; in < 2; ++in) {
        json u;
        for (int q = 0; q < kSpectra; ++q)
            u[column_name(q)] = spectrum_column_unit(q, unit_input(in), us);
        qu[input_name(in)] = u;
    }
    units["rms"] = qu;
    units["derivative"] = "rms unit per parameter unit; critical_speed: speed unit per parameter unit";
    units["elasticity"] = "-";
    doc["units"] = units;
    return doc.dump(2) + "\n";
}

std::string sensitivity_text(const Study& study, const SensitivityStudy& s) {
    const UnitSystem us = study.unit_system;
    std::string o;
    o += "elasticities (p/y) dy/dp of the rms values [-]\n";
    std::size_t w = 10;
    for (const auto& p : s.parameters) w = std::max(w, p.path.size());
    // Columns: short names of the 15 quantities.
    const char* const shortname[kQuantities] = {"ftr_lat", "ftr_yaw", "ftr_warp", "rtr_lat",
                                                "rtr_yaw", "rtr_warp", "body_lat", "body_yaw",
                                                "body_roll", "axle1_F", "axle2_F", "axle3_F",
                                                "axle4_F", "cp_pos", "cp_F"};
    for (const SpeedSensitivity& r : s.runs) {
        for (int in = 0; in < 3; ++in) {
            const RmsSensitivity& rs = of(r, in);
            o += fmt::format("\nspeed {}, {}\n", speed_text(r.speed, us), input_name(in));
            o += fmt::format("{:<{}}", "parameter", w);
            for (int q = 0; q < kQuantities; ++q) o += fmt::format(" {:>9}", shortname[q]);
            o += "\n";
            for (std::size_t i = 0; i < s.parameters.size(); ++i) {
                o += fmt::format("{:<{}}", s.parameters[i].path, w);
                for (int q = 0; q < kQuantities; ++q) {
                    const double e = rs.elasticity[i][q];
                    o += std::isfinite(e) ? fmt::format(" {:>9.3g}", e) : fmt::format(" {:>9}", "n/a");
                }
                o += "\n";
            }
        }
        o += fmt::format("least damping ratio {:.4g}: d zeta/dp [1 per parameter unit]\n",
                         r.least_damping.damping_ratio);
        for (std::size_t i = 0; i < s.parameters.size(); ++i)
            o += fmt::format("  {:<{}} {:>12.4g} per {}\n", s.parameters[i].path, w,
                             r.least_damping.derivative[i] * parameter_factor(s.parameters[i], us),
                             parameter_unit(s.parameters[i], us));
        const std::size_t at = std::size_t(&r - s.runs.data());
        if (at < s.extended.size()) {
            const ExtendedSensitivity& x = s.extended[at];
            // The largest L/V of the combined input, its axle's elasticities.
            std::size_t worst = 0;
            const auto& lv = x.lateral_to_vertical[std::size_t(ExtendedInput::combined)];
            for (std::size_t a = 1; a < lv.size(); ++a)
                if (lv[a].value > lv[worst].value) worst = a;
            o += fmt::format("ride and L/V (combined), elasticities [-]; a_w in m/s^2\n{:<{}}",
                             "parameter", w);
            std::vector<const ScalarSensitivity*> cols;
            std::size_t cw = 12;  // wide enough for every heading
            for (const BodyPointSensitivity& b : x.body_points) cw = std::max(cw, b.point.name.size() + 3);
            for (const BodyPointSensitivity& b : x.body_points) {
                o += fmt::format(" {:>{}}", "Wz " + b.point.name, cw);
                cols.push_back(&b.sperling_wz[std::size_t(ExtendedInput::combined)]);
            }
            for (const BodyPointSensitivity& b : x.body_points) {
                o += fmt::format(" {:>{}}", "aw " + b.point.name, cw);
                cols.push_back(&b.iso2631_wd_rms[std::size_t(ExtendedInput::combined)]);
            }
            o += fmt::format(" {:>{}}\n", fmt::format("L/V axle {}", worst + 1), cw);
            cols.push_back(&lv[worst]);
            o += fmt::format("{:<{}}", "value", w);
            for (const ScalarSensitivity* c : cols)
                o += std::isfinite(c->value) ? fmt::format(" {:>{}.4g}", c->value, cw)
                                             : fmt::format(" {:>{}}", "n/a", cw);
            o += "\n";
            for (std::size_t i = 0; i < s.parameters.size(); ++i) {
                o += fmt::format("{:<{}}", s.parameters[i].path, w);
                for (const ScalarSensitivity* c : cols) {
                    const double e = c->elasticity[i];
                    o += std::isfinite(e) ? fmt::format(" {:>{}.3g}", e, cw) : fmt::format(" {:>{}}", "n/a", cw);
                }
                o += "\n";
            }
        }
    }
    const CriticalSpeedSensitivity& c = s.critical;
    o += "\n";
    if (!c.found) {
        o += fmt::format("critical speed: {} in the search range: no derivative\n",
                         to_string(c.search.status));
        return o;
    }
    const double fv = si_factor(Dimension::speed, us);
    o += fmt::format("critical speed {}: dVc/dp and elasticity\n", speed_text(c.critical_speed, us));
    for (std::size_t i = 0; i < s.parameters.size(); ++i) {
        if (!std::isfinite(c.derivative[i])) {
            o += fmt::format("  {:<{}} {:>12}\n", s.parameters[i].path, w, "n/a");
            continue;
        }
        o += fmt::format("  {:<{}} {:>12.4g} {} per {}   elasticity {:.4g}\n", s.parameters[i].path, w,
                         c.derivative[i] * parameter_factor(s.parameters[i], us) / fv,
                         output_unit(Dimension::speed, us), parameter_unit(s.parameters[i], us),
                         c.elasticity[i]);
    }
    return o;
}

std::vector<OutputFile> render_sensitivity_outputs(const Study& study, const SensitivityStudy& s,
                                                   const std::vector<int>& quantities) {
    std::vector<OutputFile> files = render_tornado_svgs(study, s, quantities);
    files.push_back({"sensitivity.json", sensitivity_json(study, s)});
    files.push_back({"sensitivity.txt", sensitivity_text(study, s)});
    return files;
}

std::vector<std::string> sensitivity_console_messages(const SensitivityStudy& s,
                                                      const SensitivityRequest& request,
                                                      UnitSystem system) {
    std::vector<std::string> out;
    for (const auto& r : s.runs)
        for (const auto& w : r.warnings)
            // A band value is a note, as in run (console.cpp), not a fault.
            out.push_back(fmt::format("{}: {}: {}", w.code == "band_cutoff" ? "note" : "warning",
                                      speed_text(r.speed, system), w.message));
    if (!s.critical.found)
        out.push_back(fmt::format("note: no critical speed in {}-{}: its derivatives are null",
                                  speed_text(request.critical_from, system),
                                  speed_text(request.critical_to, system)));
    return out;
}

}  // namespace fr9dof::io
