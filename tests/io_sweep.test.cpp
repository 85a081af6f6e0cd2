// Tests of the "sweep" object in the I/O library (fr9dof/io/config.hpp, lib/io/sweep_config.cpp):
// a sweep is typed and converted to SI when the config loads, checked against every
// variant's parameters there (so `validate` sees what `sweep` would refuse), and written
// back in any unit system by write_config / `fr9dof convert`.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/io.hpp"
#include "support/approx.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fr9dof;
using fr9dof::test::within_rel;

const fs::path kSample = fs::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper.json";

nlohmann::json sample_json() {
    std::ifstream in(kSample);
    nlohmann::json j;
    in >> j;
    return j;
}

/// The sample (US units) with a sweep over car-body masses 1000 and 1102 slug, speeds 20 to
/// 60 ft/s by 20, and creep at 30 % and 100 %.
nlohmann::json us_sweep_config() {
    nlohmann::json j = sample_json();
    REQUIRE(j.at("unit_system") == "US");
    j["sweep"] = {{"speeds", {{"from", 20}, {"to", 60}, {"step", 20}}},
                  {"parameters", {{{"path", "car_body/mass"}, {"values", {1000, 1102}}}}},
                  {"creep_scale", {0.3, 1.0}}};
    return j;
}

io::Study load(const nlohmann::json& j, const std::string& name = "sweep.json") {
    return io::load_study_from_string(j.dump(2), name, io::InputKind::json);
}

/// The located messages of a config that must not load.
std::vector<std::string> errors_of(const nlohmann::json& j) {
    try {
        load(j, "bad.json");
    } catch (const io::IoErrors& e) {
        std::vector<std::string> out;
        for (const auto& err : e.errors()) {
            CHECK(err.code() == io::data_error);
            out.push_back(err.located());
        }
        return out;
    }
    FAIL("the config loaded");
    return {};
}

