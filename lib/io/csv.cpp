// CSV tables (RFC 4180: comma separated, CRLF line ends, a header record, fields quoted
// when they hold a comma, a quote or a line break). Units are in the column names, in
// the config's unit system; a non-finite number is an empty field.
//
//   <input>_v<speed>.csv : frequency_hz, <quantity>_psd [u^2/Hz] x 15, track_input_psd,
//                          <quantity>_transfer_magnitude [u/input], _transfer_phase [deg] x 15
//   rms.csv              : speed, input, stable, <quantity>_rms [u] x 15, track input rms
#include <fmt/core.h>

#include <cmath>

#include "detail.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both
namespace detail {
namespace {

constexpr const char* kEol = "\r\n";

std::string number(double v) {
    if (!std::isfinite(v)) return "";
    return fmt::format("{:.10g}", v);
}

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

std::string render_input_csv(const Study& config, const SpeedResult& r, TrackInput input) {
    const UnitSystem s = config.unit_system;
    const InputResponse& resp = input == TrackInput::alignment ? r.alignment : r.crosslevel;
    const auto& names = quantity_names();
    std::vector<std::string> header{"frequency_hz"};
    for (int q = 0; q < kQuantities; ++q)
        header.push_back(fmt::format("{}_psd [{}]", names[q], quantity_psd_unit(q, s)));
    header.push_back(fmt::format("track_input_psd [{}]", track_input_psd_unit(input, s)));
    for (int q = 0; q < kQuantities; ++q) {
        header.push_back(
            fmt::format("{}_transfer_magnitude [{}]", names[q], transfer_unit(q, input, s)));
        header.push_back(fmt::format("{}_transfer_phase [deg]", names[q]));
    }
    std::string out;
    record(out, header);
    double k_psd[kSpectra], k_tf[kQuantities];
    for (int c = 0; c < kSpectra; ++c) k_psd[c] = spectrum_from_si_multiplier(c, input, s);
    for (int q = 0; q < kQuantities; ++q) k_tf[q] = transfer_from_si_multiplier(q, input, s);
    std::vector<std::string> row;
    for (std::size_t i = 0; i < r.f_hz.size(); ++i) {
        const auto ri = static_cast<Index>(i);
        row.clear();
        row.push_back(number(r.f_hz[i]));
        for (int c = 0; c < kSpectra; ++c)
            row.push_back(ri < resp.psd.rows() ? number(resp.psd(ri, c) * k_psd[c]) : "");
        for (int q = 0; q < kQuantities; ++q) {
            if (ri < resp.transfer.rows()) {
                const auto t = resp.transfer(ri, q);
                row.push_back(number(std::abs(t) * k_tf[q]));
                row.push_back(number(std::arg(t) * 180.0 / 3.14159265358979323846));
            } else {
                row.push_back("");
                row.push_back("");
            }
        }
        record(out, row);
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
    header.push_back(
        fmt::format("alignment_input_rms [{}]", track_input_unit(TrackInput::alignment, s)));
    header.push_back(
        fmt::format("crosslevel_input_rms [{}]", track_input_unit(TrackInput::crosslevel, s)));
    std::string out;
    record(out, header);
    for (const auto& r : results) {
        for (TrackInput input : {TrackInput::alignment, TrackInput::crosslevel}) {
            const InputResponse& resp = input == TrackInput::alignment ? r.alignment : r.crosslevel;
            std::vector<std::string> row{number(speed_in_units(r.speed, s)),
                                         std::string(input_name(input)),
                                         !r.stability.checked ? std::string("unchecked")
                                         : r.stability.stable ? std::string("yes")
                                                              : std::string("no")};
            for (int q = 0; q < kQuantities; ++q)
                row.push_back(number(resp.rms[q] * rms_from_si_multiplier(q, input, s)));
            const std::string track = number(resp.rms[kTrackInputColumn] *
                                             rms_from_si_multiplier(kTrackInputColumn, input, s));
            row.push_back(input == TrackInput::alignment ? track : "");
            row.push_back(input == TrackInput::crosslevel ? track : "");
            record(out, row);
        }
    }
    return out;
}

}  // namespace fr9dof::io
