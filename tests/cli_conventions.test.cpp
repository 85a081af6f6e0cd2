// The conventions of docs/cli.md the commands share, through the binary: the band note of
// a run (once, explained), critical-speed's speed text in an SI study, run's ride warnings
// (as `ride` prints them), the help of the subcommands (one metavar, one option set), and the
// default output folders.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/child.hpp"
#include "support/cli.hpp"
#include "support/sample_config.hpp"
#include "support/temp_dir.hpp"

using namespace fr9dof::test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

const std::string kExamples = std::string(FR9DOF_SOURCE_DIR) + "/examples/";

}  // namespace

TEST_CASE("run: band values are a note, explained once per run", "[cli][conventions]") {
    TempDir tmp("fr9dof_conventions");
    const CliRun r = run_cli_captured(
        {"run", kExamples + "hopper.json", "--speed", "20,40", "-o", (tmp / "out").string()},
        tmp.path());
    REQUIRE(r.code == 0);
    // The first line: the sample's alignment band share, as README.md quotes it (at 40 ft/s).
    CHECK(r.err.rfind("fr9dof: note: speeds 20, 40 ft/s: alignment: up to ", 0) == 0);
    CHECK(count(r.err, "warning: ") == 0);  // nothing else is wrong with the sample
    CHECK(count(r.err, "fr9dof: note: band values: ") == 1);
    CHECK(r.err.find("1/Omega^2") != std::string::npos);
    CHECK(r.err.find("\"frequency_grid\"") != std::string::npos);
    // The data keep the warning's code (results.json, report.txt).
    const std::string json = read_text(tmp / "out" / "results.json");
    CHECK(json.find("\"code\": \"band_cutoff\"") != std::string::npos);
    // README.md quotes the line of the sample run as it is printed.
    const CliRun one = run_cli_captured({"run", kExamples + "hopper.json", "-o",
                                         (tmp / "one").string()}, tmp.path());
    REQUIRE(one.code == 0);
    const std::string first = one.err.substr(0, one.err.find('\n'));
    CHECK(read_text(std::string(FR9DOF_SOURCE_DIR) + "/README.md").find(first + "\n") !=
          std::string::npos);
}

TEST_CASE("critical-speed: an SI study prints its speed once", "[cli][conventions]") {
    TempDir tmp("fr9dof_conventions");
    const CliRun si = run_cli_captured(
        {"critical-speed", kExamples + "hopper_si.json", "--from", "6", "--to", "120"},
        tmp.path());
    REQUIRE(si.code == 0);
    const std::regex si_line("critical speed: [0-9.]+ m/s, bracket [0-9.]+ \\.\\. [0-9.]+ m/s\n");
    CHECK(std::regex_search(si.out, si_line));
    const CliRun us = run_cli_captured(
        {"critical-speed", kExamples + "hopper.json", "--from", "20", "--to", "400"}, tmp.path());
    REQUIRE(us.code == 0);
    // US: the SI value beside it.
    const std::regex us_line(
        "critical speed: [0-9.]+ ft/s \\([0-9.]+ m/s\\), bracket [0-9.]+ \\.\\. [0-9.]+ ft/s\n");
    CHECK(std::regex_search(us.out, us_line));
}

TEST_CASE("run with a ride object prints the ride warnings as ride does", "[cli][conventions]") {
    TempDir tmp("fr9dof_conventions");
    std::ofstream(tmp / "ride.json") << sample_with({{"ride", nlohmann::ordered_json::object()}});
    const std::string config = (tmp / "ride.json").string();
    const CliRun ride = run_cli_captured({"ride", config}, tmp.path());
    REQUIRE(ride.code == 0);
    const std::string cut = "does not cover the ride-index bands";
    REQUIRE(count(ride.err, cut) == 1);  // the sample's grid ends at 20.54 Hz
    const std::string ride_line = ride.err.substr(ride.err.rfind('\n', ride.err.find(cut)) + 1);
    const CliRun run =
        run_cli_captured({"run", config, "-o", (tmp / "out").string()}, tmp.path());
    REQUIRE(run.code == 0);
    CHECK(count(run.err, cut) == 1);
    CHECK(run.err.find(ride_line.substr(0, ride_line.find('\n'))) != std::string::npos);
}

