// Issue 23, the CLI and I/O edges, end to end through the CLI (docs/reliability.md "Edges"):
// stdout write failures exit 74 with their reason, single-file outputs never replace a FIFO
// or a device and "-" streams, long commands stop on Ctrl-C within a second, work is
// bounded before it starts (synthesis length, simulate memory, critical-speed steps, ride
// body points, sweep checks, plot input), and every message names its file, place and rule.
// Each test states its reference: the exit code of sysexits(3) and the message
// docs/reliability.md promises; time bounds are generous guards of "seconds, not minutes".
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fr9dof/io/console.hpp"
#include "support/cli.hpp"
#include "support/child.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fr9dof::test::spawn_cli;
using fr9dof::test::wait_exit;
using fr9dof::test::wait_signals_blocked;
using fr9dof::test::read_text;
using fr9dof::test::shell_quote;
using fr9dof::test::TempDir;
using fr9dof::test::write_text;

TEST_CASE("console: a warning repeated at one speed names the speed once, with the count",
          "[edges][console]") {
    using namespace fr9dof;
    SpeedResult r;
    r.speed = 12.192;  // 40 ft/s
    for (int k = 0; k < 146; ++k) {
        Warning w;
        w.code = "ill_conditioned";
        w.message = "ill-conditioned at " + std::to_string(k) + " Hz";
        w.frequency_hz = k;
        w.speed = r.speed;
        r.warnings.push_back(w);
    }
    const auto lines = io::run_console_messages({r}, UnitSystem::US);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].rfind("warning: speed 40 ft/s (146 warnings): ill-conditioned at 0 Hz (at 40 "
                         "ft/s; the text at each speed is in report.txt and results.json)",
                         0) == 0);
    CHECK(lines[0].find("40, 40") == std::string::npos);
}

#ifdef FR9DOF_CLI_PATH

