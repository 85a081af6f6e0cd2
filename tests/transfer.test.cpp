// The transfer solver against closed forms, and its promise of no heap allocation.
#include <catch2/catch.hpp>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

// Count heap allocations made by this test binary (global replacement). Sanitizer builds
// keep their own operator new (ASan reports a mismatch otherwise): the count test is
// compiled only without them.
#if defined(__SANITIZE_ADDRESS__)
#define FR9DOF_COUNT_ALLOCATIONS 0
#else
#define FR9DOF_COUNT_ALLOCATIONS 1
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

using namespace fr9dof;
using fr9dof::test::within_rel;

namespace {
// Nine uncoupled oscillators m_i x'' + c_i x' + k_i x = b_i(w) U: closed-form transfer.
VehicleModel diagonal_model() {
    VehicleModel m = build_model(sample_hopper_car(), 10.0, ModelOptions{});
    m.mass.setZero();
    m.damping.setZero();
    m.stiffness.setZero();
    for (int i = 0; i < 9; ++i) {
        m.mass(i, i) = 1.0 + i;
        m.damping(i, i) = 0.3 + 0.1 * i;
        m.stiffness(i, i) = 50.0 * (i + 1);
    }
    m.alignment_constant.setZero();
    m.alignment_rate.setZero();
    m.crosslevel_constant.setZero();
    m.crosslevel_rate.setZero();
    m.alignment_constant(0, 6) = 2.0;  // DOF 1 driven by wheelset 4 (columns 7, 8)
    m.alignment_rate(4, 2) = 0.5;      // DOF 5 driven by the rate of wheelset 2
    m.crosslevel_constant(8, 2) = 3.0; // DOF 9 driven by wheelset 3
    return m;
}
}  // namespace

TEST_CASE("transfer of uncoupled oscillators with delays: closed form", "[transfer][analytic]") {
    const VehicleModel m = diagonal_model();
    const TransferSolver s(m);
    for (double f : {0.05, 0.7, 1.3, 4.0}) {
        const TransferPoint p = s.solve(f);
        const double w = 2 * M_PI * f;
        REQUIRE(within_rel(p.omega, w, 1e-15, 0.0));
        auto h = [&](int i) {
            return 1.0 / std::complex<double>(m.stiffness(i, i) - w * w * m.mass(i, i), w * m.damping(i, i));
        };
        auto delay = [&](int axle) {  // corrected: exp(-j w l / V)
            return std::exp(std::complex<double>(0, -w * m.axle_delay_distance[axle] / m.speed));
        };
        CHECK(within_rel(p.alignment(0), h(0) * 2.0 * delay(3), 1e-13, 0.0));
        CHECK(within_rel(p.alignment(4), h(4) * std::complex<double>(0, w * 0.5) * delay(1), 1e-13, 0.0));
        CHECK(within_rel(p.crosslevel(8), h(8) * 3.0 * delay(2), 1e-13, 0.0));
        CHECK(std::abs(p.alignment(1)) == 0.0);
        CHECK(p.rcond > 1e-3);
    }
    // FR9DOF's formulation: w = 6.2832 f and an advance exp(+j w l/V) [D7, D9]
    VehicleModel o = m;
    o.options = ModelOptions::for_formulation(Formulation::fr9dof);
    const TransferPoint q = TransferSolver(o).solve(1.3);
    CHECK(q.omega == 6.2832 * 1.3);
    const double w = q.omega;
    const auto h0 = 1.0 / std::complex<double>(m.stiffness(0, 0) - w * w * m.mass(0, 0), w * m.damping(0, 0));
    CHECK(within_rel(q.alignment(0), h0 * 2.0 * std::exp(std::complex<double>(0, w * m.axle_delay_distance[3] / m.speed)), 1e-13, 0.0));
}

#if FR9DOF_COUNT_ALLOCATIONS
TEST_CASE("the frequency loop allocates nothing on the heap", "[transfer][memory]") {
    const VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    const TransferSolver s(m);
    const auto grid = fr9dof_grid(0.1, 40, 20);
    std::complex<double> sink = 0;
    const long before = g_allocations.load();
    for (double f : grid) {
        const TransferPoint p = s.solve(f);
        const QuantityVector qa = response_quantities(m, p.omega, p.alignment, TrackInput::alignment);
        const QuantityVector qc = response_quantities(m, p.omega, p.crosslevel, TrackInput::crosslevel);
        sink += qa(9) + qc(9);
    }
    const long after = g_allocations.load();
    CHECK(after - before == 0);
    CHECK(std::isfinite(sink.real()));
}
#endif
