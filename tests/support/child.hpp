// The CLI as a child process the test can signal (fork/exec), and a bounded wait for it: for
// the Ctrl-C/SIGTERM and concurrent-writer tests (cli_edges, cli_reliability).
#pragma once

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#ifdef FR9DOF_CLI_PATH

namespace fr9dof::test {

/// Starts the CLI with `args`, stdout and stderr into `log`, in folder `dir` (the test's own
/// current folder when empty). @return its pid
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::filesystem::path& log,
                       const std::filesystem::path& dir = {}) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> argv;
        std::string exe = FR9DOF_CLI_PATH;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        if (!dir.empty() && ::chdir(dir.c_str()) != 0) ::_exit(126);
        std::FILE* f = std::fopen(log.c_str(), "w");
        if (f) {
            ::dup2(fileno(f), 1);
            ::dup2(fileno(f), 2);
        }
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

/// Waits at most `limit` until the child runs the CLI (exec done: /proc/PID/exe is the CLI)
/// and its main thread blocks every signal of `signals` (the CLI's signal thread is
/// installed: SigBlk of /proc/PID/status), so a signal sent now reaches the CLI's handling
/// and not the default action. A fixed sleep instead lost that race under AddressSanitizer
/// on a loaded machine (the child killed outright, exit -1). Linux. @return false on timeout
/// or when the child has exited
inline bool wait_signals_blocked(pid_t pid, const std::vector<int>& signals,
                                 std::chrono::milliseconds limit = std::chrono::seconds(30)) {
    namespace fs = std::filesystem;
    const std::string proc = "/proc/" + std::to_string(pid);
    std::error_code ec;
    const fs::path cli = fs::canonical(FR9DOF_CLI_PATH, ec);
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
        if (fs::read_symlink(proc + "/exe", ec) == cli && !ec) {
            std::ifstream status(proc + "/status");
            std::string line;
            while (std::getline(status, line)) {
                if (line.rfind("SigBlk:", 0) != 0) continue;
                const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
                bool all = true;
                for (const int sig : signals) all = all && ((mask >> (sig - 1)) & 1ULL) != 0;
                if (all) return true;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

/// Waits for the child at most `limit`, then kills it and returns -2 (the generous guard:
/// "returns within seconds" failed). @return its exit code, -1 when it did not exit normally
inline int wait_exit(pid_t pid, std::chrono::milliseconds limit = std::chrono::seconds(60)) {
    const auto end = std::chrono::steady_clock::now() + limit;
    for (;;) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (std::chrono::steady_clock::now() > end) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            return -2;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

}  // namespace fr9dof::test

#endif  // FR9DOF_CLI_PATH