namespace {

using fr9dof::test::run_cli_captured;

const fs::path kExamples = fs::path(FR9DOF_SOURCE_DIR) / "examples";
const fs::path kSample = kExamples / "hopper.json";

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// The CLI with `args`, stdout to /dev/full, stderr to `err`. @return the exit code
int run_to_full(const std::vector<std::string>& args, const fs::path& err) {
    std::string cmd = shell_quote(FR9DOF_CLI_PATH);
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " >/dev/full 2>" + shell_quote(err.string());
    const int status = std::system(cmd.c_str());
    return status == -1 || !WIFEXITED(status) ? -1 : WEXITSTATUS(status);
}



/// The sample config as JSON, to vary.
nlohmann::ordered_json sample() {
    auto j = nlohmann::ordered_json::parse(read_text(kSample));
    j.erase("$schema");
    return j;
}

fs::path put(const TempDir& tmp, const std::string& name, const nlohmann::ordered_json& j) {
    const fs::path p = tmp / name;
    write_text(p, j.dump(2));
    return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("stdout on a full disk: every command exits 74 and says why", "[edges][cli]") {
    if (!fs::exists("/dev/full")) {
        WARN("no /dev/full on this machine: not tested");
        return;
    }
    TempDir tmp;
    const std::string cfg = kSample.string();
    const std::vector<std::vector<std::string>> commands = {
        {"convert", cfg, "-o", "-", "--to", "json"},
        {"modes", cfg},
        {"modes", "--json", cfg},
        {"ride", cfg},
        {"ride", "--json", cfg},
        {"creep", cfg},
        {"validate", cfg},
        {"critical-speed", cfg, "--from", "20", "--to", "60"},
        {"track-psd", "--synthesize", cfg, "--length", "100", "--step", "1", "-o", "-"},
        {"--help"},
        {"run", "--help"},
        {"--version"},
    };
    for (const auto& args : commands) {
        std::string shown;
        for (const auto& a : args) shown += a + " ";
        INFO(shown);
        const fs::path err = tmp / "err.txt";
        CHECK(run_to_full(args, err) == 74);
        const std::string e = read_text(err);
        INFO(e);
        CHECK(contains(e, "fr9dof: <stdout>: write error: No space left on device\n"));
        CHECK_FALSE(contains(e, "internal error"));
    }
}

TEST_CASE("single-file outputs: a FIFO, a device or a folder refused with 73 before the work; "
          "- streams",
          "[edges][cli]") {
    TempDir tmp;
    const fs::path fifo = tmp / "fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const std::string cfg = kSample.string();
    const std::vector<std::vector<std::string>> writers = {
        {"convert", cfg, "--to", "deck", "-o"},
        {"critical-speed", cfg, "--from", "20", "--to", "200", "--steps", "10000", "--plot"},
        {"track-psd", "--synthesize", cfg, "--length", "100000", "--step", "0.1", "-o"},
    };
    for (const auto& base : writers) {
        for (const std::string& target : {fifo.string(), std::string("/dev/null"), tmp.path().string()}) {
            auto args = base;
            args.push_back(target);
            INFO(args[0] << " -> " << target);
            const auto t0 = std::chrono::steady_clock::now();
            const auto r = run_cli_captured(args, tmp.path());
            INFO(r.err);
            CHECK(r.code == 73);
            CHECK(seconds_since(t0) < 5);  // refused before the computation (10,000 steps: ~10 s)
            CHECK(contains(r.err, "fr9dof: " + target + ": "));
            CHECK(contains(r.err, target == tmp.path().string() ? "is a folder; give a file name"
                                  : target == fifo.string()     ? "is a FIFO, not a regular file"
                                                                : "is a device, not a regular file"));
        }
    }
    struct stat st {};
    REQUIRE(::stat(fifo.c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));

    // "-": the file's text on stdout, nothing on disk.
    auto r = run_cli_captured({"convert", cfg, "-o", "-", "--to", "json"}, tmp.path());
    CHECK(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["unit_system"] == "US");
    r = run_cli_captured({"track-psd", "--synthesize", cfg, "--length", "100", "--step", "1", "-o", "-"},
                         tmp.path());
    CHECK(r.code == 0);
    CHECK(r.out.rfind("distance [ft],alignment [ft],crosslevel [rad]\r\n", 0) == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 129);  // header + 128 samples
    CHECK(contains(r.err, "written to <stdout>"));
    r = run_cli_captured({"critical-speed", cfg, "--from", "20", "--to", "200", "--plot", "-"},
                         tmp.path());
    CHECK(r.code == 0);
    CHECK(contains(r.out.substr(0, 200), "<svg"));
    CHECK(r.out.find("</svg>") != std::string::npos);
    CHECK(contains(r.err, "critical speed"));  // the report, on stderr with the SVG on stdout
    r = run_cli_captured({"critical-speed", cfg, "--from", "20", "--to", "200", "--plot", "-", "--json"},
                         tmp.path());
    CHECK(r.code == 64);
    CHECK(contains(r.err, "fr9dof: --plot: '-' (the SVG on stdout) cannot go with --json"));
    CHECK(fs::exists(fifo));
}

TEST_CASE("long commands stop on Ctrl-C within a second and leave nothing half-written",
          "[edges][cli]") {
    TempDir tmp;
    const std::string cfg = kSample.string();
    struct Long {
        std::vector<std::string> args;
        std::string output;
    };
    const std::vector<Long> runs = {
        {{"track-psd", "--synthesize", cfg, "--length", "1048576", "--step", "1", "-o", "p.csv"},
         "p.csv"},
        {{"simulate", cfg, "--speed", "40", "--duration", "2000", "-o", "sim"}, "sim"},
    };
    for (const auto& run : runs) {
        for (const int sig : {SIGINT, SIGTERM}) {
            INFO(run.args[0] << " signal " << sig);
            const pid_t pid = spawn_cli(run.args, tmp / "log.txt", tmp.path());
            // The CLI's handling installed, then 0.4 s into the work: well inside the
            // 2^20-sample synthesis and the 2000 s simulation (seconds on an idle 2-core
            // machine), both started by then.
            REQUIRE(wait_signals_blocked(pid, {SIGINT, SIGTERM}));
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
            const auto t0 = std::chrono::steady_clock::now();
            ::kill(pid, sig);
            const int code = wait_exit(pid, std::chrono::milliseconds(10000));
            const double took = seconds_since(t0);
            const std::string log = read_text(tmp / "log.txt");
            INFO(log << "stopped after " << took << " s");
            CHECK(code == 128 + sig);
            CHECK(took < 1.0);
            CHECK(contains(log, "interrupted"));
            CHECK_FALSE(fs::exists(tmp / run.output));
            // Nothing beside it: no temporary file or folder, no lock.
            for (const auto& e : fs::directory_iterator(tmp.path()))
                CHECK(e.path().filename() == "log.txt");
        }
    }
}

TEST_CASE("work bounded before it starts: the limit and the estimate in the message",
          "[edges][cli]") {
    TempDir tmp;
    const std::string cfg = kSample.string();
    struct Case {
        std::vector<std::string> args;
        int code;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"track-psd", "--synthesize", cfg, "--length", "100", "--step", "1e-300", "-o", "p.csv"}, 64,
         "fr9dof: --length: --length 100 / --step 1e-300 asks for 1e+302 samples, more than the "
         "limit of 1048576 (2^20: a profile CSV of about 70 MiB, what track-psd and simulate "
         "--profile read back)"},
        {{"track-psd", "--synthesize", cfg, "--length", "1e9", "--step", "1", "-o", "p.csv"}, 64,
         "asks for 1e+09 samples, more than the limit of 1048576"},
        {{"track-psd", "--synthesize", cfg, "--length", "inf", "--step", "1", "-o", "p.csv"}, 64,
         "\"inf\" is not a decimal number"},
        {{"simulate", cfg, "--speed", "40", "--duration", "20000", "-o", "sim"}, 64,
         "fr9dof: --duration: --duration 20000 s at --step 0.002 s: 1e+07 samples need about 14.9 "
         "GiB (1350 bytes a sample for the histories, 250 a written one for time_history.csv and "
         "its plot), more than the limit of 4 GiB"},
        {{"critical-speed", cfg, "--from", "20", "--to", "200", "--steps", "100000"}, 64,
         "fr9dof: --steps: 100000 must be in 1 .. 10000 (a step is an eigenvalue solve, about 1 "
         "ms and 9 kB: 10000 steps take about 10 s and 90 MB)"},
    };
    for (const auto& c : cases) {
        INFO(c.args[0] << " " << c.message);
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = run_cli_captured(c.args, tmp.path());
        INFO(r.err);
        CHECK(r.code == c.code);
        CHECK(contains(r.err, c.message));
        CHECK(seconds_since(t0) < 5);
        CHECK_FALSE(fs::exists(tmp / "p.csv"));
        CHECK_FALSE(fs::exists(tmp / "sim"));
    }
}

