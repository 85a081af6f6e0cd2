// `fr9dof convert IN -o OUT [--to json|deck] [--unit-system US|SI]`: a JSON config to an
// FR9DOF deck and back. The format follows OUT's extension (.json: a config; anything else:
// a deck) unless --to says otherwise; `-o -` writes to stdout. A JSON config keeps the
// input's unit system unless --unit-system asks for the other one; a deck is always in US
// units. The input is validated first, the output is read back and checked to hold the very
// same parameters, and written atomically; the input is never overwritten.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli.hpp"
#include "input_detail.hpp"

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

void convert(const ConvertOptions& o) {
    const bool to_stdout = o.output == "-";
    std::string format = o.to;
    if (format.empty()) {
        if (to_stdout)
            throw CliError(usage, "", "writing to stdout (-o -) needs --to json or --to deck");
        format = detail::input_kind_for(o.output) == detail::InputKind::json ? "json" : "deck";
    }
    if (format == "deck" && o.unit_system == "SI")
        throw CliError(usage, "", "an FR9DOF deck is always in US units: drop --unit-system SI");
    if (!to_stdout && same_file(o.input, o.output))
        throw CliError(usage, o.output, "refusing to overwrite the input: give another -o");

    RunConfig cfg = load_run_config(o.input);
    for (const auto& w : cfg.warnings) fmt::print(stderr, "fr9dof: warning: {}\n", w);
    const UnitSystem input_units = cfg.unit_system;
    if (o.unit_system == "US") cfg.unit_system = UnitSystem::US;
    if (o.unit_system == "SI") cfg.unit_system = UnitSystem::SI;

    const std::string name = to_stdout ? std::string("<stdout>") : o.output;
    std::string text;
    if (format == "json") {
        text = detail::dump_config_json(to_json_config(cfg));
    } else {
        cfg.unit_system = UnitSystem::US;
        text = to_deck(cfg);
        const OutputSelection all;
        if (!cfg.analysis.check_stability || cfg.outputs.report != all.report ||
            cfg.outputs.csv != all.csv || cfg.outputs.plots != all.plots ||
            cfg.outputs.results_json != all.results_json ||
            cfg.analysis.band_cutoff_warning != AnalysisOptions{}.band_cutoff_warning)
            fmt::print(stderr,
                       "fr9dof: warning: {}: a deck has no place for \"outputs\", "
                       "\"stability_check\" and \"band_cutoff_warning\": they were dropped\n",
                       name);
        if (cfg.raw.is_object() && cfg.raw.contains("sweep"))
            fmt::print(stderr,
                       "fr9dof: warning: {}: a deck has no place for \"sweep\": it was "
                       "dropped\n",
                       name);
    }

    // Read the output back: it must hold the very same study. In the input's unit system
    // (or from US to SI, where the factor is exact) the values are bit-identical; from SI to
    // US a decimal may not reach every double, so the last bits may differ.
    const RunConfig back = detail::load_run_config_from_string(
        text, name, format == "json" ? detail::InputKind::json : detail::InputKind::deck);
    const bool exact = !(input_units == UnitSystem::SI && cfg.unit_system == UnitSystem::US);
    for (const auto& leaf : detail::parameter_leaves()) {
        const double a = leaf.get(back), b = leaf.get(cfg);
        if (exact ? a != b : std::abs(a - b) > 1e-15 * std::max(std::abs(a), std::abs(b)))
            throw CliError(software, name,
                           fmt::format("internal error: {} reads back as {} instead of {}",
                                       leaf.pointer, leaf.get(back), leaf.get(cfg)));
    }
    if (back.speeds.size() != cfg.speeds.size() || back.f_hz.size() != cfg.f_hz.size())
        throw CliError(software, name, "internal error: speeds or grid do not read back");

    if (to_stdout) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
    } else {
        write_file_atomically(o.output, text);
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
