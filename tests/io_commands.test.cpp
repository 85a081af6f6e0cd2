// The commands' recipes that the I/O library holds for every embedder (io/simulate.hpp,
// io/convert.hpp, io/problems.hpp, io/run.hpp, find_critical_speed, render_sensitivity_outputs and
// sensitivity_console_messages): called here in process, their files and texts against
// what the fr9dof binary writes and prints for the same inputs (byte for byte), and their
// numbers against values worked out another way.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/convert.hpp"
#include "fr9dof/io/io.hpp"
#include "fr9dof/io/problems.hpp"
#include "fr9dof/io/run.hpp"
#include "fr9dof/io/simulate.hpp"
#include "support/approx.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"
#include "support/sample_config.hpp"
#include "support/temp_dir.hpp"

using namespace fr9dof;
namespace fs = std::filesystem;
using fr9dof::test::read_text;
using fr9dof::test::within_rel;

namespace {

constexpr double kFtPerS = 0.3048;  // [m/s] per ft/s

/// The lines of a text, without their "\n".
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

}  // namespace

TEST_CASE("io: problem_text and located_problems, the one text of a core problem",
          "[io][problems]") {
    const ParameterProblem p{"overlap", 1.0, "must be in [0, 1)"};
    CHECK(io::problem_text(p) == "overlap: value 1 must be in [0, 1)");
    CHECK(io::problem_text({"time_step", 2.5e-3, "must be > 0"}) ==
          "time_step: value 0.0025 must be > 0");

    const InvalidParameter two({p, {"segment_length", 8.0, "must be a power of 2 >= 16"}});
    const io::IoErrors e = io::located_problems(two, "track.csv");
    REQUIRE(e.errors().size() == 2);
    CHECK(e.code() == io::data_error);
    CHECK(e.errors()[0].where() == "track.csv");
    CHECK(e.errors()[0].located() == "track.csv: overlap: value 1 must be in [0, 1)");
    CHECK(e.errors()[1].located() ==
          "track.csv: segment_length: value 8 must be a power of 2 >= 16");
    // No problem listed: the exception's own text, at the file.
    const io::IoErrors none = io::located_problems(InvalidParameter(std::vector<ParameterProblem>{}), "x.json");
    REQUIRE(none.errors().size() == 1);
    CHECK(none.errors()[0].where() == "x.json");
    CHECK(none.errors()[0].code() == io::data_error);
}

TEST_CASE("io: find_critical_speed converts the request as critical_speed is called by hand",
          "[io][stability]") {
    const io::Study study = io::load_study(fr9dof::test::kSampleJson);  // US: ft/s
    const ModelOptions options = io::model_options_with_override(study, "");
    const io::CriticalSpeedRequest request{40, 200, 0.01, 100, false};
    int calls = 0;
    const CriticalSpeedResult r = io::find_critical_speed(
        study, options, request, UnitSystem::US, [&](double, double, double, int) { ++calls; });
    // The core's search with the SI values written out here: the same result to the bit.
    CriticalSpeedOptions by_hand;
    by_hand.model = options;
    by_hand.tolerance_m_per_s = 0.01 * kFtPerS;
    by_hand.coarse_steps = 100;
    const CriticalSpeedResult ref =
        critical_speed(study.vehicle, 40 * kFtPerS, 200 * kFtPerS, by_hand);
    REQUIRE(r.status == CriticalSpeedStatus::found);
    REQUIRE(ref.critical_speed.has_value());
    CHECK(*r.critical_speed == *ref.critical_speed);
    CHECK(r.bracket_low == ref.bracket_low);
    CHECK(r.evaluations == ref.evaluations);
    CHECK(calls > 0);  // the progress, after each scan speed
    // `fr9dof critical-speed hopper.json --from 40 --to 200 --json`'s critical_speed_m_per_s.
    CHECK(within_rel(*r.critical_speed, 26.75243387222411, 1e-12, 0.0));
}