TEST_CASE("ride body points count in the memory estimate; duplicate names one message each, fast",
          "[edges][cli]") {
    TempDir tmp;
    auto j = sample();
    j["speeds"] = {{"from", 10}, {"to", 109}, {"step", 1}};  // 100 speeds
    auto& points = j["ride"]["body_points"] = nlohmann::ordered_json::array();
    for (int i = 0; i < 2000; ++i)
        points.push_back({{"name", "p" + std::to_string(i)}, {"distance_ahead", 0.01 * i},
                          {"height_above_cg", 1.0}});
    const fs::path many = put(tmp, "many_points.json", j);
    for (const std::string command : {"validate", "run"}) {
        std::vector<std::string> args{command, many.string()};
        if (command == "run") args.insert(args.end(), {"-o", (tmp / "out").string()});
        const auto r = run_cli_captured(args, tmp.path());
        INFO(r.err);
        CHECK(r.code == 65);
        CHECK(contains(r.err, "fr9dof: " + many.string() +
                                  ": 100 speeds x 146 frequencies with 2000 ride body points need "
                                  "about 14.7 GB of memory and output (8.5 kB per speed and "
                                  "frequency and 0.5 kB more per body point), more than the "
                                  "limit of 4 GiB"));
        CHECK_FALSE(fs::exists(tmp / "out"));
    }
    // 3000 identical names: one message, in seconds (it was 4.5 million lines, > 120 s).
    j["speeds"] = {40};
    for (auto& p : points) p["name"] = "same";
    for (int i = 2000; i < 3000; ++i)
        points.push_back({{"name", "same"}, {"distance_ahead", 1.0}, {"height_above_cg", 1.0}});
    points.push_back({{"name", "twice"}, {"distance_ahead", 1.0}, {"height_above_cg", 1.0}});
    points.push_back({{"name", "twice"}, {"distance_ahead", 2.0}, {"height_above_cg", 1.0}});
    const fs::path same = put(tmp, "same_names.json", j);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_cli_captured({"validate", same.string()}, tmp.path());
    CHECK(seconds_since(t0) < 10);
    CHECK(r.code == 65);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
    CHECK(contains(r.err, "fr9dof: " + same.string() +
                              ": /ride/body_points/1/name: 'same' is given 3000 times (first "
                              "/ride/body_points/0/name): each body point needs its own name\n"));
    CHECK(contains(r.err, "fr9dof: " + same.string() +
                              ": /ride/body_points/3001/name: 'twice' is given twice (also "
                              "/ride/body_points/3000/name)\n"));
}

