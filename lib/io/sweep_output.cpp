// The files of a sweep (fr9dof/io/sweep_output.hpp): cases.jsonl lines, summary.csv rows
// and sweep.json, in the study's unit system.
#include "fr9dof/io/sweep_output.hpp"

#include <fmt/core.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "detail.hpp"

namespace fr9dof::io {
namespace {

using ojson = nlohmann::ordered_json;
using detail::csv_field;

/// Name of the RMS column kTrackInputColumn in outputs.
constexpr const char* kTrackInputName = "track_input";

/// The unit label of an RMS column, as results.json and rms.csv write it ("rad" for angles).
std::string rms_unit(TrackInput input, int column, UnitSystem us) {
    return column == kTrackInputColumn ? detail::track_input_unit(input, us)
                                       : detail::quantity_unit(column, us);
}

/// The speed as the grid defines it (12 significant digits, no conversion noise).
double speed_out(double v_si, UnitSystem us) { return speed_in_units(v_si, us); }

/// The unit of a quantity's RMS in the output unit system.
Dimension rms_dimension(TrackInput input, int column) {
    if (column == kTrackInputColumn)
        return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
    return quantity_dimension(column);
}

std::string column_name(int column) {
    return column == kTrackInputColumn ? std::string(kTrackInputName)
                                       : std::string(quantity_names()[column]);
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
    if (!(alignment ? s.alignment_table : s.crosslevel_table)) return alignment ? "eq15" : "eq16";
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
        const auto& table = alignment ? s.alignment_table : s.crosslevel_table;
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

/// Shortest round-trip text of a double; "nan", "inf" as such (CSV).
std::string num(double v) {
    if (std::isnan(v)) return "nan";
    return fmt::format("{}", v);
}


}  // namespace

namespace {

ojson case_line(const SweepCaseResult& r, const SweepDefinition& def, UnitSystem us) {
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
    if (study.alignment_table || study.crosslevel_table)
        h += ",alignment_spectrum,crosslevel_spectrum";
    h += ",stable,max_real_part [1/s]";
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel})
        for (int c = 0; c < kSpectra; ++c)
            h += fmt::format(",{}/{}_rms [{}]",
                             input == TrackInput::alignment ? "alignment" : "crosslevel",
                             column_name(c), rms_unit(input, c, us));
    return h + ",warnings,error\r\n";
}

std::string csv_row(const Study& study, const SweepCaseResult& r, const SweepDefinition& def,
                    UnitSystem us) {
    std::string row = fmt::format("{},{}", r.index, num(speed_out(r.speed, us)));
    for (std::size_t k = 0; k < def.axes.size(); ++k)
        row += "," + num(axis_value_out(def.axes[k], r.axis_values[k], us));
    if (study.alignment_table || study.crosslevel_table)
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
    return row + "," + csv_field(warn) + "," + csv_field(r.error) + "\r\n";
}

ojson describe(const Study& config, const SweepDefinition& def, const SweepSummary& summary,
               std::size_t shard_index, std::size_t shard_count) {
    const UnitSystem us = config.unit_system;
    ojson j;
    j["format_version"] = kSweepFormatVersion;
    j["unit_system"] = std::string(to_string(us));
    j["formulation"] = std::string(to_string(config.analysis.model.formulation));
    j["fr9dof_version"] = version_string();
    j["transfer_kernel"] = transfer_kernel_version();
    j["config"] = config.source.string();
    j["label"] = config.label;
    j["check_stability"] = config.analysis.check_stability;
    j["grid"] = {{"points", config.f_hz.size()},
                 {"fstart_hz", config.f_hz.empty() ? 0.0 : config.f_hz.front()},
                 {"fstop_hz", config.f_hz.empty() ? 0.0 : config.f_hz.back()}};
    if (config.alignment_table || config.crosslevel_table)  // absent on eqs. 15-16 (as before)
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
    j["files"] = {"cases.jsonl", "summary.csv"};
    return j;
}


}  // namespace

std::string sweep_case_line(const Study& study, const SweepDefinition& sweep,
                            const SweepCaseResult& result) {
    return case_line(result, sweep, study.unit_system).dump() + "\n";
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

}  // namespace fr9dof::io
