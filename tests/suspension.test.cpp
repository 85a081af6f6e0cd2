// Tests of include/fr9dof/suspension.hpp: the element deflections against the model's own
// suspension matrices (the energy identity, docs/model.md sec. 13.2).
#include "fr9dof/suspension.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"

namespace {
using namespace fr9dof;
using fr9dof::test::within_rel;

// The sample car with unequal roll coefficients on each truck, so that every term of the
// vertical springs (also the Gamma_1 - Gamma_2 yaw couplings) is non-zero.
VehicleParams unequal_gamma_car() {
    VehicleParams p = sample_hopper_car();
    p.axles[1].roll_coefficient *= 1.3;
    p.axles[3].roll_coefficient *= 0.7;
    return p;
}

// The suspension part of K (C): K is affine in the spring rates (the gravity term
// -2 H2 DELOF KYF of K(9,9) does not depend on KYF: DELOF = load/KYF), so halving every
// rate removes half of the suspension part: S = 2 (K(k) - K(k/2)).
Matrix9 suspension_part(const VehicleParams& p, const ModelOptions& opt, bool damping) {
    VehicleParams h = p;
    for (Suspension* s : {&h.front, &h.rear}) {
        if (damping) {
            s->lateral_damping /= 2; s->vertical_damping /= 2;
            s->centerplate_damping /= 2; s->warp_damping /= 2;
        } else {
            s->lateral_stiffness /= 2; s->vertical_stiffness /= 2;
            s->centerplate_stiffness /= 2; s->warp_stiffness /= 2;
        }
    }
    const VehicleModel a = build_model(p, 20.0, opt), b = build_model(h, 20.0, opt);
    Matrix9 s;
    for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 9; ++c)
            s(r, c) = damping ? 2 * (a.damping(r, c) - b.damping(r, c))
                              : 2 * (a.stiffness(r, c) - b.stiffness(r, c));
    return s;
}

}  // namespace

TEST_CASE("suspension energy identity: sum k_e a_e a_e^T is K's and C's suspension part",
          "[suspension]") {
    for (Formulation f : {Formulation::corrected, Formulation::fr9dof}) {
        const ModelOptions opt = ModelOptions::for_formulation(f);
        const VehicleParams p = unequal_gamma_car();
        const VehicleModel m = build_model(p, 20.0, opt);
        const auto elements = suspension_elements(m);
        REQUIRE(elements.size() == 12);
        for (bool damping : {false, true}) {
            INFO((damping ? "C" : "K") << " of the " << to_string(f) << " formulation");
            const Matrix9 S = suspension_part(p, opt, damping);
            Matrix9 E;  // the element energy
            for (const auto& e : elements) {
                const double k = damping ? e.damping : e.stiffness;
                for (int r = 0; r < 9; ++r)
                    for (int c = 0; c < 9; ++c)
                        E(r, c) += k * e.dof_coefficients(r) * e.dof_coefficients(c);
            }
            // FR9DOF's omissions, named: E minus them must be S term by term.
            Matrix9 omitted;
            int nonzero = 0;
            for (const auto& t : omitted_suspension_terms(
                     m, damping ? SuspensionMatrix::damping : SuspensionMatrix::stiffness)) {
                omitted(t.row, t.col) += t.value;
                if (t.value != 0) ++nonzero;
            }
            CHECK(nonzero == 10);  // 5 per truck with Gamma_1 != Gamma_2
            double scale = 0;
            for (double v : S.data) scale = std::max(scale, std::abs(v));
            for (int r = 0; r < 9; ++r)
                for (int c = 0; c < 9; ++c) {
                    INFO("entry (" << r + 1 << "," << c + 1 << ") 1-based");
                    CHECK(within_rel(S(r, c), E(r, c) - omitted(r, c), 0.0, 1e-12 * scale));
                }
            // The omitted terms are the lack of symmetry of FR9DOF's suspension part: K(1,9)
            // is missing, its twin K(9,1) holds the vertical springs' term.
            CHECK(within_rel(S(8, 0) - S(0, 8), omitted(0, 8), 1e-12, 0.0));
            CHECK(within_rel(S(8, 3) - S(3, 8), omitted(3, 8), 1e-12, 0.0));
        }
        // The input part of the vertical elements produces the model's roll-row input:
        // B0(9, j) = -sum_e k_e a_e(9) b_ej and B1(9, j) = -sum_e c_e a_e(9) b_ej.
        for (int c = 0; c < 8; ++c) {
            double bk = 0, bc = 0;
            for (const auto& e : elements) {
                bk -= e.stiffness * e.dof_coefficients(8) * e.alignment_coefficients(c);
                bc -= e.damping * e.dof_coefficients(8) * e.alignment_coefficients(c);
            }
            INFO("alignment column " << c + 1);
            CHECK(within_rel(bk, m.alignment_constant(8, c), 1e-13, 0.0));
            CHECK(within_rel(bc, m.alignment_rate(8, c), 1e-13, 0.0));
        }
        for (int c = 0; c < 4; ++c) {
            double bk = 0, bc = 0;
            for (const auto& e : elements) {
                bk -= e.stiffness * e.dof_coefficients(8) * e.crosslevel_coefficients(c);
                bc -= e.damping * e.dof_coefficients(8) * e.crosslevel_coefficients(c);
            }
            INFO("crosslevel column " << c + 1);
            CHECK(within_rel(bk, m.crosslevel_constant(8, c), 1e-13, 0.0));
            CHECK(within_rel(bc, m.crosslevel_rate(8, c), 1e-13, 0.0));
        }
    }
}

