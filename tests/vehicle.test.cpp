#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::within_rel;

TEST_CASE("parameter table: 55 unique fields, FR9DOF symbols, every field reachable", "[vehicle][fields]") {
    const auto& f = parameter_fields();
    CHECK(f.size() == 55);
    std::set<std::string_view> paths, symbols;
    VehicleParams p{};
    double v = 1.0;
    for (const auto& x : f) {
        paths.insert(x.path);
        symbols.insert(x.symbol);
        x.ref(p) = v;
        v += 1.0;
    }
    CHECK(paths.size() == 55);
    CHECK(symbols.size() == 55);
    // each field wrote to a distinct member: reading back gives the values in order
    v = 1.0;
    for (const auto& x : f) {
        CHECK(x.get(p) == v);
        v += 1.0;
    }
    CHECK(track_fields().size() == 4);
}

TEST_CASE("unit conversion: exact definitions and round trips", "[vehicle][units]") {
    CHECK(si_factor(Dimension::mass, UnitSystem::US) == us::pound_force_N / us::foot_m);
    CHECK(within_rel(si_factor(Dimension::mass, UnitSystem::US), 14.593902937, 1e-10, 0.0));
    const VehicleParams si = sample_hopper_car();
    const VehicleParams us_ = convert(si, UnitSystem::SI, UnitSystem::US);
    CHECK(within_rel(us_.car_body_mass, 1102.0, 1e-14, 0.0));
    CHECK(within_rel(us_.front.lateral_stiffness, 24000.0, 1e-14, 0.0));
    CHECK(within_rel(us_.creep.spin, 24.1, 1e-14, 0.0));
    const VehicleParams back = convert(us_, UnitSystem::US, UnitSystem::SI);
    for (const auto& x : parameter_fields())
        CHECK(within_rel(x.get(back), x.get(si), 1e-15, 1e-300));
    // K(1,1) [lb/ft], K(2,1) [lb], K(2,2) [lb ft/rad]
    CHECK(within_rel(matrix_entry_si_factor(0, 0, UnitSystem::US), us::pound_force_N / us::foot_m, 1e-15, 0.0));
    CHECK(within_rel(matrix_entry_si_factor(1, 0, UnitSystem::US), us::pound_force_N, 1e-15, 0.0));
    CHECK(within_rel(matrix_entry_si_factor(1, 1, UnitSystem::US), us::pound_force_N * us::foot_m, 1e-15, 0.0));
    CHECK(unit_label(Dimension::linear_stiffness, UnitSystem::US) == "lb/ft");
}

TEST_CASE("the same car in SI and US units gives the same physics", "[vehicle][units]") {
    // A car specified in US units, converted to SI through the one conversion table,
    // against the same car typed directly in SI: results equal to round-off.
    VehicleParams si = sample_hopper_car();
    si.car_body_mass = 16082.48;  // kg, typed in SI
    const VehicleParams us_ = convert(si, UnitSystem::SI, UnitSystem::US);
    const VehicleParams si2 = convert(us_, UnitSystem::US, UnitSystem::SI);
    AnalysisOptions opt;
    opt.check_stability = false;
    const auto grid = fr9dof_grid(0.1, 10, 20);
    const SpeedResult a = analyse_speed(si, TrackSpectra(sample_track()), 12.0, grid, opt);
    const SpeedResult b = analyse_speed(si2, TrackSpectra(sample_track()), 12.0, grid, opt);
    for (int q = 0; q < kSpectra; ++q) {
        CHECK(within_rel(a.alignment.rms[q], b.alignment.rms[q], 1e-12, 0.0));
        CHECK(within_rel(a.crosslevel.rms[q], b.crosslevel.rms[q], 1e-12, 0.0));
    }
}

TEST_CASE("validation reports every broken rule at once", "[vehicle][validation]") {
    VehicleParams p = sample_hopper_car();
    p.car_body_mass = -1;
    p.semi_gauge = 0;
    p.front.lateral_stiffness = -5;
    p.rear.warp_damping = std::nan("");
    p.wheel_radius = std::numeric_limits<double>::infinity();
    const auto probs = p.problems();
    REQUIRE(probs.size() == 5);
    std::set<std::string> fields;
    for (const auto& x : probs) fields.insert(x.field);
    CHECK(fields.count("car_body/mass") == 1);
    CHECK(fields.count("truck_geometry/semi_gauge") == 1);
    CHECK(fields.count("front_suspension/lateral_stiffness") == 1);
    CHECK(fields.count("rear_suspension/warp_damping") == 1);
    CHECK(fields.count("wheelset/rolling_radius") == 1);
    CHECK_THROWS_AS(p.validate(), InvalidParameter);
    CHECK_THROWS_AS(build_model(sample_hopper_car(), 0.0, ModelOptions{}), InvalidParameter);
    CHECK_THROWS_AS(build_model(sample_hopper_car(), -3.0, ModelOptions{}), InvalidParameter);
    CHECK_NOTHROW(sample_hopper_car().validate());
    TrackPsdParams t = sample_track();
    t.rolloff_frequency = 0;
    CHECK(t.problems().size() == 1);
}
