// The extended responses in results.json and in extended_psd_v<tag>.csv (issue 13 item 1):
// the values against the library's extended_responses() directly, the time-derivative
// identities in the written files, and results.json without the new keys when the config
// has no "ride" object.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <optional>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/io.hpp"
#include "fr9dof/io/track.hpp"
#include "support/approx.hpp"
#include "support/csv.hpp"
#include "support/files.hpp"
#include "support/sample_config.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace fr9dof;
using fr9dof::test::within_rel;

namespace {

std::string slurp(const fs::path& p) { return fr9dof::test::read_text(p); }

const fs::path kExample = fr9dof::test::kSampleJson;

using fr9dof::test::sample_with;

struct Run {
    io::Study study;
    std::vector<SpeedResult> results;
};

Run analyse(const std::string& text) {
    Run r{io::parse_config(text, "car.json"), {}};
    r.results = analyse_speeds(r.study.vehicle, r.study.track, r.study.speeds,
                               r.study.f_hz, r.study.analysis);
    return r;
}

// A JSON number or null (NaN) as written by results.json.
double num(const nlohmann::json& v) {
    return v.is_null() ? std::nan("") : v.get<double>();
}

// Equal to 1e-12 relative, or both not finite (written as null).
bool same(double json_value, double expected) {
    if (!std::isfinite(expected)) return !std::isfinite(json_value);
    return within_rel(json_value, expected, 1e-12, 0.0);
}

}  // namespace

TEST_CASE("results.json of a ride config: the extended responses equal extended_responses()",
          "[ride][results_json]") {
    const Run run = analyse(sample_with(
        {{"ride",
          {{"coherence", 0.5},
           {"body_points", {{{"name", "cab"}, {"distance_ahead", 20.0}, {"height_above_cg", 2.0}}}}}}}));
    const io::Study& s = run.study;
    REQUIRE(s.ride.has_value());
    REQUIRE(run.results.size() <= io::kTransferTablesMaxSpeeds);  // tables and transfer
    const auto j = nlohmann::json::parse(io::results_json(s, run.results));
    CHECK(j["contents"]["extended"]["tables"] == true);
    CHECK(j["contents"]["extended"]["transfer"] == true);
    REQUIRE(j["runs"].size() == run.results.size());
    const ExtendedOptions opt = io::ride_options(s);
    for (std::size_t k = 0; k < run.results.size(); ++k) {
        const ExtendedResponses x = extended_responses(run.results[k], opt);
        const auto& e = j["runs"][k]["extended"];
        const std::size_t n = x.frequencies;
        CHECK(within_rel(e["coherence"].get<double>(), 0.5, 1e-15, 0.0));
        CHECK(same(e["peak_duration_s"].get<double>(), x.peak_duration_s));
        CHECK(same(e["static_wheel_load"].get<double>(),
                   x.static_wheel_load / si_factor(Dimension::force, s.unit_system)));
        REQUIRE(e["quantities"].size() == x.quantities.size());
        int psd_columns = 0;
        for (int i = 0; i < kExtendedInputs; ++i) {
            const auto input = static_cast<ExtendedInput>(i);
            const auto& ej = e[to_string(input)];
            const ExtendedInputResult& in = x.inputs[std::size_t(i)];
            for (std::size_t q = 0; q < x.quantities.size(); ++q) {
                const ExtendedQuantity& qq = x.quantities[q];
                const double c = extended_si_to(qq, s.unit_system);
                INFO(to_string(input) << " " << qq.name);
                CHECK(j["units"]["extended"]["rms"][qq.name] == extended_unit(qq, s.unit_system));
                CHECK(same(num(ej["rms"][qq.name]), in.rms[q] * c));
                CHECK(same(num(ej["expected_maximum"][qq.name]), in.peaks[q].expected_maximum * c));
                CHECK(same(num(ej["zero_upcrossing_rate_hz"][qq.name]),
                           in.peaks[q].zero_upcrossing_rate_hz));
                CHECK(same(num(ej["peak_factor"][qq.name]), in.peaks[q].peak_factor));
                if (qq.group == "fr9dof") {
                    CHECK_FALSE(ej["psd"].contains(qq.name));  // in the run's own psd
                    continue;
                }
                const auto& p = ej["psd"][qq.name];
                REQUIRE(p.size() == n);
                ++psd_columns;
                for (std::size_t f = 0; f < n; f += 7)
                    CHECK(same(num(p[f]), in.psd[q * n + f] * c * c));
                if (input == ExtendedInput::combined) {
                    CHECK_FALSE(ej.contains("transfer"));
                    continue;
                }
                const double k_in =
                    input == ExtendedInput::alignment ? si_factor(Dimension::length, s.unit_system) : 1.0;
                const auto& t = ej["transfer"][qq.name];
                REQUIRE(t["magnitude"].size() == n);
                for (std::size_t f = 0; f < n; f += 7) {
                    CHECK(same(num(t["magnitude"][f]), std::abs(in.transfer[q * n + f]) * c * k_in));
                    CHECK(same(num(t["phase_deg"][f]), std::arg(in.transfer[q * n + f]) * 180 / M_PI));
                }
            }
        }
        CHECK(psd_columns == 3 * (2 * 9 + 12 + 4 * 1));  // velocities, accelerations, 12 elements, 1 point
        REQUIRE(e["body_points"].size() == x.body_points.size());
        for (std::size_t b = 0; b < x.body_points.size(); ++b) {
            const BodyPointRide& bp = x.body_points[b];
            const auto& bj = e["body_points"][b];
            CHECK(bj["name"] == bp.point.name);
            CHECK(within_rel(bj["distance_ahead"].get<double>(), 20.0, 1e-12, 0.0));
            CHECK(within_rel(bj["height_above_cg"].get<double>(), 2.0, 1e-12, 0.0));
            for (int i = 0; i < kExtendedInputs; ++i) {
                const auto& r = bj[to_string(ExtendedInput(i))];
                INFO(bp.point.name << " " << to_string(ExtendedInput(i)));
                CHECK(same(num(r["acceleration_rms"]), bp.acceleration_rms[std::size_t(i)]));
                CHECK(same(num(r["sperling_wz"]), bp.sperling_wz[std::size_t(i)].value));
                CHECK(same(num(r["iso2631_wd_rms"]), bp.iso2631_wd_rms[std::size_t(i)].value));
                CHECK(r["sperling_band_complete"] == bp.sperling_wz[std::size_t(i)].band_complete);
            }
        }
        for (int i = 0; i < kExtendedInputs; ++i)
            for (int a = 0; a < kAxles; ++a)
                CHECK(same(num(e["lateral_to_vertical"][to_string(ExtendedInput(i))][a]),
                           x.lateral_to_vertical[std::size_t(i)][std::size_t(a)]));
    }
}

