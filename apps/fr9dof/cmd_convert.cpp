// `fr9dof convert IN -o OUT [--to json|deck] [--unit-system US|SI]`: a JSON config to an
// FR9DOF deck and back. The format follows OUT's extension (.json: a config; anything else:
// a deck) unless --to says otherwise; `-o -` writes to stdout. A JSON config keeps the
// input's unit system unless --unit-system asks for the other one; a deck is always in US
// units. The input is validated first, the output is read back and checked to hold the very
// same parameters (and sweep), and written atomically; the input is never overwritten.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli.hpp"
#include "fr9dof/io/convert.hpp"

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
        format = io::input_kind_for(o.output) == io::InputKind::json ? "json" : "deck";
    }
    if (format == "deck" && o.unit_system == "SI")
        throw CliError(usage, "", "an FR9DOF deck is always in US units: drop --unit-system SI");
    if (!to_stdout && same_file(o.input, o.output))
        throw CliError(usage, o.output, "refusing to overwrite the input: give another -o");
    // Before reading: never a device, a FIFO or a folder, and a folder that can be written.
    check_output_file(o.output, {fs::path(o.input)});

    const io::Study cfg = io::load_study(o.input);
    print_input_warnings(cfg);
    std::optional<UnitSystem> units;
    if (o.unit_system == "US") units = UnitSystem::US;
    if (o.unit_system == "SI") units = UnitSystem::SI;
    const std::string name = to_stdout ? std::string("<stdout>") : o.output;
    const io::ConvertedStudy converted = io::convert_study(
        cfg, format == "json" ? io::InputKind::json : io::InputKind::deck, units, o.input, name);
    for (const auto& dropped : converted.warnings)
        fmt::print(stderr, "fr9dof: warning: {}: {}\n", name, dropped);
    write_output_file(o.output, converted.text, {fs::path(o.input)});  // "-": stdout
}

}  // namespace

void register_convert_command(CLI::App& app) {
    auto o = std::make_shared<ConvertOptions>();
    CLI::App* cmd = app.add_subcommand(
        "convert", "Convert an FR9DOF deck to a JSON config or a JSON config to a deck");
    cmd->add_option("IN", o->input, "config (.json) or FR9DOF deck to read")->required();
    add_output_option(*cmd, "-o,--output", o->output,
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