TEST_CASE("suspension deflection: DOF combination plus the delayed input part", "[suspension]") {
    const VehicleModel m = build_model(sample_hopper_car(), 20.0, ModelOptions{});
    const auto el = suspension_elements(m);
    Vector9c x;
    for (int k = 0; k < 9; ++k) x(k) = {0.1 * (k + 1), -0.05 * k};
    const double w = 7.0;
    const VehicleParams& p = m.params;
    // Rear vertical right: -D (phi_C - phi_SF), phi_SF with axles 3, 4 and the crosslevel
    // of axles 3, 4 delayed by exp(-j w l_i / V) (D9 corrected).
    const auto& e = el[9];
    REQUIRE(e.name == "rear_vertical_right");
    const double D = p.semi_sideframe_spacing, a = p.semi_gauge, L1 = p.semi_wheelbase;
    const double G3 = p.axles[2].roll_coefficient, G4 = p.axles[3].roll_coefficient;
    const std::complex<double> j(0, 1);
    const auto U = [&](int i) { return std::exp(-j * w * m.axle_delay_distance[i] / m.speed); };
    const std::complex<double> phi_sf_x =
        G3 / (2 * a) * (x(3) + L1 * x(4)) + G4 / (2 * a) * (x(3) - L1 * x(4));
    const auto expected_c = -D * (x(8) - phi_sf_x - 0.5 * (U(2) + U(3)));
    const auto expected_a = -D * (x(8) - phi_sf_x - G3 / (2 * a) * U(2) - G4 / (2 * a) * U(3));
    CHECK(within_rel(suspension_deflection(e, m, w, x, TrackInput::crosslevel), expected_c, 1e-14, 0));
    CHECK(within_rel(suspension_deflection(e, m, w, x, TrackInput::alignment), expected_a, 1e-14, 0));
    // Front lateral: x_TF - x_C - CLF th_C - HCG phi_C, no input part.
    CHECK(within_rel(suspension_deflection(el[0], m, w, x, TrackInput::crosslevel),
                     x(0) - x(6) - p.front_truck_distance * x(7) - p.cg_height * x(8), 1e-14, 0));
    CHECK(within_rel(suspension_deflection(el[4], m, w, x, TrackInput::alignment),
                     x(1) + x(2) - x(7), 1e-14, 0));
}
