// The files of a sweep (fr9dof/io/sweep_output.hpp): cases.jsonl lines, summary.csv rows
// and sweep.json, in the study's unit system.
#include "fr9dof/io/sweep_output.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../input/input.hpp"  // clean_from_si, parameter_dimension
#include "output_detail.hpp"
#include "number_text.hpp"

namespace fr9dof::io {
namespace {

using ojson = nlohmann::ordered_json;
using detail::column_name;
using detail::csv_field;

/// The unit label of an RMS column, as results.json and rms.csv write it ("rad" for angles).
std::string rms_unit(TrackInput input, int column, UnitSystem us) {
    return spectrum_column_unit(column, input, us);
}

/// The speed as the grid defines it (12 significant digits, no conversion noise).
double speed_out(double v_si, UnitSystem us) { return speed_in_units(v_si, us); }

/// The unit of a quantity's RMS in the output unit system.
Dimension rms_dimension(TrackInput input, int column) {
    if (column == kTrackInputColumn)
        return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
    return quantity_dimension(column);
}

double axis_value_out(const SweepAxis& axis, double v, UnitSystem us) {
    if (axis.kind == AxisKind::scale) return v;
    const auto dim = detail::parameter_dimension(axis.paths.front());
    return dim ? from_si(v, *dim, us) : v;
}

std::string axis_unit(const SweepAxis& axis, UnitSystem us) {
    if (axis.kind == AxisKind::scale) return "-";
    const auto dim = detail::parameter_dimension(axis.paths.front());
    return dim ? std::string(unit_label(*dim, us)) : std::string();
}

/// What gives an input's spectrum, for summary.csv: "eq15" / "eq16", or "table:<file>"
/// ("table:inline" for a table written in the config).
std::string spectrum_of(const Study& s, TrackInput input) {
    const bool alignment = input == TrackInput::alignment;
    if (!(alignment ? s.track.alignment : s.track.crosslevel)) return alignment ? "eq15" : "eq16";
    const std::string& file = alignment ? s.alignment_table_file : s.crosslevel_table_file;
    return "table:" + (file.empty() ? std::string("inline") : file);
}

/// sweep.json's "track" of a tabulated study: per input, the equation or the table (its
/// source, points, range in the study's units, tail rules). The constants the axes may
/// change are in the config.
ojson track_description(const Study& s) {
    const UnitSystem us = s.unit_system;
    ojson j;
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        const bool alignment = input == TrackInput::alignment;
        const auto& table = alignment ? s.track.alignment : s.track.crosslevel;
        ojson d;
        if (!table) {
            d["spectrum"] = alignment ? "eq15" : "eq16";
        } else {
            const std::string& file = alignment ? s.alignment_table_file : s.crosslevel_table_file;
            auto tail = [](const TableTail& t) -> ojson {
                if (t.kind == TableTail::Kind::error) return "error";
                return {{"power_law_exponent", t.exponent}};
            };
            d["spectrum"] = "table";
            d["source"] = file.empty() ? std::string("inline") : file;
            d["points"] = table->omega.size();
            d["spatial_frequency_unit"] = us == UnitSystem::US ? "rad/ft" : "rad/m";
            d["spatial_frequency_range"] = {
                detail::clean_from_si(table->omega.front(), Dimension::spatial_frequency, us),
                detail::clean_from_si(table->omega.back(), Dimension::spatial_frequency, us)};
            d["below"] = tail(table->below);
            d["above"] = tail(table->above);
        }
        j[alignment ? "alignment" : "crosslevel"] = std::move(d);
    }
    return j;
}

/// The body points of the study's ride (the config's, or the base car's defaults; with the
/// defaults a case's own car places them, sweep.hpp), none without a "ride" object.
std::vector<BodyPoint> ride_points(const Study& s) {
    if (!s.ride) return {};
    return s.ride->body_points.empty() ? default_body_points(s.vehicle) : s.ride->body_points;
}

constexpr std::array<ExtendedInput, kExtendedInputs> kRideInputs = {
    ExtendedInput::alignment, ExtendedInput::crosslevel, ExtendedInput::combined};

/// cases.jsonl's "ride" of a case: per point its name, per input the three values [SI] and
/// the band flags (NaN -> null); an empty array for a case without ride values (failed).
ojson ride_member(const SweepCaseResult& r) {
    ojson points = ojson::array();
    for (const BodyPointRide& b : r.ride) {
        ojson p;
        p["name"] = b.point.name;
        for (const ExtendedInput in : kRideInputs) {
            const auto i = std::size_t(in);
            p[to_string(in)] = {{"acceleration_rms", b.acceleration_rms[i]},
                                {"sperling_wz", b.sperling_wz[i].value},
                                {"sperling_band_complete", b.sperling_wz[i].band_complete},
                                {"iso2631_wd_rms", b.iso2631_wd_rms[i].value},
                                {"iso2631_band_complete", b.iso2631_wd_rms[i].band_complete}};
        }
        points.push_back(std::move(p));
    }
    return points;
}

/// A CSV number field: the convention of every CSV (number_text.hpp: 10 significant
/// digits, an empty field for a non-finite value, no "-0").
std::string num(double v) { return detail::csv_number(v); }


}  // namespace

