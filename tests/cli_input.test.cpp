// The input side of the CLI (apps/fr9dof/config.cpp, deck.cpp, cmd_validate.cpp,
// cmd_convert.cpp): the sample car as deck, US and SI config; Fortran list-directed forms;
// the two layouts of cards 11-14; round trips; the schema and docs against the library; and
// the table of bad inputs run through the real CLI (exit code, located message, no output).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "support/approx.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../lib/io/input/input.hpp"  // the input wing's internals: JSON forms, leaf lookup

namespace {

namespace fs = std::filesystem;
using namespace fr9dof;
using fr9dof::io::IoError;
using fr9dof::io::IoErrors;
using fr9dof::io::Study;
namespace input = fr9dof::io::detail;

const fs::path kSourceDir = FR9DOF_SOURCE_DIR;
const fs::path kExamples = kSourceDir / "examples";
const fs::path kBadInputs = fs::path(FR9DOF_TEST_DATA_DIR) / "bad_inputs";

using fr9dof::test::read_text;
using fr9dof::test::write_text;
using TempDir = fr9dof::test::TempDir;

Study load_text(const std::string& text, const std::string& name) {
    return io::load_study_from_string(text, name, io::input_kind_for(name));
}

/// The messages of a failed load, one "located" line each.
std::vector<std::string> errors_of(const std::string& text, const std::string& name) {
    try {
        load_text(text, name);
    } catch (const IoErrors& e) {
        std::vector<std::string> out;
        for (const auto& err : e.errors()) out.push_back(err.located());
        return out;
    }
    return {};
}

bool same_parameters(const Study& a, const Study& b, double rel) {
    bool ok = true;
    for (const auto& leaf : io::parameter_leaves()) {
        const double x = leaf.get(a), y = leaf.get(b);
        const bool same =
            rel == 0 ? x == y : std::abs(x - y) <= rel * std::max(std::abs(x), std::abs(y));
        if (!same) {
            UNSCOPED_INFO(leaf.pointer << ": " << x << " vs " << y);
            ok = false;
        }
    }
    return ok;
}

std::string replace_line(const std::string& text, std::size_t index, const std::string& line) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    REQUIRE(index < lines.size());
    lines[index] = line;
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

}  // namespace

// ------------------------------------------------------------------------------------------
// The sample car

TEST_CASE("the sample car: deck and configs load to the same parameters", "[cli_input]") {
    const Study us = io::load_study(kExamples / "hopper.json");
    const Study deck = io::load_study(kExamples / "hopper.deck");
    const Study si = io::load_study(kExamples / "hopper_si.json");

    // Deck and US config: the same conversion of the same numbers, bit-identical.
    CHECK(same_parameters(deck, us, 0.0));
    // SI config: the same physics.
    CHECK(same_parameters(si, us, 1e-12));
    // And the library's own sample car.
    Study library;
    library.vehicle = sample_hopper_car();
    library.track = TrackSpectra(sample_track());
    CHECK(same_parameters(library, us, 1e-12));

    const double v40 = to_si(40.0, Dimension::speed, UnitSystem::US);
    for (const Study* c : {&us, &deck, &si}) {
        INFO(c->source);
        REQUIRE(c->speeds.size() == 1);
        CHECK(std::abs(c->speeds[0] - v40) <= 1e-12 * v40);
        CHECK(c->grid.kind == "fr9dof");
        CHECK(c->f_hz.size() == 146);
        CHECK(c->f_hz == us.f_hz);
        CHECK(c->analysis.model.formulation() == Formulation::fr9dof);
        CHECK(c->label == "EXAMPLE PROBLEM TYPICAL OF OPEN HOPPER CARS");
        CHECK(c->warnings.empty());
    }
    CHECK(us.speeds == deck.speeds);
    CHECK(deck.deck_axle_layout == "per_axle");
    CHECK(deck.source_kind == "deck");
    CHECK(us.source_kind == "json");
    CHECK(us.unit_system == UnitSystem::US);
    CHECK(si.unit_system == UnitSystem::SI);
    CHECK(deck.unit_system == UnitSystem::US);
}

TEST_CASE("the sample config holds every value of the published listing", "[cli_input]") {
    // tests/data/reference/params.csv: name, value, unit, description, as printed (OCR names).
    const std::map<std::string, std::string> ocr = {
        {"XKICPF", "XKTCPF"}, {"XKICPR", "XKTCPR"}, {"XKITWF", "XKTWF"}, {"XKITWR", "XKTWR"},
        {"DIWF", "DTWF"},     {"DIWR", "DTWR"},     {"DICPF", "DTCPF"},  {"DICPR", "DTCPR"}};
    const Study us = io::load_study(kExamples / "hopper.json");  // it loads, and as written:
    const auto raw = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    std::istringstream csv(read_text(fs::path(FR9DOF_TEST_DATA_DIR) / "reference" / "params.csv"));
    std::string line;
    std::getline(csv, line);  // header
    int checked = 0;
    while (std::getline(csv, line)) {
        const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
        std::string name = line.substr(0, c1);
        if (auto it = ocr.find(name); it != ocr.end()) name = it->second;
        const double value = std::stod(line.substr(c1 + 1, c2 - c1 - 1));
        const io::ParameterLeaf* leaf = nullptr;  // by its FR9DOF symbol
        for (const auto& l : io::parameter_leaves())
            if (l.symbol == name) leaf = &l;
        INFO(name);
        REQUIRE(leaf != nullptr);
        CHECK(raw.at(nlohmann::json::json_pointer(leaf->pointer)).get<double>() == value);
        CHECK(fr9dof::test::within_rel(from_si(leaf->get(us), leaf->dimension, UnitSystem::US),
                                       value, 1e-15, 0.0));
        ++checked;
    }
    CHECK(checked == static_cast<int>(io::parameter_leaves().size()));
}

// ------------------------------------------------------------------------------------------
// Decks

