#include <catch2/catch.hpp>
#include <cmath>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::within_rel;

TEST_CASE("FR9DOF grid: one decade at FSTEP points, then half steps, first point above FSTOP", "[grid]") {
    const auto f = fr9dof_grid(0.1, 40, 20.0);
    REQUIRE(f.size() == 146);
    CHECK(f.front() == 0.1);
    CHECK(within_rel(f[40], 1.0, 1e-13, 0.0));
    CHECK(within_rel(f[41] / f[40], std::pow(10.0, 0.5 / 40), 1e-13, 0.0));
    CHECK(f[144] <= 20.0);
    CHECK(f[145] > 20.0);
    CHECK(within_rel(f.back(), std::pow(10.0, 105.0 / 80.0), 1e-12, 0.0));  // 20.535 Hz
    // the first decade is always complete, as in the listing
    CHECK(fr9dof_grid(0.1, 10, 0.3).size() == 11);
}

TEST_CASE("grids reject bad arguments with the field and rule", "[grid][validation]") {
    CHECK_THROWS_AS(fr9dof_grid(0.0, 40, 20), InvalidParameter);
    CHECK_THROWS_AS(fr9dof_grid(1.0, 0, 20), InvalidParameter);
    CHECK_THROWS_AS(fr9dof_grid(1.0, 40, 0.5), InvalidParameter);
    CHECK_THROWS_AS(fr9dof_grid(0.1, 40, 20, 100), InvalidParameter);
    CHECK_THROWS_AS(log_grid(1, 0.5, 10), InvalidParameter);
    CHECK_THROWS_AS(linear_grid(1, 2, 1), InvalidParameter);
    CHECK_THROWS_AS(validate_grid({1.0, 1.0}), InvalidParameter);
    CHECK_THROWS_AS(validate_grid({1.0, std::nan("")}), InvalidParameter);
    try {
        fr9dof_grid(-1.0, 40, 20);
        FAIL("no exception");
    } catch (const InvalidParameter& e) {
        REQUIRE(e.problems().size() == 1);
        CHECK(e.problems()[0].field == "frequency_grid/fstart_hz");
        CHECK(e.problems()[0].rule == "must be > 0");
    }
    const auto lg = log_grid(0.1, 10, 3);
    CHECK(within_rel(lg[1], 1.0, 1e-14, 0.0));
    const auto ln = linear_grid(1, 3, 3);
    CHECK(ln[1] == 2.0);
}
