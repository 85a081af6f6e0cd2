/// @file io/sensitivity.hpp
/// @brief `fr9dof sensitivity`: the exact parameter sensitivities of a study
/// (fr9dof/sensitivity.hpp) as JSON, as a table and as tornado plots, in the study's units.
///
/// Units: a derivative d rms_q / d p is written in (the rms unit of q) per (the unit of p)
/// of the study's unit system, e.g. "ft per lb/ft"; dVc/dp in (speed unit) per (unit of p);
/// an elasticity (p / y) dy/dp is dimensionless and the same in every unit system.
#pragma once

#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/sensitivity.hpp"

namespace fr9dof::io {

/// @brief What `fr9dof sensitivity` computes [SI].
struct SensitivityRequest {
    std::vector<std::string> parameters;  ///< paths; empty: default_sensitivity_parameters()
    std::vector<double> speeds;           ///< [m/s]; empty: the study's speeds
    double critical_from = 1.0;           ///< critical-speed search range [m/s]
    double critical_to = 300.0;           ///< [m/s]
    /// Also extended_sensitivity() at each speed (`--extended`): every extended column's rms
    /// and expected maximum, L/V, Wz and a_w at the body points (the study's "ride" options)
    bool extended = false;
};

/// @brief The parameters used when none are named: the 16 suspension stiffnesses and
/// dampings, the car body mass and the common creep scale.
FR9DOF_IO_API std::vector<std::string> default_sensitivity_parameters();

/// @brief The parameters of a list of paths (leading '/' allowed).
/// @throws IoError (64, at `option`) naming every unknown or repeated path, with a
/// did-you-mean suggestion
FR9DOF_IO_API std::vector<SensitivityParameter> sensitivity_parameters_of(
    const std::vector<std::string>& paths, const std::string& option = "--parameters");

/// @brief The quantity indices (response.hpp) of rms names of results.json; all 15 when
/// `names` is empty. @throws IoError (64, at --quantities) for an unknown name, with a
/// did-you-mean suggestion
FR9DOF_IO_API std::vector<int> tornado_quantities(const std::vector<std::string>& names);

/// @brief The sensitivities of a study.
struct SensitivityStudy {
    std::vector<SensitivityParameter> parameters;  ///< in the requested order
    std::vector<SpeedSensitivity> runs;            ///< one per speed
    std::vector<ExtendedSensitivity> extended;     ///< one per speed when requested, else empty
    CriticalSpeedSensitivity critical;             ///< over the request's range
    ModelOptions model;                            ///< the formulation used
};

/// @brief speed_sensitivity() at each speed and critical_speed_sensitivity(), with the
/// study's analysis options (formulation overridden by `model`).
/// @throws fr9dof::Error as those; IoError (64) for unknown parameters
FR9DOF_IO_API SensitivityStudy compute_sensitivity(const Study& study, const ModelOptions& model,
                                                   const SensitivityRequest& request);

/// @brief The document of `fr9dof sensitivity --json` (ends with "\n"):
/// {"parameters": [paths], "runs": [{"speed": V, "derivative": {INPUT: {QUANTITY:
/// {PARAMETER: d}}}, "elasticity": {same shape}, "rms": {INPUT: {QUANTITY: y}},
/// "least_damping": {...}}], "critical_speed": {"value": Vc, "derivative": {PARAMETER:
/// dVc/dp}, "elasticity": {...}}, "unit_system", "units": {...}}. INPUT "alignment",
/// "crosslevel", "combined"; QUANTITY the rms names of results.json ("track_input" for
/// alignment and crosslevel only). A value that does not exist (an elasticity of a zero
/// rms, dVc/d speed, no critical speed in the range) is null. With the extended
/// sensitivities each run adds "extended": {"columns": {INPUT: {COLUMN: {"unit", "rms",
/// "derivative": {PARAMETER: d}, "elasticity", "expected_maximum", "expected_maximum_derivative",
/// "expected_maximum_elasticity"}}}, "lateral_to_vertical": {INPUT: {"axle_N": {"value",
/// "derivative", "elasticity"}}}, "body_points": {POINT: {"sperling_wz": {INPUT: {"value",
/// "derivative", "elasticity"}}, "iso2631_wd_rms": {...}}}} (COLUMN the names of
/// extended_responses(), every value in the study's units but a_w, in m/s^2 as results.json).
FR9DOF_IO_API std::string sensitivity_json(const Study& study, const SensitivityStudy& s);

/// @brief The table `fr9dof sensitivity` prints: per speed and input the elasticities
/// (parameter x quantity), then the critical speed's derivatives (ends with "\n"); with the
/// extended sensitivities, per speed the elasticities of Wz and a_w at each body point and of
/// the largest L/V (combined input) after each speed's least damping ratio.
FR9DOF_IO_API std::string sensitivity_text(const Study& study, const SensitivityStudy& s);

/// @brief One tornado plot per speed and quantity: the parameters ranked by the largest
/// |elasticity| of the quantity's rms, a bar for each input (alignment, crosslevel,
/// combined); "tornado_<quantity>_v<speed>.svg". And "tornado_critical_speed.svg" when a
/// critical speed was found. @param[in] quantities indices 0..14 (response.hpp)
FR9DOF_IO_API std::vector<OutputFile> render_tornado_svgs(const Study& study,
                                                          const SensitivityStudy& s,
                                                          const std::vector<int>& quantities);

/// @brief Every file of `fr9dof sensitivity -o OUTDIR`: render_tornado_svgs(), then
/// sensitivity.json (sensitivity_json()) and sensitivity.txt (sensitivity_text()).
FR9DOF_IO_API std::vector<OutputFile> render_sensitivity_outputs(const Study& study,
                                                                 const SensitivityStudy& s,
                                                                 const std::vector<int>& quantities);

/// @brief What `fr9dof sensitivity` says on stderr (without "fr9dof: " and "\n"): each
/// speed's analysis warnings ("warning: 40 ft/s: ..."; a band_cutoff, a band value rather
/// than a fault, as "note: ...", as run says it), then "note: no critical speed in
/// V1-V2: its derivatives are null" when the search found none.
/// @param[in] request its critical-speed range [m/s] @param[in] system the study's unit system
FR9DOF_IO_API std::vector<std::string> sensitivity_console_messages(
    const SensitivityStudy& s, const SensitivityRequest& request, UnitSystem system);

}  // namespace fr9dof::io