TEST_CASE("a sweep of 10^7 cases is checked in seconds, each bad value named once",
          "[edges][cli]") {
    TempDir tmp;
    auto j = sample();
    std::vector<double> masses, stiffness;
    for (int i = 0; i < 3000; ++i) masses.push_back(1000 + i);
    masses[1500] = -1;
    for (int i = 0; i < 3000; ++i) stiffness.push_back(1e5 + i);
    j["sweep"] = {{"speeds", {40}},
                  {"parameters",
                   {{"car_body/mass", {{"values", masses}}},
                    {"front_suspension/lateral_stiffness", {{"values", stiffness}}}}}};
    const fs::path cfg = put(tmp, "big_sweep.json", j);
    for (const std::string command : {"validate", "modes", "creep"}) {
        INFO(command);
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = run_cli_captured({command, cfg.string()}, tmp.path());
        const double took = seconds_since(t0);
        INFO(r.err << took << " s");
        CHECK(took < 10);  // 9,000,000 variants: 30-120 s before
        CHECK(r.code == 65);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(contains(r.err, "fr9dof: " + cfg.string() +
                                  ": /sweep: car_body/mass=-1 slug: car_body/mass: value -1 slug "
                                  "must be > 0\n"));
    }
    masses[1500] = 1500;
    j["sweep"]["parameters"]["car_body/mass"]["values"] = masses;
    const fs::path good = put(tmp, "good_sweep.json", j);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_cli_captured({"validate", good.string()}, tmp.path());
    CHECK(seconds_since(t0) < 10);
    CHECK(r.code == 0);
}

TEST_CASE("simulate and track-psd option values: 64 naming the option and the rule",
          "[edges][cli]") {
    TempDir tmp;
    const std::string cfg = kSample.string();
    REQUIRE(run_cli_captured({"track-psd", "--synthesize", cfg, "--length", "1000", "--step", "1", "-o",
                              (tmp / "p.csv").string()},
                             tmp.path())
                .code == 0);
    const std::string profile = (tmp / "p.csv").string();
    struct Case {
        std::vector<std::string> args;
        int code;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"simulate", cfg, "--speed", "40", "--duration", "2", "--transient", "-1"}, 64,
         "fr9dof: --transient: value -1 s must be in [0, T) with T = --duration 2 s"},
        {{"simulate", cfg, "--speed", "40", "--duration", "2", "--transient", "2"}, 64,
         "fr9dof: --transient: value 2 s must be in [0, T) with T = --duration 2 s"},
        {{"simulate", cfg, "--speed", "40", "--duration", "2", "--transient", "nan"}, 64,
         "\"nan\" is not a decimal number"},
        {{"simulate", cfg, "--speed", "40", "--duration", "2", "--seed", "-1"}, 64,
         "\"-1\" is not a seed: expected a whole number from 0 to 18446744073709551615"},
        {{"track-psd", "--synthesize", cfg, "--length", "100", "--step", "1", "--seed", "-1", "-o",
          "q.csv"},
         64, "\"-1\" is not a seed"},
        {{"simulate", cfg, "--speed", "40", "--duration", "100", "--profile", profile}, 65,
         "fr9dof: " + profile + ": the profile is 1023 ft long; the run needs 4039.37 ft (V T plus the "
         "axle spread)"},
        {{"track-psd", profile, "--segment", "17"}, 64,
         "fr9dof: --segment: value 17 must be a power of 2 >= 16"},
        {{"track-psd", profile, "--overlap", "1"}, 64, "fr9dof: --overlap: value 1 must be in [0, 1)"},
        {{"track-psd", profile, "--segment", "2048"}, 65,
         "fr9dof: " + profile + ": alignment samples: value 1024 the record is shorter than one segment of 2048 "
         "samples"},
        {{"run", cfg, "-o", ""}, 64, "an empty name: give a file or folder name"},
        {{"run", cfg, "-o", "o", "--outputs", "all,none"}, 64,
         "fr9dof: --outputs: 'none' cannot go with other outputs (all): give none alone, or the "
         "outputs to write"},
    };
    for (const auto& c : cases) {
        INFO(c.message);
        const auto r = run_cli_captured(c.args, tmp.path());
        INFO(r.err);
        CHECK(r.code == c.code);
        CHECK(contains(r.err, c.message));
        CHECK_FALSE(fs::exists(tmp / "simulate"));
        CHECK_FALSE(fs::exists(tmp / "track_psd"));
        CHECK_FALSE(fs::exists(tmp / "q.csv"));
        CHECK_FALSE(fs::exists(tmp / "o"));
        CHECK_FALSE(fs::exists(tmp / "out"));
    }
    // A given --transient is the one used: 0 is allowed.
    const auto r = run_cli_captured({"simulate", cfg, "--speed", "40", "--duration", "2",
                                     "--transient", "0", "-o", (tmp / "sim").string()},
                                    tmp.path());
    CHECK(r.code == 0);
    CHECK(contains(r.out, "rms over t >= 0 s"));
}