TEST_CASE("decks: Fortran list-directed forms read like the plain deck", "[cli_input][deck]") {
    const Study plain = io::load_study(kExamples / "hopper.deck");
    // Commas, repeats, D and sign-only exponents, comment lines (even inside a card), blank
    // lines, tabs, CR LF line ends, a '/' comment, sequence numbers in columns 73-80.
    const std::string seq(72 - 15, ' ');
    const std::string text =
        "40,40,1\r\n"
        "1.D-1 40. 2d1 / FSTART FSTEP FSTOP\r\n"
        "1.104D-07, 1.104d-7\r\n"
        "C the roll-off frequencies follow on the next line\r\n"
        "2.513-1\t.134\r\n"
        "EXAMPLE PROBLEM TYPICAL OF OPEN HOPPER CARS\r\n"
        "\r\n"
        "76.6 53.1 448.5" +
        seq +
        "00000050\r\n"
        "36.1 2*178.6\r\n"
        "* sideframe\r\n"
        "24 77.6\r\n"
        "1102 234000 13000 0\r\n"
        "2.833 3.25 1.375 2.46\r\n"
        "2.99 2*16.85\r\n"
        "0.05 0 2*0.05\r\n0.05 0 2*0.05\r\n0.05 0 2*0.05\r\n0.05 0 2*0.05\r\n"
        "635900 3633 24.1 658000\r\n"
        "3035 9520 265800 24000\r\n3035 9520 265800 24000\r\n"
        "2220 13220 0 3.81E+06\r\n2220 13220 0 381D4\r\n"
        "C FR9DOF-FORMULATION FR9DOF\r\n";
    const Study forms = load_text(text, "forms.deck");
    CHECK(same_parameters(forms, plain, 0.0));
    CHECK(forms.speeds == plain.speeds);
    CHECK(forms.f_hz == plain.f_hz);
    CHECK(forms.label == plain.label);
    CHECK(forms.analysis.model.formulation() == Formulation::fr9dof);
    CHECK(forms.warnings.empty());
}