TEST_CASE("simulate states its band and the frequency domain's rms over it",
          "[cli][conventions][cli_simulate]") {
    // simulate synthesizes N = the next power of 2 of (V T + 2 x axle spread) / (V h)
    // samples at ds = V h: the band is 1 / (N h) to 1 / (2 h). `run` on a log grid over that
    // band with simulate's 40 points per decade must print the same frequency-domain rms.
    TempDir tmp("fr9dof_conventions");
    const double h = 0.002, duration = 30, speed = 40;
    const double spread = 2 * 16.85 + 2 * 2.833;  // axle 1 to axle 4 of the sample [ft]
    std::size_t n = 16;
    while (double(n) * speed * h < speed * duration + 2 * spread) n *= 2;
    const double f_lo = 1.0 / (double(n) * h), f_hi = 1.0 / (2 * h);
    const auto points = std::size_t(std::ceil(40 * std::log10(f_hi / f_lo)) + 1);
    std::ofstream(tmp / "sim.json") << sample_with(
        {{"formulation", "corrected"},
         {"frequency_grid", {{"kind", "log"}, {"from_hz", f_lo}, {"to_hz", f_hi}, {"points", points}}},
         {"outputs", {{"report", false}, {"csv", false}, {"rms", false}, {"plots", false},
                      {"results_json", true}}}});
    const std::string config = (tmp / "sim.json").string();
    const CliRun sim = run_cli_captured({"simulate", config, "--speed", "40", "--duration", "30",
                                         "-o", (tmp / "sim").string()},
                                        tmp.path());
    REQUIRE(sim.code == 0);
    char band[64];
    std::snprintf(band, sizeof band, "band: the track holds %.4g-%.4g Hz", f_lo, f_hi);
    CHECK(sim.out.find(band) != std::string::npos);
    std::smatch m;
    const std::regex row("\n  front_truck_lateral +([0-9.e+-]+) +([0-9.e+-]+) ft\n");
    REQUIRE(std::regex_search(sim.out, m, row));
    const double fd = std::stod(m[2].str());
    const CliRun run = run_cli_captured({"run", config, "-o", (tmp / "run").string()}, tmp.path());
    REQUIRE(run.code == 0);
    const auto json = nlohmann::json::parse(read_text(tmp / "run" / "results.json"));
    const double ra = json["runs"][0]["alignment"]["rms"]["front_truck_lateral"].get<double>();
    const double rc = json["runs"][0]["crosslevel"]["rms"]["front_truck_lateral"].get<double>();
    CHECK(std::abs(fd - std::hypot(ra, rc)) <= 0.5e-4 * std::hypot(ra, rc));  // 5 digits printed
    CHECK(sim.out.find("they differ by the record's sampling error") != std::string::npos);
}

TEST_CASE("without -o the commands write under out/, as docs/cli.md states",
          "[cli][conventions]") {
    // docs/cli.md "Default output folders": out/<input stem> for run, out/<stem>-<command>
    // for the others; nothing in the current folder itself.
    TempDir tmp("fr9dof_default_folders");
    for (const char* name : {"hopper.json", "hopper-sweep.json", "hopper-optimize.json"}) {
        std::ifstream in(kExamples + name, std::ios::binary);
        std::ofstream out(tmp / name, std::ios::binary);
        out << in.rdbuf();
    }
    struct Case {
        std::vector<std::string> args;
        const char* folder;
        const char* file;
    };
    const std::vector<Case> cases = {
        {{"run", "hopper.json"}, "out/hopper", "results.json"},
        {{"sweep", "hopper-sweep.json"}, "out/hopper-sweep-sweep", "summary.csv"},
        {{"optimize", "hopper-optimize.json", "--max-evaluations", "2"},
         "out/hopper-optimize-optimize", "optimized.json"},
    };
    TempDir logs("fr9dof_default_folders_logs");
    for (const auto& c : cases) {
        INFO(c.args.front());
        const auto log = logs / (c.args.front() + ".txt");
        const int code = wait_exit(spawn_cli(c.args, log, tmp.path()), std::chrono::seconds(300));
        INFO(read_text(log));
        REQUIRE(code == 0);
        CHECK(std::filesystem::exists(tmp / c.folder / c.file));
    }
    // The current folder holds the three inputs and out/, nothing else.
    std::vector<std::string> entries;
    for (const auto& e : std::filesystem::directory_iterator(tmp.path()))
        entries.push_back(e.path().filename().string());
    std::sort(entries.begin(), entries.end());
    CHECK(entries == std::vector<std::string>{"hopper-optimize.json", "hopper-sweep.json",
                                              "hopper.json", "out"});
}