TEST_CASE("results.json without a ride object has no extended keys, with --outputs extended it has",
          "[ride][results_json]") {
    Run run = analyse(sample_with(nlohmann::ordered_json::object()));
    REQUIRE_FALSE(run.study.ride.has_value());
    const std::string plain = io::results_json(run.study, run.results);
    CHECK(plain.find("\"extended\"") == std::string::npos);
    run.study.outputs.extended = true;
    const std::string with = io::results_json(run.study, run.results);
    const auto j = nlohmann::json::parse(with);
    CHECK(j["runs"][0].contains("extended"));
    CHECK(j["units"].contains("extended"));
    // The extended members are additions: without them the document is the plain one.
    auto stripped = j;
    stripped["contents"].erase("extended");
    stripped["units"].erase("extended");
    for (auto& r : stripped["runs"]) r.erase("extended");
    CHECK(stripped == nlohmann::json::parse(plain));
    // Lean rule: more than 3 speeds give the statistics without the per-frequency columns.
    run.study.speeds = {run.study.speeds.front(), 15.0, 20.0, 25.0};
    run.results = analyse_speeds(run.study.vehicle, run.study.track, run.study.speeds,
                                 run.study.f_hz, run.study.analysis);
    const auto lean = nlohmann::json::parse(io::results_json(run.study, run.results));
    CHECK(lean["contents"]["extended"]["tables"] == false);
    const auto& e = lean["runs"][3]["extended"]["alignment"];
    CHECK(e.contains("rms"));
    CHECK_FALSE(e.contains("psd"));
    CHECK_FALSE(e.contains("transfer"));
}

