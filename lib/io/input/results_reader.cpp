// The results.json reader of `fr9dof plot`: the text read by the one JSON reader
// (json_reader.hpp), then PlotData from its values (the plots themselves: the plot wing,
// run_plots.cpp over the SVG engine svg.hpp).
#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "../plot/plot_detail.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/results.hpp"
#include "json_reader.hpp"

namespace fr9dof::io::detail {

namespace {

using json = nlohmann::ordered_json;


class Reader {
public:
    Reader(const json& j, std::string source) : j_(j), source_(std::move(source)) {}

    const json& at(const std::string& pointer) const {
        const json::json_pointer ptr(pointer);
        if (!j_.contains(ptr))
            throw IoError(data_error, source_ + ": " + pointer, "missing in results file");
        return j_.at(ptr);
    }
    bool has(const std::string& pointer) const { return j_.contains(json::json_pointer(pointer)); }
    std::string text(const std::string& pointer, const std::string& fallback) const {
        const json::json_pointer ptr(pointer);
        if (!j_.contains(ptr) || !j_.at(ptr).is_string()) return fallback;
        return j_.at(ptr).get<std::string>();
    }
    double number(const std::string& pointer) const {
        const json& v = at(pointer);
        if (!v.is_number())
            throw IoError(data_error, source_ + ": " + pointer, "expected a number");
        return v.get<double>();
    }
    /// A number, NaN for null (a non-finite value written as null).
    double number_or_nan(const std::string& pointer) const {
        return at(pointer).is_null() ? kNaN : number(pointer);
    }
    /// An array of numbers; null entries become NaN.
    std::vector<double> numbers(const std::string& pointer) const {
        const json& v = at(pointer);
        if (!v.is_array())
            throw IoError(data_error, source_ + ": " + pointer, "expected an array of numbers");
        std::vector<double> out;
        out.reserve(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (v[i].is_null()) {
                out.push_back(kNaN);
            } else if (v[i].is_number()) {
                out.push_back(v[i].get<double>());
            } else {
                throw IoError(data_error, fmt::format("{}: {}/{}", source_, pointer, i),
                               "expected a number or null");
            }
        }
        return out;
    }