TEST_CASE("decks: cards 11-14 per axle (default) and per coefficient", "[cli_input][deck]") {
    const std::string base = read_text(kExamples / "hopper.deck");
    // Card lines 11-14 are lines 10-13 (0-based) of the example.
    std::string per_axle = base;
    const char* rows[4] = {"0.011 0.012 0.013 0.014", "0.021 0.022 0.023 0.024",
                           "0.031 0.032 0.033 0.034", "0.041 0.042 0.043 0.044"};
    for (int k = 0; k < 4; ++k) per_axle = replace_line(per_axle, 10 + k, rows[k]);
    std::string per_coefficient = per_axle + "C FR9DOF-AXLE-LAYOUT PER-COEFFICIENT\n";
    // The example states PER-AXLE: drop that line for the per-coefficient deck.
    const auto at = per_coefficient.find("C FR9DOF-AXLE-LAYOUT PER-AXLE\n");
    REQUIRE(at != std::string::npos);
    per_coefficient.erase(at, std::string("C FR9DOF-AXLE-LAYOUT PER-AXLE\n").size());

    const Study a = load_text(per_axle, "axle.deck");
    const Study c = load_text(per_coefficient, "coefficient.deck");
    CHECK(a.deck_axle_layout == "per_axle");
    CHECK(c.deck_axle_layout == "per_coefficient");
    for (int i = 0; i < 4; ++i) {
        INFO("axle " << i + 1);
        const double row = 0.01 * (i + 1);
        // Per axle: card 11+i holds GAMi BDELi DELOi ALAM1i.
        CHECK(fr9dof::test::within_rel(a.vehicle.axles[i].roll_coefficient, row + 0.001, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(a.vehicle.axles[i].contact_angle_coefficient, row + 0.002, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(a.vehicle.axles[i].initial_contact_angle, row + 0.003, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(a.vehicle.axles[i].conicity, row + 0.004, 1e-12, 0.0));
        // Per coefficient: card 11 holds GAM1..GAM4, card 12 BDEL1..4, ...
        const double column = 0.001 * (i + 1);
        CHECK(fr9dof::test::within_rel(c.vehicle.axles[i].roll_coefficient, 0.01 + column, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(c.vehicle.axles[i].contact_angle_coefficient, 0.02 + column, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(c.vehicle.axles[i].initial_contact_angle, 0.03 + column, 1e-12, 0.0));
        CHECK(fr9dof::test::within_rel(c.vehicle.axles[i].conicity, 0.04 + column, 1e-12, 0.0));
    }
    // Written back, each deck keeps its layout and values.
    const Study back = load_text(io::write_deck(c), "back.deck");
    CHECK(back.deck_axle_layout == "per_coefficient");
    CHECK(same_parameters(back, c, 0.0));
}

TEST_CASE("decks: errors name file, line, column, card and parameter", "[cli_input][deck]") {
    const std::string base = read_text(kExamples / "hopper.deck");
    SECTION("a garbage token") {
        const auto e = errors_of(replace_line(base, 6, "24.0        abc"), "hopper.deck");
        REQUIRE(e.size() == 1);
        CHECK(e[0] ==
              "hopper.deck:7:13: card 7 (XMS, XIS2): 'abc' is not a number (XIS2: moment "
              "of inertia of the sideframe in yaw [slug ft^2])");
    }
    SECTION("every error at once") {
        std::string text = replace_line(base, 6, "-24 abc");
        text = replace_line(text, 15, "3035 9520 265800 -1");
        const auto e = errors_of(text, "d.deck");
        REQUIRE(e.size() == 3);
        CHECK(e[0].rfind("d.deck:7:5: card 7 (XMS, XIS2): 'abc' is not a number", 0) == 0);
        CHECK(e[1] == "d.deck:7:1: card 7 (XMS, XIS2): XMS value -24 must be > 0");
        CHECK(e[2] == "d.deck:16:18: card 16 (DYF, DXF, XKYF, XKXF): XKXF value -1 must be >= 0");
    }
    SECTION("a missing value is found at the end, with the card that took the next values") {
        std::string text;
        std::istringstream in(base);
        int n = 0;
        for (std::string l; std::getline(in, l); ++n) {
            if (l.rfind("C", 0) != 0) l = l.substr(0, l.find('/'));
            text += (n == 6 ? std::string("24") : l) + "\n";
        }
        const auto e = errors_of(text, "short.deck");
        REQUIRE(e.size() >= 2);
        CHECK(e[e.size() - 2].find("end of file") != std::string::npos);
        CHECK(e.back() ==
              "short.deck: note: card 7 (XMS, XIS2) starts on line 7 and takes values "
              "from line 8: a card with too few values takes those of the next card");
    }
    SECTION("a label that starts like a comment is written indented") {
        Study c = io::load_study(kExamples / "hopper.deck");
        c.label = "C 40 FT/S";
        const std::string deck = io::write_deck(c);
        CHECK(deck.find("\n C 40 FT/S\n") != std::string::npos);
        CHECK(load_text(deck, "c.deck").label == "C 40 FT/S");
    }
}

// ------------------------------------------------------------------------------------------
// JSON configs

TEST_CASE("configs: every problem at once, located by JSON pointer", "[cli_input][json]") {
    const auto e = errors_of(read_text(kBadInputs / "multiple_errors.json"), "m.json");
    REQUIRE(e.size() == 3);
    CHECK(e[0] ==
          "m.json: /truck_geometry/semi_gauge: expected a number [ft], got the string "
          "\"wide\"");
    CHECK(e[1] == "m.json: /car_body/mass: value -1 must be > 0");
    CHECK(e[2] == "m.json: /speeds/1: value -40 must be > 0");
}

TEST_CASE("configs: band_cutoff_warning is a share in [0, 1]", "[cli_input][json]") {
    nlohmann::json j = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    j["band_cutoff_warning"] = 1.5;
    const auto e = errors_of(j.dump(), "b.json");
    REQUIRE(e.size() == 1);
    CHECK(e[0] == "b.json: /band_cutoff_warning: value 1.5 must be a share between 0 and 1 "
                  "(1: never warn)");
    j["band_cutoff_warning"] = "half";
    const auto e2 = errors_of(j.dump(), "b.json");
    REQUIRE(e2.size() == 1);
    CHECK(e2[0] == "b.json: /band_cutoff_warning: expected a number, got the string \"half\"");
    // The sample car warns of its alignment band at the default 0.5, not at 1.
    j["band_cutoff_warning"] = 1;
    AnalysisOptions opt = load_text(j.dump(), "b.json").analysis;
    const SpeedResult quiet = analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()), 12.192,
                                            fr9dof_grid(0.1, 40, 20), opt);
    opt.band_cutoff_warning = 0.5;
    const SpeedResult loud = analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()), 12.192,
                                           fr9dof_grid(0.1, 40, 20), opt);
    auto has_band_warning = [](const SpeedResult& r) {
        for (const Warning& w : r.warnings)
            if (w.code == "band_cutoff") return true;
        return false;
    };
    CHECK_FALSE(has_band_warning(quiet));
    CHECK(has_band_warning(loud));
    CHECK(quiet.alignment.cutoff_share == loud.alignment.cutoff_share);
}

TEST_CASE("configs: speeds, grids, corrections and outputs", "[cli_input][json]") {
    nlohmann::json j = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    j["speeds"] = {{"from", 40}, {"to", 100}, {"step", 20}};
    j["frequency_grid"] = {{"kind", "log"}, {"from_hz", 0.1}, {"to_hz", 30}, {"points", 50}};
    j["formulation"] = "corrected";
    j["corrections"] = {{"exact_two_pi", false}};
    j["outputs"] = {{"plots", false}};
    j["stability_check"] = false;
    j["band_cutoff_warning"] = 1;
    const Study c = load_text(j.dump(), "c.json");
    REQUIRE(c.speeds.size() == 4);
    CHECK(c.speeds.back() == to_si(100.0, Dimension::speed, UnitSystem::US));
    CHECK(c.f_hz.size() == 50);
    CHECK(fr9dof::test::within_rel(c.f_hz.front(), 0.1, 1e-12, 0.0));
    CHECK(fr9dof::test::within_rel(c.f_hz.back(), 30, 1e-12, 0.0));
    CHECK(c.analysis.model.formulation() == Formulation::corrected);
    CHECK_FALSE(c.analysis.model.corrections.exact_two_pi);
    CHECK(c.analysis.model.corrections.symmetric_mass);
    CHECK_FALSE(c.outputs.plots);
    CHECK(c.outputs.report);
    CHECK_FALSE(c.analysis.check_stability);
    CHECK(c.analysis.band_cutoff_warning == 1.0);

    // Written back: the same study, the range kept as a range.
    const nlohmann::json back = input::to_json_config(c);
    CHECK(back["band_cutoff_warning"] == 1.0);
    CHECK(back["speeds"] == nlohmann::json({{"from", 40}, {"to", 100}, {"step", 20}}));
    CHECK(back["corrections"] == nlohmann::json({{"exact_two_pi", false}}));
    const Study again = load_text(input::dump_config_json(back), "again.json");
    CHECK(same_parameters(again, c, 0.0));
    CHECK(again.speeds == c.speeds);
    CHECK(again.f_hz == c.f_hz);
    CHECK_FALSE(again.analysis.model.corrections.exact_two_pi);
    CHECK_FALSE(again.outputs.plots);
    // A log grid cannot be written to a deck.
    CHECK_THROWS_AS(io::write_deck(c), IoError);
}

TEST_CASE("core problems: one path to located errors, leaves found by their exact path",
          "[cli_input][problems]") {
    // The core names a field by its parameter_fields() path; the leaf is that path, whole (no
    // tail or prefix matching: "cg_height" alone, a symbol or a 1-based index is no path).
    REQUIRE(input::problem_leaf("car_body/cg_height") != nullptr);
    CHECK(input::problem_leaf("car_body/cg_height")->pointer == "/car_body/cg_height");
    CHECK(input::problem_leaf("wheel_rail/axles/3/conicity")->symbol == "ALAM14");
    CHECK(input::problem_leaf("track/alignment_constant")->symbol == "AX");
    CHECK(input::problem_leaf("cg_height") == nullptr);
    CHECK(input::problem_leaf("#HCG") == nullptr);
    CHECK(input::problem_leaf("/car_body/cg_height") == nullptr);
    CHECK(input::problem_leaf("wheel_rail/axles/4/conicity") == nullptr);

    // io::parameter_errors (what the Python module raises) says them as a config does.
    Study s = load_text(read_text(kExamples / "hopper.json"), "s.json");
    s.vehicle.car_body_mass = -to_si(2.5, Dimension::mass, UnitSystem::US);
    s.vehicle.cg_height = std::numeric_limits<double>::quiet_NaN();
    const std::vector<IoError> e = io::parameter_errors(s, "s.json");
    REQUIRE(e.size() == 2);
    CHECK(e[0].located() == "s.json: /car_body/mass: value -2.5 must be > 0");
    CHECK(e[1].located() == "s.json: /car_body/cg_height: value nan must be a finite number");
    // The same problems in a config: the value as written, at the same pointers.
    nlohmann::json j = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    j["car_body"]["mass"] = -2.50;
    try {
        load_text(j.dump(), "s.json");
        FAIL("a negative mass was accepted");
    } catch (const IoErrors& all) {
        REQUIRE(all.errors().size() == 1);
        CHECK(all.errors()[0].located() == "s.json: /car_body/mass: value -2.5 must be > 0");
    }
}

TEST_CASE("configs: the formulation is derived from the corrections, never a stored label",
          "[cli_input][json][formulation]") {
    // formulation_of(): fr9dof when 5 or more of the 9 switches are off. Only a config that
    // mixes 5 or more switches against its "formulation" changes label: "fr9dof" with 5 of
    // them on is the corrected formulation with 4 defects kept, and says so.
    Corrections c = Corrections::for_formulation(Formulation::corrected);
    CHECK(formulation_of(c) == Formulation::corrected);
    const auto& fields = correction_fields();
    REQUIRE(fields.size() == 9);
    for (std::size_t k = 0; k < fields.size(); ++k) {
        c.*fields[k].member = false;
        INFO(k + 1 << " switches off");
        CHECK(formulation_of(c) == (k + 1 >= 5 ? Formulation::fr9dof : Formulation::corrected));
    }
    CHECK(formulation_of(Corrections::for_formulation(Formulation::fr9dof)) == Formulation::fr9dof);
    CHECK(formulation_from_string("fr9dof") == Formulation::fr9dof);
    CHECK(formulation_from_string("corrected") == Formulation::corrected);
    CHECK_FALSE(formulation_from_string("FR9DOF").has_value());  // exact, as to_string writes
    CHECK_FALSE(formulation_from_string("fr9dofx").has_value());

    nlohmann::json j = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    j["formulation"] = "fr9dof";
    j["corrections"] = {{"symmetric_mass", true}, {"trailing_alignment_lever", true},
                        {"per_axle_alignment_columns", true}, {"complex_force_product", true},
                        {"no_static_force_in_transfer", true}};
    const Study five = load_text(j.dump(), "five.json");
    CHECK(five.analysis.model.formulation() == Formulation::corrected);
    // Written back under its derived label, with the 4 defects it keeps: the same switches.
    const nlohmann::json back = input::to_json_config(five);
    CHECK(back["formulation"] == "corrected");
    CHECK(back["corrections"] == nlohmann::json({{"warp_rate_spin_force", false},
                                                 {"exact_two_pi", false},
                                                 {"crosslevel_psd_two_pi", false},
                                                 {"delay_lags", false}}));
    const Study again = load_text(input::dump_config_json(back), "again.json");
    for (const auto& f : fields)
        CHECK(again.analysis.model.corrections.*f.member == five.analysis.model.corrections.*f.member);
    // Four switches on keep the label the config gives.
    j["corrections"].erase("no_static_force_in_transfer");
    CHECK(load_text(j.dump(), "four.json").analysis.model.formulation() == Formulation::fr9dof);
}

TEST_CASE("configs: values in the wrong unit system give warnings", "[cli_input][json]") {
    nlohmann::json us = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    us["car_body"]["mass"] = 16082;  // kg written into a US config
    us["truck_geometry"]["semi_gauge"] = 0.75;
    const Study c = load_text(us.dump(), "w.json");
    REQUIRE(c.warnings.size() == 2);
    CHECK(c.warnings[0].rfind("w.json: /car_body/mass: XMC = 16082 slug looks like a value in SI "
                              "units",
                              0) == 0);
    CHECK(c.warnings[1].rfind("w.json: /truck_geometry/semi_gauge: A = 0.75 ft", 0) == 0);

    nlohmann::json si = nlohmann::json::parse(read_text(kExamples / "hopper_si.json"));
    si["truck_geometry"]["semi_gauge"] = 2.46;  // ft written into an SI config
    const Study s = load_text(si.dump(), "s.json");
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].find("/truck_geometry/semi_gauge: A = 2.46 m looks like a value in US "
                             "units") != std::string::npos);
}

