/// @file sensitivity.hpp
/// @brief Exact parameter sensitivities of the forced response and of the stability:
///        d(RMS)/dp of the 15 FR9DOF columns for each input and combined, the least damping
///        ratio and the critical speed; of the extended responses (every column's rms and
///        expected maximum, Wz and a_w at the body points, L/V) (docs/model.md section 16).
///
/// Usage:
/// @code
///   #include <fr9dof/sensitivity.hpp>
///   using namespace fr9dof;
///   const std::vector<SensitivityParameter> p = sensitivity_parameters(
///       {"car_body/mass", "front_suspension/lateral_stiffness", "creep/scale", "speed"});
///   const SpeedSensitivity s = speed_sensitivity(car, TrackSpectra(track), 21.3, f_hz, p, {});
///   double d = s.alignment.derivative[1][kCenterplateForce];  // d rms / d k_x [N per N/m]
///   double e = s.alignment.elasticity[1][kCenterplateForce];  // (k_x / rms) d rms / d k_x [-]
///   const CriticalSpeedSensitivity c = critical_speed_sensitivity(car, 10, 60, p, {});
///   if (c.found) double dvc = c.derivative[1];                 // dVc / d k_x [m/s per N/m]
/// @endcode
/// Everything is SI (units.hpp converts): a derivative is in (SI unit of the quantity) per
/// (SI unit of the parameter); an elasticity is dimensionless. The order of `parameters` is
/// the order of every per-parameter vector.
///
/// Equations. At each frequency of the grid the analysis solves Z(w) X = F(w) with
/// Z = K - w^2 M + j w C(V) and F = (B0 + j w B1) U(w) (transfer.hpp). For a parameter p
///   dX/dp = Z^-1 (dF/dp - dZ/dp X),   dZ/dp = dK/dp - w^2 dM/dp + j w dC/dp,
/// one LU of Z per frequency serving every parameter and both inputs. dM/dp, dC/dp, dK/dp,
/// dB/dp, the delay distances' and the response coefficients' derivatives come from the
/// model's own builders run on forward-mode dual numbers (Eigen's AutoDiff), not from finite
/// differences. A quantity q = R X (+ FR9DOF's static term) has dq/dp = dR/dp X + R dX/dp;
/// its PSD G = |q|^2 S has dG/dp = 2 Re(conj(q) dq/dp) S + |q|^2 dS/dp; the variance is the
/// same trapezoid sum over the same points as the analysis, and d rms = d var / (2 rms).
/// Eigenvalues: with s an eigenvalue of Q(s) = s^2 M + s C + K, v and w its right and left
/// null vectors, ds/dp = -(w^H (s^2 dM + s dC + dK) v) / (w^H (2 s M + C) v) (the same as
/// (w^H dA v)/(w^H v) for the state matrix A of stability.hpp); the critical speed Vc
/// solves Re s(Vc) = 0 for the critical mode, so dVc/dp = -(d Re s/dp) / (d Re s/dV).
/// Exact means: the derivatives of the very numbers the library computes (same grid, same
/// trapezoid rule, same formulation), to rounding; they agree with central differences of
/// analyse_speed() and critical_speed() to the differences' own truncation and rounding.
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/analysis.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/extended_response.hpp"
#include "fr9dof/stability.hpp"
#include "fr9dof/track_psd.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/units.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// @brief What a sensitivity parameter is.
enum class SensitivityKind {
    vehicle,      ///< a field of VehicleParams (parameter_fields())
    track,        ///< a constant of eqs. (15)-(16) (track_fields())
    creep_scale,  ///< a common factor s on F11, F12, F22, F33, at s = 1
    speed         ///< the forward speed V
};

/// @brief One parameter p of a sensitivity.
struct FR9DOF_API SensitivityParameter {
    SensitivityKind kind = SensitivityKind::vehicle;
    /// The config's path: "car_body/mass", "front_suspension/lateral_stiffness",
    /// "wheel_rail/axles/0/conicity", "creep/f11", "track/alignment_constant",
    /// "creep/scale", "speed".
    std::string path;
    Dimension dimension = Dimension::dimensionless;  ///< unit of p (SI in the library)
    int field = -1;  ///< index in parameter_fields() (vehicle) or track_fields() (track), else -1

    /// @brief p [SI] of a car, track and speed [m/s]; 1 for creep_scale.
    double value(const VehicleParams& car, const TrackPsdParams& track, double speed) const;
};

/// @brief Every path sensitivity_parameter() knows: the vehicle fields, the track constants,
/// "creep/scale" and "speed", in that order.
FR9DOF_API std::vector<std::string> sensitivity_parameter_paths();

/// @brief The parameter of a path (without or with a leading '/'), or nullopt.
FR9DOF_API std::optional<SensitivityParameter> find_sensitivity_parameter(std::string_view path);

/// @brief The parameters of a list of paths, in order.
/// @throws InvalidParameter naming every unknown or repeated path (value NaN)
FR9DOF_API std::vector<SensitivityParameter> sensitivity_parameters(
    const std::vector<std::string>& paths);

