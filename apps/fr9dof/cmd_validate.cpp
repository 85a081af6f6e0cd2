// `fr9dof validate FILE...`: reads each config or deck, reports every problem and warning on
// stderr, prints "FILE: ok (N speeds, M frequencies, formulation X)" on stdout for each good
// one, and computes nothing. A config's "sweep" is checked as `sweep` checks it. Exit 65 when any file has a data error, else 66 when a file is
// missing or unreadable, else 0.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"

namespace fr9dof::cli {
namespace {

void print_error(const CliError& e) { fmt::print(stderr, "fr9dof: {}\n", e.located()); }

void validate(const std::vector<std::string>& files) {
    bool data_errors = false;
    std::optional<CliError> missing;  // the last unreadable file, reported through main()
    for (const auto& file : files) {
        try {
            const io::Study cfg = io::load_study(file);
            print_input_warnings(cfg);
            fmt::print(stdout, "{}: {}\n", file, io::validate_summary(cfg));
            std::fflush(stdout);
        } catch (const CliErrors& e) {
            if (!e.errors().empty() && e.code() == no_input) {
                // Only files that cannot be read (a missing table): 66 unless a data error.
                for (std::size_t i = 0; i + 1 < e.errors().size(); ++i) print_error(e.errors()[i]);
                if (missing) print_error(*missing);
                missing = e.errors().back();
                continue;
            }
            for (const auto& err : e.errors()) print_error(err);
            data_errors = true;
        } catch (const CliError& e) {
            if (e.code() == no_input) {
                if (missing) print_error(*missing);
                missing = e;
            } else {
                print_error(e);
                data_errors = true;
            }
        } catch (const InvalidParameter& e) {
            for (const auto& p : e.problems())
                fmt::print(stderr, "fr9dof: {}: {}\n", file, io::problem_text(p));
            data_errors = true;
        } catch (const Error& e) {
            fmt::print(stderr, "fr9dof: {}: {}\n", file, e.what());
            data_errors = true;
        }
    }
    if (data_errors) {
        if (missing) print_error(*missing);
        throw CliErrors({});  // every message is printed; main() exits 65
    }
    if (missing) throw *missing;  // main() prints it and exits 66
}

}  // namespace

void register_validate_command(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "validate",
        "Check configs (.json) and FR9DOF decks: report every problem, compute nothing");
    cmd->add_option("FILE", *files, "JSON configs (.json) or FR9DOF decks (any other name)")
        ->required();
    cmd->callback([files] { validate(*files); });
}

}  // namespace fr9dof::cli
