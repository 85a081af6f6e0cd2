// `fr9dof convert IN -o OUT [--to json|deck] [--unit-system US|SI]`: a JSON config to an
// FR9DOF deck and back. The format follows OUT's extension (.json: a config; anything else:
// a deck) unless --to says otherwise; `-o -` writes to stdout. A JSON config keeps the
// input's unit system unless --unit-system asks for the other one; a deck is always in US
// units. The input is validated first, the output is read back and checked to hold the very
// same parameters (and sweep), and written atomically; the input is never overwritten.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct ConvertOptions {
    std::string input;
    std::string output;
    std::string to;           // "" | "json" | "deck"
    std::string unit_system;  // "" | "US" | "SI"
};

bool same_file(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    const auto na = fs::weakly_canonical(fs::absolute(a, ec), ec);
    const auto nb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return na == nb;
}

bool same_value(double a, double b, bool exact) {
    return exact ? a == b : std::abs(a - b) <= 1e-15 * std::max(std::abs(a), std::abs(b));
}

/// The same sweep, values compared as the parameters are (exactly, or to the last bits).
bool same_sweep(const std::optional<io::SweepSpec>& a, const std::optional<io::SweepSpec>& b,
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

void convert(const ConvertOptions& o) {
    const bool to_stdout = o.output == "-";
    std::string format = o.to;
    if (format.empty()) {
        if (to_stdout)
            throw CliError(usage, "", "writing to stdout (-o -) needs --to json or --to deck");
        format = io::input_kind_for(o.output) == io::InputKind::json ? "json" : "deck";
    }
    if (format == "deck" && o.unit_system == "SI")
        throw CliError(usage, "", "an FR9DOF deck is always in US units: drop --unit-system SI");
    if (!to_stdout && same_file(o.input, o.output))
        throw CliError(usage, o.output, "refusing to overwrite the input: give another -o");

    io::Study cfg = io::load_study(o.input);
    print_input_warnings(cfg);
    const UnitSystem input_units = cfg.unit_system;
    if (o.unit_system == "US") cfg.unit_system = UnitSystem::US;
    if (o.unit_system == "SI") cfg.unit_system = UnitSystem::SI;

    const std::string name = to_stdout ? std::string("<stdout>") : o.output;
    std::string text;
    if (format == "json") {
        text = io::write_config(cfg);
    } else {
        if (cfg.track.tabulated())
            throw CliError(data_error, o.input,
                           "a deck cannot hold the tabulated track spectra of "
                           "/track/alignment_table or /track/crosslevel_table: convert to a "
                           ".json config");
        cfg.unit_system = UnitSystem::US;
        text = io::write_deck(cfg);
        const io::OutputSelection all;
        if (!cfg.analysis.check_stability || cfg.outputs.report != all.report ||
            cfg.outputs.csv != all.csv || cfg.outputs.plots != all.plots ||
            cfg.outputs.results_json != all.results_json || cfg.outputs.rms != all.rms ||
            cfg.outputs.transfer.has_value() ||
            cfg.analysis.band_cutoff_warning != AnalysisOptions{}.band_cutoff_warning)
            fmt::print(stderr,
                       "fr9dof: warning: {}: a deck has no place for \"outputs\", "
                       "\"stability_check\" and \"band_cutoff_warning\": they were dropped\n",
                       name);
        if (cfg.sweep)
            fmt::print(stderr,
                       "fr9dof: warning: {}: a deck has no place for \"sweep\": it was "
                       "dropped\n",
                       name);
        if (cfg.ride)
            fmt::print(stderr,
                       "fr9dof: warning: {}: a deck has no place for \"ride\": it was "
                       "dropped\n",
                       name);
    }

    // Read the output back: it must hold the very same study. In the input's unit system
    // (or from US to SI, where the factor is exact) the values are bit-identical; from SI to
    // US a decimal may not reach every double, so the last bits may differ.
    const io::Study back = io::load_study_from_string(
        text, name, format == "json" ? io::InputKind::json : io::InputKind::deck);
    const bool exact = !(input_units == UnitSystem::SI && cfg.unit_system == UnitSystem::US);
    for (const auto& leaf : io::parameter_leaves()) {
        const double a = leaf.get(back), b = leaf.get(cfg);
        if (!same_value(a, b, exact))
            throw CliError(software, name,
                           fmt::format("internal error: {} reads back as {} instead of {}",
                                       leaf.pointer, leaf.get(back), leaf.get(cfg)));
    }
    if (back.speeds.size() != cfg.speeds.size() || back.f_hz.size() != cfg.f_hz.size())
        throw CliError(software, name, "internal error: speeds or grid do not read back");
    if (format == "json" && !same_sweep(back.sweep, cfg.sweep, exact))
        throw CliError(software, name, "internal error: the sweep does not read back");

    if (to_stdout) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
    } else {
        write_output_file(o.output, text);
    }
}

}  // namespace

void register_convert_command(CLI::App& app) {
    auto o = std::make_shared<ConvertOptions>();
    CLI::App* cmd = app.add_subcommand(
        "convert", "Convert an FR9DOF deck to a JSON config or a JSON config to a deck");
    cmd->add_option("IN", o->input, "config (.json) or FR9DOF deck to read")->required();
    cmd->add_option("-o,--output", o->output,
                    "file to write: .json gives a JSON config, any other name a deck; - for "
                    "stdout (with --to)")
        ->required();
    cmd->add_option("--to", o->to, "output format, overriding OUT's extension")
        ->check(CLI::IsMember({"json", "deck"}));
    cmd->add_option("--unit-system", o->unit_system,
                    "unit system of a JSON output (default: the input's; decks are always US)")
        ->check(CLI::IsMember({"US", "SI"}));
    cmd->callback([o] { convert(*o); });
}

}  // namespace fr9dof::cli
