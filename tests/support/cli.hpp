// The one way the tests run the fr9dof CLI as a subprocess (FR9DOF_CLI_PATH, set by
// tests/CMakeLists.txt when fr9dof_cli is built; without it the suite fails:
// cli_output.test.cpp "the CLI is built").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "support/files.hpp"

#ifdef FR9DOF_CLI_PATH

namespace fr9dof::test {

/// Runs the CLI with `args` (each one word), stdout and stderr to `log`.
/// @return its exit code, or -1 when it did not exit normally
inline int run_cli(const std::vector<std::string>& args, const std::filesystem::path& log) {
    return run_program(FR9DOF_CLI_PATH, args, log);
}

/// Runs the CLI with `args`, a command-line fragment the caller has quoted, stdout and
/// stderr to `log`. @return its exit code, or -1
inline int run_cli_line(const std::string& args, const std::filesystem::path& log) {
    return run_command_line(FR9DOF_CLI_PATH, args, log);
}

/// The same with stdout to `out` and stderr to `err`.
inline int run_cli_line(const std::string& args, const std::filesystem::path& out,
                        const std::filesystem::path& err) {
    return run_command_line(FR9DOF_CLI_PATH, args, out, err);
}

/// What a CLI run printed, and its exit code.
struct CliRun {
    int code = -1;
    std::string out;  ///< stdout
    std::string err;  ///< stderr
};

/// Runs the CLI with `args` (each one word); stdout and stderr are kept in `dir`
/// (stdout.txt, stderr.txt) and returned.
inline CliRun run_cli_captured(const std::vector<std::string>& args,
                               const std::filesystem::path& dir) {
    std::string line;
    for (const auto& a : args) line += (line.empty() ? "" : " ") + shell_quote(a);
    CliRun r;
    r.code = run_cli_line(line, dir / "stdout.txt", dir / "stderr.txt");
    r.out = read_text(dir / "stdout.txt");
    r.err = read_text(dir / "stderr.txt");
    return r;
}

}  // namespace fr9dof::test

#endif  // FR9DOF_CLI_PATH
