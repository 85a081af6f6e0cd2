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
    // The inverse is owned by the core as well: within 1 ulp of 1 / factor for every entry,
    // and 1 exactly in SI.
    for (int i = 0; i < kDofs; ++i)
        for (int j = 0; j < kDofs; ++j) {
            INFO("entry (" << i << ", " << j << ")");
            CHECK(within_rel(matrix_entry_from_si_multiplier(i, j, UnitSystem::US) *
                                 matrix_entry_si_factor(i, j, UnitSystem::US),
                             1.0, 2.3e-16, 0.0));
            CHECK(matrix_entry_from_si_multiplier(i, j, UnitSystem::SI) == 1.0);
        }
    CHECK(within_rel(matrix_entry_from_si_multiplier(0, 0, UnitSystem::US), us::foot_m / us::pound_force_N, 1e-15, 0.0));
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

TEST_CASE("the library's option and parameter checks: gravity, NaN guards, a parameter "
          "beyond any car",
          "[vehicle][options]") {
    // Issue 23: the library accepted band_cutoff_warning NaN and ill_conditioned_rcond -1;
    // cg_height 1e300 failed at run time unlocated ("did not converge at V = 12.192 m/s").
    // (It accepted Formulation(42) too; the formulation is no longer stored but derived from
    // the corrections, formulation_of(), so no such value can be given.)
    ModelOptions mo;
    mo.gravity = -9.81;
    REQUIRE(mo.problems().size() == 1);
    CHECK(mo.problems()[0].field == "gravity");
    CHECK(mo.problems()[0].value == -9.81);
    CHECK_THROWS_AS(build_model(sample_hopper_car(), 10.0, mo), InvalidParameter);
    AnalysisOptions ao;
    ao.band_cutoff_warning = std::numeric_limits<double>::quiet_NaN();
    ao.ill_conditioned_rcond = -1;
    ao.model.gravity = std::numeric_limits<double>::quiet_NaN();
    const auto p = ao.problems();
    REQUIRE(p.size() == 3);
    CHECK(p[0].field == "band_cutoff_warning");
    CHECK(p[1].field == "ill_conditioned_rcond");
    CHECK(p[2].field == "model.gravity");
    CHECK_THROWS_AS(analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()), 10.0,
                                  log_grid(0.5, 5, 10), ao),
                    InvalidParameter);
    VehicleParams car = sample_hopper_car();
    car.cg_height = 1e300;
    auto q = car.problems();
    REQUIRE(q.size() == 1);
    CHECK(q[0].field == "car_body/cg_height");
    CHECK_THAT(q[0].rule, Catch::Contains("must not exceed 1e30"));
    car.cg_height = 1e29;  // within the bound: accepted, and the model builds finite
    CHECK(car.problems().empty());
    const VehicleModel m = build_model(car, 10.0, ModelOptions{});
    for (int i = 0; i < kDofs; ++i)
        for (int j = 0; j < kDofs; ++j) CHECK(std::isfinite(m.mass(i, j)));
}