namespace {

ojson case_line(const SweepCaseResult& r, const SweepDefinition& def, UnitSystem us, bool ride) {
    ojson j;
    j["case"] = r.index;
    j["speed"] = speed_out(r.speed, us);
    ojson params = ojson::object();
    for (std::size_t k = 0; k < def.axes.size(); ++k)
        params[def.axes[k].name] = axis_value_out(def.axes[k], r.axis_values[k], us);
    j["parameters"] = std::move(params);
    if (r.stability.checked) {
        j["stable"] = r.stability.stable;
        j["max_real_part"] = r.stability.max_real_part;
    } else {
        j["stable"] = nullptr;
        j["max_real_part"] = nullptr;
    }
    ojson rms;
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        const auto& values = input == TrackInput::alignment ? r.alignment_rms : r.crosslevel_rms;
        ojson col;
        for (int c = 0; c < kSpectra; ++c)
            col[column_name(c)] = from_si(values[c], rms_dimension(input, c), us);  // NaN -> null
        rms[input == TrackInput::alignment ? "alignment" : "crosslevel"] = std::move(col);
    }
    j["rms"] = std::move(rms);
    if (ride) j["ride"] = ride_member(r);  // only with a "ride" object (else as before)
    std::map<std::string, int> codes;
    for (const auto& w : r.warnings) ++codes[w.code];
    ojson warnings = ojson::object();
    for (const auto& [code, n] : codes) warnings[code] = n;
    j["warnings"] = std::move(warnings);
    if (!r.error.empty()) j["error"] = r.error;
    return j;
}

std::string csv_header(const Study& study, const SweepDefinition& def, UnitSystem us) {
    std::string h = fmt::format("case,speed [{}]", unit_label(Dimension::speed, us));
    for (const auto& a : def.axes)
        h += "," + csv_field(fmt::format("{} [{}]", a.name, axis_unit(a, us)));
    // Only with a table (the columns of a sweep on eqs. 15-16 stay as they were).
    if (study.track.tabulated())
        h += ",alignment_spectrum,crosslevel_spectrum";
    h += ",stable,max_real_part [1/s]";
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel})
        for (int c = 0; c < kSpectra; ++c)
            h += fmt::format(",{}/{}_rms [{}]",
                             input == TrackInput::alignment ? "alignment" : "crosslevel",
                             column_name(c), rms_unit(input, c, us));
    h += ",warnings,error";
    // With a "ride" object only, after every other column (so those keep their places).
    for (const BodyPoint& p : ride_points(study))
        for (const ExtendedInput in : kRideInputs) {
            const std::string c = p.name + "/" + to_string(in) + "/";
            for (const char* name :
                 {"acceleration_rms [m/s^2]", "sperling_wz [-]", "sperling_band_complete",
                  "iso2631_wd_rms [m/s^2]", "iso2631_band_complete"})
                h += "," + csv_field(c + name);
        }
    return h + "\r\n";
}