TEST_CASE("convert: JSON and deck round trips", "[cli_input][convert]") {
    const Study us = io::load_study(kExamples / "hopper.json");
    // The example deck is exactly what to_deck writes for the example config.
    CHECK(io::write_deck(us) == read_text(kExamples / "hopper.deck"));
    // US -> SI -> US: bit-identical parameters.
    Study si = us;
    si.unit_system = UnitSystem::SI;
    const Study si_back =
        load_text(input::dump_config_json(input::to_json_config(si)), "si.json");
    CHECK(same_parameters(si_back, us, 0.0));
    Study us_again = si_back;
    us_again.unit_system = UnitSystem::US;
    const Study us_back =
        load_text(input::dump_config_json(input::to_json_config(us_again)), "us.json");
    CHECK(same_parameters(us_back, us, 0.0));
    // The SI example is what convert writes.
    nlohmann::json si_example = nlohmann::json::parse(read_text(kExamples / "hopper_si.json"));
    si_example.erase("$schema");
    CHECK(si_example == input::to_json_config(si));
}

// ------------------------------------------------------------------------------------------
// Schema and docs against the library

TEST_CASE("the schema and docs/config.md name every parameter", "[cli_input][schema]") {
    const nlohmann::json schema =
        nlohmann::json::parse(read_text(kSourceDir / "schema" / "fr9dof-config.schema.json"));
    const std::string docs = read_text(kSourceDir / "docs" / "config.md");
    CHECK(schema["$schema"] == "https://json-schema.org/draft/2020-12/schema");
    CHECK(schema["additionalProperties"] == false);
    for (const auto& leaf : io::parameter_leaves()) {
        INFO(leaf.pointer);
        const nlohmann::json* node = &schema;
        for (const auto& seg : leaf.segments) {
            if (node->contains("prefixItems")) {
                node = &(*node)["prefixItems"][std::stoul(seg)];
            } else {
                REQUIRE(node->contains("properties"));
                REQUIRE((*node)["properties"].contains(seg));
                node = &(*node)["properties"][seg];
            }
        }
        CHECK((*node)["type"] == "number");
        const std::string description = (*node)["description"];
        CHECK(description.rfind(std::string(leaf.symbol) + ":", 0) == 0);
        const std::string unit(unit_label(leaf.dimension, UnitSystem::US));
        if (unit != "-") CHECK(description.find("[" + unit + " | ") != std::string::npos);
        std::string documented = leaf.pointer;
        if (const auto at = documented.find("/axles/"); at != std::string::npos)
            documented.replace(at + 7, 1, "i");
        CHECK(docs.find("`" + documented + "`") != std::string::npos);
    }
    // Every top-level key of the examples is in the schema.
    const nlohmann::json example = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    for (const auto& item : example.items()) CHECK(schema["properties"].contains(item.key()));
}

