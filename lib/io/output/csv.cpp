// CSV tables (RFC 4180: comma separated, CRLF line ends, a header record, fields quoted
// when they hold a comma, a quote or a line break). Units are in the column names, in
// the config's unit system; a non-finite number is an empty field. Columns are named
// <quantity>_<statistic> [unit], prefixed by <input>/ when they hold one input's values in
// a row of both (docs/cli.md, "Conventions").
//
//   <input>_v<speed>.csv : frequency_hz, <quantity>_psd [u^2/Hz] x 15, track_input_psd,
//                          and when the run writes transfer tables
//                          <quantity>_transfer_magnitude [u/input], _transfer_phase [deg] x 15
//   rms.csv              : speed, input, stable (true/false, empty when not checked),
//                          <quantity>_rms [u] x 15, alignment/track_input_rms,
//                          crosslevel/track_input_rms
#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <iterator>

#include "fr9dof/units.hpp"
#include "output_detail.hpp"
#include "number_text.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both
namespace detail {
namespace {

constexpr const char* kEol = "\r\n";

/// Appends a number field (number_text.hpp: 10 significant digits, nothing for a
/// non-finite value, no "-0").
void number(std::string& out, double v) { append_csv_number(out, v); }

void record(std::string& out, const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) out += ',';
        out += csv_field(fields[i]);
    }
    out += kEol;
}

}  // namespace

std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string q = "\"";
    for (char ch : text) {
        if (ch == '"') q += '"';
        q += ch;
    }
    q += '"';
    return q;
}

}  // namespace detail

std::string render_input_csv(const Study& config, const SpeedResult& r, TrackInput input,
                             TransferColumns columns) {
    const bool transfer = columns == TransferColumns::included;
    const UnitSystem s = config.unit_system;
    const InputResponse& resp = input == TrackInput::alignment ? r.alignment : r.crosslevel;
    const auto& names = quantity_names();
    std::vector<std::string> header{"frequency_hz"};
    for (int q = 0; q < kQuantities; ++q)
        header.push_back(fmt::format("{}_psd [{}]", names[q], quantity_psd_unit(q, s)));
    header.push_back(fmt::format("track_input_psd [{}]", track_input_psd_unit(input, s)));
    if (transfer) {
        for (int q = 0; q < kQuantities; ++q) {
            header.push_back(
                fmt::format("{}_transfer_magnitude [{}]", names[q], transfer_unit(q, input, s)));
            header.push_back(fmt::format("{}_transfer_phase [deg]", names[q]));
        }
    }
    std::string out;
    out.reserve(2048 + r.f_hz.size() * (transfer ? 47 : 17) * 18);
    record(out, header);
    double k_psd[kSpectra], k_tf[kQuantities];
    for (int c = 0; c < kSpectra; ++c) k_psd[c] = spectrum_from_si_multiplier(c, input, s);
    for (int q = 0; q < kQuantities; ++q) k_tf[q] = transfer_from_si_multiplier(q, input, s);
    for (std::size_t i = 0; i < r.f_hz.size(); ++i) {
        const auto ri = static_cast<Index>(i);
        number(out, r.f_hz[i]);
        for (int c = 0; c < kSpectra; ++c) {
            out += ',';
            if (ri < resp.psd.rows()) number(out, resp.psd(ri, c) * k_psd[c]);
        }
        if (transfer) {
            for (int q = 0; q < kQuantities; ++q) {
                out += ',';
                if (ri >= resp.transfer.rows()) {
                    out += ',';
                    continue;
                }
                const auto t = resp.transfer(ri, q);
                number(out, std::abs(t) * k_tf[q]);
                out += ',';
                number(out, std::arg(t) * 180.0 / kPi);
            }
        }
        out += kEol;
    }
    return out;
}


std::string render_rms_csv(const Study& config, const std::vector<SpeedResult>& results) {
    const UnitSystem s = config.unit_system;
    const auto& names = quantity_names();
    std::vector<std::string> header{fmt::format("speed [{}]", unit_label(Dimension::speed, s)),
                                    "input", "stable"};
    for (int q = 0; q < kQuantities; ++q)
        header.push_back(fmt::format("{}_rms [{}]", names[q], quantity_unit(q, s)));
    // The track input's unit differs between the inputs: one column each, filled in the
    // rows of that input.
    header.push_back(fmt::format("alignment/track_input_rms [{}]",
                                 track_input_unit(TrackInput::alignment, s)));
    header.push_back(fmt::format("crosslevel/track_input_rms [{}]",
                                 track_input_unit(TrackInput::crosslevel, s)));
    std::string out;
    record(out, header);
    for (const auto& r : results) {
        for (TrackInput input : {TrackInput::alignment, TrackInput::crosslevel}) {
            const InputResponse& resp = input == TrackInput::alignment ? r.alignment : r.crosslevel;
            number(out, speed_in_units(r.speed, s));
            out += ',';
            out += input_name(input);
            out += !r.stability.checked ? "," : r.stability.stable ? ",true" : ",false";
            for (int q = 0; q < kQuantities; ++q) {
                out += ',';
                number(out, resp.rms[q] * rms_from_si_multiplier(q, input, s));
            }
            const double track =
                resp.rms[kTrackInputColumn] * rms_from_si_multiplier(kTrackInputColumn, input, s);
            out += ',';
            if (input == TrackInput::alignment) number(out, track);
            out += ',';
            if (input == TrackInput::crosslevel) number(out, track);
            out += kEol;
        }
    }
    return out;
}

}  // namespace fr9dof::io
