// Command-line values shared by run, modes and critical-speed (cli.hpp).
#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <functional>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <unistd.h>

#include "cli.hpp"

namespace fr9dof::cli {

std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system,
                                        std::size_t frequencies) {
    return io::speeds_to_si(speeds, system, frequencies, "--speed");
}

std::string check_number_text(const std::string& text) {
    // A plain decimal number: digits, one point, an exponent; no hex, inf, nan or blank.
    std::size_t i = 0;
    const std::size_t n = text.size();
    auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t digits = 0;
    while (digit(i)) ++i, ++digits;
    if (i < n && text[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits > 0 && i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t k = i + 1;
        if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
        if (digit(k)) {
            while (digit(k)) ++k;
            i = k;
        }
    }
    if (digits == 0 || i != n)
        return fmt::format("\"{}\" is not a decimal number (expected e.g. 40, 12.5 or 1e2)", text);
    errno = 0;
    const double v = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE || !std::isfinite(v))
        return fmt::format("\"{}\" is {} for a double", text,
                           std::abs(v) < 1 ? "too close to 0" : "too large");
    return "";
}

std::string check_seed_text(const std::string& text) {
    const bool digits = !text.empty() && text.size() <= 20 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    errno = 0;
    if (digits) (void)std::strtoull(text.c_str(), nullptr, 10);
    if (!digits || errno == ERANGE)
        return fmt::format("\"{}\" is not a seed: expected a whole number from 0 to "
                           "18446744073709551615",
                           text);
    return "";
}

std::vector<double> parse_number_list(const std::string& option,
                                      const std::vector<std::string>& texts) {
    std::vector<double> out;
    for (const auto& text : texts) {
        std::size_t start = 0;
        for (;;) {
            const std::size_t comma = text.find(',', start);
            const std::string item =
                text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (item.empty())
                throw CliError(usage, option,
                               fmt::format("\"{}\" has an empty item (expected e.g. 40,60)", text));
            if (auto m = check_number_text(item); !m.empty()) throw CliError(usage, option, m);
            out.push_back(std::strtod(item.c_str(), nullptr));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    return out;
}

CLI::Option* add_output_option(CLI::App& cmd, const std::string& names, std::string& target,
                       const std::string& help) {
    return cmd.add_option(names, target, help)
        ->check(CLI::Validator(
            [](const std::string& text) {
                return text.empty() ? std::string("an empty name: give a file or folder name")
                                    : std::string();
            },
            ""));
}

void add_config_argument(CLI::App& cmd, std::string& config) {
    cmd.add_option("CONFIG", config, "JSON config (.json) or FR9DOF card deck")->required();
}

void add_formulation_option(CLI::App& cmd, std::string& formulation, const std::string& help) {
    cmd.add_option("--formulation", formulation, help)
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
}

void add_speeds_option(CLI::App& cmd, std::vector<std::string>& texts, const std::string& help) {
    cmd.add_option("--speed", texts, help)->allow_extra_args(false);
}

ProgressLine::ProgressLine(bool wanted)
    : shown_(wanted && !quiet() && ::isatty(STDERR_FILENO) == 1),
      last_(std::chrono::steady_clock::now() - std::chrono::seconds(1)) {}

void ProgressLine::update(const std::string& text, bool force) {
    if (!shown_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    fmt::print(stderr, "\r{}\x1b[K", text);
    std::fflush(stderr);
}

void ProgressLine::clear() {
    if (shown_) fmt::print(stderr, "\r\x1b[K");
}

void print_input_warnings(const io::Study& study) {
    if (quiet()) return;
    for (const auto& w : study.warnings) fmt::print(stderr, "fr9dof: warning: {}\n", w);
}

}  // namespace fr9dof::cli

namespace fr9dof::cli {
namespace {

/// Words of `text` in lines of at most `width` columns, joined with "\n" (CLI11 indents
/// each line break of a description under the description's column).
std::string wrap(const std::string& text, std::size_t width) {
    std::string out, line;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find_first_of(" \n", start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!line.empty() && line.size() + 1 + word.size() > width) {
            out += line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        if (end < text.size() && text[end] == '\n') {
            out += line + "\n";
            line.clear();
        }
        start = end + 1;
    }
    return out + line;
}

/// The metavar of an option in every subcommand's help, as docs/cli.md writes it.
std::string metavar(const std::string& command, const std::string& name) {
    if (name == "speed") return "V";
    if (name == "from") return "V1";
    if (name == "to") return command == "convert" ? "json|deck" : "V2";
    if (name == "tol" || name == "duration") return "T";
    if (name == "transient") return "T0";
    if (name == "steps" || name == "every" || name == "threads" || name == "segment") return "N";
    if (name == "formulation") return "fr9dof|corrected";
    if (name == "unit-system") return "US|SI";
    if (name == "step") return command == "track-psd" ? "DS" : "H";
    if (name == "seed") return "S";
    if (name == "profile") return "PROFILE.csv";
    if (name == "outputs") return "LIST";
    if (name == "shard") return "K/N";
    if (name == "overlap") return "R";
    if (name == "fit-band") return "LO,HI";
    if (name == "synthesize") return "CONFIG";
    if (name == "length") return "L";
    if (name == "plot") return "FILE.svg";
    if (name == "output" || name == "outdir") {
        if (command == "convert") return "OUT";
        if (command == "track-psd") return "OUTDIR|PROFILE.csv";
        return "OUTDIR";
    }
    std::string upper = name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return upper;
}

}  // namespace

void tidy_help(CLI::App& app) {
    constexpr std::size_t kColumn = 30, kWidth = 80;
    app.get_formatter()->column_width(kColumn);
    auto tidy = [&](CLI::App& cmd) {
        const std::string command = cmd.get_name();
        for (CLI::Option* opt : cmd.get_options({})) {
            if (!opt->get_description().empty())
                opt->description(wrap(opt->get_description(), kWidth - kColumn));
            if (opt->get_expected_max() == 0 || !opt->get_option_text().empty()) continue;  // flags
            std::string text;
            if (!opt->get_positional()) {
                const auto& l = opt->get_lnames();
                text = metavar(command, l.empty() ? opt->get_name() : l.front());
            }
            if (opt->get_expected_max() > 1) text += text.empty() ? "..." : " ...";
            if (opt->get_required()) text += text.empty() ? "(required)" : " (required)";
            opt->option_text(text.empty() ? " " : text);
        }
    };
    tidy(app);
    for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
        // One paragraph, wrapped for the subcommand list of `fr9dof --help`.
        std::string text = sub->get_description();
        for (char& c : text) c = c == '\n' ? ' ' : c;
        sub->description(wrap(text, kWidth - kColumn));
        tidy(*sub);
    }
}

}  // namespace fr9dof::cli