/// @brief Options of speed_sensitivity().
struct FR9DOF_API SensitivityOptions {
    AnalysisOptions analysis;  ///< the analysis whose results are differentiated
    /// Coherence gamma of the combined input (statistics.hpp), in [-1, 1] [-].
    double coherence = 0;

    /// @brief Every broken rule: coherence outside [-1, 1], and the analysis options'.
    std::vector<ParameterProblem> problems() const;
};

/// @brief RMS values of one input (or combined) and their derivatives.
/// Columns as InputResponse::rms: the 15 quantities (response.hpp) and the track input
/// (kTrackInputColumn; NaN for combined, where alignment and crosslevel do not add).
struct RmsSensitivity {
    std::array<double, kSpectra> rms{};  ///< y [SI unit of the column]
    /// derivative[i][q] = d rms_q / d p_i [SI unit of q per SI unit of p_i]; 0 where rms_q
    /// is 0 (a minimum of the rms)
    std::vector<std::array<double, kSpectra>> derivative;
    /// elasticity[i][q] = (p_i / rms_q) d rms_q / d p_i [-]; NaN where rms_q is 0
    std::vector<std::array<double, kSpectra>> elasticity;
};

/// @brief The least damped mode at a speed and its sensitivity.
struct DampingSensitivity {
    double damping_ratio = 0;           ///< zeta = -Re s / |s| of the least damped mode [-]
    std::complex<double> eigenvalue;    ///< its s [1/s], Im s >= 0
    /// d zeta / d p_i [1 per SI unit of p_i]
    std::vector<double> derivative;
    /// d s / d p_i [1/s per SI unit of p_i]
    std::vector<std::complex<double>> eigenvalue_derivative;
};

/// @brief The sensitivities at one speed.
struct SpeedSensitivity {
    double speed = 0;                              ///< V [m/s]
    std::vector<SensitivityParameter> parameters;  ///< p, as given
    std::vector<double> values;                    ///< p_i [SI] (creep_scale: 1)
    RmsSensitivity alignment;   ///< to alignment
    RmsSensitivity crosslevel;  ///< to crosslevel
    RmsSensitivity combined;    ///< both inputs with SensitivityOptions::coherence
    DampingSensitivity least_damping;  ///< over all modes at this speed
    std::vector<Warning> warnings;     ///< the analysis's (an unstable speed, a singular point)
};

/// @brief Exact derivatives of every RMS of analyse_speed() and of the least damping ratio.
/// @param[in] car vehicle [SI] @param[in] track spectra [SI] (as analyse_speed)
/// @param[in] speed V [m/s] > 0 @param[in] f_hz the grid [Hz] (validate_grid)
/// @param[in] parameters p (sensitivity_parameters()); may be empty
/// @param[in] options the analysis options, coherence
/// @throws InvalidParameter on bad inputs (as analyse_speed), a bad coherence, or the speed
///         or a track constant as a parameter of an input given by a table (the table's
///         derivative is not available)
FR9DOF_API SpeedSensitivity speed_sensitivity(const VehicleParams& car, const TrackSpectra& track,
                                              double speed, const std::vector<double>& f_hz,
                                              const std::vector<SensitivityParameter>& parameters,
                                              const SensitivityOptions& options = {});

/// @brief One value and its derivatives (ride index, expected maximum, L/V, an rms).
struct ScalarSensitivity {
    double value = std::numeric_limits<double>::quiet_NaN();  ///< y [SI unit of y]
    /// d y / d p_i [SI unit of y per SI unit of p_i]; 0 where y is 0 (a minimum), NaN where
    /// y is NaN
    std::vector<double> derivative;
    /// (p_i / y) d y / d p_i [-]; NaN where y is 0 or NaN
    std::vector<double> elasticity;
};

/// @brief One column of extended_responses() for one input: its rms and its expected
/// maximum over the options' duration (Davenport), with their derivatives.
struct ColumnSensitivity {
    ScalarSensitivity rms;               ///< [unit of the column]
    ScalarSensitivity expected_maximum;  ///< k sigma [unit of the column]
};

/// @brief Sperling's Wz and ISO 2631-1 a_w at one body point, per input, with derivatives.
struct BodyPointSensitivity {
    BodyPoint point;  ///< as extended_responses() (defaults move with CLF, CLR, HCG)
    std::array<ScalarSensitivity, kExtendedInputs> sperling_wz;     ///< [-]
    std::array<ScalarSensitivity, kExtendedInputs> iso2631_wd_rms;  ///< [m/s^2]
};

/// @brief Options of extended_sensitivity(): the analysis and the extended responses
/// (body points, coherence, peak duration or distance) whose results are differentiated.
struct FR9DOF_API ExtendedSensitivityOptions {
    AnalysisOptions analysis;
    ExtendedOptions extended;
    /// @brief Every broken rule of the two.
    std::vector<ParameterProblem> problems() const;
};