TEST_CASE("io: analyse_study in parts with progress is one analyse_speeds call",
          "[io][run]") {
    const io::Study study = io::load_study(fr9dof::test::kSampleJson);
    std::vector<double> speeds;
    for (int k = 0; k < 11; ++k) speeds.push_back((20 + 7 * k) * kFtPerS);
    std::vector<std::array<double, 3>> calls;
    const auto parts = io::analyse_study(study, speeds, 2, [&](std::size_t done, std::size_t n, double v) {
        calls.push_back({double(done), double(n), v});
    });
    // 4 speeds per thread on 2 threads: parts of 8, progress before each.
    REQUIRE(calls.size() == 2);
    CHECK(calls[0] == std::array<double, 3>{8, 11, speeds[7]});
    CHECK(calls[1] == std::array<double, 3>{11, 11, speeds[10]});
    const auto one = analyse_speeds(study.vehicle, study.track, speeds, study.f_hz, study.analysis);
    REQUIRE(parts.size() == one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        CHECK(parts[i].speed == one[i].speed);
        CHECK(parts[i].alignment.rms == one[i].alignment.rms);  // bit for bit
        CHECK(parts[i].crosslevel.rms == one[i].crosslevel.rms);
        CHECK(parts[i].warnings.size() == one[i].warnings.size());
    }
    // Without progress: one call, the same numbers.
    const auto plain = io::analyse_study(study, speeds, 1);
    REQUIRE(plain.size() == one.size());
    CHECK(plain.back().crosslevel.rms == one.back().crosslevel.rms);
}

#ifdef FR9DOF_CLI_PATH

TEST_CASE("io: the simulate recipe writes and prints what fr9dof simulate does",
          "[io][simulate][cli]") {
    fr9dof::test::TempDir dir("fr9dof_io_simulate");
    const std::string cfg = fr9dof::test::kSampleJson.string();
    const fs::path out = dir / "cli";
    const auto cli = fr9dof::test::run_cli_captured(
        {"simulate", cfg, "--speed", "40", "--duration", "3", "--every", "7", "-o", out.string(),
         "-q"},
        dir.path());
    REQUIRE(cli.code == 0);

    const io::Study study = io::load_study(cfg);
    io::SimulateRequest request;
    request.config = cfg;
    request.speed_m_per_s = 40 * kFtPerS;
    request.duration_s = 3;
    request.every = 7;
    const io::SimulationSetup setup = io::prepare_simulation(study, request);
    CHECK(setup.transient_s == 3.0 / 5);  // T / 5 without a transient
    const io::SimulationHistories h = io::simulate_histories(setup);
    REQUIRE(h.t_s.size() > 1000);  // 0 .. 3 s at 2 ms
    CHECK(std::abs(h.t_s.back() - 3) < 1e-9);
    const io::TimeHistoryRms rms =
        io::time_history_rms(h.t_s, h.combined.quantities, setup.transient_s);
    const io::SimulateOutputs o = io::render_simulate_outputs(study, setup, h, rms);

    CHECK(o.text == cli.out);
    REQUIRE(o.files.size() == 3);
    for (const auto& f : o.files) {
        INFO(f.name);
        CHECK(f.content == read_text(out / f.name));
    }
    // The car body's lateral rms, summed here over the samples at t >= t0 (relative 1e-12:
    // the same squares in another order).
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < h.t_s.size(); ++i)
        if (h.t_s[i] >= setup.transient_s) sum += std::pow(h.combined.quantities(i, 6), 2), ++n;
    CHECK(n == rms.samples);
    CHECK(within_rel(o.rms.rms[6], std::sqrt(sum / double(n)), 1e-12, 0.0));
    // On a synthesized track the error is at least the batch-means one.
    CHECK(o.rms.bandwidth);
    for (int q = 0; q < kQuantities; ++q) CHECK(o.rms.standard_error[q] >= rms.standard_error[q]);

    // A profile too short for the run: located at the profile, as the CLI says it.
    const fs::path profile = dir / "short.csv";
    fr9dof::test::write_text(profile, io::render_profile_csv(
                                          io::synthesize_track_profile(study.track, {0.5, 64, 0, 1}),
                                          UnitSystem::US));
    io::SimulateRequest on_profile = request;
    on_profile.profile = profile.string();
    const auto cli_short = fr9dof::test::run_cli_captured(
        {"simulate", cfg, "--speed", "40", "--duration", "3", "--profile", profile.string(), "-o",
         (dir / "cli2").string()},
        dir.path());
    CHECK(cli_short.code == 65);
    try {
        (void)io::prepare_simulation(study, on_profile);
        FAIL("a 32 m profile for a 36.6 m run");
    } catch (const io::IoError& e) {
        CHECK(e.code() == io::data_error);
        CHECK(e.where() == profile.string());
        CHECK("fr9dof: " + e.located() + "\n" == cli_short.err);
    }
}