std::string csv_row(const Study& study, const SweepCaseResult& r, const SweepDefinition& def,
                    UnitSystem us) {
    std::string row = fmt::format("{},{}", r.index, num(speed_out(r.speed, us)));
    for (std::size_t k = 0; k < def.axes.size(); ++k)
        row += "," + num(axis_value_out(def.axes[k], r.axis_values[k], us));
    if (study.track.tabulated())
        row += "," + csv_field(spectrum_of(study, TrackInput::alignment)) + "," +
               csv_field(spectrum_of(study, TrackInput::crosslevel));
    row += r.stability.checked ? (r.stability.stable ? ",true," : ",false,") : ",,";
    row += r.stability.checked ? num(r.stability.max_real_part) : std::string();
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        const auto& values = input == TrackInput::alignment ? r.alignment_rms : r.crosslevel_rms;
        for (int c = 0; c < kSpectra; ++c)
            row += "," + num(from_si(values[c], rms_dimension(input, c), us));
    }
    std::map<std::string, int> codes;
    for (const auto& w : r.warnings) ++codes[w.code];
    std::string warn;
    for (const auto& [code, n] : codes)
        warn += fmt::format("{}{}:{}", warn.empty() ? "" : ";", code, n);
    row += "," + csv_field(warn) + "," + csv_field(r.error);
    // Ride columns (docs/cli.md "Conventions": 10 significant digits, empty when not finite;
    // every field empty for a case without ride values, a failed one).
    const std::size_t points = ride_points(study).size();
    for (std::size_t p = 0; p < points; ++p)
        for (const ExtendedInput in : kRideInputs) {
            if (p >= r.ride.size()) {
                row += ",,,,,";
                continue;
            }
            const BodyPointRide& b = r.ride[p];
            const auto i = std::size_t(in);
            row += ',';
            detail::append_csv_number(row, b.acceleration_rms[i]);
            row += ',';
            detail::append_csv_number(row, b.sperling_wz[i].value);
            row += b.sperling_wz[i].band_complete ? ",true," : ",false,";
            detail::append_csv_number(row, b.iso2631_wd_rms[i].value);
            row += b.iso2631_wd_rms[i].band_complete ? ",true" : ",false";
        }
    return row + "\r\n";
}