#ifdef FR9DOF_CLI_PATH
namespace {
int run_cli(const std::string& args, const fs::path& out, const fs::path& err) {
    return fr9dof::test::run_command_line(FR9DOF_CLI_PATH, args, out, err);
}

// The column of a CSV header that starts with `prefix` (the unit follows).
std::size_t column_starting(const fr9dof::test::CsvTable& t, const std::string& prefix) {
    for (std::size_t i = 0; i < t.header.size(); ++i)
        if (t.header[i].rfind(prefix, 0) == 0) return i;
    throw std::out_of_range("no column " + prefix);
}
}  // namespace

TEST_CASE("fr9dof run writes extended_psd_v<tag>.csv: velocity and acceleration PSDs are w^2 and w^4 times the displacement PSD",
          "[ride][cli]") {
    fr9dof::test::TempDir dir("fr9dof_ride_results");
    const fs::path cfg = dir.path() / "car.json";
    std::ofstream(cfg) << sample_with({{"ride", nlohmann::ordered_json::object()}});
    const fs::path out = dir.path() / "out";
    REQUIRE(run_cli("run -q '" + cfg.string() + "' -o '" + out.string() + "'", dir.path() / "o",
                    dir.path() / "e") == 0);
    const fs::path csv_path = out / "extended_psd_v40.csv";
    REQUIRE(fs::exists(csv_path));
    const std::string raw = slurp(csv_path);
    CHECK(raw.find("\r\n") != std::string::npos);
    CHECK(raw.find("alignment/car_body_roll_velocity_psd [(rad/s)^2/Hz]") != std::string::npos);
    CHECK(raw.find("combined/front_truck_lateral_acceleration_psd [(ft/s^2)^2/Hz]") != std::string::npos);
    CHECK(raw.find("crosslevel/front_warp_deflection_transfer_magnitude [rad/rad]") !=
          std::string::npos);
    const auto t = fr9dof::test::read_csv(csv_path.string());
    const auto j = nlohmann::json::parse(slurp(out / "results.json"));
    const auto& run = j["runs"][0];
    const auto f = run["frequencies_hz"].get<std::vector<double>>();
    REQUIRE(t.rows.size() == f.size());
    const double two_pi = j["corrections"]["exact_two_pi"].get<bool>() ? 2 * M_PI : 6.2832;
    const auto dofs = dof_names();
    int checked = 0;
    for (const char* input : {"alignment", "crosslevel"})
        for (int d = 0; d < kDofs; ++d) {
            const std::string name(dofs[std::size_t(d)]);
            const auto disp = run[input]["psd"][name];  // 17 digits
            const std::size_t cv = column_starting(t, std::string(input) + "/" + name + "_velocity_psd [");
            const std::size_t ca =
                column_starting(t, std::string(input) + "/" + name + "_acceleration_psd [");
            for (std::size_t k = 0; k < f.size(); ++k) {
                if (disp[k].is_null()) continue;
                const double w2 = std::pow(two_pi * f[k], 2);
                const double x = disp[k].get<double>();
                INFO(input << " " << name << " at " << f[k] << " Hz");
                CHECK(within_rel(std::stod(t.rows[k][cv]), w2 * x, 1e-9, 0.0));
                CHECK(within_rel(std::stod(t.rows[k][ca]), w2 * w2 * x, 1e-9, 0.0));
                ++checked;
            }
        }
    CHECK(checked == 2 * kDofs * int(f.size()));
    CHECK(run["extended"]["alignment"]["psd"].contains("floor_mid_body_lateral_acceleration"));

    // Without "ride" and without --outputs extended: no extended file, no extended key.
    REQUIRE(run_cli("run -q '" + kExample.string() + "' -o '" + (dir.path() / "plain").string() + "'",
                    dir.path() / "o", dir.path() / "e") == 0);
    CHECK_FALSE(fs::exists(dir.path() / "plain" / "extended_psd_v40.csv"));
    CHECK(slurp(dir.path() / "plain" / "results.json").find("\"extended\"") == std::string::npos);
    // --outputs extended asks for them without a ride object (no ride.json then).
    REQUIRE(run_cli("run -q '" + kExample.string() + "' -o '" + (dir.path() / "asked").string() +
                        "' --outputs results_json,csv,extended",
                    dir.path() / "o", dir.path() / "e") == 0);
    CHECK(fs::exists(dir.path() / "asked" / "extended_psd_v40.csv"));
    CHECK_FALSE(fs::exists(dir.path() / "asked" / "ride.json"));
    CHECK(nlohmann::json::parse(slurp(dir.path() / "asked" / "results.json"))["runs"][0].contains("extended"));
}
#endif

