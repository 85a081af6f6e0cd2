// `fr9dof sensitivity` through the binary: the --json layout of docs/cli.md, derivatives
// in the config's units against central differences of `fr9dof run` on perturbed configs
// (relative step 1e-5: results.json's numbers round-trip, 1e-6 relative where the
// elasticity is at least 1e-2), the critical speed against `fr9dof critical-speed`, the
// same elasticities from the SI config, the tornado plots, and the errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/approx.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"
#include "support/sample_config.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fr9dof::test::read_text;
using fr9dof::test::run_cli_line;
using fr9dof::test::sample_with;
using fr9dof::test::within_rel;

namespace {

const char* const kParams = "car_body/mass,front_suspension/lateral_stiffness,rear_suspension/warp_damping";

/// rms of results.json of `fr9dof run` at 70 ft/s on the sample with one value set.
nlohmann::json run_rms(const fs::path& dir, const std::string& section, const std::string& key,
                       double value) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_text(fr9dof::test::kSampleJson));
    j.erase("$schema");
    j[section][key] = value;
    j["speeds"] = {70};
    const fs::path cfg = dir / "moved.json";
    std::ofstream(cfg) << j.dump(1);
    REQUIRE(run_cli_line("run '" + cfg.string() + "' -o '" + (dir / "out").string() + "' --force",
                         dir / "log.txt") == 0);
    return nlohmann::json::parse(read_text(dir / "out" / "results.json"))["runs"][0];
}

}  // namespace

