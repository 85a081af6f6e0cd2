// The JSON documents of the stability commands (fr9dof/io/stability_output.hpp).
#include "fr9dof/io/stability_output.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fmt/core.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "fr9dof/io/error.hpp"
#include "json_dom.hpp"
#include "output_detail.hpp"

namespace fr9dof::io {
namespace {

// Ordered: the keys are written in the order below (identification first, then the
// results), as results.json's are, not alphabetically.
using json = nlohmann::ordered_json;
using detail::number_or_null;

json complex_json(std::complex<double> z) { return json{{"re", z.real()}, {"im", z.imag()}}; }


json series_json(const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(number_or_null(x));
    return a;
}

json mode_json(const Mode& m) {
    json dominant = json::array();
    for (const ModeComponent& c : m.dominant) {
        dominant.push_back({{"dof", std::string(dof_names()[static_cast<std::size_t>(c.dof)])},
                            {"amplitude", c.amplitude},
                            {"phase_deg", c.phase_deg}});
    }
    json shape = json::array();
    for (int i = 0; i < kDofs; ++i) {
        shape.push_back({{"dof", std::string(dof_names()[static_cast<std::size_t>(i)])},
                         {"re", m.shape(i).real()},
                         {"im", m.shape(i).imag()}});
    }
    return json{{"eigenvalue", complex_json(m.eigenvalue)},
                {"natural_frequency_hz", m.natural_frequency_hz},
                {"damped_frequency_hz", m.damped_frequency_hz},
                {"damping_ratio", m.damping_ratio},
                {"oscillatory", m.oscillatory},
                {"stable", m.stable},
                {"kinematic", m.kinematic},
                {"description", m.description},
                {"energy_share",
                 {{"front_truck", m.energy.front_truck},
                  {"rear_truck", m.energy.rear_truck},
                  {"car_body", m.energy.car_body}}},
                {"dominant", dominant},
                {"shape", shape}};
}

}  // namespace

ModesAtSpeed modes_at_speed(const Study& study, const ModelOptions& options, double speed) {
    ModesAtSpeed out;
    out.speed = speed;
    const VehicleModel model = build_model(study.vehicle, speed, options);
    out.modes = modes(model);
    out.max_real_part = -std::numeric_limits<double>::infinity();
    for (const Mode& m : out.modes) {
        out.max_real_part = std::max(out.max_real_part, m.eigenvalue.real());
        out.stable = out.stable && m.stable;
    }
    out.truck_kinematic_hz = truck_kinematic_frequency_hz(study.vehicle, speed);
    out.wheelset_kinematic_hz = wheelset_kinematic_frequency_hz(study.vehicle, speed);
    return out;
}

std::string modes_json(const Study& study, const ModelOptions& options,
                       const std::vector<ModesAtSpeed>& speeds) {
    const UnitSystem units = study.unit_system;
    const double length_scale = mode_length_scale(study.vehicle);
    json out{{"format_version", 1},
             {"command", "modes"},
             {"unit_system", std::string(to_string(units))},
             {"source", study.source.string()},
             {"formulation", std::string(to_string(options.formulation()))},
             {"unit", std::string(unit_label(Dimension::speed, units))},
             {"length_scale",
              {{"value", from_si(length_scale, Dimension::length, units)},
               {"unit", std::string(unit_label(Dimension::length, units))},
               {"meaning", "semi gauge a: lateral DOFs are divided by it in mode shapes"}}},
             {"speeds", json::array()}};
    for (const ModesAtSpeed& s : speeds) {
        json js{{"speed", speed_in_units(s.speed, units)},
                {"speed_m_per_s", s.speed},
                {"stable", s.stable},
                {"max_real_part", s.max_real_part},
                {"kinematic_frequency_hz",
                 {{"truck", s.truck_kinematic_hz}, {"wheelset", s.wheelset_kinematic_hz}}},
                {"modes", json::array()}};
        for (const Mode& m : s.modes) js["modes"].push_back(mode_json(m));
        out["speeds"].push_back(std::move(js));
    }
    return out.dump(2) + "\n";
}

std::string critical_speed_json(const Study& study, const ModelOptions& options,
                                const CriticalSpeedResult& r, const CriticalSpeedRequest& o) {
    const UnitSystem units = study.unit_system;
    json out{
        {"format_version", 1},
        {"command", "critical-speed"},
        {"unit_system", std::string(to_string(units))},
        {"source", study.source.string()},
        {"critical_speed",
         r.critical_speed ? json(speed_in_units(*r.critical_speed, units)) : json(nullptr)},
        {"critical_speed_m_per_s", r.critical_speed ? json(*r.critical_speed) : json(nullptr)},
        {"unit", std::string(unit_label(Dimension::speed, units))},
        {"formulation", std::string(to_string(options.formulation()))},
        {"status", std::string(to_string(r.status))},
        {"range", {{"from", o.from}, {"to", o.to}}},
        {"tolerance", o.tolerance},
        {"steps", o.steps},  // as requested (--steps)
        // The coarse steps the scan took (at least kScanStepsPerDecade per decade) and the
        // speeds at which it solved the eigenproblem (coarse, refinements and tracking
        // halvings: the loci's speeds; the bisection's are in "evaluations" only).
        {"scan_steps", critical_speed_scan_steps(to_si(o.from, Dimension::speed, units),
                                                 to_si(o.to, Dimension::speed, units), o.steps)},
        {"speeds_evaluated", r.speeds.size()},
        {"bracket", r.status == CriticalSpeedStatus::found
                        ? json{{"low", speed_in_units(r.bracket_low, units)},
                               {"high", speed_in_units(r.bracket_high, units)}}
                        : json(nullptr)},
        {"evaluations", r.evaluations},
        {"min_tracking_mac", r.min_tracking_mac}};
    if (r.mode) {
        out["mode"] = {{"frequency_hz", r.mode->damped_frequency_hz},
                       {"natural_frequency_hz", r.mode->natural_frequency_hz},
                       {"damping_ratio", r.mode->damping_ratio},
                       {"eigenvalue", complex_json(r.mode->eigenvalue)},
                       {"kinematic", r.mode->kinematic},
                       {"description", r.mode->description}};
    } else {
        out["mode"] = nullptr;
    }
    if (o.loci) {
        json speeds = json::array();
        for (double v : r.speeds) speeds.push_back(speed_in_units(v, units));
        json loci = json::array();
        for (std::size_t l = 0; l < r.loci.size(); ++l) {
            const ModeLocus& locus = r.loci[l];
            loci.push_back({{"description", locus.description},
                            {"goes_unstable", static_cast<int>(l) == r.locus},
                            {"damped_frequency_hz", series_json(locus.damped_frequency_hz)},
                            {"natural_frequency_hz", series_json(locus.natural_frequency_hz)},
                            {"damping_ratio", series_json(locus.damping_ratio)}});
        }
        out["loci"] = {{"speeds", speeds}, {"modes", loci}};
    }
    return out.dump(2) + "\n";
}

void check_critical_speed_request(const CriticalSpeedRequest& o, UnitSystem units) {
    const std::string unit(unit_label(Dimension::speed, units));
    if (!std::isfinite(o.from) || o.from <= 0)
        throw IoError(usage, "--from", fmt::format("speed {:g} {} must be > 0", o.from, unit));
    if (!std::isfinite(o.to) || o.to <= o.from)
        throw IoError(usage, "--to",
                      fmt::format("speed {:g} {} must be greater than --from {:g} {}", o.to, unit,
                                  o.from, unit));
    if (!std::isfinite(o.tolerance) || o.tolerance <= 0)
        throw IoError(usage, "--tol",
                      fmt::format("tolerance {:g} {} must be > 0", o.tolerance, unit));
    // Bounded before the work: a step is an eigenvalue solve and a stored locus, about 1 ms
    // and 9 kB on the sample car (10,000 steps: 9 s, 93 MB measured).
    if (o.steps < 1 || o.steps > 10000)
        throw IoError(usage, "--steps",
                      fmt::format("{} must be in 1 .. 10000 (a step is an eigenvalue solve, "
                                  "about 1 ms and 9 kB: 10000 steps take about 10 s and 90 MB)",
                                  o.steps));
    if (auto m = check_speed_range(to_si(o.from, Dimension::speed, units), units); !m.empty())
        throw IoError(usage, "--from", m);
    if (auto m = check_speed_range(to_si(o.to, Dimension::speed, units), units); !m.empty())
        throw IoError(usage, "--to", m);
}

CriticalSpeedResult find_critical_speed(const Study& study, const ModelOptions& options,
                                        const CriticalSpeedRequest& request, UnitSystem system,
                                        CriticalSpeedProgress progress) {
    CriticalSpeedOptions search;
    search.model = options;
    search.tolerance_m_per_s = to_si(request.tolerance, Dimension::speed, system);
    search.coarse_steps = request.steps;
    search.progress = std::move(progress);
    return critical_speed(study.vehicle, to_si(request.from, Dimension::speed, system),
                          to_si(request.to, Dimension::speed, system), search);
}

std::string critical_speed_text(const Study& study, const ModelOptions& options,
                                const CriticalSpeedResult& r, const CriticalSpeedRequest& o) {
    const UnitSystem units = study.unit_system;
    const std::string unit(unit_label(Dimension::speed, units));
    std::string out = fmt::format(
        "fr9dof critical-speed: {}{}formulation {}, {:g} .. {:g} {}, tolerance {:g} {}\n",
        study.label, study.label.empty() ? "" : ", ", to_string(options.formulation()), o.from,
        o.to, unit, o.tolerance, unit);
    switch (r.status) {
        case CriticalSpeedStatus::found:
            // The SI value in parentheses only for a US study (an SI one would repeat it).
            out += fmt::format(
                "critical speed: {:.6g} {}{}, bracket {:.6g} .. {:.6g} {}\n",
                speed_in_units(*r.critical_speed, units), unit,
                units == UnitSystem::SI ? std::string()
                                        : fmt::format(" ({:.6g} m/s)", *r.critical_speed),
                speed_in_units(r.bracket_low, units), speed_in_units(r.bracket_high, units), unit);
            out += fmt::format("unstable mode: {}, {:.4g} Hz\n", r.mode->description,
                               r.mode->damped_frequency_hz);
            break;
        case CriticalSpeedStatus::none_in_range:
            out += fmt::format("critical speed: none in the range (stable from {:g} to {:g} {})\n",
                               o.from, o.to, unit);
            break;
        case CriticalSpeedStatus::unstable_at_start:
            out += fmt::format("critical speed: below the range, already unstable at {:g} {}\n",
                               o.from, unit);
            out += fmt::format("least damped mode there: {}, {:.4g} Hz, damping ratio {:.4g}\n",
                               r.mode->description, r.mode->damped_frequency_hz,
                               r.mode->damping_ratio);
            break;
    }
    out += fmt::format("{} eigenvalue problems, {} tracked modes, worst tracking MAC {:.3f}\n",
                       r.evaluations, r.loci.size(), r.min_tracking_mac);
    return out;
}

std::string critical_speed_progress(double speed, const CriticalSpeedRequest& o,
                                    UnitSystem units, int evaluations) {
    return fmt::format("critical-speed: scan at {:.6g} of {:g} .. {:g} {}, {} eigenvalue problems",
                       speed_in_units(speed, units), o.from, o.to,
                       unit_label(Dimension::speed, units), evaluations);
}

std::string critical_speed_note(const CriticalSpeedResult& r, const CriticalSpeedRequest& o,
                                UnitSystem units) {
    if (r.status != CriticalSpeedStatus::unstable_at_start) return "";
    return fmt::format(
        "note: the car is already unstable at --from {:g} {}; lower --from to find the critical "
        "speed",
        o.from, unit_label(Dimension::speed, units));
}

}  // namespace fr9dof::io
