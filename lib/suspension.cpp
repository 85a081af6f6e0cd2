// Suspension element deflections (include/fr9dof/suspension.hpp, docs/model.md sec. 13.2).
#include "fr9dof/suspension.hpp"

#include <cmath>

namespace fr9dof {

namespace {

struct TruckData {
    const char* stem;
    int b;          // first DOF of the truck
    int axle0;      // first axle
    double lever;   // +CLF front, -CLR rear: bolster ahead of the body c.g. [m]
    const Suspension* s;
};

std::array<TruckData, 2> trucks(const VehicleParams& p) {
    return {TruckData{"front", 0, 0, p.front_truck_distance, &p.front},
            TruckData{"rear", 3, 2, -p.rear_truck_distance, &p.rear}};
}

}  // namespace

std::vector<SuspensionElement> suspension_elements(const VehicleModel& m) {
    const VehicleParams& p = m.params;
    const double H2 = p.cg_height, Dd = p.semi_sideframe_spacing, a = p.semi_gauge,
                 L1 = p.semi_wheelbase;
    const bool per_axle = m.options.corrections.per_axle_alignment_columns;
    std::vector<SuspensionElement> out;
    out.reserve(12);
    for (const TruckData& t : trucks(p)) {
        const int b = t.b;
        for (int side : {+1, -1}) {  // lateral: x_T - (x_C + l th_C + H2 phi_C)
            SuspensionElement e;
            e.name = std::string(t.stem) + "_lateral_" + (side > 0 ? "left" : "right");
            e.truck = b / 3;
            e.kind = SuspensionKind::lateral;
            e.side = side;
            e.stiffness = t.s->lateral_stiffness;
            e.damping = t.s->lateral_damping;
            e.dimension = Dimension::length;
            e.dof_coefficients(b) = 1;
            e.dof_coefficients(6) = -1;
            e.dof_coefficients(7) = -t.lever;
            e.dof_coefficients(8) = -H2;
            out.push_back(e);
        }
        const double G0 = p.axles[std::size_t(t.axle0)].roll_coefficient,
                     G1 = p.axles[std::size_t(t.axle0 + 1)].roll_coefficient;
        for (int side : {+1, -1}) {  // vertical: s D (phi_C - phi_SF)
            SuspensionElement e;
            e.name = std::string(t.stem) + "_vertical_" + (side > 0 ? "left" : "right");
            e.truck = b / 3;
            e.kind = SuspensionKind::vertical;
            e.side = side;
            e.stiffness = t.s->vertical_stiffness;
            e.damping = t.s->vertical_damping;
            e.dimension = Dimension::length;
            // phi_SF = Gamma_0/(2a) (x_T + L1 th_T) + Gamma_1/(2a) (x_T - L1 th_T) + ...
            e.dof_coefficients(8) = side * Dd;
            e.dof_coefficients(b) = -side * Dd * (G0 + G1) / (2 * a);
            e.dof_coefficients(b + 1) = -side * Dd * L1 * (G0 - G1) / (2 * a);
            // Alignment: columns 4 t .. 4 t + 3 (two per axle), the axle the model gives the
            // column (D3): Gamma/(2a) u per axle, half per column.
            for (int c = 4 * e.truck; c < 4 * e.truck + 4; ++c) {
                const int ax = per_axle ? c / 2 : c % 4;
                e.alignment_coefficients(c) =
                    -side * Dd * p.axles[std::size_t(ax)].roll_coefficient / (4 * a);
            }
            // Crosslevel: the mean rail-plane angle of the truck's two axles.
            for (int i = t.axle0; i < t.axle0 + 2; ++i) e.crosslevel_coefficients(i) = -side * Dd / 2;
            out.push_back(e);
        }
        {  // centerplate: bolster yaw (th_T + th_W) against the car body (th_C)
            SuspensionElement e;
            e.name = std::string(t.stem) + "_centerplate";
            e.truck = b / 3;
            e.kind = SuspensionKind::centerplate;
            e.stiffness = t.s->centerplate_stiffness;
            e.damping = t.s->centerplate_damping;
            e.dimension = Dimension::dimensionless;
            e.dof_coefficients(b + 1) = 1;
            e.dof_coefficients(b + 2) = 1;
            e.dof_coefficients(7) = -1;
            out.push_back(e);
        }
        {  // warp
            SuspensionElement e;
            e.name = std::string(t.stem) + "_warp";
            e.truck = b / 3;
            e.kind = SuspensionKind::warp;
            e.stiffness = t.s->warp_stiffness;
            e.damping = t.s->warp_damping;
            e.dimension = Dimension::dimensionless;
            e.dof_coefficients(b + 2) = 1;
            out.push_back(e);
        }
    }
    return out;
}

std::complex<double> suspension_deflection(const SuspensionElement& e, const VehicleModel& m,
                                           double w, const Vector9c& x, TrackInput input) {
    std::complex<double> d = 0;
    for (int k = 0; k < kDofs; ++k) d += e.dof_coefficients(k) * x(k);
    if (e.kind != SuspensionKind::vertical) return d;
    // eq. (25): U_i = exp(s j w l_i / V), s = -1 with D9 corrected, +1 as FR9DOF.
    const double s = m.options.corrections.delay_lags ? -1.0 : 1.0;
    for (int i = 0; i < kAxles; ++i) {
        const double coef = input == TrackInput::alignment
                                ? e.alignment_coefficients(2 * i) + e.alignment_coefficients(2 * i + 1)
                                : e.crosslevel_coefficients(i);
        if (coef == 0) continue;
        const double ph = s * w * m.axle_delay_distance[std::size_t(i)] / m.speed;
        d += coef * std::complex<double>(std::cos(ph), std::sin(ph));
    }
    return d;
}

std::vector<OmittedTerm> omitted_suspension_terms(const VehicleModel& m,
                                                  SuspensionMatrix matrix) {
    const bool damping = matrix == SuspensionMatrix::damping;
    std::vector<OmittedTerm> out;
    for (const SuspensionElement& e : suspension_elements(m)) {
        if (e.kind != SuspensionKind::vertical || e.side < 0) continue;  // both sides: x2
        const double k = 2 * (damping ? e.damping : e.stiffness);
        const int b = 3 * e.truck;
        const auto& a = e.dof_coefficients;
        const char* why_block = "vertical springs: sideframe roll (Gamma) on the truck rows";
        out.push_back({b, b, k * a(b) * a(b), why_block});
        out.push_back({b, b + 1, k * a(b) * a(b + 1), why_block});
        out.push_back({b + 1, b, k * a(b + 1) * a(b), why_block});
        out.push_back({b + 1, b + 1, k * a(b + 1) * a(b + 1), why_block});
        out.push_back({b, 8, k * a(b) * a(8),
                       "vertical springs: truck lateral force from body roll (twin of row 9's)"});
    }
    return out;
}

}  // namespace fr9dof