ojson describe(const Study& config, const SweepDefinition& def, const SweepSummary& summary,
               std::size_t shard_index, std::size_t shard_count) {
    const UnitSystem us = config.unit_system;
    ojson j;
    j["format_version"] = kSweepFormatVersion;
    j["unit_system"] = std::string(to_string(us));
    j["formulation"] = std::string(to_string(config.analysis.model.formulation()));
    j["fr9dof_version"] = version_string();
    j["transfer_kernel"] = transfer_kernel_version();
    j["config"] = config.source.string();
    j["label"] = config.label;
    j["check_stability"] = config.analysis.check_stability;
    j["grid"] = {{"points", config.f_hz.size()},
                 {"fstart_hz", config.f_hz.empty() ? 0.0 : config.f_hz.front()},
                 {"fstop_hz", config.f_hz.empty() ? 0.0 : config.f_hz.back()}};
    if (config.track.tabulated())  // absent on eqs. 15-16 (as before)
        j["track"] = track_description(config);
    ojson speeds = ojson::array();
    for (double v : def.speeds) speeds.push_back(speed_out(v, us));
    j["speeds"] = std::move(speeds);
    ojson axes = ojson::array();
    for (const auto& a : def.axes) {
        ojson values = ojson::array();
        for (double v : a.values) values.push_back(axis_value_out(a, v, us));
        axes.push_back({{"name", a.name},
                        {"paths", a.paths},
                        {"kind", a.kind == AxisKind::scale ? "scale" : "values"},
                        {"unit", axis_unit(a, us)},
                        {"values", std::move(values)}});
    }
    j["axes"] = std::move(axes);
    j["case_order"] =
        "index = ((i_0 n_1 + i_1) n_2 + ...) n_speeds + i_speed (first axis slowest, speed "
        "fastest)";
    j["cases_total"] = summary.cases_total;
    j["shard"] = {{"k", shard_index + 1}, {"n", shard_count}};
    j["cases_run"] = summary.cases_run;
    j["unstable"] = summary.unstable;
    j["failed"] = summary.failed;
    ojson units;
    units["speed"] = std::string(unit_label(Dimension::speed, us));
    units["max_real_part"] = "1/s";
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        ojson col;
        for (int c = 0; c < kSpectra; ++c)
            col[column_name(c)] = rms_unit(input, c, us);
        units["rms"][input == TrackInput::alignment ? "alignment" : "crosslevel"] = std::move(col);
    }
    j["units"] = std::move(units);
    if (config.ride) {  // absent without a "ride" object (as before)
        ojson ride;
        ride["coherence"] = config.ride->coherence;
        ride["default_points"] = config.ride->body_points.empty();
        ride["acceleration"] =
            "body-fixed lateral accelerometer: -w^2 y_P + g phi_C, positive to the left "
            "(docs/model.md 13.3)";
        ojson points = ojson::array();
        for (const BodyPoint& p : ride_points(config))
            points.push_back(
                {{"name", p.name},
                 {"distance_ahead", detail::clean_from_si(p.distance_ahead, Dimension::length, us)},
                 {"height_above_cg",
                  detail::clean_from_si(p.height_above_cg, Dimension::length, us)}});
        ride["points"] = std::move(points);
        ride["inputs"] = {"alignment", "crosslevel", "combined"};
        ride["units"] = {{"distance_ahead", std::string(unit_label(Dimension::length, us))},
                         {"height_above_cg", std::string(unit_label(Dimension::length, us))},
                         {"acceleration_rms", "m/s^2"},
                         {"sperling_wz", "-"},
                         {"iso2631_wd_rms", "m/s^2"}};
        j["ride"] = std::move(ride);
    }
    j["files"] = {"cases.jsonl", "summary.csv"};
    return j;
}


}  // namespace

std::string sweep_case_line(const Study& study, const SweepDefinition& sweep,
                            const SweepCaseResult& result) {
    return case_line(result, sweep, study.unit_system, study.ride.has_value()).dump() + "\n";
}

std::string sweep_csv_header(const Study& study, const SweepDefinition& sweep) {
    return csv_header(study, sweep, study.unit_system);
}

std::string sweep_csv_row(const Study& study, const SweepDefinition& sweep,
                          const SweepCaseResult& result) {
    return csv_row(study, result, sweep, study.unit_system);
}

std::string sweep_description_json(const Study& study, const SweepDefinition& sweep,
                                   const SweepSummary& summary, std::size_t shard_index,
                                   std::size_t shard_count) {
    return describe(study, sweep, summary, shard_index, shard_count).dump(2) + "\n";
}

std::size_t shard_case_count(const SweepDefinition& sweep, std::size_t shard_index,
                             std::size_t shard_count) {
    const std::size_t total = case_count(sweep);
    return total / shard_count + (shard_index < total % shard_count ? 1 : 0);
}

std::string sweep_summary_line(const Study& study, const SweepSummary& summary,
                               std::size_t shard_index, std::size_t shard_count, double seconds,
                               const std::string& outdir) {
    return fmt::format(
        "sweep: {} of {} cases (shard {}/{}), {} frequencies, {} thread{}, {:.2f} s, "
        "{} unstable, {} failed -> {}\n",
        summary.cases_run, summary.cases_total, shard_index + 1, shard_count, study.f_hz.size(),
        summary.threads, summary.threads == 1 ? "" : "s", seconds, summary.unstable,
        summary.failed, outdir);
}

}  // namespace fr9dof::io
