// fr9dof command-line tool: wiring only. Each subcommand lives in its cmd_*.cpp.
#include <sched.h>
#include <stdio_ext.h>

#include <CLI/CLI.hpp>
#include <thread>
#include <algorithm>
#include <string_view>
#include <vector>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <system_error>
#include <fmt/core.h>
#include <fmt/format.h>

#include "cli.hpp"

namespace fr9dof::cli {

namespace {
int g_verbosity = 1;
bool g_sync = false;
}
bool quiet() { return g_verbosity <= 0; }
bool verbose() { return g_verbosity >= 2; }
bool sync_outputs() { return g_sync; }

unsigned usable_cpus() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (::sched_getaffinity(0, sizeof set, &set) == 0) {
        const int n = CPU_COUNT(&set);
        if (n > 0) return static_cast<unsigned>(n);
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace fr9dof::cli

namespace {

/// stdout flushed before the exit: a write that failed (a full disk, /dev/full, a closed
/// stdout) is said with its reason and exits 74, whatever the command printed; a failure
/// code of the command itself is kept.
int finish_stdout(int code) {
    errno = 0;
    const bool flush_failed = std::fflush(stdout) != 0;
    int err = errno;
    if (!flush_failed && !std::ferror(stdout)) return code;
    if (err == 0) {
        // An earlier write failed and its errno is gone: one more byte says why (the output
        // is broken already).
        std::clearerr(stdout);
        errno = 0;
        if (std::fputc('\n', stdout) == EOF || std::fflush(stdout) != 0) err = errno;
    }
    fmt::print(stderr, "fr9dof: <stdout>: write error: {}\n",
               std::strerror(err != 0 ? err : EIO));
    return code == 0 ? fr9dof::cli::ExitCode::io_error : code;
}

/// fmt's "cannot write to file" when stdout fails in the middle of a print.
bool is_write_failure(const std::system_error& e) {
    return std::string_view(e.what()).find("cannot write to file") != std::string_view::npos;
}

int report_cli_error(const fr9dof::cli::CliError& e) {
    fmt::print(stderr, "fr9dof: {}\n", e.located());
    return e.code();
}

/// The long option names of a (sub)command, "--name".
std::vector<std::string> long_options(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::Option* o : app.get_options())
        for (const auto& n : o->get_lnames()) out.push_back("--" + n);
    return out;
}

/// A usage error in the one-line form of data errors: "fr9dof: [SUBCOMMAND: ]what;
/// see fr9dof [SUBCOMMAND] --help", naming an unknown subcommand or option and the
/// closest known one. Returns 64 (EX_USAGE).
int report_usage_error(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
        commands.push_back(sub->get_name());
    // The subcommand named on the command line (the first word that is not an option).
    CLI::App* sub = nullptr;
    for (int i = 1; i < argc && sub == nullptr; ++i) {
        const std::string a = argv[i];
        if (a.empty() || a[0] == '-') continue;
        for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
            if (s->get_name() == a) sub = s;
        if (sub == nullptr) {
            fmt::print(stderr, "fr9dof: unknown subcommand '{}'{}; subcommands: {}; see fr9dof --help\n",
                       a, fr9dof::io::did_you_mean(a, commands), fmt::join(commands, ", "));
            return fr9dof::cli::ExitCode::usage;
        }
    }
    if (sub == nullptr) {
        fmt::print(stderr, "fr9dof: a subcommand is required ({}); see fr9dof --help\n",
                   fmt::join(commands, ", "));
        return fr9dof::cli::ExitCode::usage;
    }
    // An option the subcommand does not know.
    std::vector<std::string> known = long_options(*sub);
    for (const auto& g : long_options(app)) known.push_back(g);
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--") break;
        if (a.rfind("--", 0) != 0) continue;
        a = a.substr(0, a.find('='));
        if (std::find(known.begin(), known.end(), a) == known.end()) {
            fmt::print(stderr, "fr9dof: {}: unknown option '{}'{}; see fr9dof {} --help\n",
                       sub->get_name(), a, fr9dof::io::did_you_mean(a, known), sub->get_name());
            return fr9dof::cli::ExitCode::usage;
        }
    }
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    while (!what.empty() && what.back() == ' ') what.pop_back();
    fmt::print(stderr, "fr9dof: {}: {}; see fr9dof {} --help\n", sub->get_name(), what,
               sub->get_name());
    return fr9dof::cli::ExitCode::usage;
}

}  // namespace

namespace fr9dof::cli {
void register_track_psd_command(CLI::App& app);  // cmd_track_psd.cpp
void register_simulate_command(CLI::App& app);   // cmd_simulate.cpp
void register_sensitivity_command(CLI::App& app);  // cmd_sensitivity.cpp
void register_optimize_command(CLI::App& app);   // cmd_optimize.cpp
}  // namespace fr9dof::cli

namespace {

int run_app(CLI::App& app, int argc, char** argv) {
    using namespace fr9dof::cli;
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; real usage errors exit 64 (EX_USAGE).
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        return report_usage_error(app, e, argc, argv);
    } catch (const CliErrors& e) {
        for (const auto& err : e.errors()) report_cli_error(err);
        return e.code();  // 65, or 66 when every problem is a file that cannot be read
    } catch (const CliError& e) {
        return report_cli_error(e);
    } catch (const fr9dof::InvalidParameter& e) {
        for (const auto& p : e.problems())
            fmt::print(stderr, "fr9dof: {}\n", fr9dof::io::problem_text(p));
        return ExitCode::data_error;
    } catch (const fr9dof::Error& e) {
        fmt::print(stderr, "fr9dof: {}\n", e.what());
        return ExitCode::data_error;
    } catch (const std::system_error& e) {
        if (is_write_failure(e)) {
            __fpurge(stdout);  // what is left would fail again at the exit
            std::clearerr(stdout);
            fmt::print(stderr, "fr9dof: <stdout>: write error: {}\n", e.code().message());
            return ExitCode::io_error;
        }
        fmt::print(stderr, "fr9dof: internal error: {}\n", e.what());
        return ExitCode::software;
    } catch (const std::exception& e) {
        fmt::print(stderr, "fr9dof: internal error: {}\n", e.what());
        return ExitCode::software;
    }
    return 0;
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
    bool quiet_flag = false, verbose_flag = false, sync_flag = false;
    app.add_flag("-q,--quiet", quiet_flag, "print no warnings or notes (errors still print)");
    app.add_flag("-v,--verbose", verbose_flag, "also print the timing and the kernel version");
    app.add_flag("--sync", sync_flag,
                 "flush every file written and its folder to the disk before exiting (fsync): "
                 "the results survive a power loss; without it the output is atomic but left "
                 "to the kernel's writeback");
    app.fallthrough();  // -q, -v and --sync also after the subcommand
    app.parse_complete_callback([&] {
        fr9dof::cli::g_verbosity = quiet_flag ? 0 : verbose_flag ? 2 : 1;
        fr9dof::cli::g_sync = sync_flag;
    });
    register_run_command(app);
    register_validate_command(app);
    register_convert_command(app);
    register_plot_command(app);
    register_modes_command(app);
    register_critical_speed_command(app);
    register_sweep_command(app);
    register_creep_command(app);
    register_ride_command(app);
    register_track_psd_command(app);
    register_simulate_command(app);
    register_sensitivity_command(app);
    register_optimize_command(app);
    tidy_help(app);
    // Before any thread exists: SIGINT/SIGTERM go to the signal thread (signals.cpp), which
    // removes what is being written and exits 130/143 within a second, in every command.
    install_signal_thread();
    return finish_stdout(run_app(app, argc, argv));
}
