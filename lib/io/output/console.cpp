// The console text of the commands (fr9dof/io/console.hpp): the run's grouped warnings and
// the modes table.
#include "fr9dof/io/console.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <string_view>

#include "fr9dof/io/results.hpp"
#include "fr9dof/fr9dof.hpp"

namespace fr9dof::io {

std::string band_values_note() {
    return "note: band values: each rms is the root of its PSD integrated over the grid's "
           "band only, as FR9DOF's RMS was. The track's alignment and crosslevel spectra grow "
           "as 1/Omega^2 towards long wavelengths and the car follows the track there, so "
           "its lateral displacements take most of their variance below the band's lowest "
           "frequency (forces and accelerations do not). For the whole rms extend the grid "
           "downwards (\"frequency_grid\", docs/config.md) and check that the share falls; "
           "to compare with FR9DOF read the band value as it did (\"band_cutoff_warning\": 1 "
           "drops this note). The shares are cutoff_share in results.json";
}

std::vector<std::string> run_console_messages(const std::vector<SpeedResult>& results,
                                              UnitSystem s) {
    struct Group {
        std::string key, first_message;
        bool same = true;
        std::vector<double> speeds;  // [config units], each once
        std::size_t count = 0;       // warnings in the group
    };
    std::vector<Group> groups;
    std::vector<double> unstable;
    for (const auto& r : results) {
        for (const auto& w : effective_warnings(r)) {
            // One group per code, and per input for the input's warnings ("alignment: ...").
            const std::string key =
                w.code + "|" + (w.input ? std::string(input_name(*w.input)) : "");
            auto g = std::find_if(groups.begin(), groups.end(),
                                  [&](const Group& x) { return x.key == key; });
            if (g == groups.end()) {
                groups.push_back({key, w.message, true, {}, 0});
                g = std::prev(groups.end());
            } else if (g->first_message != w.message) {
                g->same = false;
            }
            ++g->count;
            const double v = speed_in_units(r.speed, s);
            // Each speed once: a warning of every frequency at one speed is one "speed 40".
            if (g->speeds.empty() || g->speeds.back() != v) g->speeds.push_back(v);
        }
        if (r.stability.checked && !r.stability.stable)
            unstable.push_back(speed_in_units(r.speed, s));
    }
    std::vector<std::string> lines;
    const std::string_view unit = unit_label(Dimension::speed, s);
    bool band_values = false;
    for (const auto& g : groups) {
        const bool one = g.speeds.size() == 1;
        std::string where = fmt::format("speed{} {:g} {}", one ? "" : "s",
                                        fmt::join(g.speeds, ", "), unit);
        if (g.count > g.speeds.size()) where += fmt::format(" ({} warnings)", g.count);
        // A band value is what FR9DOF computed, not a fault: a note, explained once below.
        const bool band = g.key.rfind("band_cutoff|", 0) == 0;
        band_values = band_values || band;
        const char* level = band ? "note" : "warning";
        if (g.count == 1 || g.same)
            lines.push_back(fmt::format("{}: {}: {}", level, where, g.first_message));
        else
            lines.push_back(fmt::format(
                "{}: {}: {} (at {:g} {}; the text at each speed is in report.txt and "
                "results.json)",
                level, where, g.first_message, g.speeds.front(), unit));
    }
    if (band_values) lines.push_back(band_values_note());
    if (!unstable.empty())
        lines.push_back(fmt::format(
            "note: speed{} {:g} {}: the car is unstable; the forced response is written anyway, "
            "flagged \"stable\": false in results.json and marked in report.txt, rms.csv and the "
            "plots (it is not a stationary response); --no-stability-check skips the check",
            unstable.size() == 1 ? "" : "s", fmt::join(unstable, ", "), unit));
    return lines;
}

std::vector<std::string> ride_console_messages(const std::vector<SpeedResult>& results,
                                               const std::vector<ExtendedResponses>& extended,
                                               UnitSystem units) {
    std::vector<std::string> lines;
    for (const SpeedResult& r : results)
        for (const Warning& w : effective_warnings(r))
            if (w.code == "unstable_speed" || w.code == "singular_frequency")
                lines.push_back(fmt::format("warning: speed {:g} {}: {}",
                                            speed_in_units(r.speed, units),
                                            unit_label(Dimension::speed, units), w.message));
    // Once per kind: the ride band warning is the same at every speed.
    std::vector<std::string> seen;
    for (const ExtendedResponses& x : extended)
        for (const Warning& w : x.warnings) {
            if (std::find(seen.begin(), seen.end(), w.code) != seen.end()) continue;
            seen.push_back(w.code);
            lines.push_back("warning: " + w.message);
        }
    return lines;
}

namespace {

std::string dominant_text(const Mode& m) {
    std::string text;
    for (const ModeComponent& c : m.dominant) {
        if (!text.empty()) text += ", ";
        text += fmt::format("{} {:.2f} at {:.0f} deg", dof_names()[static_cast<std::size_t>(c.dof)],
                            c.amplitude, c.phase_deg);
    }
    return text;
}

}  // namespace

std::string modes_table(const Study& study, const ModelOptions& options,
                        const std::vector<ModesAtSpeed>& speeds, bool shapes) {
    const UnitSystem units = study.unit_system;
    const std::string speed_unit(unit_label(Dimension::speed, units));
    const std::string length_unit(unit_label(Dimension::length, units));
    const double length_scale = mode_length_scale(study.vehicle);
    std::string text = fmt::format(
        "fr9dof modes: {}{}formulation {}\n"
        "shapes: lateral DOFs divided by the semi gauge a = {:.4g} {}; amplitude relative to "
        "the largest component, phase in deg\n",
        study.label, study.label.empty() ? "" : ", ", to_string(options.formulation()),
        from_si(length_scale, Dimension::length, units), length_unit);
    for (const ModesAtSpeed& s : speeds) {
        const double v = s.speed;
        text += fmt::format(
            "\nspeed {:g} {}{}: {}, max Re(s) = {:.4g} 1/s; kinematic frequency "
            "{:.4g} Hz (rigid truck), {:.4g} Hz (wheelset)\n",
            speed_in_units(v, units), speed_unit,
            units == UnitSystem::SI ? std::string() : fmt::format(" ({:.6g} m/s)", v),
            s.stable ? "stable" : "UNSTABLE", s.max_real_part, s.truck_kinematic_hz,
            s.wheelset_kinematic_hz);
        text += fmt::format("  {:>2}  {:>9}  {:>9}  {:>8}  {:>10}  {:>10}  {:<6}  {}\n", "#",
                            "f_n [Hz]", "f_d [Hz]", "damping", "Re(s) 1/s", "Im(s) 1/s", "stable",
                            "description");
        int index = 0;
        for (const Mode& m : s.modes) {
            text += fmt::format(
                "  {:>2}  {:>9.4f}  {:>9.4f}  {:>8.4f}  {:>10.4g}  {:>10.4g}  {:<6}  {}\n", ++index,
                m.natural_frequency_hz, m.damped_frequency_hz, m.damping_ratio, m.eigenvalue.real(),
                m.eigenvalue.imag(), m.stable ? "yes" : "NO", m.description);
            if (shapes) text += fmt::format("  {:>2}  {}\n", "", dominant_text(m));
        }
    }
    return text;
}

std::string modes_unstable_note(const ModesAtSpeed& s, UnitSystem units) {
    if (s.stable) return "";
    return fmt::format(
        "note: speed {:g} {}: the car is unstable (a mode has a damping ratio <= 0); a forced "
        "response at this speed is not a stationary response",
        speed_in_units(s.speed, units), unit_label(Dimension::speed, units));
}

std::string run_timing_text(const RunTiming& t) {
    return fmt::format(
        "timing: analysis {:.1f} ms ({} speeds x {} frequencies, transfer kernel {}), "
        "rendering {:.1f} ms, writing {} files ({:.1f} MB) {:.1f} ms",
        t.analysis_ms, t.speeds, t.frequencies, transfer_kernel_version(), t.rendering_ms,
        t.files, static_cast<double>(t.bytes) / 1e6, t.writing_ms);
}

std::string validate_summary(const Study& cfg) {
    std::string extra;
    if (cfg.source_kind == "deck") extra = fmt::format(", deck layout {}", cfg.deck_axle_layout);
    if (cfg.sweep) extra += fmt::format(", sweep of {} cases", case_count(cfg.sweep->definition));
    return fmt::format("ok ({} speeds, {} frequencies, formulation {}{})", cfg.speeds.size(),
                       cfg.f_hz.size(),
                       cfg.analysis.model.formulation() == Formulation::fr9dof ? "fr9dof" : "corrected",
                       extra);
}

}  // namespace fr9dof::io