#ifdef FR9DOF_CLI_PATH
TEST_CASE("extended_rms.csv and ride.csv read back equal extended_responses() to 1e-9 relative; "
          "10 significant digits, non-finite is an empty field",
          "[ride][cli][csv]") {
    // Two speeds and a body point, so the rows of more than one speed and point are read.
    const std::string text = sample_with(
        {{"speeds", {40.0, 60.0}},
         {"ride",
          {{"body_points", {{{"name", "cab"}, {"distance_ahead", 20.0}, {"height_above_cg", 2.0}}}}}}});
    fr9dof::test::TempDir dir("fr9dof_extended_rms_csv");
    const fs::path cfg = dir.path() / "car.json";
    fr9dof::test::write_text(cfg, text);
    const fs::path out = dir.path() / "out";
    REQUIRE(run_cli("run -q '" + cfg.string() + "' -o '" + out.string() + "'", dir.path() / "o",
                    dir.path() / "e") == 0);
    // The reference: the library on the same config, independently of the file writer.
    const Run run = analyse(text);
    const io::Study& s = run.study;
    REQUIRE(run.results.size() == 2);
    const ExtendedOptions opt = io::ride_options(s);
    std::vector<ExtendedResponses> xs;
    for (const SpeedResult& r : run.results) xs.push_back(extended_responses(r, opt));

    const auto t = fr9dof::test::read_csv((out / "extended_rms.csv").string());
    REQUIRE(t.header.size() == 10);
    CHECK(t.header[0] == "speed [ft/s]");
    CHECK(t.header[5] == "rms");
    const std::size_t n_q = xs[0].quantities.size();
    REQUIRE(t.rows.size() == xs.size() * kExtendedInputs * n_q);
    std::size_t row = 0;
    for (const ExtendedResponses& x : xs)
        for (int i = 0; i < kExtendedInputs; ++i)
            for (std::size_t q = 0; q < n_q; ++q, ++row) {
                const auto& cells = t.rows[row];
                const ExtendedInputResult& in = x.inputs[std::size_t(i)];
                const double c = extended_si_to(x.quantities[q], s.unit_system);
                INFO("row " << row << ": " << to_string(ExtendedInput(i)) << " "
                            << x.quantities[q].name);
                REQUIRE(cells.size() == 10);
                CHECK(cells[1] == to_string(ExtendedInput(i)));
                CHECK(cells[2] == x.quantities[q].name);
                CHECK(cells[4] == extended_unit(x.quantities[q], s.unit_system));
                auto agrees = [](const std::string& cell,
                                 double expected) -> fr9dof::test::CloseResult {
                    if (!std::isfinite(expected))
                        return {cell.empty(), "non-finite expected, cell \"" + cell + "\""};
                    return within_rel(fr9dof::test::to_double_or_nan(cell), expected, 1e-9, 0.0);
                };
                CHECK(agrees(cells[0], x.speed / si_factor(Dimension::speed, s.unit_system)));
                CHECK(agrees(cells[5], in.rms[q] * c));
                CHECK(agrees(cells[6], in.peaks[q].zero_upcrossing_rate_hz));
                CHECK(agrees(cells[7], in.peaks[q].peak_factor));
                CHECK(agrees(cells[8], in.peaks[q].expected_maximum * c));
                CHECK(agrees(cells[9], in.peaks[q].duration_s));
            }

    // ride.csv: one row per speed, body point and input, in that order.
    const auto r = fr9dof::test::read_csv((out / "ride.csv").string());
    std::size_t rr = 0;
    for (const ExtendedResponses& x : xs)
        for (const BodyPointRide& b : x.body_points)
            for (int i = 0; i < kExtendedInputs; ++i, ++rr) {
                REQUIRE(rr < r.rows.size());
                const auto& cells = r.rows[rr];
                INFO("ride.csv row " << rr << ": " << b.point.name);
                CHECK(cells[1] == b.point.name);
                CHECK(within_rel(std::stod(cells[5]), b.acceleration_rms[std::size_t(i)], 1e-9, 0.0));
                CHECK(within_rel(std::stod(cells[6]), b.sperling_wz[std::size_t(i)].value, 1e-9, 0.0));
                CHECK(within_rel(std::stod(cells[8]), b.iso2631_wd_rms[std::size_t(i)].value, 1e-9, 0.0));
            }
    CHECK(rr == r.rows.size());

    // The writer itself: a non-finite value is an empty field (not "nan"), a negative zero
    // is "0", and a value keeps 10 significant digits.
    std::vector<ExtendedResponses> odd{xs[0]};
    auto& al = odd[0].inputs[0];
    al.rms[0] = std::nan("");
    al.peaks[0].expected_maximum = std::numeric_limits<double>::infinity();
    al.peaks[0].peak_factor = -0.0;
    al.rms[1] = 1.234567890123 / extended_si_to(odd[0].quantities[1], s.unit_system);
    const std::string csv = io::render_extended_rms_csv(s, odd);
    CHECK(csv.find("nan") == std::string::npos);
    CHECK(csv.find("inf") == std::string::npos);
    const auto first = csv.substr(csv.find("\r\n") + 2);
    const std::string q0 = odd[0].quantities[0].name;  // row 1: alignment, quantity 0
    const std::string row0 = first.substr(0, first.find("\r\n"));
    // speed,input,quantity,group,unit,rms(empty),rate,0,expected_maximum(empty),duration
    const auto t0 = [&] {
        std::vector<std::string> f;
        std::size_t a = 0;
        for (std::size_t b; (b = row0.find(',', a)) != std::string::npos; a = b + 1)
            f.push_back(row0.substr(a, b - a));
        f.push_back(row0.substr(a));
        return f;
    }();
    REQUIRE(t0.size() == 10);
    CHECK(t0[2] == q0);
    CHECK(t0[5].empty());
    CHECK(t0[7] == "0");
    CHECK(t0[8].empty());
    CHECK(csv.find("," + odd[0].quantities[1].name + ",") != std::string::npos);
    CHECK(csv.find(",1.23456789,") != std::string::npos);  // 10 digits: 1.234567890 -> 1.23456789
}
#endif