TEST_CASE("output names: a legal 245-byte -o is written, a mount point refused before the work",
          "[edges][cli]") {
    TempDir tmp;
    const std::string name(245, 'n');
    const auto r = run_cli_captured({"run", kSample.string(), "-o", (tmp / name).string()}, tmp.path());
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK(fs::exists(tmp / name / "results.json"));
    // Nothing left beside it (its lock file had a name of its own, short enough).
    for (const auto& e : fs::directory_iterator(tmp.path())) {
        const std::string n = e.path().filename().string();
        CHECK((n == name || n == "stdout.txt" || n == "stderr.txt"));
    }
    // A second run replaces it (its temporaries and lock named the same way).
    CHECK(run_cli_captured({"run", kSample.string(), "-o", (tmp / name).string()}, tmp.path()).code == 0);
    // A mount point cannot be swapped in: refused before the computation.
    struct stat a {}, b {};
    if (::stat("/dev/shm", &a) == 0 && ::stat("/dev", &b) == 0 && a.st_dev != b.st_dev) {
        const auto m = run_cli_captured({"run", kSample.string(), "-o", "/dev/shm"}, tmp.path());
        CHECK(m.code == 73);
        CHECK(contains(m.err, "fr9dof: /dev/shm: is a mount point"));
    } else {
        WARN("/dev/shm is not a mount point here: the mount-point case is not tested");
    }
}

TEST_CASE("input text: UTF-16, NUL and garbage after the JSON, a huge unknown key, 1e-400, "
          "steps in the profile's unit, a missing table 66",
          "[edges][cli]") {
    TempDir tmp;
    const std::string text = read_text(kSample);
    // UTF-16LE without a byte order mark, and with one.
    std::string utf16;
    for (const char c : text) utf16 += std::string(1, c) + std::string(1, '\0');
    write_text(tmp / "utf16.json", utf16);
    write_text(tmp / "utf16_bom.json", std::string("\xFF\xFE", 2) + utf16);
    write_text(tmp / "nul.json", text + std::string("\0\0garbage", 9));
    auto j = sample();
    j["car_body"][std::string(100000, 'k')] = 1;
    write_text(tmp / "long_key.json", j.dump(2));
    struct Case {
        std::string file;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"utf16.json", "utf16.json:1:2: the file is UTF-16LE text (a NUL byte in every character): "
                       "a file fr9dof reads must be UTF-8; convert it (iconv -f UTF-16LE -t UTF-8)"},
        {"utf16_bom.json", "utf16_bom.json:1:1: the file is UTF-16LE text (its byte order mark)"},
        {"nul.json", ": NUL byte (0x00): a JSON file must be UTF-8 text without NUL bytes"},
        {"long_key.json", ": /car_body/kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...: unknown key "
                          "'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...'"},
    };
    for (const auto& c : cases) {
        INFO(c.file);
        const auto r = run_cli_captured({"validate", (tmp / c.file).string()}, tmp.path());
        INFO(r.err.substr(0, 2000));
        CHECK(r.code == 65);
        CHECK(contains(r.err, c.message));
        CHECK(r.err.size() < 2000);  // nothing echoed whole
    }
    // Profile CSVs: a number out of the range of a double, an uneven step in ft.
    write_text(tmp / "tiny.csv",
               "distance [ft],alignment [ft],crosslevel [rad]\n0,1e-400,0\n1,0,0\n2,0,0\n");
    write_text(tmp / "uneven.csv",
               "distance [ft],alignment [ft],crosslevel [rad]\n0,0,0\n1,0,0\n3,0,0\n");
    auto r = run_cli_captured({"track-psd", (tmp / "tiny.csv").string()}, tmp.path());
    CHECK(r.code == 65);
    CHECK(contains(r.err, "tiny.csv:2:3: '1e-400' is out of the range of a double (too small in "
                          "magnitude)"));
    r = run_cli_captured({"track-psd", (tmp / "uneven.csv").string()}, tmp.path());
    CHECK(r.code == 65);
    CHECK(contains(r.err, "uneven.csv:4:1: uneven spacing: step 2 ft here, 1 ft at the start"));
    // A table file that does not exist: 66 (docs/reliability.md), for validate and run.
    auto t = sample();
    t["track"]["alignment_table"] = {{"file", "no_such_table.csv"}, {"sided", "one"}};
    const fs::path cfg = put(tmp, "missing_table.json", t);
    for (const std::string command : {"validate", "run"}) {
        std::vector<std::string> args{command, cfg.string()};
        if (command == "run") args.insert(args.end(), {"-o", (tmp / "out").string()});
        r = run_cli_captured(args, tmp.path());
        INFO(r.err);
        CHECK(r.code == 66);
        CHECK(contains(r.err, "no_such_table.csv: cannot open: no such file or directory (named by "
                              "/track/alignment_table/file)"));
    }
}

