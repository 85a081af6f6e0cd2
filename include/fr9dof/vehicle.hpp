/// @file vehicle.hpp
/// @brief The 9-DOF freight car model: parameters, formulation and the matrix builder.
///
/// Degrees of freedom (FR9DOF's order, Table 1 of the manual; docs/model.md):
///   x = [ x_TF, th_TF, th_WF,  x_TR, th_TR, th_WR,  x_C, th_C, phi_C ]^T
///   1 front truck lateral [m], 2 front truck yaw [rad], 3 front truck warp [rad],
///   4-6 the same for the rear truck, 7 car body lateral [m], 8 car body yaw [rad],
///   9 car body roll [rad]. Lateral positive to the left facing forward, yaw positive
///   counterclockwise seen from above, roll positive clockwise seen from the rear.
///
/// Equations of motion (manual eq. 17-18, docs/model.md eq. M1):
///   M x'' + C(V) x' + K x = Re/Im parts of  [B_a0 + j w B_a1(V)] U_a(w)   (alignment)
///                                      or  [B_c0 + j w B_c1(V)] U_c(w)   (crosslevel)
/// with U the wheelset time-delay vector exp(j w l_i / V) (eq. 25).
///
/// Units: every field of VehicleParams is in SI; units.hpp converts FR9DOF's US
/// customary inputs. The builder is a free function; speed is an argument, not state.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string_view>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/error.hpp"
#include "fr9dof/matrix.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof {

inline constexpr int kDofs = 9;     ///< number of degrees of freedom
inline constexpr int kAxles = 4;    ///< number of wheelsets (axles)

/// Plain column-major matrices (fr9dof/matrix.hpp; same layout for any compile flags).
/// Rows and columns of the 9-DOF matrices follow the DOF order above; units per field.
using Matrix9 = FixedMatrix<double, 9, 9>;
using Vector9 = FixedMatrix<double, 9, 1>;
using Vector9c = FixedMatrix<std::complex<double>, 9, 1>;
using Matrix9x4 = FixedMatrix<double, 9, 4>;  ///< rows: DOFs, cols: axles 1..4
using Matrix9x8 = FixedMatrix<double, 9, 8>;  ///< rows: DOFs, cols: 2 per axle (two rails)

/// @brief The two track inputs.
enum class TrackInput { alignment, crosslevel };

/// @brief Suspension of one truck (FR9DOF cards 16-19).
struct Suspension {
    double lateral_stiffness;      ///< XKXF/XKXR: lateral stiffness, sideframe to bolster, per side [N/m]
    double vertical_stiffness;     ///< XKYF/XKYR: vertical stiffness, sideframe to bolster, per side [N/m]
    double lateral_damping;        ///< DXF/DXR: lateral damping, sideframe to bolster, per side [N s/m]
    double vertical_damping;       ///< DYF/DYR: vertical damping, sideframe to bolster, per side [N s/m]
    double centerplate_stiffness;  ///< XKTCPF/XKTCPR: centerplate yaw stiffness [N m/rad]
    double centerplate_damping;    ///< DTCPF/DTCPR: centerplate yaw damping [N m s/rad]
    double warp_stiffness;         ///< XKTWF/XKTWR: truck warp stiffness [N m/rad]
    double warp_damping;           ///< DTWF/DTWR: truck warp damping [N m s/rad]
};

/// @brief Linearised wheel/rail geometry of one axle (FR9DOF cards 11-14), eqs. (1)-(4).
struct AxleContact {
    double roll_coefficient;           ///< GAMi = Gamma: wheelset roll phi = (Gamma/a)(x_w - x_a) [-]
    double contact_angle_coefficient;  ///< BDELi = Delta: (dL - dR)/2 = (Delta/a)(x_w - x_a) [-]
    double initial_contact_angle;      ///< DELOi = delta_0: (dL + dR)/2 [rad]
    double conicity;                   ///< ALAM1i = lambda: (rL - rR)/(2a) = (lambda/a)(x_w - x_a) [-]
};

/// @brief Kalker linear creep coefficients per wheel (FR9DOF card 15), eqs. (5)-(12).
struct CreepCoefficients {
    double lateral;        ///< F11 [N]
    double lateral_spin;   ///< F12 [N m]
    double spin;           ///< F22 [N m^2]
    double longitudinal;   ///< F33 [N]
};