#ifdef FR9DOF_CLI_PATH
TEST_CASE("the config's outputs.extended: run writes extended_rms.csv and results.json's extended; "
          "a non-boolean is exit 65 at /outputs/extended; convert writes it back",
          "[ride][cli][config]") {
    fr9dof::test::TempDir dir("fr9dof_outputs_extended");
    const fs::path cfg = dir.path() / "car.json";
    fr9dof::test::write_text(cfg, sample_with({{"outputs", {{"extended", true}}}}));
    const fs::path out = dir.path() / "out";
    REQUIRE(run_cli("run -q '" + cfg.string() + "' -o '" + out.string() + "'", dir.path() / "o",
                    dir.path() / "e") == 0);
    REQUIRE(fs::exists(out / "extended_rms.csv"));
    CHECK(fs::exists(out / "extended_psd_v40.csv"));
    CHECK(fs::exists(out / "rms.csv"));            // the other outputs keep their defaults
    CHECK_FALSE(fs::exists(out / "ride.json"));    // no "ride" object: no ride files
    CHECK_FALSE(fs::exists(out / "ride.csv"));
    const auto j = nlohmann::json::parse(slurp(out / "results.json"));
    REQUIRE(j["runs"][0].contains("extended"));
    // The table's rms of one extended quantity is results.json's (10 vs 17 digits).
    const auto t = fr9dof::test::read_csv((out / "extended_rms.csv").string());
    int found = 0;
    for (const auto& row : t.rows)
        if (row[1] == "combined" && row[2] == "car_body_roll_acceleration") {
            CHECK(within_rel(std::stod(row[5]),
                             j["runs"][0]["extended"]["combined"]["rms"]["car_body_roll_acceleration"]
                                 .get<double>(),
                             1e-9, 0.0));
            ++found;
        }
    CHECK(found == 1);

    // Without the key (or false): none of it.
    fr9dof::test::write_text(cfg, sample_with({{"outputs", {{"extended", false}}}}));
    REQUIRE(run_cli("run -q '" + cfg.string() + "' -o '" + (dir.path() / "off").string() + "'",
                    dir.path() / "o", dir.path() / "e") == 0);
    CHECK_FALSE(fs::exists(dir.path() / "off" / "extended_rms.csv"));
    CHECK(slurp(dir.path() / "off" / "results.json").find("\"extended\"") == std::string::npos);

    // A value that is not a boolean: a data error at its pointer, naming the value.
    fr9dof::test::write_text(cfg, sample_with({{"outputs", {{"extended", "yes"}}}}));
    CHECK(run_cli("validate '" + cfg.string() + "'", dir.path() / "o", dir.path() / "e") == 65);
    const std::string err = slurp(dir.path() / "e");
    CHECK(err.find("car.json: /outputs/extended: expected true or false") != std::string::npos);
    CHECK(err.find("\"yes\"") != std::string::npos);
    CHECK(run_cli("run -q '" + cfg.string() + "' -o '" + (dir.path() / "bad").string() + "'",
                  dir.path() / "o", dir.path() / "e") == 65);
    CHECK_FALSE(fs::exists(dir.path() / "bad"));

    // convert keeps it: true is written back and reloads as true; false is the default.
    fr9dof::test::write_text(cfg, sample_with({{"outputs", {{"extended", true}, {"csv", false}}}}));
    const fs::path conv = dir.path() / "converted.json";
    REQUIRE(run_cli("convert '" + cfg.string() + "' -o '" + conv.string() + "'", dir.path() / "o",
                    dir.path() / "e") == 0);
    const auto c = nlohmann::json::parse(slurp(conv));
    CHECK(c["outputs"]["extended"] == true);
    CHECK(c["outputs"]["csv"] == false);
    const io::Study back = io::load_study(conv);
    CHECK(back.outputs.extended == std::optional<bool>(true));
    CHECK_FALSE(back.outputs.csv);
    CHECK(io::write_config(back) == slurp(conv));  // a fixed point
    const io::Study plain = io::parse_config(sample_with({}), "plain.json");
    CHECK_FALSE(plain.outputs.extended.has_value());  // unset: "when there is a ride object"
    CHECK_FALSE(nlohmann::json::parse(io::write_config(plain))["outputs"].contains("extended"));
}

