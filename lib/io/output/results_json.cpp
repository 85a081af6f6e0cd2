// results.json of a run (the units of every output: units.cpp).
//
// Everything in results.json is in the config's unit system (unit_system), with the unit
// of each number in "units". Non-finite numbers are written as null, each array or value
// concerned with a "non_finite_output" warning in its run (never silently).
#include <fmt/core.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <charconv>
#include <complex>
#include <iterator>
#include <limits>
#include <set>
#include <utility>
#include <stdexcept>

#include "fr9dof/units.hpp"
#include "../input/input.hpp"  // the parameter tree
#include "output_detail.hpp"
#include "json_out.hpp"
#include "fr9dof/io/ride.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both
namespace detail {
namespace {


}  // namespace
}  // namespace detail

namespace detail {

std::string speed_tag(double v) {
    std::string s = fmt::format("{:.6f}", v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

}  // namespace detail

std::string_view input_name(TrackInput input) {
    return input == TrackInput::alignment ? "alignment" : "crosslevel";
}


std::vector<std::string> speed_tags(const Study& config,
                                    const std::vector<SpeedResult>& results) {
    std::vector<std::string> tags;
    std::set<std::string> used;
    for (const auto& r : results) {
        const std::string base = speed_tag(speed_in_units(r.speed, config.unit_system));
        std::string tag = base;
        for (int k = 2; used.count(tag) != 0; ++k) tag = fmt::format("{}_{}", base, k);
        used.insert(tag);
        tags.push_back(tag);
    }
    return tags;
}


// analyse_speed adds the one "unstable_speed" warning of an unstable speed itself.
std::vector<Warning> effective_warnings(const SpeedResult& r) { return r.warnings; }

namespace detail {

namespace {

constexpr double kDeg = 180.0 / kPi;  // fr9dof/units.hpp


std::string non_finite_message(const std::string& where, int n) {
    return fmt::format("{} non-finite value{} at {} written as null", n, n == 1 ? "" : "s", where);
}

void warning_object(JsonOut& o, std::string_view code, std::string_view message, double f_hz) {
    o.begin_object();
    o.key("code");
    o.value(code);
    o.key("message");
    o.value(message);
    o.key("frequency_hz");
    if (std::isfinite(f_hz)) {
        o.number(f_hz, "");
    } else {
        o.null();
    }
    o.end_object();
}

void matrix_out(JsonOut& o, const Matrix9& m, const std::string& where) {
    o.begin_array();
    for (int i = 0; i < kDofs; ++i) {
        std::array<double, kDofs> row{};
        for (int j = 0; j < kDofs; ++j) row[static_cast<std::size_t>(j)] = m(i, j);
        o.numbers(row, fmt::format("{}/{}", where, i));
    }
    o.end_array();
}

void matrix_units_out(JsonOut& o, MatrixKind kind, UnitSystem s) {
    o.begin_array();
    for (int i = 0; i < kDofs; ++i) {
        o.begin_array(true);
        for (int j = 0; j < kDofs; ++j) o.value(matrix_unit(kind, i, j, s));
        o.end_array();
    }
    o.end_array();
}

void input_units_out(JsonOut& o, TrackInput input, UnitSystem s, bool transfer) {
    const auto& names = quantity_names();
    o.begin_object();
    o.key("rms");
    o.begin_object();
    for (int q = 0; q < kQuantities; ++q) {
        o.key(names[q]);
        o.value(quantity_unit(q, s));
    }
    o.key("track_input");
    o.value(track_input_unit(input, s));
    o.end_object();
    o.key("psd");
    o.begin_object();
    for (int q = 0; q < kQuantities; ++q) {
        o.key(names[q]);
        o.value(quantity_psd_unit(q, s));
    }
    o.key("track_input");
    o.value(track_input_psd_unit(input, s));
    o.end_object();
    if (transfer) {
        o.key("transfer");
        o.begin_object();
        for (int q = 0; q < kQuantities; ++q) {
            o.key(names[q]);
            o.begin_object(true);
            o.key("magnitude");
            o.value(transfer_unit(q, input, s));
            o.key("phase_deg");
            o.value("deg");
            o.end_object();
        }
        o.end_object();
    }
    o.key("cutoff_share");
    o.value("-");
    o.end_object();
}

void input_out(JsonOut& o, const Study& config, const SpeedResult& r, const InputResponse& resp,
               TrackInput input, const std::string& where, bool transfer) {
    const UnitSystem s = config.unit_system;
    const auto n = static_cast<Index>(r.f_hz.size());
    if (resp.psd.rows() != n || resp.transfer.rows() != n) {
        throw std::logic_error(
            fmt::format("{}: {} frequencies but {} PSD rows and {} transfer rows", where, n,
                        resp.psd.rows(), resp.transfer.rows()));
    }
    const auto& names = quantity_names();
    auto name_of = [&](int c) {
        return c == kTrackInputColumn ? std::string_view("track_input") : names[c];
    };
    std::vector<Index> rows(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) rows[static_cast<std::size_t>(i)] = i;
    o.begin_object();
    o.key("rms");
    o.begin_object();
    for (int c = 0; c < kSpectra; ++c) {
        o.key(name_of(c));
        o.number(resp.rms[c] * rms_from_si_multiplier(c, input, s),
                 fmt::format("{}/rms/{}", where, name_of(c)));
    }
    o.end_object();
    o.key("cutoff_share");
    o.begin_object();
    for (int c = 0; c < kSpectra; ++c) {
        o.key(name_of(c));
        o.number(resp.cutoff_share[c], fmt::format("{}/cutoff_share/{}", where, name_of(c)));
    }
    o.end_object();
    o.key("band_hz");
    o.begin_array(true);
    if (r.f_hz.empty()) {
        o.null();
        o.null();
    } else {
        o.number(r.f_hz.front(), where + "/band_hz");
        o.number(r.f_hz.back(), where + "/band_hz");
    }
    o.end_array();
    o.key("psd");
    o.begin_object();
    for (int c = 0; c < kSpectra; ++c) {
        const double k = spectrum_from_si_multiplier(c, input, s);
        o.key(name_of(c));
        o.numbers(rows, fmt::format("{}/psd/{}", where, name_of(c)),
                  [&](Index i) { return resp.psd(i, c) * k; });
    }
    o.end_object();
    if (transfer) {
        o.key("transfer");
        o.begin_object();
        for (int q = 0; q < kQuantities; ++q) {
            const double k = transfer_from_si_multiplier(q, input, s);
            const std::string at = fmt::format("{}/transfer/{}", where, names[q]);
            o.key(names[q]);
            o.begin_object();
            o.key("magnitude");
            o.numbers(rows, at + "/magnitude",
                      [&](Index i) { return std::abs(resp.transfer(i, q)) * k; });
            o.key("phase_deg");
            o.numbers(rows, at + "/phase_deg",
                      [&](Index i) { return std::arg(resp.transfer(i, q)) * kDeg; });
            o.end_object();
        }
        o.end_object();
    }
    o.end_object();
}

/// The extended quantities' units (top-level "units"/"extended").
void extended_units_out(JsonOut& o, const ExtendedResponses& x, UnitSystem s, bool tables,
                        bool transfer) {
    o.begin_object();
    o.key("rms");
    o.begin_object();
    for (const auto& q : x.quantities) {
        o.key(q.name);
        o.value(extended_unit(q, s));
    }
    o.end_object();
    o.key("expected_maximum");
    o.value("unit of rms");
    o.key("zero_upcrossing_rate_hz");
    o.value("Hz");
    o.key("peak_factor");
    o.value("-");
    o.key("duration");
    o.value("s");
    o.key("static_wheel_load");
    o.value(unit_label(Dimension::force, s));
    o.key("lateral_to_vertical");
    o.value("-");
    o.key("body_point_coordinates");
    o.value(unit_label(Dimension::length, s));
    o.key("acceleration_rms");
    o.value("m/s^2");
    o.key("sperling_wz");
    o.value("-");
    o.key("iso2631_wd_rms");
    o.value("m/s^2");
    if (tables) {
        o.key("psd");
        o.begin_object();
        for (const auto& q : x.quantities) {
            if (q.group == "fr9dof") continue;
            o.key(q.name);
            o.value(squared_unit(extended_unit(q, s)) + "/Hz");
        }
        o.end_object();
    }
    if (transfer) {
        for (TrackInput input : {TrackInput::alignment, TrackInput::crosslevel}) {
            o.key(fmt::format("{}_transfer", input_name(input)));
            o.begin_object();
            for (const auto& q : x.quantities) {
                if (q.group == "fr9dof") continue;
                o.key(q.name);
                o.begin_object(true);
                o.key("magnitude");
                o.value(extended_unit(q, s) + "/" + track_input_unit(input, s));
                o.key("phase_deg");
                o.value("deg");
                o.end_object();
            }
            o.end_object();
        }
    }
    o.end_object();
}

/// One run's "extended" object: options used, per input the statistics of every quantity
/// (and the per-frequency PSDs, transfer functions of the new quantities when asked), the
/// ride at each body point, the L/V indicators and the warnings of the extended results.
void extended_out(JsonOut& o, const Study& config, const ExtendedResponses& x,
                  const std::string& where, bool tables, bool transfer) {
    const UnitSystem s = config.unit_system;
    const std::size_t n = x.frequencies;
    const std::size_t nq = x.quantities.size();
    o.begin_object();
    o.key("coherence");
    o.number(x.coherence, where + "/coherence");
    o.key("peak_duration_s");
    o.number(x.peak_duration_s, where + "/peak_duration_s");
    o.key("static_wheel_load");
    o.number(x.static_wheel_load / si_factor(Dimension::force, s), where + "/static_wheel_load");
    o.key("quantities");
    o.begin_array(true);
    for (const auto& q : x.quantities) o.value(q.name);
    o.end_array();
    o.key("groups");
    o.begin_array(true);
    for (const auto& q : x.quantities) o.value(q.group);
    o.end_array();
    for (int i = 0; i < kExtendedInputs; ++i) {
        const auto input = static_cast<ExtendedInput>(i);
        const ExtendedInputResult& in = x.inputs[std::size_t(i)];
        const std::string at = fmt::format("{}/{}", where, to_string(input));
        o.key(to_string(input));
        o.begin_object();
        auto per_quantity = [&](std::string_view key, auto value) {
            o.key(key);
            o.begin_object();
            for (std::size_t q = 0; q < nq; ++q) {
                o.key(x.quantities[q].name);
                o.number(value(q), fmt::format("{}/{}/{}", at, key, x.quantities[q].name));
            }
            o.end_object();
        };
        per_quantity("rms", [&](std::size_t q) {
            return in.rms[q] * extended_si_to(x.quantities[q], s);
        });
        per_quantity("zero_upcrossing_rate_hz",
                     [&](std::size_t q) { return in.peaks[q].zero_upcrossing_rate_hz; });
        per_quantity("peak_factor", [&](std::size_t q) { return in.peaks[q].peak_factor; });
        per_quantity("expected_maximum", [&](std::size_t q) {
            return in.peaks[q].expected_maximum * extended_si_to(x.quantities[q], s);
        });
        o.key("few_crossings");  // nu_0 T < e: peak factor 1 (docs/model.md section 13)
        o.begin_array(true);
        for (std::size_t q = 0; q < nq; ++q)
            if (!in.peaks[q].valid) o.value(x.quantities[q].name);
        o.end_array();
        if (tables) {
            o.key("psd");
            o.begin_object();
            for (std::size_t q = 0; q < nq; ++q) {
                if (x.quantities[q].group == "fr9dof") continue;
                const double k2 = extended_si_to(x.quantities[q], s);
                const double k = k2 * k2;
                const double* p = in.psd.data() + q * n;
                o.key(x.quantities[q].name);
                o.numbers(std::vector<double>(p, p + n),
                          fmt::format("{}/psd/{}", at, x.quantities[q].name),
                          [&](double v) { return v * k; });
            }
            o.end_object();
        }
        if (transfer && input != ExtendedInput::combined && in.transfer.size() == nq * n) {
            const double k_in = si_factor(track_input_dimension(input == ExtendedInput::alignment
                                                              ? TrackInput::alignment
                                                              : TrackInput::crosslevel),
                                          s);
            o.key("transfer");
            o.begin_object();
            for (std::size_t q = 0; q < nq; ++q) {
                if (x.quantities[q].group == "fr9dof") continue;
                const double k = extended_si_to(x.quantities[q], s) * k_in;
                const auto* t = in.transfer.data() + q * n;
                const std::vector<std::complex<double>> col(t, t + n);
                const std::string tat = fmt::format("{}/transfer/{}", at, x.quantities[q].name);
                o.key(x.quantities[q].name);
                o.begin_object();
                o.key("magnitude");
                o.numbers(col, tat + "/magnitude",
                          [&](const std::complex<double>& v) { return std::abs(v) * k; });
                o.key("phase_deg");
                o.numbers(col, tat + "/phase_deg",
                          [&](const std::complex<double>& v) { return std::arg(v) * kDeg; });
                o.end_object();
            }
            o.end_object();
        }
        o.end_object();
    }
    o.key("body_points");
    o.begin_array();
    for (std::size_t b = 0; b < x.body_points.size(); ++b) {
        const BodyPointRide& bp = x.body_points[b];
        const std::string at = fmt::format("{}/body_points/{}", where, b);
        o.begin_object();
        o.key("name");
        o.value(bp.point.name);
        o.key("distance_ahead");
        o.number(from_si(bp.point.distance_ahead, Dimension::length, s), at + "/distance_ahead");
        o.key("height_above_cg");
        o.number(from_si(bp.point.height_above_cg, Dimension::length, s),
                 at + "/height_above_cg");
        o.key("acceleration_quantity");
        o.value(x.quantities[std::size_t(bp.acceleration_column)].name);
        for (int i = 0; i < kExtendedInputs; ++i) {
            const std::string iat = fmt::format("{}/{}", at, to_string(ExtendedInput(i)));
            const RideIndex& wz = bp.sperling_wz[std::size_t(i)];
            const RideIndex& wd = bp.iso2631_wd_rms[std::size_t(i)];
            o.key(to_string(ExtendedInput(i)));
            o.begin_object();
            o.key("acceleration_rms");
            o.number(bp.acceleration_rms[std::size_t(i)], iat + "/acceleration_rms");
            o.key("sperling_wz");
            o.number(wz.value, iat + "/sperling_wz");
            o.key("sperling_band_hz");
            o.begin_array(true);
            o.number(wz.covered_from_hz, iat + "/sperling_band_hz");
            o.number(wz.covered_to_hz, iat + "/sperling_band_hz");
            o.end_array();
            o.key("sperling_band_complete");
            o.value(wz.band_complete);
            o.key("iso2631_wd_rms");
            o.number(wd.value, iat + "/iso2631_wd_rms");
            o.key("iso2631_band_hz");
            o.begin_array(true);
            o.number(wd.covered_from_hz, iat + "/iso2631_band_hz");
            o.number(wd.covered_to_hz, iat + "/iso2631_band_hz");
            o.end_array();
            o.key("iso2631_band_complete");
            o.value(wd.band_complete);
            o.end_object();
        }
        o.end_object();
    }
    o.end_array();
    o.key("lateral_to_vertical");  // expected maximum axle force over T / W_N, per axle
    o.begin_object();
    for (int i = 0; i < kExtendedInputs; ++i) {
        o.key(to_string(ExtendedInput(i)));
        o.numbers(x.lateral_to_vertical[std::size_t(i)],
                  fmt::format("{}/lateral_to_vertical/{}", where, to_string(ExtendedInput(i))));
    }
    o.end_object();
    o.key("warnings");
    o.begin_array();
    for (const auto& w : x.warnings) warning_object(o, w.code, w.message, w.frequency_hz);
    o.end_array();
    o.end_object();
}

/// The parameters nested by their JSON pointers, members in the order of their first leaf
/// in parameter_leaves() (car body, bolster, ..., creep, track); a node whose members are
/// 0, 1, ... is an array (the axles).
struct ParamNode {
    std::string name;
    const ParameterLeaf* leaf = nullptr;
    std::vector<ParamNode> members;
};

const ParamNode& parameter_tree() {
    static const ParamNode root = [] {
        ParamNode r;
        for (const auto& leaf : parameter_leaves()) {
            std::vector<std::string> seg = leaf.segments;
            if (leaf.track != nullptr && (seg.empty() || seg[0] != "track"))
                seg.insert(seg.begin(), "track");
            ParamNode* node = &r;
            for (const auto& name : seg) {
                auto it = std::find_if(node->members.begin(), node->members.end(),
                                       [&](const ParamNode& m) { return m.name == name; });
                if (it == node->members.end()) {
                    node->members.push_back({name, nullptr, {}});
                    it = std::prev(node->members.end());
                }
                node = &*it;
            }
            node->leaf = &leaf;
        }
        return r;
    }();
    return root;
}

bool is_array_node(const ParamNode& n) {
    for (std::size_t k = 0; k < n.members.size(); ++k)
        if (n.members[k].name != std::to_string(k)) return false;
    return !n.members.empty();
}

template <class F>
void parameters_out(JsonOut& o, const ParamNode& node, F& leaf_value) {
    if (node.leaf != nullptr) {
        leaf_value(*node.leaf);
        return;
    }
    const bool array = is_array_node(node);
    if (array) {
        o.begin_array();
    } else {
        o.begin_object();
    }
    for (const auto& m : node.members) {
        if (!array) o.key(m.name);
        parameters_out(o, m, leaf_value);
    }
    if (array) {
        o.end_array();
    } else {
        o.end_object();
    }
}

template <class F>
void parameters_out(JsonOut& o, F leaf_value) {
    parameters_out(o, parameter_tree(), leaf_value);
}

}  // namespace

std::string write_results_json(const Study& config, const std::vector<SpeedResult>& results,
                               std::vector<std::string>* non_finite,
                               const std::vector<ExtendedResponses>* extended) {
    const UnitSystem s = config.unit_system;
    const bool transfer = config.outputs.transfer_for(results.size());
    const bool tables = config.outputs.tables_for(results.size());
    if (extended != nullptr && extended->size() != results.size())
        throw std::logic_error(fmt::format("{} extended results for {} speeds",
                                           extended->size(), results.size()));
    std::size_t points = 0;
    for (const auto& r : results) points += r.f_hz.size();
    std::string text;
    // About 20 bytes per number: PSDs (16 x 2), transfer (15 x 2 x 2) per frequency.
    text.reserve(16384 + results.size() * 6000 + points * 20 * (32 + (transfer ? 60 : 0)));
    JsonOut o(text);
    auto report = [&](const std::string& prefix) {
        std::vector<std::pair<std::string, int>> found = o.take();
        if (non_finite != nullptr)
            for (const auto& [where, n] : found)
                non_finite->push_back(prefix + non_finite_message(where, n));
        return found;
    };

    o.begin_object();
    o.key("format_version");
    o.integer(kResultsFormatVersion);
    o.key("unit_system");
    o.value(to_string(s));
    o.key("formulation");
    o.value(to_string(config.analysis.model.formulation()));
    o.key("corrections");
    o.begin_object();
    for (const auto& cf : correction_fields()) {
        o.key(cf.name);
        o.value(config.analysis.model.corrections.*cf.member);
    }
    o.end_object();
    o.key("label");
    o.value(config.label);
    o.key("source");
    o.value(config.source.string());
    o.key("source_kind");
    o.value(config.source_kind);
    if (!config.deck_axle_layout.empty()) {
        o.key("deck_axle_layout");
        o.value(config.deck_axle_layout);
    }
    o.key("fr9dof_version");
    o.value(version_string());
    o.key("transfer_kernel");
    o.value(transfer_kernel_version());
    o.key("gravity");
    o.number(from_si(config.analysis.model.gravity, Dimension::acceleration, s), "/gravity");
    o.key("grid");
    o.begin_object();
    o.key("kind");
    o.value(config.grid.kind);
    o.key("fstart_hz");
    o.number(config.grid.fstart_hz, "/grid/fstart_hz");
    o.key("fstop_hz");
    o.number(config.grid.fstop_hz, "/grid/fstop_hz");
    o.key("points_per_decade");
    o.integer(config.grid.points_per_decade);
    o.key("points");
    o.integer(static_cast<long long>(config.f_hz.size()));
    o.end_object();
    o.key("options");
    o.begin_object();
    o.key("check_stability");
    o.value(config.analysis.check_stability);
    o.key("band_cutoff_warning");
    o.number(config.analysis.band_cutoff_warning, "/options/band_cutoff_warning");
    o.key("ill_conditioned_rcond");
    o.number(config.analysis.ill_conditioned_rcond, "/options/ill_conditioned_rcond");
    o.end_object();
    o.key("contents");
    o.begin_object();
    o.key("transfer");
    o.value(transfer);
    o.key("tables");  // the report's PSD tables and the per-speed CSV tables
    o.value(tables);
    if (extended != nullptr) {
        // The extended responses (a "ride" object or --outputs extended): statistics always,
        // per-frequency PSDs with "tables", transfer functions with "transfer".
        o.key("extended");
        o.begin_object(true);
        o.key("tables");
        o.value(tables);
        o.key("transfer");
        o.value(transfer);
        o.end_object();
    }
    o.end_object();

    o.key("quantities");
    o.begin_array(true);
    for (const auto& n : quantity_names()) o.value(n);
    o.value("track_input");
    o.end_array();

    o.key("units");
    o.begin_object();
    o.key("speed");
    o.value(unit_label(Dimension::speed, s));
    o.key("frequency");
    o.value("Hz");
    o.key("gravity");
    o.value(unit_label(Dimension::acceleration, s));
    o.key("alignment");
    input_units_out(o, TrackInput::alignment, s, transfer);
    o.key("crosslevel");
    input_units_out(o, TrackInput::crosslevel, s, transfer);
    o.key("matrices");
    o.begin_object();
    o.key("M");
    matrix_units_out(o, MatrixKind::mass, s);
    o.key("C");
    matrix_units_out(o, MatrixKind::damping, s);
    o.key("K");
    matrix_units_out(o, MatrixKind::stiffness, s);
    o.end_object();
    o.key("parameters");
    parameters_out(o, [&](const ParameterLeaf& leaf) {
        o.value(leaf.vehicle != nullptr && leaf.dimension == Dimension::dimensionless
                    ? std::string_view("-")
                    : unit_label(leaf.dimension, s));
    });
    if (extended != nullptr && !extended->empty()) {
        o.key("extended");
        extended_units_out(o, extended->front(), s, tables, transfer);
    }
    o.end_object();

    // The parameters as run, in the config's units, nested by their JSON paths.
    o.key("parameters");
    parameters_out(o, [&](const ParameterLeaf& leaf) {
        o.number(from_si(leaf.get(config), leaf.dimension, s), "/parameters" + leaf.pointer);
    });

    o.key("warnings");
    o.begin_array();
    for (const auto& w : config.warnings) warning_object(o, "config", w, kNaN);
    for (const auto& [where, n] : report(""))
        warning_object(o, "non_finite_output", non_finite_message(where, n), kNaN);
    o.end_array();

    const auto tags = speed_tags(config, results);
    o.key("runs");
    o.begin_array();
    for (std::size_t k = 0; k < results.size(); ++k) {
        const SpeedResult& r = results[k];
        const std::string where = fmt::format("/runs/{}", k);
        const double speed = speed_in_units(r.speed, s);
        o.begin_object();
        o.key("speed");
        o.number(speed, where + "/speed");
        o.key("speed_tag");
        o.value(tags[k]);
        o.key("unit_system");
        o.value(to_string(s));
        o.key("formulation");
        o.value(to_string(config.analysis.model.formulation()));
        o.key("stable");
        if (r.stability.checked) {
            o.value(r.stability.stable);
        } else {
            o.null();
        }
        o.key("stability");
        o.begin_object();
        o.key("checked");
        o.value(r.stability.checked);
        o.key("stable");
        o.value(r.stability.stable);
        o.key("max_real_part_per_s");
        if (std::isfinite(r.stability.max_real_part)) {
            o.number(r.stability.max_real_part, "");
        } else {
            o.null();
        }
        o.key("unstable_modes");
        o.begin_array();
        for (const auto& m : r.stability.unstable_modes) o.value(m);
        o.end_array();
        o.end_object();
        o.key("alignment");
        input_out(o, config, r, r.alignment, TrackInput::alignment, where + "/alignment", transfer);
        o.key("crosslevel");
        input_out(o, config, r, r.crosslevel, TrackInput::crosslevel, where + "/crosslevel",
                  transfer);
        o.key("frequencies_hz");
        o.numbers(r.f_hz, where + "/frequencies_hz");
        o.key("rcond");
        o.numbers(r.rcond, where + "/rcond");
        o.key("matrices");
        o.begin_object();
        o.key("M");
        matrix_out(o, matrix_in_units(r.model.mass, s), where + "/matrices/M");
        o.key("C");
        matrix_out(o, matrix_in_units(r.model.damping, s), where + "/matrices/C");
        o.key("K");
        matrix_out(o, matrix_in_units(r.model.stiffness, s), where + "/matrices/K");
        o.end_object();
        if (extended != nullptr) {
            o.key("extended");
            extended_out(o, config, (*extended)[k], where + "/extended", tables, transfer);
        }
        // Last: the non-finite numbers of this run are known only once it is written.
        o.key("warnings");
        o.begin_array();
        for (const auto& w : effective_warnings(r))
            warning_object(o, w.code, w.message, w.frequency_hz);
        const std::string speed_text =
            fmt::format("speed {:g} {}: ", speed, unit_label(Dimension::speed, s));
        for (const auto& [w, n] : report(speed_text))
            warning_object(o, "non_finite_output", non_finite_message(w, n), kNaN);
        o.end_array();
        o.end_object();
    }
    o.end_array();
    o.end_object();
    text += '\n';
    return text;
}

}  // namespace detail

std::string results_json(const Study& study, const std::vector<SpeedResult>& results) {
    if (extended_outputs(study)) {
        const std::vector<ExtendedResponses> extended = compute_extended(study, results);
        return detail::write_results_json(study, results, nullptr, &extended);
    }
    return detail::write_results_json(study, results, nullptr);
}

}  // namespace fr9dof::io