TEST_CASE("fr9dof sensitivity --json: layout, units and central differences of run",
          "[sensitivity][cli]") {
    fr9dof::test::TempDir dir("fr9dof_sensitivity_cli");
    const std::string cfg = fr9dof::test::kSampleJson.string();
    REQUIRE(run_cli_line("sensitivity '" + cfg + "' --speed 70 --parameters " + kParams + " --json",
                         dir.path() / "out.json", dir.path() / "err.txt") == 0);
    const auto j = nlohmann::json::parse(read_text(dir.path() / "out.json"));
    REQUIRE(j["parameters"] == nlohmann::json::array(
                                   {"car_body/mass", "front_suspension/lateral_stiffness",
                                    "rear_suspension/warp_damping"}));
    REQUIRE(j["runs"].size() == 1);
    const auto& run = j["runs"][0];
    CHECK(run["speed"] == 70.0);
    for (const char* in : {"alignment", "crosslevel", "combined"}) {
        REQUIRE(run["derivative"].contains(in));
        REQUIRE(run["elasticity"].contains(in));
        CHECK(run["derivative"][in].size() == (std::string(in) == "combined" ? 15u : 16u));
    }
    CHECK(j["units"]["parameters"]["front_suspension/lateral_stiffness"] == "lb/ft");
    CHECK(j["unit_system"] == "US");

    // d rms / d KXF [rms unit per lb/ft] against run at KXF (1 +- 1e-5), KXF = 24000 lb/ft.
    const double k = 24000, h = k * 1e-5;
    const auto up = run_rms(dir.path(), "front_suspension", "lateral_stiffness", k + h);
    const auto dn = run_rms(dir.path(), "front_suspension", "lateral_stiffness", k - h);
    int large = 0;
    for (const char* in : {"alignment", "crosslevel"}) {
        for (const auto& item : run["derivative"][in].items()) {
            const std::string q = item.key();
            const double d = item.value()["front_suspension/lateral_stiffness"].get<double>();
            const double y = run["rms"][in][q].get<double>();
            const double fd = (up[in]["rms"][q].get<double>() - dn[in]["rms"][q].get<double>()) / (2 * h);
            INFO(in << " " << q << " exact " << d << " fd " << fd);
            if (std::fabs(k / y * fd) >= 1e-2) {
                ++large;
                CHECK(within_rel(d, fd, 1e-6, 0.0));
            } else {
                CHECK(std::fabs(k / y * (d - fd)) <= 1e-8);
            }
            CHECK(within_rel(run["elasticity"][in][q]["front_suspension/lateral_stiffness"].get<double>(),
                             k / y * d, 1e-12, 1e-15));
        }
    }
    CHECK(large >= 8);

    // The critical speed is critical-speed's (its bracket of 0.01 ft/s), with derivatives.
    REQUIRE(run_cli_line("critical-speed '" + cfg + "' --from 3.28083989501 --to 984.251968504 --json",
                         dir.path() / "cs.json", dir.path() / "err.txt") == 0);
    const auto cs = nlohmann::json::parse(read_text(dir.path() / "cs.json"));
    CHECK(j["critical_speed"]["status"] == "found");
    CHECK(std::fabs(j["critical_speed"]["value"].get<double>() - cs["critical_speed"].get<double>()) <= 0.01);
    CHECK(j["critical_speed"]["derivative"]["car_body/mass"].is_number());

    // The SI config: the same elasticities, the derivatives in SI units.
    const std::string si = (fs::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper_si.json").string();
    REQUIRE(run_cli_line("sensitivity '" + si + "' --speed 21.336 --parameters " + kParams + " --json",
                         dir.path() / "si.json", dir.path() / "err.txt") == 0);
    const auto s = nlohmann::json::parse(read_text(dir.path() / "si.json"));
    const double e_us = run["elasticity"]["combined"]["car_body_lateral"]["car_body/mass"].get<double>();
    const double e_si = s["runs"][0]["elasticity"]["combined"]["car_body_lateral"]["car_body/mass"].get<double>();
    CHECK(within_rel(e_si, e_us, 1e-9, 0.0));
    CHECK(within_rel(s["critical_speed"]["elasticity"]["front_suspension/lateral_stiffness"].get<double>(),
                     j["critical_speed"]["elasticity"]["front_suspension/lateral_stiffness"].get<double>(),
                     1e-6, 0.0));
}

TEST_CASE("fr9dof sensitivity: table, tornado plots and errors", "[sensitivity][cli]") {
    fr9dof::test::TempDir dir("fr9dof_sensitivity_cli2");
    const std::string cfg = fr9dof::test::kSampleJson.string();
    const fs::path out = dir.path() / "sens";
    REQUIRE(run_cli_line("sensitivity '" + cfg + "' --speed 40,70 --quantities car_body_lateral -o '" +
                             out.string() + "'",
                         dir.path() / "out.txt", dir.path() / "err.txt") == 0);
    const std::string text = read_text(dir.path() / "out.txt");
    CHECK(text.find("speed 70 ft/s, combined") != std::string::npos);
    CHECK(text.find("creep/scale") != std::string::npos);
    CHECK(text.find("critical speed") != std::string::npos);
    for (const char* f : {"tornado_car_body_lateral_v40.svg", "tornado_car_body_lateral_v70.svg",
                          "tornado_critical_speed.svg", "sensitivity.json", "sensitivity.txt"})
        CHECK(fs::exists(out / f));
    CHECK(read_text(out / "tornado_car_body_lateral_v40.svg").find("creep/scale") != std::string::npos);

    // Unknown paths: one usage error naming each, with the closest path.
    CHECK(run_cli_line("sensitivity '" + cfg + "' --speed 40 --parameters car_body/mas,bogus",
                       dir.path() / "o.txt", dir.path() / "e.txt") == 64);
    const std::string err = read_text(dir.path() / "e.txt");
    CHECK(err.find("'car_body/mas' is not a parameter path (did you mean 'car_body/mass'?)") !=
          std::string::npos);
    CHECK(err.find("'bogus'") != std::string::npos);
    CHECK(run_cli_line("sensitivity '" + cfg + "' --speed 40 --quantities car_body_lateal",
                       dir.path() / "o.txt", dir.path() / "e.txt") == 64);
    CHECK(read_text(dir.path() / "e.txt").find("did you mean 'car_body_lateral'") != std::string::npos);
}

TEST_CASE("fr9dof sensitivity --extended: Wz, a_w and L/V against central differences of run",
          "[sensitivity][cli][extended]") {
    // The sample with a "ride" object (default floor points, independent inputs): the
    // derivatives of Wz and a_w at the floor points and of L/V, in the config's units, against
    // results.json's extended results of `fr9dof run` at KXF (1 +- 1e-5); without --extended
    // the document has no "extended" object (the existing output unchanged).
    fr9dof::test::TempDir dir("fr9dof_sensitivity_extended");
    nlohmann::ordered_json base = nlohmann::ordered_json::parse(read_text(fr9dof::test::kSampleJson));
    base.erase("$schema");
    base["ride"] = nlohmann::ordered_json::object();
    base["speeds"] = {70};
    const fs::path cfg = dir.path() / "ride.json";
    std::ofstream(cfg) << base.dump(1);
    REQUIRE(run_cli_line("sensitivity '" + cfg.string() + "' --parameters " + kParams + " --json",
                         dir.path() / "plain.json", dir.path() / "err.txt") == 0);
    CHECK_FALSE(nlohmann::json::parse(read_text(dir.path() / "plain.json"))["runs"][0].contains("extended"));
    REQUIRE(run_cli_line("sensitivity '" + cfg.string() + "' --parameters " + kParams + " --extended --json",
                         dir.path() / "out.json", dir.path() / "err.txt") == 0);
    const auto x = nlohmann::json::parse(read_text(dir.path() / "out.json"))["runs"][0]["extended"];
    REQUIRE(x["body_points"].size() == 3);
    CHECK(x["columns"]["combined"]["car_body_lateral_acceleration"]["unit"] == "ft/s^2");

    const double k = 24000, h = k * 1e-5;
    auto run_at = [&](double value) {
        nlohmann::ordered_json j = base;
        j["front_suspension"]["lateral_stiffness"] = value;
        const fs::path moved = dir.path() / "moved.json";
        std::ofstream(moved) << j.dump(1);
        REQUIRE(run_cli_line("run '" + moved.string() + "' -o '" + (dir.path() / "run").string() + "' --force",
                             dir.path() / "log.txt") == 0);
        return nlohmann::json::parse(read_text(dir.path() / "run" / "results.json"))["runs"][0]["extended"];
    };
    const auto up = run_at(k + h), dn = run_at(k - h);
    const char* p = "front_suspension/lateral_stiffness";
    int compared = 0;
    for (std::size_t b = 0; b < 3; ++b) {
        const std::string name = up["body_points"][b]["name"].get<std::string>();
        for (const char* in : {"alignment", "crosslevel", "combined"})
            for (const char* key : {"sperling_wz", "iso2631_wd_rms"}) {
                const auto& e = x["body_points"][name][key][in];
                const double y = e["value"].get<double>(), d = e["derivative"][p].get<double>();
                const double fd = (up["body_points"][b][in][key].get<double>() -
                                   dn["body_points"][b][in][key].get<double>()) / (2 * h);
                INFO(name << " " << in << " " << key << " exact " << d << " fd " << fd);
                // results.json's numbers round-trip: the differences' rounding is ~1e-16 y / 1e-5.
                CHECK(std::fabs(d - fd) <= 1e-6 * std::fabs(fd) + 1e-9 * y / k);
                ++compared;
            }
    }
    CHECK(compared == 18);
}