TEST_CASE("io: convert_study writes and warns as fr9dof convert does", "[io][convert][cli]") {
    fr9dof::test::TempDir dir("fr9dof_io_convert");
    const fs::path cfg = dir / "car.json";
    fr9dof::test::write_text(cfg, fr9dof::test::sample_with({{"stability_check", false}}));
    const io::Study study = io::load_study(cfg);

    // To a deck: the deck, and the warning of what it drops.
    const auto cli = fr9dof::test::run_cli_captured(
        {"convert", cfg.string(), "-o", (dir / "car.deck").string()}, dir.path());
    REQUIRE(cli.code == 0);
    const io::ConvertedStudy deck = io::convert_study(study, io::InputKind::deck, std::nullopt,
                                                      cfg.string(), (dir / "car.deck").string());
    CHECK(deck.text == read_text(dir / "car.deck"));
    REQUIRE(deck.warnings.size() == 1);
    CHECK(lines_of(cli.err) ==
          std::vector<std::string>{"fr9dof: warning: " + (dir / "car.deck").string() + ": " +
                                   deck.warnings[0]});

    // To SI: the file of the CLI, and the car body's mass its US value in kg.
    REQUIRE(fr9dof::test::run_cli_captured({"convert", cfg.string(), "-o",
                                            (dir / "si.json").string(), "--unit-system", "SI"},
                                           dir.path())
                .code == 0);
    const io::ConvertedStudy si = io::convert_study(study, io::InputKind::json, UnitSystem::SI,
                                                    cfg.string(), "si.json");
    CHECK(si.text == read_text(dir / "si.json"));
    CHECK(si.warnings.empty());
    const auto j = nlohmann::json::parse(si.text);
    const double us_mass = nlohmann::json::parse(read_text(cfg))["car_body"]["mass"].get<double>();
    const double si_mass = j["car_body"]["mass"].get<double>();
    CHECK(j["unit_system"] == "SI");
    // The US file's mass is in slugs (lb s^2/ft): 0.45359237 kg/lb x 9.80665 / 0.3048 kg each.
    CHECK(within_rel(si_mass, us_mass * (0.45359237 * 9.80665 / 0.3048), 1e-12, 0.0));

    // Tabulated spectra have no place in a deck: refused at the input, as the CLI says.
    const fs::path tables = fs::path(FR9DOF_TEST_DATA_DIR) / "hopper_tables.json";
    const auto refused = fr9dof::test::run_cli_captured(
        {"convert", tables.string(), "-o", (dir / "t.deck").string()}, dir.path());
    CHECK(refused.code == 65);
    try {
        (void)io::convert_study(io::load_study(tables), io::InputKind::deck, std::nullopt,
                                tables.string(), "t.deck");
        FAIL("a deck of tabulated spectra");
    } catch (const io::IoError& e) {
        CHECK(e.code() == io::data_error);
        CHECK("fr9dof: " + e.located() + "\n" == refused.err);
    }
}

TEST_CASE("io: the sensitivity files and messages are fr9dof sensitivity's",
          "[io][sensitivity][cli]") {
    fr9dof::test::TempDir dir("fr9dof_io_sensitivity");
    const std::string cfg = fr9dof::test::kSampleJson.string();
    const auto cli = fr9dof::test::run_cli_captured(
        {"sensitivity", cfg, "--speed", "40", "--parameters", "car_body/mass", "--quantities",
         "car_body_lateral", "--from", "1", "--to", "2", "-o", (dir / "out").string()},
        dir.path());
    REQUIRE(cli.code == 0);

    const io::Study study = io::load_study(cfg);
    io::SensitivityRequest request;
    request.parameters = {"car_body/mass"};
    request.speeds = {40 * kFtPerS};
    request.critical_from = 1 * kFtPerS;
    request.critical_to = 2 * kFtPerS;
    const io::SensitivityStudy s =
        io::compute_sensitivity(study, io::model_options_with_override(study, ""), request);
    const auto files = io::render_sensitivity_outputs(study, s, io::tornado_quantities({"car_body_lateral"}));
    REQUIRE(files.size() == 3);  // one tornado (no critical speed in 1-2 ft/s), json, txt
    CHECK(files[1].name == "sensitivity.json");
    CHECK(files[2].name == "sensitivity.txt");
    for (const auto& f : files) {
        INFO(f.name);
        CHECK(f.content == read_text(dir / "out" / f.name));
    }
    CHECK(files[2].content == cli.out);  // the table printed is the file

    const auto messages = io::sensitivity_console_messages(s, request, study.unit_system);
    REQUIRE(!messages.empty());
    CHECK(messages.back() == "note: no critical speed in 1 ft/s-2 ft/s: its derivatives are null");
    std::vector<std::string> expected;
    for (const auto& m : messages) expected.push_back("fr9dof: " + m);
    expected.push_back("fr9dof: sensitivity: written to " + (dir / "out").string());
    CHECK(lines_of(cli.err) == expected);
}

#endif  // FR9DOF_CLI_PATH
