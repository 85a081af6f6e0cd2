// Invariants of the model that follow from the physics, independent of the sample run.
#include <catch2/catch.hpp>
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::IsCloseTo;
using fr9dof::test::within_rel;

namespace {
const double kV = 40 * us::foot_m;  // sample speed [m/s]

Vector9c rigid_translation() {
    Vector9c t = Vector9c::Zero();
    t(0) = t(3) = t(6) = 1.0;  // both trucks and the car body shifted laterally by 1 m
    return t;
}
}  // namespace

TEST_CASE("corrected mass matrix is symmetric, fr9dof's is not (D1)", "[properties][mass]") {
    const auto c = build_model(sample_hopper_car(), kV, ModelOptions::for_formulation(Formulation::corrected));
    CHECK((as_eigen(c.mass) - as_eigen(c.mass).transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(c.mass(8, 6) > 0);
    const auto f = build_model(sample_hopper_car(), kV, ModelOptions::for_formulation(Formulation::fr9dof));
    CHECK(f.mass(8, 6) == 0.0);                   // FR9DOF: M(9,7) = M(7,8) = MB (L2 - L3) = 0
    CHECK(within_rel(f.mass(6, 8), c.mass(8, 6), 1e-15, 0.0));
    // M positive definite (Cholesky succeeds)
    Eigen::LLT<Eigen::Matrix<double, 9, 9>> llt(as_eigen(c.mass));
    CHECK(llt.info() == Eigen::Success);
}

TEST_CASE("stiffness and damping of the suspension part are symmetric", "[properties][symmetry]") {
    // With creep and gravity removed, K and C are those of springs and dampers: symmetric.
    VehicleParams p = sample_hopper_car();
    p.creep = {0, 0, 0, 0};
    for (auto& a : p.axles) a = {0, 0, 0, 0};
    p.wheelset_axle_inertia = 0;  // no gyroscopic coupling
    ModelOptions o = ModelOptions::for_formulation(Formulation::corrected);
    o.gravity = 1e-30;            // no gravitational stiffness
    const auto m = build_model(p, kV, o);
    CHECK_THAT(Eigen::MatrixXd(as_eigen(m.stiffness)), IsCloseTo(Eigen::MatrixXd(as_eigen(m.stiffness).transpose()), 1e-9, 0.0));
    CHECK_THAT(Eigen::MatrixXd(as_eigen(m.damping)), IsCloseTo(Eigen::MatrixXd(as_eigen(m.damping).transpose()), 1e-12, 0.0));
}

TEST_CASE("low frequency alignment: the car follows the track as a rigid body", "[properties][limits]") {
    // A uniform lateral shift of the track shifts the whole car (quasi-static limit w -> 0):
    // K t = -B_a0 * 1 with FR9DOF's sign of u_a. The fr9dof formulation breaks it through
    // the trailing wheelsets' yaw lever (D2): its truck yaws under a uniform shift.
    const double f = 1e-8;  // [Hz]: phase terms w l / V and j w B_1 vanish with f
    const auto corrected = build_model(sample_hopper_car(), kV, ModelOptions::for_formulation(Formulation::corrected));
    const TransferPoint pc = TransferSolver(corrected).solve(f);
    CHECK_THAT(Eigen::VectorXcd(as_eigen(pc.alignment)), IsCloseTo(Eigen::VectorXcd(-as_eigen(rigid_translation())), 1e-5, 1e-6));

    const auto orig = build_model(sample_hopper_car(), kV, ModelOptions::for_formulation(Formulation::fr9dof));
    const TransferPoint po = TransferSolver(orig).solve(f);
    // truck yaw is clearly non-zero in FR9DOF's formulation
    CHECK(std::abs(po.alignment(1)) > 1e-3);
    CHECK(std::abs(pc.alignment(1)) < 1e-6);
}

TEST_CASE("high frequency: response tends to (-w^2 M)^-1 j w B_1 U", "[properties][limits]") {
    const auto m = build_model(sample_hopper_car(), kV, ModelOptions::for_formulation(Formulation::corrected));
    const TransferSolver s(m);
    const double f = 1e5;  // [Hz]
    const TransferPoint p = s.solve(f);
    for (TrackInput in : {TrackInput::alignment, TrackInput::crosslevel}) {
        const Vector9c b = input_vector(m, in, p.omega);
        const Eigen::Matrix<std::complex<double>, 9, 9> Z = (-p.omega * p.omega * as_eigen(m.mass)).cast<std::complex<double>>();
        const Vector9c asym = to_fixed(Z.partialPivLu().solve(as_eigen(b)));
        const Vector9c& x = in == TrackInput::alignment ? p.alignment : p.crosslevel;
        // relative error O(C / (w M)) ~ 1e-3 at 1e5 Hz
        CHECK_THAT(Eigen::VectorXcd(as_eigen(x)), IsCloseTo(Eigen::VectorXcd(as_eigen(asym)), 1e-2, 0.0));
    }
}

TEST_CASE("response PSDs are linear in the track constants", "[properties][linearity]") {
    const auto grid = fr9dof_grid(0.1, 10, 20);
    AnalysisOptions opt;
    opt.check_stability = false;
    TrackPsdParams t = sample_track();
    const SpeedResult a = analyse_speed(sample_hopper_car(), TrackSpectra(t), kV, grid, opt);
    t.alignment_constant *= 3.0;
    t.crosslevel_constant *= 0.25;
    const SpeedResult b = analyse_speed(sample_hopper_car(), TrackSpectra(t), kV, grid, opt);
    CHECK_THAT(Eigen::MatrixXd(as_eigen(b.alignment.psd)), IsCloseTo(Eigen::MatrixXd(3.0 * as_eigen(a.alignment.psd)), 1e-13, 0.0));
    CHECK_THAT(Eigen::MatrixXd(as_eigen(b.crosslevel.psd)), IsCloseTo(Eigen::MatrixXd(0.25 * as_eigen(a.crosslevel.psd)), 1e-13, 0.0));
    for (int q = 0; q < kSpectra; ++q) {
        CHECK(within_rel(b.alignment.rms[q], std::sqrt(3.0) * a.alignment.rms[q], 1e-12, 0.0));
        CHECK(within_rel(b.crosslevel.rms[q], 0.5 * a.crosslevel.rms[q], 1e-12, 0.0));
    }
}

TEST_CASE("speed enters the delays and the track spectra through w/V", "[properties][speed]") {
    const auto m1 = build_model(sample_hopper_car(), kV, ModelOptions{});
    const auto m2 = build_model(sample_hopper_car(), 2 * kV, ModelOptions{});
    // Velocity-independent input parts see the same delays at (w, V) and (2w, 2V).
    for (double w : {0.7, 5.0, 40.0}) {
        Eigen::VectorXcd d1 = as_eigen(input_vector(m1, TrackInput::crosslevel, w)) - std::complex<double>(0, w) *
                      (as_eigen(m1.crosslevel_rate).cast<std::complex<double>>() * Eigen::Vector4cd::Ones());
        (void)d1;
        const double ph1 = w * m1.axle_delay_distance[3] / m1.speed;
        const double ph2 = 2 * w * m2.axle_delay_distance[3] / m2.speed;
        CHECK(within_rel(ph1, ph2, 1e-15, 0.0));
    }
    // Creep damping scales as 1/V, gyroscopic terms as V: C(V) - C_suspension = a/V + b V.
    const auto m4 = build_model(sample_hopper_car(), 4 * kV, ModelOptions{});
    // C(1,1) = 4 F11 / V + 2 DXF
    const double c_susp = 2 * sample_hopper_car().front.lateral_damping;
    CHECK(within_rel((m1.damping(0, 0) - c_susp), 4 * (m4.damping(0, 0) - c_susp), 1e-12, 0.0));
    // Temporal track PSDs: V S(f, V) / (2 pi) = S_spatial(2 pi f / V).
    const auto t = sample_track();
    for (double f : {0.1, 1.0, 10.0})
        for (double V : {5.0, 20.0, 60.0}) {
            const double Om = 2 * M_PI * f / V;
            CHECK(within_rel(V * alignment_temporal_psd(t, V, f) / (2 * M_PI), alignment_spatial_psd(t, Om), 1e-12, 0.0));
            CHECK(within_rel(V * crosslevel_temporal_psd(t, V, f) / (2 * M_PI), crosslevel_spatial_psd(t, Om), 1e-12, 0.0));
        }
}

TEST_CASE("all corrections off is exactly the fr9dof formulation", "[properties][formulation]") {
    ModelOptions a = ModelOptions::for_formulation(Formulation::fr9dof);
    ModelOptions b = ModelOptions::for_formulation(Formulation::corrected);
    b.corrections = Corrections::for_formulation(Formulation::fr9dof);
    const auto ma = build_model(sample_hopper_car(), kV, a);
    const auto mb = build_model(sample_hopper_car(), kV, b);
    CHECK(ma.mass == mb.mass);
    CHECK(ma.damping == mb.damping);
    CHECK(ma.stiffness == mb.stiffness);
    CHECK(ma.alignment_constant == mb.alignment_constant);
    CHECK(ma.crosslevel_rate == mb.crosslevel_rate);
    // Each correction alone changes what it names: D1 only M(9,7).
    ModelOptions c = a;
    c.corrections.symmetric_mass = true;
    const auto mc = build_model(sample_hopper_car(), kV, c);
    Eigen::Matrix<double, 9, 9> diff = as_eigen(mc.mass) - as_eigen(ma.mass);
    CHECK(diff(8, 6) != 0.0);
    diff(8, 6) = 0;
    CHECK(diff.cwiseAbs().maxCoeff() == 0.0);
    CHECK(mc.stiffness == ma.stiffness);
}

TEST_CASE("a singular system is reported with its frequency, not returned as numbers", "[properties][singular]") {
    // Remove every restoring and dissipative term on the car body yaw: with K = C = 0 in
    // that row and column, Z(0) is singular (w = 0 exactly).
    VehicleModel m = build_model(sample_hopper_car(), kV, ModelOptions{});
    m.stiffness.setZero();
    m.damping.setZero();
    const TransferSolver s(m);
    const TransferPoint p = s.solve(0.0);
    CHECK(p.singular);
    CHECK(as_eigen(p.alignment).cwiseAbs().maxCoeff() == 0.0);
    CHECK(!s.solve(1.0).singular);
}
