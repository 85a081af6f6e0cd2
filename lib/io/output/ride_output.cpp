// The extended responses and ride indices as text, CSV, JSON and plots (io/ride.hpp).
#include "fr9dof/units.hpp"
#include "fr9dof/io/ride.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "../plot/plot_detail.hpp"  // render_curves_svg
#include "output_detail.hpp"
#include "number_text.hpp"
#include "json_out.hpp"
#include "../../detail/parallel.hpp"
#include "fr9dof/ride.hpp"

namespace fr9dof::io {

namespace {

constexpr const char* kEol = "\r\n";
constexpr ExtendedInput kInputs[] = {ExtendedInput::alignment, ExtendedInput::crosslevel,
                                     ExtendedInput::combined};

// For the report's text tables only (fixed widths): 6 significant digits, "nan".
std::string g6(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }

// CSV number fields: detail::csv_number (number_text.hpp), the convention of every CSV.
using detail::csv_number;

}  // namespace

ExtendedOptions ride_options(const Study& study) {
    return study.ride ? *study.ride : ExtendedOptions{};
}

std::vector<ExtendedResponses> compute_extended(const Study& study,
                                                const std::vector<SpeedResult>& results) {
    const ExtendedOptions o = ride_options(study);
    // One speed per task on every CPU (the same numbers as one after the other: each speed
    // is computed alone); 100 speeds: 51 ms on one thread (bench_outputs).
    std::vector<ExtendedResponses> out(results.size());
    fr9dof::detail::parallel_for(results.size(), 0, [&](std::size_t k) {
        out[k] = extended_responses(results[k], o);
    });
    return out;
}

std::string ride_json(const Study& study, const std::vector<ExtendedResponses>& ext) {
    // Streamed (detail::JsonOut, as results.json): objects one member per line, arrays of
    // numbers on one line, non-finite numbers null and counted in the run's warnings.
    const UnitSystem us = study.unit_system;
    const std::string speed_unit(unit_label(Dimension::speed, us));
    const std::string length_unit(unit_label(Dimension::length, us));
    const ExtendedOptions o = ride_options(study);
    std::size_t points = 0;
    for (const ExtendedResponses& x : ext) points += x.frequencies * (1 + 3 * x.body_points.size());
    std::string text;
    text.reserve(4096 + ext.size() * 60000 + points * 24);
    detail::JsonOut j(text);
    auto count = [](std::vector<std::pair<std::string, int>> found) {
        std::size_t n = 0;
        for (const auto& f : found) n += std::size_t(f.second);
        return n;
    };
    j.begin_object();
    j.key("format");
    j.value("fr9dof-ride");
    j.key("format_version");
    j.integer(1);
    j.key("unit_system");
    j.value(to_string(us));
    j.key("label");
    j.value(study.label);
    j.key("formulation");
    j.value(to_string(study.analysis.model.formulation()));
    j.key("coherence");
    j.number(o.coherence, "");
    j.key("units");
    j.begin_object();
    for (const auto& [k, v] : std::initializer_list<std::pair<const char*, std::string>>{
             {"speed", speed_unit},
             {"distance_ahead", length_unit},
             {"height_above_cg", length_unit},
             {"f_hz", "Hz"},
             {"acceleration_psd", "(m/s^2)^2/Hz"},
             {"acceleration_rms", "m/s^2"},
             {"sperling_wz", "-"},
             {"iso2631_wd_rms", "m/s^2"},
             {"peak_duration_s", "s"},
             {"zero_upcrossing_rate_hz", "Hz"},
             {"lateral_to_vertical", "-"}}) {
        j.key(k);
        j.value(v);
    }
    j.end_object();
    j.key("acceleration");
    j.value("body-fixed lateral accelerometer: -w^2 y_P + g phi_C, positive to the left "
            "(docs/model.md 13.3)");
    (void)j.take();
    j.key("runs");
    j.begin_array();
    for (const ExtendedResponses& x : ext) {
        j.begin_object();
        j.key("speed");
        j.number(speed_in_units(x.speed, us), "");
        j.key("speed_m_per_s");
        j.number(x.speed, "");
        j.key("peak_duration_s");
        j.number(x.peak_duration_s, "");
        j.key("f_hz");
        j.numbers(x.f_hz, "");
        j.key("points");
        j.begin_array();
        for (const BodyPointRide& b : x.body_points) {
            j.begin_object();
            j.key("name");
            j.value(b.point.name);
            j.key("distance_ahead");
            j.number(from_si(b.point.distance_ahead, Dimension::length, us), "");
            j.key("height_above_cg");
            j.number(from_si(b.point.height_above_cg, Dimension::length, us), "");
            for (ExtendedInput in : kInputs) {
                const auto i = std::size_t(in);
                j.key(to_string(in));
                j.begin_object();
                const double* g = x.psd(in, std::size_t(b.acceleration_column));
                j.key("acceleration_psd");
                struct Span {  // the PSD column in place, without a copy
                    const double *first, *last;
                    const double* begin() const { return first; }
                    const double* end() const { return last; }
                };
                j.numbers(Span{g, g + x.frequencies}, "");
                j.key("acceleration_rms");
                j.number(b.acceleration_rms[i], "");
                j.key("sperling_wz");
                j.number(b.sperling_wz[i].value, "");
                j.key("sperling_band_complete");
                j.value(b.sperling_wz[i].band_complete);
                j.key("sperling_ride_quality");
                j.value(sperling_ride_quality(b.sperling_wz[i].value));
                j.key("sperling_comfort");
                j.value(sperling_comfort(b.sperling_wz[i].value));
                j.key("iso2631_wd_rms");
                j.number(b.iso2631_wd_rms[i].value, "");
                j.key("iso2631_band_complete");
                j.value(b.iso2631_wd_rms[i].band_complete);
                j.key("iso2631_comfort");
                j.value(iso2631_comfort(b.iso2631_wd_rms[i].value));
                j.end_object();
            }
            j.end_object();
        }
        j.end_array();
        j.key("quantities");
        j.begin_array();
        for (std::size_t c = 0; c < x.quantities.size(); ++c) {
            const ExtendedQuantity& q = x.quantities[c];
            const double s = extended_si_to(q, us);
            j.begin_object();
            j.key("name");
            j.value(q.name);
            j.key("group");
            j.value(q.group);
            j.key("unit");
            j.value(extended_unit(q, us));
            for (ExtendedInput in : kInputs) {
                const auto& r = x.inputs[std::size_t(in)];
                j.key(to_string(in));
                j.begin_object(true);
                j.key("rms");
                j.number(r.rms[c] * s, "");
                j.key("zero_upcrossing_rate_hz");
                j.number(r.peaks[c].zero_upcrossing_rate_hz, "");
                j.key("expected_maximum");
                j.number(r.peaks[c].expected_maximum * s, "");
                j.end_object();
            }
            j.end_object();
        }
        j.end_array();
        j.key("lateral_to_vertical");
        j.begin_object();
        for (ExtendedInput in : kInputs) {
            j.key(to_string(in));
            j.numbers(x.lateral_to_vertical[std::size_t(in)], "");
        }
        j.end_object();
        const std::size_t nulls = count(j.take());
        j.key("warnings");
        j.begin_array();
        auto warning = [&](std::string_view code, std::string_view message) {
            j.begin_object(true);
            j.key("code");
            j.value(code);
            j.key("message");
            j.value(message);
            j.end_object();
        };
        for (const Warning& w : x.warnings) warning(w.code, w.message);
        if (nulls > 0)
            warning("non_finite_output",
                    fmt::format("{} non-finite values written as null (singular frequencies or "
                                "no variance)",
                                nulls));
        j.end_array();
        j.end_object();
    }
    j.end_array();
    j.end_object();
    text += '\n';
    return text;
}

std::string render_ride_text(const Study& study, const std::vector<ExtendedResponses>& ext) {
    const UnitSystem us = study.unit_system;
    const std::string speed_unit(unit_label(Dimension::speed, us));
    const std::string length_unit(unit_label(Dimension::length, us));
    const ExtendedOptions o = ride_options(study);
    std::string t = fmt::format(
        "RIDE AT BODY POINTS: body-fixed lateral acceleration (with g phi_C), SI units;\n"
        "Sperling Wz (lateral, 0.5-30 Hz), ISO 2631-1 Wd-weighted rms a_w (0.5-80 Hz);\n"
        "combined = alignment and crosslevel with coherence {:g}\n",
        o.coherence);
    std::string band_cut_message;
    for (const ExtendedResponses& x : ext) {
        t += fmt::format("\nspeed {:g} {}{}\n", speed_in_units(x.speed, us), speed_unit,
                         us == UnitSystem::SI ? std::string() : fmt::format(" ({:.6g} m/s)", x.speed));
        t += fmt::format("  {:<14} {:>9} {:>9}  {:<10} {:>12} {:>6} {:>12}  {}\n", "point",
                         "p [" + length_unit + "]", "z [" + length_unit + "]", "input",
                         "rms [m/s^2]", "Wz", "a_w [m/s^2]", "ride quality (Wz) / comfort (a_w)");
        for (const BodyPointRide& b : x.body_points)
            for (ExtendedInput in : kInputs) {
                const auto i = std::size_t(in);
                const RideIndex& wz = b.sperling_wz[i];
                const RideIndex& aw = b.iso2631_wd_rms[i];
                t += fmt::format("  {:<14} {:>9.4g} {:>9.4g}  {:<10} {:>12.4g} {:>6.3f}{} {:>11.4g}{}  {} / {}\n",
                                 b.point.name, from_si(b.point.distance_ahead, Dimension::length, us),
                                 from_si(b.point.height_above_cg, Dimension::length, us),
                                 to_string(in), b.acceleration_rms[i], wz.value,
                                 wz.band_complete ? " " : "*", aw.value, aw.band_complete ? " " : "*",
                                 sperling_ride_quality(wz.value), iso2631_comfort(aw.value));
            }
        t += fmt::format("  L/V (expected max lateral wheel force over {:.4g} s / static wheel load {:.4g} {}):",
                         x.peak_duration_s,
                         from_si(x.static_wheel_load, Dimension::force, us),
                         unit_label(Dimension::force, us));
        for (ExtendedInput in : kInputs) {
            t += fmt::format("\n    {:<10}", to_string(in));
            int axle = 1;
            for (double v : x.lateral_to_vertical[std::size_t(in)])
                t += fmt::format("  axle {} {:.3f}", axle++, v);
        }
        t += "\n";
        // The band cut is the footnote of the starred values, the same at every speed; other
        // warnings are printed where they apply.
        for (const Warning& w : x.warnings)
            if (w.code != "ride_band_cut") t += "  warning: " + w.message + "\n";
        for (const Warning& w : x.warnings)
            if (w.code == "ride_band_cut" && band_cut_message.empty()) band_cut_message = w.message;
    }
    t += "\n  * " + (band_cut_message.empty()
                          ? std::string("the grid does not cover the index's band: the value is over the covered part")
                          : band_cut_message) + "\n"
         "  Sperling ride quality: 1 very good, 2 good, 3 satisfactory, 4 acceptable for running,\n"
         "    4.5 not acceptable for running, 5 dangerous\n"
         "  ISO 2631-1 Annex C comfort (a_w): < 0.315 not uncomfortable, 0.315-0.63 a little,\n"
         "    0.5-1 fairly, 0.8-1.6 uncomfortable, 1.25-2.5 very, > 2 m/s^2 extremely uncomfortable\n"
         "  L/V is quasi-static: the model has no vertical dynamics (static wheel load)\n";
    return t;
}

std::string render_extended_text(const Study& study, const std::vector<ExtendedResponses>& ext) {
    const UnitSystem us = study.unit_system;
    std::string t =
        "EXTENDED RESPONSES: rms per input and the expected maximum over T (combined input),\n"
        "for the config's track spectra, in its units; every row: extended_rms.csv\n";
    for (const ExtendedResponses& x : ext) {
        t += fmt::format("\nspeed {:g} {}, T = {:.4g} s\n", speed_in_units(x.speed, us),
                         unit_label(Dimension::speed, us), x.peak_duration_s);
        t += fmt::format("  {:<42} {:<9} {:>12} {:>12} {:>12} {:>12}\n", "quantity", "unit",
                         "alignment", "crosslevel", "combined", "max combined");
        for (std::size_t c = 0; c < x.quantities.size(); ++c) {
            const ExtendedQuantity& q = x.quantities[c];
            if (q.group == "fr9dof") continue;
            const double s = extended_si_to(q, us);
            t += fmt::format("  {:<42} {:<9} {:>12} {:>12} {:>12} {:>12}\n", q.name,
                             extended_unit(q, us), g6(x.inputs[0].rms[c] * s),
                             g6(x.inputs[1].rms[c] * s), g6(x.inputs[2].rms[c] * s),
                             g6(x.inputs[2].peaks[c].expected_maximum * s));
        }
    }
    return t;
}

std::string render_ride_csv(const Study& study, const std::vector<ExtendedResponses>& ext) {
    const UnitSystem us = study.unit_system;
    const std::string lu(unit_label(Dimension::length, us));
    std::string t = fmt::format(
        "speed [{}],point,distance_ahead [{}],height_above_cg [{}],input,acceleration_rms "
        "[m/s^2],sperling_wz [-],sperling_band_complete,iso2631_wd_rms [m/s^2],"
        "iso2631_band_complete{}",
        unit_label(Dimension::speed, us), lu, lu, kEol);
    for (const ExtendedResponses& x : ext)
        for (const BodyPointRide& b : x.body_points)
            for (ExtendedInput in : kInputs) {
                const auto i = std::size_t(in);
                t += fmt::format("{},{},{},{},{},{},{},{},{},{}{}",
                                 csv_number(speed_in_units(x.speed, us)),
                                 detail::csv_field(b.point.name),
                                 csv_number(from_si(b.point.distance_ahead, Dimension::length, us)),
                                 csv_number(from_si(b.point.height_above_cg, Dimension::length, us)),
                                 to_string(in), csv_number(b.acceleration_rms[i]),
                                 csv_number(b.sperling_wz[i].value),
                                 b.sperling_wz[i].band_complete ? "true" : "false",
                                 csv_number(b.iso2631_wd_rms[i].value),
                                 b.iso2631_wd_rms[i].band_complete ? "true" : "false", kEol);
            }
    return t;
}

std::string render_extended_rms_csv(const Study& study, const std::vector<ExtendedResponses>& ext) {
    const UnitSystem us = study.unit_system;
    std::string t = fmt::format(
        "speed [{}],input,quantity,group,unit,rms,zero_upcrossing_rate [Hz],peak_factor [-],"
        "expected_maximum,duration [s]{}",
        unit_label(Dimension::speed, us), kEol);
    for (const ExtendedResponses& x : ext)
        for (ExtendedInput in : kInputs) {
            const auto& r = x.inputs[std::size_t(in)];
            for (std::size_t c = 0; c < x.quantities.size(); ++c) {
                const ExtendedQuantity& q = x.quantities[c];
                const double s = extended_si_to(q, us);
                t += fmt::format("{},{},{},{},{},{},{},{},{},{}{}",
                                 csv_number(speed_in_units(x.speed, us)), to_string(in), q.name,
                                 q.group, detail::csv_field(extended_unit(q, us)),
                                 csv_number(r.rms[c] * s),
                                 csv_number(r.peaks[c].zero_upcrossing_rate_hz),
                                 csv_number(r.peaks[c].peak_factor),
                                 csv_number(r.peaks[c].expected_maximum * s),
                                 csv_number(r.peaks[c].duration_s), kEol);
            }
        }
    return t;
}

std::string render_extended_psd_csv(const Study& study, const ExtendedResponses& x,
                                    TransferColumns columns) {
    const bool transfer = columns == TransferColumns::included;
    const UnitSystem us = study.unit_system;
    const std::size_t n = x.frequencies;
    std::vector<std::size_t> cols;  // the quantities beyond FR9DOF's 15 (those are in <input>_v)
    for (std::size_t q = 0; q < x.quantities.size(); ++q)
        if (x.quantities[q].group != "fr9dof") cols.push_back(q);
    auto input_unit = [&](ExtendedInput in) {
        return in == ExtendedInput::alignment ? std::string(unit_label(Dimension::length, us))
                                              : std::string("rad");
    };
    auto squared = [](const std::string& u) {
        return u.find_first_of(" /*") != std::string::npos ? "(" + u + ")^2" : u + "^2";
    };
    std::string t = "frequency_hz";
    for (ExtendedInput in : kInputs)
        for (std::size_t q : cols)
            t += "," + detail::csv_field(fmt::format("{}/{}_psd [{}/Hz]", to_string(in),
                                                     x.quantities[q].name,
                                                     squared(extended_unit(x.quantities[q], us))));
    if (transfer)
        for (ExtendedInput in : {ExtendedInput::alignment, ExtendedInput::crosslevel})
            for (std::size_t q : cols) {
                t += "," + detail::csv_field(fmt::format(
                               "{}/{}_transfer_magnitude [{}/{}]", to_string(in),
                               x.quantities[q].name, extended_unit(x.quantities[q], us),
                               input_unit(in)));
                t += "," + detail::csv_field(fmt::format("{}/{}_transfer_phase [deg]",
                                                         to_string(in), x.quantities[q].name));
            }
    t += kEol;
    // 12 significant digits: the time-derivative identities (w^2, w^4 times the
    // displacement PSDs) hold in the file to 1e-11.
    auto number = [&t](double v) {
        if (!std::isfinite(v)) return;
        if (v == 0) v = 0;
        detail::append_general(t, v, 12);  // std::to_chars general 12, faster
    };
    t.reserve(t.size() + n * (cols.size() * (transfer ? 7 : 3)) * 19);
    for (std::size_t k = 0; k < n; ++k) {
        number(x.f_hz[k]);
        for (ExtendedInput in : kInputs) {
            const ExtendedInputResult& r = x.inputs[std::size_t(in)];
            for (std::size_t q : cols) {
                const double s = extended_si_to(x.quantities[q], us);
                t += ',';
                number(r.psd[q * n + k] * s * s);
            }
        }
        if (transfer)
            for (ExtendedInput in : {ExtendedInput::alignment, ExtendedInput::crosslevel}) {
                const ExtendedInputResult& r = x.inputs[std::size_t(in)];
                const double k_in =
                    in == ExtendedInput::alignment ? si_factor(Dimension::length, us) : 1.0;
                for (std::size_t q : cols) {
                    t += ',';
                    if (r.transfer.size() != x.quantities.size() * n) {
                        t += ',';
                        continue;
                    }
                    const std::complex<double> h = r.transfer[q * n + k];
                    number(std::abs(h) * extended_si_to(x.quantities[q], us) * k_in);
                    t += ',';
                    number(std::arg(h) * 180.0 / kPi);
                }
            }
        t += kEol;
    }
    return t;
}

std::vector<OutputFile> render_ride_outputs(const Study& study, const std::vector<SpeedResult>& results,
                                            const std::vector<ExtendedResponses>& ext) {
    std::vector<OutputFile> files;
    files.push_back({"ride.json", ride_json(study, ext)});
    files.push_back({"ride.csv", render_ride_csv(study, ext)});
    files.push_back({"extended_rms.csv", render_extended_rms_csv(study, ext)});
    if (study.outputs.plots) {
        const auto tags = speed_tags(study, results);
        const UnitSystem us = study.unit_system;
        for (std::size_t k = 0; k < ext.size() && k < results.size(); ++k) {
            // One colour per body point, one line style per input: the combined input solid
            // and drawn first, alignment dashed and crosslevel dotted over it.
            std::vector<detail::PlotCurve> curves;
            int point = 0;
            for (const BodyPointRide& b : ext[k].body_points) {
                for (ExtendedInput in :
                     {ExtendedInput::combined, ExtendedInput::alignment, ExtendedInput::crosslevel}) {
                    const double* g = ext[k].psd(in, std::size_t(b.acceleration_column));
                    curves.push_back({b.point.name + ", " + to_string(in), ext[k].f_hz,
                                      std::vector<double>(g, g + ext[k].frequencies), point,
                                      in == ExtendedInput::combined    ? ""
                                      : in == ExtendedInput::alignment ? "7,3"
                                                                       : "2,2"});
                }
                ++point;
            }
            files.push_back(
                {fmt::format("ride_psd_v{}.svg", tags[k]),
                 detail::render_curves_svg(
                     "Body-fixed lateral acceleration PSD at the body points",
                     fmt::format("{}  |  speed {:g} {}, coherence {:g}", study.label,
                                 speed_in_units(ext[k].speed, us), unit_label(Dimension::speed, us),
                                 ext[k].coherence),
                     "Frequency [Hz]", "PSD [(m/s\u00b2)\u00b2/Hz]", curves)});
        }
    }
    return files;
}

}  // namespace fr9dof::io