/// @brief The sensitivities of extended_responses() at one speed.
struct ExtendedSensitivity {
    double speed = 0;                              ///< V [m/s]
    std::vector<SensitivityParameter> parameters;  ///< p, as given
    std::vector<double> values;                    ///< p_i [SI] (creep_scale: 1)
    std::vector<ExtendedQuantity> quantities;      ///< the columns, as extended_responses()
    /// columns[input][q], input by ExtendedInput (alignment, crosslevel, combined)
    std::array<std::vector<ColumnSensitivity>, kExtendedInputs> columns;
    std::vector<BodyPointSensitivity> body_points;  ///< as ExtendedResponses::body_points
    /// Expected maximum lateral force of axle a / static wheel load, per input [-]
    std::array<std::array<ScalarSensitivity, kAxles>, kExtendedInputs> lateral_to_vertical;
    std::vector<Warning> warnings;  ///< the analysis's and extended_responses()'
};

/// @brief Exact derivatives of extended_responses(analyse_speed(...)): the rms and expected
/// maximum of every column (the 15 quantities, DOF velocities and accelerations, suspension
/// deflections, body-point motions) for each input and combined, Sperling's Wz and ISO
/// 2631-1 a_w at each body point, and L/V of each axle.
///
/// From the dX/dp of speed_sensitivity(): a column's transfer function T = a(p) . X (+ b(p)
/// . U for the vertical deflections) has dT = a . dX + da . X (+ db . U + b . dU); its PSD
/// derivative dG as in speed_sensitivity() (combined: the derivative of combined_psd()).
/// The moments m0, m1, m2 and the ride integrals are the same trapezoid sums (the same
/// points, the same band clipping) of dG and W(f)^2 dG, W the fixed weightings. Then
/// d sigma = d m0 / (2 sigma); with nu0 = sqrt(m2 / m0), c = nu0 T, r = sqrt(2 ln c),
/// k = r + 0.5772 / r: dk = (1 - 0.5772 / r^2) dc / (c r), dE = dk sigma + k d sigma (k = 1
/// and dk = 0 where Davenport's formula does not hold); L/V = E / W_N with W_N the static
/// wheel load; Wz = (2e4 I)^0.15: dWz = 0.15 Wz dI / I; a_w = sqrt(I): da_w = dI / (2 a_w).
/// @param[in] car vehicle [SI] @param[in] track spectra [SI] @param[in] speed V [m/s] > 0
/// @param[in] f_hz the grid [Hz] @param[in] parameters p (sensitivity_parameters())
/// @param[in] options the analysis and the extended options
/// @throws InvalidParameter as speed_sensitivity() and extended_responses()
FR9DOF_API ExtendedSensitivity extended_sensitivity(
    const VehicleParams& car, const TrackSpectra& track, double speed,
    const std::vector<double>& f_hz, const std::vector<SensitivityParameter>& parameters,
    const ExtendedSensitivityOptions& options = {});

/// @brief The critical speed and its sensitivity.
struct CriticalSpeedSensitivity {
    CriticalSpeedResult search;  ///< critical_speed()'s result
    bool found = false;          ///< search.status == found and the refinement converged
    /// Vc [m/s]: search's bracket refined by Newton's method on Re s(V) = 0 of the critical
    /// mode (within search's bracket); NaN unless found
    double critical_speed = std::numeric_limits<double>::quiet_NaN();
    std::complex<double> eigenvalue;  ///< s of the critical mode at Vc [1/s]
    double real_part_speed_derivative = 0;  ///< d Re s / dV at Vc [1/m]
    /// dVc / d p_i [m/s per SI unit of p_i]; 0 for track constants; NaN for "speed" (Vc
    /// does not depend on the speed of a run) and everywhere unless found
    std::vector<double> derivative;
    /// (p_i / Vc) dVc / d p_i [-]; NaN as derivative
    std::vector<double> elasticity;
};

/// @brief critical_speed() in [v_from, v_to] [m/s] and dVc/dp at the critical mode.
/// @throws what critical_speed() throws
FR9DOF_API CriticalSpeedSensitivity critical_speed_sensitivity(
    const VehicleParams& car, double v_from, double v_to,
    const std::vector<SensitivityParameter>& parameters,
    const CriticalSpeedOptions& options = {});

/// @brief The derivatives of the model's matrices with respect to one parameter (fields and
/// units as VehicleModel's, per SI unit of the parameter).
struct ModelDerivative {
    Matrix9 mass;                  ///< dM/dp
    Matrix9 damping;               ///< dC/dp
    Matrix9 stiffness;             ///< dK/dp
    Matrix9x8 alignment_constant;  ///< dB_a0/dp
    Matrix9x8 alignment_rate;      ///< dB_a1/dp
    Matrix9x4 crosslevel_constant; ///< dB_c0/dp
    Matrix9x4 crosslevel_rate;     ///< dB_c1/dp
    std::array<double, kAxles> axle_delay_distance{};  ///< dl_i/dp
};

/// @brief dM/dp, dC/dp, dK/dp and the input matrices' derivatives from the builders on
/// dual numbers (exact), one per parameter (track constants: all zero).
/// @throws InvalidParameter as build_model
FR9DOF_API std::vector<ModelDerivative> model_derivatives(
    const VehicleParams& car, double speed, const std::vector<SensitivityParameter>& parameters,
    const ModelOptions& options);

}  // namespace fr9dof