/// @brief Every vehicle parameter of Table 2 of the manual, in SI.
struct FR9DOF_API VehicleParams {
    // --- masses and inertias (cards 5-8)
    double wheelset_mass;               ///< XMW [kg]
    double wheelset_axle_inertia;       ///< XIW1: about the axle centreline [kg m^2]
    double wheelset_yaw_inertia;        ///< XIW2: centroidal, in yaw [kg m^2]
    double bolster_mass;                ///< XMB [kg]
    double bolster_yaw_inertia;         ///< XIB2 [kg m^2]
    double bolster_roll_inertia;        ///< XIB3 [kg m^2]
    double sideframe_mass;              ///< XMS, one sideframe [kg]
    double sideframe_yaw_inertia;       ///< XIS2, one sideframe [kg m^2]
    double car_body_mass;               ///< XMC [kg]
    double car_body_yaw_inertia;        ///< XIC2 [kg m^2]
    double car_body_roll_inertia;       ///< XIC3 [kg m^2]
    double car_body_product_of_inertia; ///< XIC23: yaw-roll product of inertia [kg m^2]
    // --- geometry (cards 9-10)
    double semi_wheelbase;              ///< TL: half the truck wheelbase [m]
    double semi_sideframe_spacing;      ///< D: half the lateral distance between sideframes [m]
    double wheel_radius;                ///< RO: rolling radius at equilibrium [m]
    double semi_gauge;                  ///< A = a: half the distance between wheel contact points [m]
    double cg_height;                   ///< HCG: vertical distance bolster (truck) to car body CG [m]
    double front_truck_distance;        ///< CLF: car body CG to front truck centre [m]
    double rear_truck_distance;         ///< CLR: car body CG to rear truck centre [m]
    // --- wheel/rail (cards 11-15)
    std::array<AxleContact, kAxles> axles;  ///< axles 1..4, front to rear
    CreepCoefficients creep;                ///< per wheel, identical for all wheels
    // --- suspension (cards 16-19)
    Suspension front;  ///< front truck
    Suspension rear;   ///< rear truck

    /// @brief Every broken rule (non-finite, non-positive mass, negative stiffness, ...).
    std::vector<ParameterProblem> problems() const;
    /// @throws InvalidParameter listing all problems when problems() is not empty.
    void validate() const;
};

/// @brief Which equations to build: FR9DOF's as printed, or with its defects removed.
enum class Formulation {
    fr9dof,     ///< reproduces the published sample run, defects included
    corrected   ///< the same model with the defects of docs/model.md section 8 removed
};

/// @brief The individual defects of FR9DOF (docs/model.md section 8); true = remove it.
struct FR9DOF_API Corrections {
    bool symmetric_mass = true;             ///< D1: M(9,7) = M(7,9), not M(7,8)
    bool trailing_alignment_lever = true;   ///< D2: trailing wheelsets' yaw alignment input uses -TL
    bool per_axle_alignment_columns = true; ///< D3: alignment columns 2i-1, 2i use axle i's coefficients
    bool complex_force_product = true;      ///< D4: contact forces as a complex product
    bool no_static_force_in_transfer = true;///< D5: no static wheel force added to the force transfer
    bool warp_rate_spin_force = true;       ///< D6: warp rate enters the contact force (TERM38)
    bool exact_two_pi = true;               ///< D7: w = 2 pi f in the transfer loop (not 6.2832 f)
    bool crosslevel_psd_two_pi = true;      ///< D8: crosslevel temporal PSD with 2 pi (not 1.28 pi)
    bool delay_lags = true;                 ///< D9: wheelset delay exp(-j w l/V) (FR9DOF, eq. 25: exp(+j w l/V))

    /// @brief All corrections for Formulation::corrected, none for Formulation::fr9dof.
    static Corrections for_formulation(Formulation f) noexcept;
};

/// @brief One switch of Corrections: its tag in docs/model.md, config name and meaning.
struct CorrectionField {
    std::string_view tag;          ///< "D1" .. "D9"
    std::string_view name;         ///< config key, e.g. "symmetric_mass"
    std::string_view description;  ///< one line: what FR9DOF does and what the correction does
    bool Corrections::*member;     ///< the switch
};

/// @brief Every switch of Corrections in tag order (the single list for configs and reports).
FR9DOF_API const std::vector<CorrectionField>& correction_fields();

/// @brief The formulation a set of corrections is: Formulation::fr9dof when 5 or more of the
/// 9 switches are off (the listing's defects kept), Formulation::corrected otherwise. The
/// label of every output is this, derived, never stored: no physics reads it, and a mix of
/// switches is named by the side it is nearer to (all on or up to 4 off: "corrected").
FR9DOF_API Formulation formulation_of(const Corrections& c) noexcept;

/// @brief Model options that are not car parameters.
struct FR9DOF_API ModelOptions {
    Corrections corrections = Corrections::for_formulation(Formulation::corrected);
    /// Gravitational acceleration [m/s^2]. FR9DOF's 32.2 ft/s^2 by default, in both
    /// formulations, so that the same car gives the same physics in any unit system.
    double gravity = 32.2 * us::foot_m;

    /// @brief The formulation of the corrections: formulation_of(corrections).
    Formulation formulation() const noexcept { return formulation_of(corrections); }
    /// @brief Options of a formulation with its default corrections.
    static ModelOptions for_formulation(Formulation f) noexcept;
    /// @brief Every broken rule: "gravity" not finite or <= 0.
    std::vector<ParameterProblem> problems() const;
};

