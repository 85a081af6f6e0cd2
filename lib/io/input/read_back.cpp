// What `fr9dof convert` checks of its output before writing it: that it reads back to the
// very same study (io/config.hpp check_reads_back), and what a deck cannot hold; and the
// conversion itself (io/convert.hpp convert_study).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fr9dof/io/config.hpp"
#include "fr9dof/io/convert.hpp"

namespace fr9dof::io {
namespace {

bool same_value(double a, double b, bool exact) {
    return exact ? a == b : std::abs(a - b) <= 1e-15 * std::max(std::abs(a), std::abs(b));
}

/// The same sweep, values compared as the parameters are (exactly, or to the last bits).
bool same_sweep(const std::optional<SweepSpec>& a, const std::optional<SweepSpec>& b,
                bool exact) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    const SweepDefinition &x = a->definition, &y = b->definition;
    if (x.speeds.size() != y.speeds.size() || x.axes.size() != y.axes.size()) return false;
    for (std::size_t i = 0; i < x.speeds.size(); ++i)
        if (!same_value(x.speeds[i], y.speeds[i], exact)) return false;
    for (std::size_t k = 0; k < x.axes.size(); ++k) {
        const SweepAxis &p = x.axes[k], &q = y.axes[k];
        if (p.name != q.name || p.paths != q.paths || p.kind != q.kind ||
            p.values.size() != q.values.size())
            return false;
        for (std::size_t i = 0; i < p.values.size(); ++i)
            if (!same_value(p.values[i], q.values[i], exact)) return false;
    }
    return true;
}

}  // namespace

std::vector<std::string> deck_dropped_parts(const Study& study) {
    std::vector<std::string> out;
    const OutputSelection all;
    if (!study.analysis.check_stability || study.outputs.report != all.report ||
        study.outputs.csv != all.csv || study.outputs.plots != all.plots ||
        study.outputs.results_json != all.results_json || study.outputs.rms != all.rms ||
        study.outputs.transfer.has_value() ||
        study.analysis.band_cutoff_warning != AnalysisOptions{}.band_cutoff_warning)
        out.emplace_back(
            "a deck has no place for \"outputs\", \"stability_check\" and "
            "\"band_cutoff_warning\": they were dropped");
    if (study.sweep) out.emplace_back("a deck has no place for \"sweep\": it was dropped");
    if (study.ride) out.emplace_back("a deck has no place for \"ride\": it was dropped");
    // FR9DOF's IVO, IVF, IDV are INTEGERs: its READ (1,*) stops on "40.5".
    bool whole = true;
    for (double v : study.speeds) {
        const double ft = from_si(v, Dimension::speed, UnitSystem::US);
        whole = whole && std::abs(ft - std::round(ft)) <= 1e-9 * std::abs(ft);
    }
    if (!whole)
        out.emplace_back(
            "the speeds are not whole ft/s: card 1 holds them as reals, which fr9dof reads and "
            "FR9DOF (IVO, IVF, IDV are INTEGERs) did not");
    if (study.optimize) out.emplace_back("a deck has no place for \"optimize\": it was dropped");
    return out;
}

void check_reads_back(const Study& study, std::string_view text, const std::string& name,
                      InputKind kind, bool exact) {
    const Study back = load_study_from_string(text, name, kind);
    for (const auto& leaf : parameter_leaves()) {
        const double a = leaf.get(back), b = leaf.get(study);
        // A deck's field holds 17 characters: a value whose shortest text is longer is
        // rounded to 11-13 significant digits (write_deck), so it reads back within 5e-11.
        const bool rounded_field =
            kind == InputKind::deck && a != b &&
            std::abs(a - b) <= 5e-11 * std::max(std::abs(a), std::abs(b));
        if (!rounded_field && !same_value(a, b, exact))
            throw IoError(software, name,
                          fmt::format("internal error: {} reads back as {} instead of {}",
                                      leaf.pointer, a, b));
    }
    if (back.speeds.size() != study.speeds.size() || back.f_hz.size() != study.f_hz.size())
        throw IoError(software, name, "internal error: speeds or grid do not read back");
    if (kind == InputKind::json && !same_sweep(back.sweep, study.sweep, exact))
        throw IoError(software, name, "internal error: the sweep does not read back");
}

ConvertedStudy convert_study(Study study, InputKind kind, std::optional<UnitSystem> unit_system,
                             const std::string& input, const std::string& output) {
    const UnitSystem input_units = study.unit_system;
    if (unit_system) study.unit_system = *unit_system;
    ConvertedStudy out;
    if (kind == InputKind::json) {
        out.text = write_config(study);
    } else {
        if (study.track.tabulated())
            throw IoError(data_error, input,
                          "a deck cannot hold the tabulated track spectra of "
                          "/track/alignment_table or /track/crosslevel_table: convert to a "
                          ".json config");
        study.unit_system = UnitSystem::US;
        out.text = write_deck(study);
        out.warnings = deck_dropped_parts(study);
    }
    // In the input's unit system (or from US to SI, where the factor is exact) the values
    // are bit-identical; from SI to US a decimal may not reach every double.
    const bool exact = !(input_units == UnitSystem::SI && study.unit_system == UnitSystem::US);
    check_reads_back(study, out.text, output, kind, exact);
    return out;
}

}  // namespace fr9dof::io
