// Floating-point check: the analysis of the sample car, in both formulations, at a stable
// and an unstable speed, raises no invalid operation and no division by zero. Traps are
// enabled (glibc feenableexcept), so a NaN produced anywhere stops the test with SIGFPE,
// which Catch2 reports as a failure of this test case.
#include <catch2/catch.hpp>
#include <cfenv>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/stability.hpp"
#include "support/models.hpp"

using namespace fr9dof;

namespace {
struct TrapGuard {
    TrapGuard() {
        std::feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(FE_INVALID | FE_DIVBYZERO);
    }
    ~TrapGuard() {
        fedisableexcept(FE_INVALID | FE_DIVBYZERO);
        std::feclearexcept(FE_ALL_EXCEPT);
    }
};
}  // namespace

TEST_CASE("no invalid operation or division by zero in an analysis", "[fpe]") {
    const auto grid = fr9dof_grid(0.1, 40, 20.0);
    for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (double v_ft_s : {40.0, 150.0, 400.0}) {
            AnalysisOptions opt;
            opt.model = ModelOptions::for_formulation(form);
            SpeedResult r;
            {
                TrapGuard guard;
                r = analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()), v_ft_s * us::foot_m, grid,
                                  opt);
            }
            CHECK(std::fetestexcept(FE_INVALID | FE_DIVBYZERO) == 0);
            for (int q = 0; q < kSpectra; ++q) {
                CHECK(std::isfinite(r.alignment.rms[q]));
                CHECK(std::isfinite(r.crosslevel.rms[q]));
            }
        }
    }
}

TEST_CASE("a singular frequency raises no invalid operation or division by zero",
          "[fpe][singular]") {
    // Uncoupled oscillators whose Z(f0) has an exactly zero first column (w0^2 = k_1): the
    // kernel's lane for f0 meets a zero pivot while its neighbours in the block are regular.
    const double f0 = 1.25;
    const TransferSolver s(test::singular_oscillators(f0));
    const std::vector<double> f = {0.3, 0.5, 0.9, f0, 1.6, 2.0, 2.5, 3.0, 3.5, f0};
    std::vector<TransferPoint> out;
    {
        TrapGuard guard;
        out = s.solve(f);
    }
    CHECK(std::fetestexcept(FE_INVALID | FE_DIVBYZERO) == 0);
    CHECK(out[3].singular);
    CHECK(out[9].singular);
    CHECK_FALSE(out[4].singular);
}