// ------------------------------------------------------------------------------------------
// The real CLI: validate, run, convert

#ifdef FR9DOF_CLI_PATH

namespace {

using fr9dof::test::run_cli_captured;

struct BadInput {
    const char* file;                   // in tests/data/bad_inputs/
    int code;                           // 65, or 66 for a missing file
    std::vector<std::string> messages;  // each must appear in stderr
};

// clang-format off
const std::vector<BadInput> kBadInputTable = {
    // --- JSON: numbers
    {"nan_number.json", 65, {"nan_number.json:20:13: 'NaN' is not a number: non-finite values are not allowed"}},
    {"infinity.json", 65, {"infinity.json:21:20: 'Infinity' is not a number"}},
    {"overflow_number.json", 65, {"overflow_number.json:22:21: number 1e999 is out of range: values must be finite"}},
    {"negative_mass.json", 65, {"negative_mass.json: /car_body/mass: value -1102 must be > 0"}},
    {"zero_inertia.json", 65, {"zero_inertia.json: /car_body/roll_inertia: value 0 must be > 0"}},
    {"negative_inertia.json", 65, {"negative_inertia.json: /bolster/yaw_inertia: value -5 must be >= 0"}},
    {"negative_stiffness.json", 65, {"negative_stiffness.json: /front_suspension/lateral_stiffness: value -1 must be >= 0"}},
    {"negative_damping.json", 65, {"negative_damping.json: /rear_suspension/vertical_damping: value -3035 must be >= 0"}},
    {"zero_gauge.json", 65, {"zero_gauge.json: /truck_geometry/semi_gauge: value 0 must be > 0"}},
    {"zero_wheel_radius.json", 65, {"zero_wheel_radius.json: /wheelset/rolling_radius: value 0 must be > 0"}},
    {"contact_angle.json", 65, {"contact_angle.json: /wheel_rail/axles/0/initial_contact_angle: value 2 must be a contact angle below pi/2 rad"}},
    {"product_of_inertia.json", 65, {"product_of_inertia.json: /car_body/product_of_inertia: value 100000 must satisfy XIC23^2 < XIC2 * XIC3"}},
    {"negative_track.json", 65, {"negative_track.json: /track/alignment_constant: value -1.104e-07 must be >= 0"}},
    // --- JSON: speeds
    {"implausible_speed.json", 65, {"implausible_speed.json: /speeds/1: speed 1e+300 ft/s is outside the plausible range 0.0328084 .. 3280.84 ft/s (0.01 .. 1000 m/s)"}},
    {"zero_speed.json", 65, {"zero_speed.json: /speeds/0: value 0 must be > 0"}},
    {"negative_speed_range.json", 65, {"negative_speed_range.json: /speeds/from: value -10 must be > 0"}},
    {"zero_speed_step.json", 65, {"zero_speed_step.json: /speeds/step: value 0 must not be 0: the speed range would never end"}},
    {"never_ending_speeds.json", 65, {"never_ending_speeds.json: /speeds/step: value -10 must be > 0 for a range from 40 up to 80: the speed range would never end"}},
    {"too_many_speeds.json", 65, {"too_many_speeds.json: /speeds/step: value 1 gives 1000000 speeds from 1 to 1000000, more than the limit of 10000"}},
    {"empty_speed_list.json", 65, {"empty_speed_list.json: /speeds: the list of speeds is empty"}},
    // --- JSON: grids
    {"empty_grid_list.json", 65, {"empty_grid_list.json: /frequency_grid/f_hz: the frequency grid is empty"}},
    {"reversed_grid.json", 65, {"reversed_grid.json: /frequency_grid/fstop_hz: value 0.1 must be > the start frequency 20"}},
    {"nonpositive_grid.json", 65, {"nonpositive_grid.json: /frequency_grid/from_hz: value 0 must be > 0"}},
    {"decreasing_grid_list.json", 65, {"decreasing_grid_list.json: /frequency_grid/f_hz/1: value 0.5 must be > the previous frequency 1"}},
    {"too_many_frequencies.json", 65, {"too_many_frequencies.json: /frequency_grid/points: value 1000000 is more than the limit of 100000 frequencies"}},
    {"fr9dof_grid_too_dense.json", 65, {"fr9dof_grid_too_dense.json: /frequency_grid/points_per_decade: value 10000000 gives about 36020602 frequencies from 0.1 to 20 Hz, more than the limit of 100000"}},
    {"unknown_grid_kind.json", 65, {"unknown_grid_kind.json: /frequency_grid/kind: 'lin' is not a grid kind: use \"fr9dof\", \"log\", \"linear\" or \"list\" (did you mean 'log'?)"}},
    // --- JSON: structure
    {"string_number.json", 65, {"string_number.json: /car_body/mass: expected a number [slug], got the string \"1102\""}},
    {"bool_number.json", 65, {"bool_number.json: /wheelset/mass: expected a number [slug], got true"}},
    {"wrong_type_group.json", 65, {"wrong_type_group.json: /creep: expected an object, got an array"}},
    {"unknown_key.json", 65, {"unknown_key.json: /car_body/masss: unknown key 'masss' (did you mean 'mass'?)",
                              "unknown_key.json: /car_body/mass: missing parameter (XMC: mass of the car body [slug]): physical parameters have no defaults"}},
    {"unknown_top_key.json", 65, {"unknown_top_key.json: /speed: unknown key 'speed' (did you mean 'speeds'?)",
                                  "unknown_top_key.json: /speeds: missing"}},
    {"duplicate_key.json", 65, {"duplicate_key.json: /car_body/mass: duplicate key: the key appears more than once in its object"}},
    {"missing_parameter.json", 65, {"missing_parameter.json: /truck_geometry/semi_gauge: missing parameter (A: semi-distance between wheel contact points [ft]): physical parameters have no defaults"}},
    {"missing_unit_system.json", 65, {"missing_unit_system.json: /unit_system: missing: every config states its units"}},
    {"bad_unit_system.json", 65, {"bad_unit_system.json: /unit_system: 'metric' is not a unit system: use \"US\" (slug, ft, lb, s, rad) or \"SI\" (kg, m, N, s, rad)"}},
    {"wrong_axle_count.json", 65, {"wrong_axle_count.json: /wheel_rail/axles: expected 4 elements (one per axle, front to rear), got 3"}},
    {"bad_formulation.json", 65, {"bad_formulation.json: /formulation: 'fr9dofx' is not a formulation: use \"fr9dof\" or \"corrected\" (did you mean 'fr9dof'?)"}},
    {"bad_correction.json", 65, {"bad_correction.json: /corrections/symetric_mass: unknown key 'symetric_mass' (did you mean 'symmetric_mass'?)"}},
    {"multiple_errors.json", 65, {"multiple_errors.json: /truck_geometry/semi_gauge: expected a number [ft], got the string \"wide\"",
                                  "multiple_errors.json: /car_body/mass: value -1 must be > 0",
                                  "multiple_errors.json: /speeds/1: value -40 must be > 0"}},
    // --- JSON: text
    {"truncated.json", 65, {"truncated.json:44:19: unexpected end of file (is the file truncated?)"}},
    {"non_utf8.json", 65, {"non_utf8.json:3:32: invalid UTF-8 byte 0xff: a config must be UTF-8 text"}},
    {"not_an_object.json", 65, {"not_an_object.json: a config must be a JSON object, got an array"}},
    {"empty.json", 65, {"empty.json: the file is empty: expected a JSON object"}},
    {"trailing_garbage.json", 65, {"trailing_garbage.json:109:1: 'x' is not a JSON value"}},
    {"comment_in_json.json", 65, {"comment_in_json.json:3:3: comments are not allowed in a JSON config"}},
    {"no_such_config.json", 66, {"no_such_config.json: cannot open: no such file or directory"}},
    // --- decks
    {"deck_garbage_token.deck", 65, {"deck_garbage_token.deck:7:13: card 7 (XMS, XIS2): 'abc' is not a number (XIS2: moment of inertia of the sideframe in yaw [slug ft^2])"}},
    {"deck_garbage_exponent.deck", 65, {"deck_garbage_exponent.deck:3:1: card 3 (AX, APHI, OMGC, OMGS): '1.104E-0.7' is not a number (AX:"}},
    {"deck_too_few_cards.deck", 65, {"deck_too_few_cards.deck:12:68: end of file: cards 13 to 19 are missing (the first one is card 13 (GAM3, BDEL3, DELO3, ALAM13)): an FR9DOF deck has 19 cards"}},
    {"deck_too_few_values.deck", 65, {"deck_too_few_values.deck:25:39: end of file: cards 18 to 19 are missing",
                                      "deck_too_few_values.deck: note: card 7 (XMS, XIS2) starts on line 7 and takes values from line 8"}},
    {"deck_empty.deck", 65, {"deck_empty.deck:1:1: the file is empty: an FR9DOF deck has 19 cards"}},
    {"deck_bad_repeat_zero.deck", 65, {"deck_bad_repeat_zero.deck:11:1: card 11 (GAM1, BDEL1, DELO1, ALAM11): '0*0.05': bad repeat count '0' (r*c needs a whole number r >= 1)"}},
    {"deck_bad_repeat_real.deck", 65, {"deck_bad_repeat_real.deck:11:1: card 11 (GAM1, BDEL1, DELO1, ALAM11): '2.5*0.05': bad repeat count '2.5'"}},
    {"deck_bad_repeat_sign.deck", 65, {"deck_bad_repeat_sign.deck:11:1: card 11 (GAM1, BDEL1, DELO1, ALAM11): '-2*0.05': bad repeat count '-2'"}},
    {"deck_null_repeat.deck", 65, {"deck_null_repeat.deck:11:1: card 11 (GAM1, BDEL1, DELO1, ALAM11): '2*' gives 2 null values: fr9dof needs every value"}},
    {"deck_null_value.deck", 65, {"deck_null_value.deck:5:6: card 5 (XMW, XIW1, XIW2): null value (nothing before this comma) for XIW1: fr9dof needs every value"}},
    {"deck_early_slash.deck", 65, {"deck_early_slash.deck:5:11: card 5 (XMW, XIW1, XIW2): '/' ends the card before XIW2: fr9dof needs every value"}},
    {"deck_nan.deck", 65, {"deck_nan.deck:8:6: card 8 (XMC, XIC2, XIC3, XIC23): 'NaN' is not a finite number: values must be finite (XIC2:"}},
    {"deck_out_of_range.deck", 65, {"deck_out_of_range.deck:5:11: card 5 (XMW, XIW1, XIW2): '448.5e999' is out of the range of a double (XIW2:"}},
    {"deck_negative_stiffness.deck", 65, {"deck_negative_stiffness.deck:16:37: card 16 (DYF, DXF, XKYF, XKXF): XKXF value -24000 must be >= 0"}},
    {"deck_negative_damping.deck", 65, {"deck_negative_damping.deck:19:1: card 19 (DTCPR, DTWR, XKTCPR, XKTWR): DTCPR value -2220 must be >= 0"}},
    {"deck_zero_mass.deck", 65, {"deck_zero_mass.deck:6:1: card 6 (XMB, XIB2, XIB3): XMB value 0 must be > 0"}},
    {"deck_zero_gauge_radius.deck", 65, {"deck_zero_gauge_radius.deck:9:14: card 9 (TL, D, RO, A): A value 0 must be > 0",
                                         "deck_zero_gauge_radius.deck:9:12: card 9 (TL, D, RO, A): RO value 0 must be > 0"}},
    {"deck_implausible_speed.deck", 65, {"deck_implausible_speed.deck:1:4: card 1 (IVO, IVF, IDV): IVF speed 1000000 ft/s is outside the plausible range 0.0328084 .. 3280.84 ft/s (0.01 .. 1000 m/s)"}},
    {"deck_zero_speed.deck", 65, {"deck_zero_speed.deck:1:1: card 1 (IVO, IVF, IDV): IVO value 0 must be > 0"}},
    {"deck_zero_speed_step.deck", 65, {"deck_zero_speed_step.deck:1:7: card 1 (IVO, IVF, IDV): IDV value 0 must not be 0: the speed range would never end"}},
    {"deck_never_ending_speeds.deck", 65, {"deck_never_ending_speeds.deck:1:7: card 1 (IVO, IVF, IDV): IDV value -10 must be > 0 for a range from 40 up to 80"}},
    {"deck_too_many_speeds.deck", 65, {"deck_too_many_speeds.deck:1:10: card 1 (IVO, IVF, IDV): IDV value 1 gives 100000 speeds from 1 to 100000, more than the limit of 10000"}},
    {"deck_reversed_grid.deck", 65, {"deck_reversed_grid.deck:2:7: card 2 (FSTART, FSTEP, FSTOP): FSTOP value 0.1 must be > the start frequency 20"}},
    {"deck_fractional_fstep.deck", 65, {"deck_fractional_fstep.deck:2:5: card 2 (FSTART, FSTEP, FSTOP): FSTEP value 40.5 must be a whole number >= 1"}},
    {"deck_too_many_frequencies.deck", 65, {"deck_too_many_frequencies.deck:2:5: card 2 (FSTART, FSTEP, FSTOP): FSTEP value 1000000 gives about 3602062 frequencies from 0.1 to 20 Hz, more than the limit of 100000"}},
    {"deck_non_utf8.deck", 65, {"deck_non_utf8.deck:4:20: invalid UTF-8 byte 0xe9: a deck must be text (ASCII or UTF-8)"}},
    {"deck_control_char.deck", 65, {"deck_control_char.deck:5:15: control character 0x00: a deck must be text"}},
    {"deck_bad_directive.deck", 65, {"deck_bad_directive.deck:26:3: unknown directive 'FR9DOF-AXLE-LAYUOT' (did you mean 'FR9DOF-AXLE-LAYOUT'?)"}},
    {"deck_bad_directive_value.deck", 65, {"deck_bad_directive_value.deck:26:3: directive FR9DOF-FORMULATION needs FR9DOF or CORRECTED, got 'FR9DOG' (did you mean 'FR9DOF'?)"}},
    {"deck_blank_label.deck", 65, {"deck_blank_label.deck:5:1: card 5 (XMW, XIW1, XIW2): 'EXAMPLE' is not a number (XMW: mass of the wheelset [slug]); the label card, line 4, is blank: FR9DOF takes the line after card 3 as the label"}},
    {"no_such_deck.deck", 66, {"no_such_deck.deck: cannot open: no such file or directory"}},
    // --- messages quote the value as written, in the config's units (issue 11 item 13)
    {"overflow_conversion.json", 65, {"overflow_conversion.json: /car_body/mass: value 1e308 slug overflows the conversion to SI units (kg): the result is not a finite number"}},
    {"underflow_number.json", 65, {"underflow_number.json: /car_body/mass: value 1e-400 must be > 0"}},
    // --- issue 23: a parameter beyond any car and a body point on no car, located in validate
    {"extreme_cg_height.json", 65, {"extreme_cg_height.json: /car_body/cg_height: value 1e300 is beyond any car: its magnitude in SI units must not exceed 1e30"}},
    {"ride_far_body_point.json", 65, {"ride_far_body_point.json: /ride/body_points/1/distance_ahead: value 1e154 ft is farther than 3.28084e+06 ft (1000 km) from the body c.g."}},
    {"deck_cr_only_zero_mass.deck", 65, {"deck_cr_only_zero_mass.deck:6:1: card 6 (XMB, XIB2, XIB3): XMB value 0 must be > 0"}},
    {"sweep_negative_speed.json", 65, {"sweep_negative_speed.json: /sweep/speeds/1: value -40 ft/s must be > 0"}},
    {"sweep_implausible_speed.json", 65, {"sweep_implausible_speed.json: /sweep/speeds/1: speed 5000 ft/s is outside the plausible range 0.0328084 .. 3280.84 ft/s (0.01 .. 1000 m/s)"}},
    {"sweep_overflow_value.json", 65, {"sweep_overflow_value.json: /sweep/parameters/car_body~1mass/values/1: value 1e+308 slug overflows the conversion to SI units (kg): the result is not a finite number"}},
    {"sweep_too_many_cases.json", 65, {"sweep_too_many_cases.json: /sweep: 2 speeds x car_body/mass (10000000 values) = 20000000 cases, more than the limit of 10000000"}},
    {"sweep_too_many_cases_float_count.json", 65, {"sweep_too_many_cases_float_count.json: /sweep: 1 speeds x car_body/mass (10000000 values) x car_body/yaw_inertia (2 values) = 20000000 cases, more than the limit of 10000000"}},
};
// clang-format on

}  // namespace