/// @brief Frequency-independent matrices of the 9-DOF model at one speed, SI.
///
/// The right-hand side at circular frequency w for a unit input amplitude is
///   alignment:   (alignment_constant + j w alignment_rate) * U8(w)
///   crosslevel:  (crosslevel_constant + j w crosslevel_rate) * U4(w)
/// where U4_i = exp(j w l_i / V) for wheelset i (l_i its distance behind axle 1) and
/// U8 repeats each U4_i twice (FR9DOF keeps two input columns per wheelset).
struct VehicleModel {
    double speed;               ///< V [m/s]
    Matrix9 mass;               ///< M [kg, kg m, kg m^2]
    Matrix9 damping;            ///< C(V) [N s/m, N s, N m s]
    Matrix9 stiffness;          ///< K [N/m, N, N m]
    Matrix9x8 alignment_constant;   ///< B_a0 (FR9DOF FAR), per unit alignment [m]
    Matrix9x8 alignment_rate;       ///< B_a1 (FR9DOF FAI / w), per unit alignment rate
    Matrix9x4 crosslevel_constant;  ///< B_c0 (FR9DOF FCLR), per unit crosslevel [rad]
    Matrix9x4 crosslevel_rate;      ///< B_c1 (FR9DOF FCLI / w)
    std::array<double, kAxles> axle_delay_distance;  ///< l_i: distance of axle i behind axle 1 [m]
    VehicleParams params;   ///< the parameters it was built from [SI]
    ModelOptions options;   ///< the options it was built with
};

/// @brief Builds M, C(V), K and the input matrices (docs/model.md sections 2-4).
/// @param[in] params  vehicle parameters [SI]; validated first
/// @param[in] speed   forward speed V [m/s], > 0
/// @param[in] options formulation, corrections and gravity
/// @throws InvalidParameter on bad parameters or speed
FR9DOF_API VehicleModel build_model(const VehicleParams& params, double speed, const ModelOptions& options);

/// @brief Factor converting entry (row, col) of M, C or K (0-based) from `system` to SI.
/// Rows are forces (lateral rows 0, 3, 6) or moments; columns lengths (0, 3, 6) or angles:
/// e.g. K(0,0) [lb/ft], K(1,0) [lb ft/ft = lb], K(1,1) [lb ft/rad], M(0,0) [slug].
FR9DOF_API double matrix_entry_si_factor(int row, int col, UnitSystem system) noexcept;

/// @brief Multiplier converting entry (row, col) of M, C or K from SI to `system`: the inverse
/// of matrix_entry_si_factor(), the one place that computes it (no caller takes 1 / factor).
/// It is the DOF's factor (a length or 1 for an angle) over the equation's (a force or a
/// moment), from the same si_factor() values, not 1 / matrix_entry_si_factor(): the two
/// differ in the last bit for some entries, and every matrix fr9dof has written (M.csv, C.csv,
/// K.csv, results.json) was multiplied by this one, so outputs stay byte for byte.
FR9DOF_API double matrix_entry_from_si_multiplier(int row, int col, UnitSystem system) noexcept;

/// @brief Names of the 9 DOFs as used in files: "front_truck_lateral", ... "car_body_roll".
FR9DOF_API const std::array<std::string_view, kDofs>& dof_names() noexcept;
/// @brief Dimension of DOF i (0-based): length for the lateral DOFs, dimensionless (rad) otherwise.
FR9DOF_API Dimension dof_dimension(int dof) noexcept;

/// @brief Description of one scalar parameter of VehicleParams, for configs, decks, reports.
struct ParameterField {
    std::string_view section;      ///< FR9DOF report heading, e.g. "STIFFNESS PROPERTIES"
    std::string_view path;         ///< JSON path, e.g. "front_suspension/lateral_stiffness"
    std::string_view symbol;       ///< FR9DOF symbol, e.g. "XKXF"
    std::string_view description;  ///< FR9DOF's description, e.g. "lateral stiffness, sideframe to bolster, front"
    Dimension dimension;           ///< physical dimension
    double& (*ref)(VehicleParams&);  ///< access to the field
    double get(const VehicleParams& p) const { return ref(const_cast<VehicleParams&>(p)); }
};

/// @brief All scalar fields of VehicleParams in FR9DOF's echo order (55 entries).
FR9DOF_API const std::vector<ParameterField>& parameter_fields();

/// @brief Converts every field between unit systems (through parameter_fields()).
FR9DOF_API VehicleParams convert(const VehicleParams& p, UnitSystem from, UnitSystem to);

/// @brief FR9DOF's sample open hopper car of the manual (chapter 4), in SI.
FR9DOF_API VehicleParams sample_hopper_car();

/// @brief The name of a formulation: "fr9dof" | "corrected" (as configs and outputs spell it).
FR9DOF_API std::string_view to_string(Formulation f) noexcept;

/// @brief The formulation of a name as to_string() writes it ("fr9dof" | "corrected", exact
/// case), or nothing for any other string: the one parser (a deck's any-case card, the CLI's
/// --formulation and Python go through it; the caller refuses an unknown name, located).
FR9DOF_API std::optional<Formulation> formulation_from_string(std::string_view name) noexcept;

}  // namespace fr9dof