TEST_CASE("a manual creep form with a wheel load of 1e300: creep, validate and run agree, located",
          "[edges][cli]") {
    TempDir tmp;
    auto j = sample();
    j["creep"] = {{"from", "manual"}, {"wheel_load", 1e300}, {"factor", 1}};
    const fs::path cfg = put(tmp, "creep_overflow.json", j);
    for (const std::string command : {"creep", "validate", "run"}) {
        std::vector<std::string> args{command, cfg.string()};
        if (command == "run") args.insert(args.end(), {"-o", (tmp / "out").string()});
        const auto r = run_cli_captured(args, tmp.path());
        INFO(command << ": " << r.err);
        CHECK(r.code == 65);
        CHECK(contains(r.err, "fr9dof: " + cfg.string() +
                                  ": /creep/wheel_load: wheel load 1e+300 lb gives F11 = "));
        CHECK(contains(r.err, "the creep coefficients overflow"));
        CHECK_FALSE(contains(r.out, "inf"));
    }
}

TEST_CASE("plot refuses a results.json it would draw wrong, at the value", "[edges][cli]") {
    TempDir tmp;
    REQUIRE(run_cli_captured({"run", kSample.string(), "-o", (tmp / "run").string(), "--speed",
                              "40,60"},
                             tmp.path())
                .code == 0);
    const auto good = nlohmann::ordered_json::parse(read_text(tmp / "run" / "results.json"));
    struct Case {
        std::string name;
        void (*edit)(nlohmann::ordered_json&);
        std::string message;
    };
    const std::vector<Case> cases = {
        {"short_psd",
         [](nlohmann::ordered_json& r) { r["runs"][0]["alignment"]["psd"]["car_body_lateral"].erase(0); },
         ": /runs/0/alignment/psd/car_body_lateral: 145 values, but /runs/0/frequencies_hz has "
         "146: one value per frequency"},
        {"reversed",
         [](nlohmann::ordered_json& r) {
             auto& f = r["runs"][1]["frequencies_hz"];
             std::reverse(f.begin(), f.end());
         },
         ": /runs/1/frequencies_hz/1: frequency 19.95262314968892 Hz must be > the previous "
         "frequency 20.53525026457159 Hz: the grid must increase"},
        {"negative_speed", [](nlohmann::ordered_json& r) { r["runs"][0]["speed"] = -40; },
         ": /runs/0/speed: speed -40 must be > 0"},
        {"units", [](nlohmann::ordered_json& r) { r["unit_system"] = "XX"; },
         ": /unit_system: unit system \"XX\" is not \"US\" or \"SI\""},
        {"version", [](nlohmann::ordered_json& r) { r["format_version"] = 99; },
         ": /format_version: format_version 99 is not one this fr9dof reads (1 .. 2)"},
    };
    for (const auto& c : cases) {
        INFO(c.name);
        auto bad = good;
        c.edit(bad);
        const fs::path dir = tmp / c.name;
        fs::create_directories(dir);
        write_text(dir / "results.json", bad.dump(1));
        const auto r = run_cli_captured({"plot", (dir / "results.json").string()}, tmp.path());
        INFO(r.err);
        CHECK(r.code == 65);
        CHECK(contains(r.err, "fr9dof: " + (dir / "results.json").string() + c.message));
        CHECK_FALSE(fs::exists(dir / "psd_alignment.svg"));
    }
}

#endif  // FR9DOF_CLI_PATH