TEST_CASE("validate: the examples are fine", "[cli_input][cli]") {
    TempDir tmp;
    const auto r =
        run_cli_captured({"validate", (kExamples / "hopper.json").string(),
                 (kExamples / "hopper.deck").string(), (kExamples / "hopper_si.json").string()},
                tmp.path());
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("hopper.json: ok (1 speeds, 146 frequencies, formulation fr9dof)\n") !=
          std::string::npos);
    CHECK(r.out.find("hopper.deck: ok (1 speeds, 146 frequencies, formulation fr9dof, deck "
                     "layout per_axle)\n") != std::string::npos);
    CHECK(r.out.find("hopper_si.json: ok (1 speeds, 146 frequencies, formulation fr9dof)\n") !=
          std::string::npos);
}

TEST_CASE("bad inputs: a located message, the exit code and no output",
          "[cli_input][cli][bad_inputs]") {
    REQUIRE(kBadInputTable.size() >= 40);
    for (const auto& c : kBadInputTable) {
        DYNAMIC_SECTION(c.file) {
            const fs::path file = kBadInputs / c.file;
            if (c.code == 65) REQUIRE(fs::exists(file));
            TempDir tmp;
            const fs::path outdir = tmp.path() / "out";
            for (const std::string command : {"validate", "run"}) {
                INFO(command << " " << file);
                std::vector<std::string> args = {command, file.string()};
                if (command == "run") args.insert(args.end(), {"-o", outdir.string()});
                const auto r = run_cli_captured(args, tmp.path());
                INFO(r.err);
                CHECK(r.code == c.code);
                for (const auto& m : c.messages)
                    CHECK(r.err.find("fr9dof: " + kBadInputs.string() + "/" + m) !=
                          std::string::npos);
                // Each message is one located line: "fr9dof: FILE...: message", lower case, no
                // final period.
                std::istringstream lines(r.err);
                for (std::string l; std::getline(lines, l);) {
                    CHECK(l.rfind("fr9dof: ", 0) == 0);
                    CHECK(l.back() != '.');
                }
                CHECK(r.out.empty());
                CHECK_FALSE(fs::exists(outdir));
            }
        }
    }
}

