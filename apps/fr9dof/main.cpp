// fr9dof command-line tool: wiring only. Each subcommand lives in its cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <fmt/core.h>

#include "cli.hpp"

namespace {

int report_cli_error(const fr9dof::cli::CliError& e) {
    fmt::print(stderr, "fr9dof: {}\n", e.located());
    return e.code();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fr9dof::cli;
    CLI::App app{"fr9dof: linear forced lateral response of a rail freight car (9 DOF) to track\n"
                 "alignment and crosslevel irregularities, successor of FRA's FR9DOF"};
    app.set_version_flag("--version",
                         fmt::format("fr9dof {} ({}, {}; transfer kernel {})",
                                     fr9dof::version_string(), fr9dof::dependency_versions(),
                                     fr9dof::io::dependency_versions(),
                                     fr9dof::transfer_kernel_version()));
    app.require_subcommand(1);
    register_run_command(app);
    register_validate_command(app);
    register_convert_command(app);
    register_plot_command(app);
    register_modes_command(app);
    register_critical_speed_command(app);
    register_sweep_command(app);
    register_creep_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; real usage errors exit 64 (EX_USAGE).
        const int rc = app.exit(e);
        return rc == 0 ? 0 : ExitCode::usage;
    } catch (const CliErrors& e) {
        for (const auto& err : e.errors()) report_cli_error(err);
        return ExitCode::data_error;
    } catch (const CliError& e) {
        return report_cli_error(e);
    } catch (const fr9dof::InvalidParameter& e) {
        for (const auto& p : e.problems())
            fmt::print(stderr, "fr9dof: {}: value {} {}\n", p.field, p.value, p.rule);
        return ExitCode::data_error;
    } catch (const fr9dof::Error& e) {
        fmt::print(stderr, "fr9dof: {}\n", e.what());
        return ExitCode::data_error;
    } catch (const std::exception& e) {
        fmt::print(stderr, "fr9dof: internal error: {}\n", e.what());
        return ExitCode::software;
    }
    return 0;
}