    const std::string& source() const { return source_; }

private:
    const json& j_;
    std::string source_;
};

constexpr const char* kInputKeys[] = {"alignment", "crosslevel"};

/// PlotData of a results.json value; `source` names the file in messages.
PlotData plot_data_of(const json& results, const std::string& source) {
    const Reader rd(results, source);
    const json& runs = rd.at("/runs");
    if (!runs.is_array()) throw IoError(data_error, source + ": /runs", "expected an array");
    // One value per frequency of its run.
    auto check_length = [&](const std::string& pointer, std::size_t n, std::size_t frequencies,
                            const std::string& run) {
        if (n != frequencies)
            throw IoError(data_error, source + ": " + pointer,
                          fmt::format("{} values, but {}/frequencies_hz has {}: one value per "
                                      "frequency",
                                      n, run, frequencies));
    };
    PlotData d;
    d.label = rd.text("/label", "");
    d.formulation = rd.text("/formulation", "?");
    d.unit_system = rd.text("/unit_system", "?");
    d.speed_unit = rd.text("/units/speed", "");
    const std::string file_units = rd.text("/unit_system", "");
    const std::string file_formulation = rd.text("/formulation", "");
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        d.rms_unit[std::size_t(q)] = rd.text(fmt::format("/units/alignment/rms/{}", names[q]), "?");
    for (int in = 0; in < 2; ++in) {
        for (int i = 0; i < kPsdPlots; ++i)
            d.psd_unit[std::size_t(in)][std::size_t(i)] =
                rd.text(fmt::format("/units/{}/psd/{}", kInputKeys[in], kPsdPlotQuantities[i]), "?");
        for (int q = 0; q < kQuantities; ++q)
            d.transfer_unit[std::size_t(in)][std::size_t(q)] = rd.text(
                fmt::format("/units/{}/transfer/{}/magnitude", kInputKeys[in], names[q]), "?");
    }
    // What this reader understands: its format versions and unit systems (a file of a newer
    // fr9dof, or edited by hand, is refused rather than drawn wrong).
    if (rd.has("/format_version")) {
        const json& v = rd.at("/format_version");
        if (!v.is_number_integer() || v.get<long long>() < 1 ||
            v.get<long long>() > kResultsFormatVersion)
            throw IoError(data_error, source + ": /format_version",
                          fmt::format("format_version {} is not one this fr9dof reads (1 .. {}): "
                                      "was the file written by a newer fr9dof?",
                                      v.dump(), kResultsFormatVersion));
    }
    auto check_units = [&](const std::string& pointer) {
        if (!rd.has(pointer)) return;
        const json& v = rd.at(pointer);
        if (!v.is_string() || (v.get<std::string>() != "US" && v.get<std::string>() != "SI"))
            throw IoError(data_error, source + ": " + pointer,
                          fmt::format("unit system {} is not \"US\" or \"SI\"", v.dump()));
    };
    check_units("/unit_system");
    std::string first_units, first_formulation;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        check_units(fmt::format("/runs/{}/unit_system", k));
        const std::string prefix = fmt::format("/runs/{}", k);
        const std::string units = rd.text(prefix + "/unit_system", file_units);
        const std::string formulation = rd.text(prefix + "/formulation", file_formulation);
        if (k == 0) {
            first_units = units;
            first_formulation = formulation;
        } else if (units != first_units) {
            throw IoError(data_error, source + ": " + prefix + "/unit_system",
                          fmt::format("unit system \"{}\" differs from \"{}\" of /runs/0: "
                                      "plot does not mix unit systems in one figure (plot each "
                                      "run's results.json on its own)",
                                      units, first_units));
        } else if (formulation != first_formulation) {
            throw IoError(data_error, source + ": " + prefix + "/formulation",
                          fmt::format("formulation \"{}\" differs from \"{}\" of /runs/0: "
                                      "plot does not mix formulations in one figure",
                                      formulation, first_formulation));
        }
        PlotRun run;
        run.speed = rd.number(prefix + "/speed");
        if (!(std::isfinite(run.speed) && run.speed > 0))
            throw IoError(data_error, source + ": " + prefix + "/speed",
                          fmt::format("speed {} must be > 0", format_number(run.speed)));
        const json& r = runs[k];
        run.unstable = r.is_object() && r.contains("stable") && r["stable"].is_boolean() &&
                       !r["stable"].get<bool>();
        run.f_hz = rd.numbers(prefix + "/frequencies_hz");
        if (run.f_hz.empty())
            throw IoError(data_error, source + ": " + prefix + "/frequencies_hz",
                          "the frequency grid is empty");
        for (std::size_t i = 0; i < run.f_hz.size(); ++i) {
            const double f = run.f_hz[i];
            const std::string at = fmt::format("{}: {}/frequencies_hz/{}", source, prefix, i);
            if (!(std::isfinite(f) && f > 0))
                throw IoError(data_error, at,
                              fmt::format("frequency {} Hz must be finite and > 0",
                                          format_number(f)));
            if (i > 0 && !(f > run.f_hz[i - 1]))
                throw IoError(data_error, at,
                              fmt::format("frequency {} Hz must be > the previous frequency {} "
                                          "Hz: the grid must increase",
                                          format_number(f), format_number(run.f_hz[i - 1])));
        }
        d.runs.push_back(std::move(run));
    }
    // The RMS values only for a plot of several speeds, the transfer magnitudes only when
    // every run has them: what is not drawn is not required.
    for (std::size_t k = 0; k < d.runs.size(); ++k) {
        const std::string prefix = fmt::format("/runs/{}", k);
        for (int in = 0; in < 2; ++in) {
            PlotInput& p = d.runs[k].inputs[std::size_t(in)];
            if (d.runs.size() > 1)
                for (int q = 0; q < kQuantities; ++q)
                    p.rms[std::size_t(q)] = rd.number_or_nan(
                        fmt::format("{}/{}/rms/{}", prefix, kInputKeys[in], names[q]));
            for (int i = 0; i < kPsdPlots; ++i) {
                const std::string pointer =
                    fmt::format("{}/{}/psd/{}", prefix, kInputKeys[in], kPsdPlotQuantities[i]);
                p.psd[std::size_t(i)] = rd.numbers(pointer);
                check_length(pointer, p.psd[std::size_t(i)].size(), d.runs[k].f_hz.size(), prefix);
            }
        }
    }
    for (int in = 0; in < 2; ++in) {
        bool all = true;
        for (std::size_t k = 0; k < d.runs.size() && all; ++k)
            all = rd.has(fmt::format("/runs/{}/{}/transfer", k, kInputKeys[in]));
        if (!all) continue;
        for (std::size_t k = 0; k < d.runs.size(); ++k) {
            PlotInput& p = d.runs[k].inputs[std::size_t(in)];
            p.has_transfer = true;
            for (int q = 0; q < kQuantities; ++q) {
                const std::string pointer = fmt::format("/runs/{}/{}/transfer/{}/magnitude", k,
                                                        kInputKeys[in], names[q]);
                p.transfer_magnitude[std::size_t(q)] = rd.numbers(pointer);
                check_length(pointer, p.transfer_magnitude[std::size_t(q)].size(),
                             d.runs[k].f_hz.size(), fmt::format("/runs/{}", k));
            }
        }
    }
    return d;
}

}  // namespace

PlotData read_results_json(std::string_view text, const std::string& name) {
    std::vector<IoError> errors;
    auto doc = read_json_document(text, name, errors, JsonSyntaxWords::parser);
    if (errors.size() == 1) throw IoError(errors.front());
    if (!errors.empty()) throw IoErrors(std::move(errors));
    const json& j = doc->root;
    if (!j.is_object() || !j.contains("runs"))
        throw IoError(data_error, name + ": /runs", "not a results.json of fr9dof run");
    return plot_data_of(j, name);
}

}  // namespace fr9dof::io::detail
