/// @file suspension.hpp
/// @brief Deflections of the suspension elements of the manual's "Suspension" section
/// (docs/model.md section 13.2): the lateral and vertical sideframe-to-bolster elements of
/// each side, the centerplate yaw element and the warp element, front and rear.
///
/// Each element is a spring k_e in parallel with a damper c_e over one deflection
///   d_e = a_e . x + sum_j b_ej U_j(w) u          (u the track input, U_j its delays)
/// with a_e read off the model's kinematics (bolster = car body at the truck, sideframe roll
/// = mean wheelset roll (Gamma_i / a)(x_wi ...) of the truck's two axles):
///   lateral (each side)  d = x_T - (x_C + l th_C + H2 phi_C)       [m]  l = +CLF, -CLR
///   vertical, left side  d = +D (phi_C - phi_SF)                   [m]  (extension > 0)
///   vertical, right side d = -D (phi_C - phi_SF)                   [m]
///     phi_SF = sum_{i of truck} Gamma_i/(2a) (x_T + l_i th_T) + input part, l_i = +-L1
///   centerplate          d = th_T + th_W - th_C                    [rad] (bolster on body)
///   warp                 d = th_W                                  [rad]
/// The input part b of the vertical elements is the one whose spring force is the model's own
/// roll-row input, B0(9, j) = -sum_e k_e a_e(9) b_ej (and B1(9, j) = -sum_e c_e a_e(9) b_ej):
/// for crosslevel -s D/2 per axle (s = +1 left, -1 right: the sideframe rolls with the mean
/// rail plane of its axles), for alignment -s D Gamma_i / (4a) per input column (two per
/// axle, Gamma_i of the column's axle as the model assigns it, D3), i.e. the sideframe roll
/// Gamma_i/(2a) (x_wi + u_a): FR9DOF's sign of the alignment input (docs/model.md 13.2).
/// No other element sees an input.
///
/// Energy identity (tests/suspension.test.cpp): sum_e k_e a_e a_e^T equals the suspension
/// part of K, and sum_e c_e a_e a_e^T that of C, except the terms FR9DOF leaves out (the
/// vertical springs' forces on the truck rows: K(1,9), K(4,9) and the Gamma^2 terms of the
/// truck blocks; `omitted_suspension_terms`).
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/matrix.hpp"
#include "fr9dof/units.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// @brief Kind of a suspension element.
enum class SuspensionKind { lateral, vertical, centerplate, warp };

/// @brief One spring-damper element and its deflection per unit DOF and input.
struct SuspensionElement {
    std::string name;       ///< e.g. "front_lateral_left", "rear_warp" (files' column stem)
    int truck = 0;          ///< 0 front, 1 rear
    SuspensionKind kind = SuspensionKind::lateral;
    int side = 0;           ///< +1 left, -1 right, 0 for the centerplate and warp elements
    double stiffness = 0;   ///< k_e [N/m] (lateral, vertical) or [N m/rad]
    double damping = 0;     ///< c_e [N s/m] or [N m s/rad]
    Dimension dimension = Dimension::length;  ///< of the deflection: length or rad
    /// a_e: d = a_e . x [m/m, m/rad] (lateral, vertical) or [rad/m, rad/rad].
    Vector9 dof_coefficients{};
    /// b_e per alignment input column (FR9DOF's two per wheelset, delays U8) [m/m or rad/m].
    FixedMatrix<double, 1, 8> alignment_coefficients{};
    /// b_e per crosslevel input column (one per wheelset, delays U4) [m/rad or rad/rad].
    FixedMatrix<double, 1, 4> crosslevel_coefficients{};
};

/// @brief The 12 elements, front then rear: lateral left, lateral right, vertical left,
/// vertical right, centerplate, warp. Left and right lateral deflections are equal (the
/// model has one bolster lateral motion per truck); both are listed because both springs are.
FR9DOF_API std::vector<SuspensionElement> suspension_elements(const VehicleModel& model);

/// @brief Deflection of element e per unit input at w [rad/s] from the DOF transfer x:
/// a_e . x + sum_j b_ej U_j(w) with the model's wheelset delays (eq. 25, D9's sign).
/// [m or rad per unit input]
FR9DOF_API std::complex<double> suspension_deflection(const SuspensionElement& e, const VehicleModel& model,
                                           double omega, const Vector9c& x, TrackInput input);

/// @brief One term of K or C (0-based row, column) that sum k_e a_e a_e^T has and FR9DOF's
/// suspension matrices do not, with the value the element energy gives it.
struct OmittedTerm {
    int row = 0, col = 0;  ///< 0-based
    double value = 0;      ///< the energy's entry [SI unit of the matrix entry]
    std::string why;       ///< e.g. "vertical springs: truck lateral force from body roll"
};

/// @brief Which matrix of the suspension: K (springs k_e) or C (dampers c_e).
enum class SuspensionMatrix { stiffness, damping };

/// @brief The terms FR9DOF leaves out of its suspension stiffness (damping: the same
/// entries with c_e for k_e): the vertical springs' forces and moments on the truck rows,
/// K(1,1), K(1,2), K(2,1), K(2,2), K(1,9) (front; K(4,4) ... K(4,9) rear), entries whose
/// value is zero (Gamma_1 = Gamma_2 kills the yaw ones) included.
/// @param[in] matrix K [N/m ...] or C [N s/m ...]
FR9DOF_API std::vector<OmittedTerm> omitted_suspension_terms(const VehicleModel& model,
                                                  SuspensionMatrix matrix);

}  // namespace fr9dof