TEST_CASE("a ride object's files follow the output selection: --outputs replaces it, "
          "\"extended\": false switches them off",
          "[ride][cli][config]") {
    fr9dof::test::TempDir dir("fr9dof_ride_outputs");
    const fs::path cfg = dir.path() / "car.json";
    fr9dof::test::write_text(cfg, sample_with({{"ride", nlohmann::ordered_json::object()}}));
    auto files = [&](const std::string& extra, const std::string& name) {
        const fs::path out = dir.path() / name;
        REQUIRE(run_cli("run -q '" + cfg.string() + "' -o '" + out.string() + "' " + extra,
                        dir.path() / "o", dir.path() / "e") == 0);
        std::set<std::string> names;
        if (fs::exists(out))
            for (const auto& e : fs::directory_iterator(out)) names.insert(e.path().filename().string());
        return names;
    };
    const auto all = files("", "default");  // the ride object alone: everything, ride files too
    CHECK(all.count("ride.json") == 1);
    CHECK(all.count("ride_psd_v40.svg") == 1);
    CHECK(all.size() == 26);
    CHECK(files("--outputs none", "none").empty());
    CHECK(files("--outputs rms", "rms") == std::set<std::string>{"rms.csv"});
    CHECK(files("--outputs rms,extended", "rmsx") ==
          std::set<std::string>{"rms.csv", "extended_rms.csv", "ride.json", "ride.csv"});
    fr9dof::test::write_text(cfg, sample_with({{"ride", nlohmann::ordered_json::object()},
                                               {"outputs", {{"extended", false}}}}));
    const auto off = files("", "off");
    CHECK(off.count("ride.json") == 0);
    CHECK(off.count("extended_rms.csv") == 0);
    CHECK(off.count("rms.csv") == 1);
    CHECK(slurp(dir.path() / "off" / "report.txt").find("RIDE AT BODY POINTS") == std::string::npos);
    CHECK(slurp(dir.path() / "default" / "report.txt").find("RIDE AT BODY POINTS") != std::string::npos);
}
#endif