bool contains(const std::vector<std::string>& lines, const std::string& text) {
    for (const auto& l : lines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("a config's sweep is read into SI when the config loads", "[io][sweep]") {
    const io::Study s = load(us_sweep_config());
    REQUIRE(s.sweep.has_value());
    CHECK(s.sweep->speeds_given);
    const SweepDefinition& d = s.sweep->definition;
    // 1 ft/s = 0.3048 m/s and 1 slug = 4.4482216152605 / 0.3048 kg, exactly by definition.
    REQUIRE(d.speeds.size() == 3);
    CHECK(within_rel(d.speeds[0], 20 * 0.3048, 1e-15, 0.0));
    CHECK(within_rel(d.speeds[2], 60 * 0.3048, 1e-15, 0.0));
    REQUIRE(d.axes.size() == 2);
    CHECK(d.axes[0].name == "car_body/mass");
    CHECK(d.axes[0].kind == AxisKind::value);
    const double slug = 4.4482216152605 / 0.3048;
    CHECK(within_rel(d.axes[0].values.at(0), 1000 * slug, 1e-15, 0.0));
    CHECK(within_rel(d.axes[0].values.at(1), 1102 * slug, 1e-15, 0.0));
    CHECK(d.axes[1].name == "creep_scale");
    CHECK(d.axes[1].values == std::vector<double>{0.3, 1.0});
    CHECK(case_count(d) == 3 * 2 * 2);
}

TEST_CASE("write_config converts a sweep's values with the rest of the config", "[io][sweep]") {
    io::Study s = load(us_sweep_config());
    s.unit_system = UnitSystem::SI;
    const auto text = io::write_config(s);
    const auto j = nlohmann::json::parse(text);
    const double slug = 4.4482216152605 / 0.3048;
    // The SI file says kg and m/s: 1000 slug = 14593.9... kg, not 1000 kg.
    const auto& values = j.at("sweep").at("parameters").at(0).at("values");
    CHECK(within_rel(values.at(0).get<double>(), 1000 * slug, 1e-15, 0.0));
    CHECK(within_rel(values.at(1).get<double>(), 1102 * slug, 1e-15, 0.0));
    CHECK(within_rel(j.at("sweep").at("speeds").at(1).get<double>(), 40 * 0.3048, 1e-15, 0.0));
    CHECK(j.at("sweep").at("creep_scale") == nlohmann::json({0.3, 1.0}));  // factors stay
    // Read back in SI: the same physical sweep, to the last bits at most.
    const io::Study back = io::load_study_from_string(text, "si.json", io::InputKind::json);
    REQUIRE(back.sweep.has_value());
    const auto &a = s.sweep->definition, &b = back.sweep->definition;
    REQUIRE(a.axes.size() == b.axes.size());
    for (std::size_t k = 0; k < a.axes.size(); ++k) {
        CHECK(a.axes[k].name == b.axes[k].name);
        CHECK(a.axes[k].paths == b.axes[k].paths);
        REQUIRE(a.axes[k].values.size() == b.axes[k].values.size());
        for (std::size_t i = 0; i < a.axes[k].values.size(); ++i)
            CHECK(within_rel(b.axes[k].values[i], a.axes[k].values[i], 1e-15, 0.0));
    }
    for (std::size_t i = 0; i < a.speeds.size(); ++i)
        CHECK(within_rel(b.speeds[i], a.speeds[i], 1e-15, 0.0));
    // And back to US: the numbers as the user typed them.
    io::Study us = back;
    us.unit_system = UnitSystem::US;
    const auto us_json = nlohmann::json::parse(io::write_config(us));
    CHECK(us_json.at("sweep").at("parameters").at(0).at("values") == nlohmann::json({1000, 1102}));
    CHECK(us_json.at("sweep").at("speeds") == nlohmann::json({20, 40, 60}));
}

TEST_CASE("a broken sweep does not load: located errors, as the sweep command gives them",
          "[io][sweep]") {
    SECTION("unknown parameter path") {
        auto j = us_sweep_config();
        j["sweep"]["parameters"][0]["path"] = "car_body/mas";
        const auto e = errors_of(j);
        CHECK(contains(e, "bad.json: /sweep/parameters/0: \"car_body/mas\" is not a parameter path"));
    }
    SECTION("a variant that breaks a parameter rule") {
        auto j = us_sweep_config();
        j["sweep"]["parameters"][0]["values"] = {1000, -5};
        const auto e = errors_of(j);
        REQUIRE_FALSE(e.empty());
        // Named by the variant and the field, the value in the config's units (slug).
        CHECK(contains(e, "bad.json: /sweep: car_body/mass="));
        CHECK(contains(e, "value -5 slug"));
    }
    SECTION("an unknown key and a non-number") {
        auto j = us_sweep_config();
        j["sweep"]["speed"] = {40};
        CHECK(contains(errors_of(j), "bad.json: /sweep/speed: unknown key"));
        j = us_sweep_config();
        j["sweep"]["creep_scale"] = {0.3, "x"};
        CHECK(contains(errors_of(j), "bad.json: /sweep/creep_scale/1: must be a number"));
    }
    SECTION("every problem at once, each as it is alone, in the order of the sweep") {
        auto j = us_sweep_config();
        j["sweep"]["speed"] = {40};
        j["sweep"]["speeds"] = {40, -5, 60};
        j["sweep"]["parameters"][0]["path"] = "car_body/mas";
        j["sweep"]["creep_scale"] = {0.3, "x"};
        const auto e = errors_of(j);
        REQUIRE(e.size() == 4);
        CHECK(e[0].find("bad.json: /sweep/speed: unknown key") == 0);
        CHECK(e[1].find("bad.json: /sweep/speeds/1: value -5 ft/s must be > 0") == 0);
        CHECK(e[2].find("bad.json: /sweep/parameters/0: \"car_body/mas\" is not a parameter "
                        "path") == 0);
        CHECK(e[3] == "bad.json: /sweep/creep_scale/1: must be a number");
    }
}

#ifdef FR9DOF_CLI_PATH
namespace {

using fr9dof::test::run_cli_line;

using fr9dof::test::read_text;

}  // namespace

TEST_CASE("fr9dof validate exits 65 on a broken sweep, convert converts a sweep", "[io][sweep][cli]") {
    const fs::path dir = fs::temp_directory_path() / ("fr9dof-io-sweep-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto good = us_sweep_config();
    std::ofstream(dir / "good.json") << good.dump(2);
    auto bad = good;
    bad["sweep"]["parameters"][0]["values"] = {1000, -5};
    std::ofstream(dir / "bad.json") << bad.dump(2);

    CHECK(run_cli_line("validate '" + (dir / "good.json").string() + "'", dir / "v1.log") == 0);
    CHECK(read_text(dir / "v1.log").find("sweep of 12 cases") != std::string::npos);
    CHECK(run_cli_line("validate '" + (dir / "bad.json").string() + "'", dir / "v2.log") == 65);
    CHECK(read_text(dir / "v2.log").find("bad.json: /sweep: car_body/mass=") != std::string::npos);
    // The sweep command refuses it the same way, and writes nothing.
    CHECK(run_cli_line("sweep '" + (dir / "bad.json").string() + "' -o '" + (dir / "out").string() + "'",
                  dir / "s.log") == 65);
    CHECK_FALSE(fs::exists(dir / "out"));

    REQUIRE(run_cli_line("convert '" + (dir / "good.json").string() + "' -o '" +
                        (dir / "si.json").string() + "' --unit-system SI",
                    dir / "c.log") == 0);
    const auto si = nlohmann::json::parse(read_text(dir / "si.json"));
    const double slug = 4.4482216152605 / 0.3048;
    CHECK(within_rel(si.at("sweep").at("parameters").at(0).at("values").at(1).get<double>(), 1102 * slug, 1e-15, 0.0));
    // The SI sweep runs the same cases as the US one: identical RMS columns.
    REQUIRE(run_cli_line("sweep '" + (dir / "good.json").string() + "' --threads 1 -o '" +
                        (dir / "us_out").string() + "'",
                    dir / "s1.log") == 0);
    REQUIRE(run_cli_line("sweep '" + (dir / "si.json").string() + "' --threads 1 -o '" +
                        (dir / "si_out").string() + "'",
                    dir / "s2.log") == 0);
    std::ifstream us_cases(dir / "us_out" / "cases.jsonl"), si_cases(dir / "si_out" / "cases.jsonl");
    std::string a, b;
    int n = 0;
    const double ft = 0.3048;
    while (std::getline(us_cases, a) && std::getline(si_cases, b)) {
        const auto x = nlohmann::json::parse(a), y = nlohmann::json::parse(b);
        CHECK(within_rel(y.at("speed").get<double>(), x.at("speed").get<double>() * ft, 1e-12, 0.0));
        CHECK(within_rel(y.at("rms").at("alignment").at("car_body_lateral").get<double>(), x.at("rms").at("alignment").at("car_body_lateral").get<double>() * ft, 1e-12, 0.0));
        ++n;
    }
    CHECK(n == 12);
    fs::remove_all(dir);
}
#endif
