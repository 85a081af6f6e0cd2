// Small file and process helpers shared by the tests that write inputs, read outputs and run
// the CLI as a subprocess (one copy instead of one per test file).
#pragma once

#include <sys/wait.h>  // WIFEXITED, WEXITSTATUS

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fr9dof::test {

/// The whole file, bytes as they are (CRLF kept); empty when it cannot be read.
inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes `text` to `p` byte for byte (replacing it).
inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// `s` as one word of a POSIX shell command line.
inline std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// Runs `program` with `args` through the shell, stdout and stderr to `log`.
/// @return its exit code, or -1 when it did not exit normally
inline int run_program(const std::string& program, const std::vector<std::string>& args,
                       const std::filesystem::path& log) {
    std::string cmd = shell_quote(program);
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " >" + shell_quote(log.string()) + " 2>&1";
    const int status = std::system(cmd.c_str());
    if (status == -1 || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
}

/// Runs `program` followed by `args`, a command-line fragment the caller has quoted
/// already, through the shell: stdout and stderr to `log`.
/// @return its exit code, or -1 when it did not exit normally
inline int run_command_line(const std::string& program, const std::string& args,
                            const std::filesystem::path& log) {
    const std::string cmd =
        shell_quote(program) + " " + args + " >" + shell_quote(log.string()) + " 2>&1";
    const int status = std::system(cmd.c_str());
    return status == -1 || !WIFEXITED(status) ? -1 : WEXITSTATUS(status);
}

/// The same with stdout to `out` and stderr to `err`.
inline int run_command_line(const std::string& program, const std::string& args,
                            const std::filesystem::path& out, const std::filesystem::path& err) {
    const std::string cmd = shell_quote(program) + " " + args + " >" + shell_quote(out.string()) +
                            " 2>" + shell_quote(err.string());
    const int status = std::system(cmd.c_str());
    return status == -1 || !WIFEXITED(status) ? -1 : WEXITSTATUS(status);
}

}  // namespace fr9dof::test