TEST_CASE("validate: all files are checked, 65 wins over 66", "[cli_input][cli]") {
    TempDir tmp;
    const auto r = run_cli_captured(
        {"validate", (kBadInputs / "no_such_config.json").string(),
         (kExamples / "hopper.json").string(), (kBadInputs / "negative_mass.json").string()},
        tmp.path());
    CHECK(r.code == 65);
    CHECK(r.out.find("hopper.json: ok (") != std::string::npos);
    CHECK(r.err.find("no_such_config.json: cannot open") != std::string::npos);
    CHECK(r.err.find("negative_mass.json: /car_body/mass: value -1102 must be > 0") !=
          std::string::npos);
}

TEST_CASE("validate: warnings do not fail", "[cli_input][cli]") {
    TempDir tmp;
    nlohmann::json us = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    us["car_body"]["mass"] = 16082;
    const fs::path file = tmp.path() / "kg.json";
    write_text(file, us.dump(2));
    const auto r = run_cli_captured({"validate", file.string()}, tmp.path());
    CHECK(r.code == 0);
    CHECK(r.err.find("fr9dof: warning: " + file.string() +
                     ": /car_body/mass: XMC = 16082 slug looks like a value in SI units") !=
          std::string::npos);
}

TEST_CASE("convert: deck to JSON and back through the CLI", "[cli_input][cli][convert]") {
    TempDir tmp;
    const fs::path json = tmp.path() / "car.json", deck = tmp.path() / "car.deck",
                   si = tmp.path() / "car_si.json";
    CHECK(run_cli_captured({"convert", (kExamples / "hopper.deck").string(), "-o", json.string()}, tmp.path())
              .code == 0);
    CHECK(run_cli_captured({"convert", json.string(), "-o", si.string(), "--unit-system", "SI"}, tmp.path())
              .code == 0);
    CHECK(run_cli_captured({"convert", si.string(), "-o", deck.string()}, tmp.path()).code == 0);
    CHECK(read_text(deck) == read_text(kExamples / "hopper.deck"));
    nlohmann::json si_example = nlohmann::json::parse(read_text(kExamples / "hopper_si.json"));
    si_example.erase("$schema");
    CHECK(nlohmann::json::parse(read_text(si)) == si_example);

    SECTION("never over the input") {
        const std::string before = read_text(json);
        const auto r = run_cli_captured({"convert", json.string(), "-o", json.string()}, tmp.path());
        CHECK(r.code == 64);
        CHECK(r.err.find("refusing to overwrite the input") != std::string::npos);
        CHECK(read_text(json) == before);
    }
    SECTION("a study that does not fit a deck") {
        nlohmann::json j = nlohmann::json::parse(read_text(json));
        j["frequency_grid"] = {{"kind", "list"}, {"f_hz", {1, 2, 3}}};
        write_text(json, j.dump());
        const fs::path out = tmp.path() / "list.deck";
        const auto r = run_cli_captured({"convert", json.string(), "-o", out.string()}, tmp.path());
        CHECK(r.code == 65);
        CHECK(r.err.find("a \"list\" frequency grid cannot be written to a deck") !=
              std::string::npos);
        CHECK_FALSE(fs::exists(out));
    }
    SECTION("a bad input writes nothing") {
        const fs::path out = tmp.path() / "bad.json";
        const auto r = run_cli_captured(
            {"convert", (kBadInputs / "deck_nan.deck").string(), "-o", out.string()}, tmp.path());
        CHECK(r.code == 65);
        CHECK_FALSE(fs::exists(out));
    }
}

#endif  // FR9DOF_CLI_PATH
