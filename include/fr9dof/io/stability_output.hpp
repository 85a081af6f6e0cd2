/// @file io/stability_output.hpp
/// @brief The JSON documents of `fr9dof modes --json` and `fr9dof critical-speed --json`
/// (docs/stability.md): eigenvalues, modes and the critical speed, speeds in the study's
/// unit system (and in m/s), frequencies in Hz, real parts in 1/s.
#pragma once

#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/stability.hpp"

namespace fr9dof::io {

/// @brief The modes of the car at one speed and what is said of them.
struct ModesAtSpeed {
    double speed = 0;                    ///< [m/s]
    std::vector<Mode> modes;             ///< stability.hpp's modes(), in its order
    bool stable = true;                  ///< every mode stable
    double max_real_part = 0;            ///< largest Re(s) [1/s]
    double truck_kinematic_hz = 0;       ///< rigid-truck kinematic frequency [Hz]
    double wheelset_kinematic_hz = 0;    ///< free-wheelset kinematic frequency [Hz]
};

/// @brief Builds the model of the study's car at `speed` [m/s] with `options` and computes
/// its modes. @throws fr9dof::Error as build_model() and modes()
FR9DOF_IO_API ModesAtSpeed modes_at_speed(const Study& study, const ModelOptions& options,
                                          double speed);

/// @brief The document of `fr9dof modes --json` (ends with "\n").
FR9DOF_IO_API std::string modes_json(const Study& study, const ModelOptions& options,
                                     const std::vector<ModesAtSpeed>& speeds);

/// @brief What a critical-speed search was asked for, in the study's units.
struct CriticalSpeedRequest {
    double from = 0;        ///< lowest speed [study units]
    double to = 0;          ///< highest speed [study units]
    double tolerance = 0;   ///< bisection tolerance [study units]
    int steps = 100;        ///< least number of coarse scan steps, as requested [-]
    bool loci = false;      ///< add the tracked modes at every speed of the scan
};

/// @brief The document of `fr9dof critical-speed --json` (ends with "\n"): besides the
/// result, "steps" (request.steps), "scan_steps" (critical_speed_scan_steps() of the
/// request), "speeds_evaluated" (result.speeds.size(): the scan's speeds, refinements
/// included) and "evaluations" (result.evaluations: those plus the bisection's).
FR9DOF_IO_API std::string critical_speed_json(const Study& study, const ModelOptions& options,
                                              const CriticalSpeedResult& result,
                                              const CriticalSpeedRequest& request);

/// @brief Checks a request against the rules of `fr9dof critical-speed`: from > 0, to >
/// from, tolerance > 0, steps in 1 .. 100000, both ends within the plausible speed range
/// (check_speed_range: it bounds the coarse scan's step and keeps the eigenvalue problem
/// within the model's validity). @param[in] system the unit system of the request's speeds
/// @throws IoError (64) naming the option (--from, --to, --tol, --steps) of the first broken rule
FR9DOF_IO_API void check_critical_speed_request(const CriticalSpeedRequest& request,
                                                UnitSystem system);

/// @brief The search of a request on the study's car: fr9dof::critical_speed over [from,
/// to] with the request's tolerance and coarse steps, each converted from `request`'s
/// units to m/s (check_critical_speed_request() first, to have the CLI's rules).
/// @param[in] options the model options (e.g. model_options_with_override())
/// @param[in] system the unit system of the request's speeds
/// @param[in] progress called after each scan speed as CriticalSpeedOptions::progress ({}: none)
/// @throws InvalidParameter as critical_speed
FR9DOF_IO_API CriticalSpeedResult find_critical_speed(const Study& study,
                                                      const ModelOptions& options,
                                                      const CriticalSpeedRequest& request,
                                                      UnitSystem system,
                                                      CriticalSpeedProgress progress = {});

/// @brief The summary `fr9dof critical-speed` prints without --json (ends with "\n"): the
/// request, the critical speed and its bracket (or why there is none), the unstable or least
/// damped mode, the evaluations and the worst tracking MAC.
FR9DOF_IO_API std::string critical_speed_text(const Study& study, const ModelOptions& options,
                                              const CriticalSpeedResult& result,
                                              const CriticalSpeedRequest& request);

/// @brief The progress line of the scan ("critical-speed: scan at 61.2 of 40 .. 200 ft/s,
/// 57 eigenvalue problems"), without "\r" or "\n". @param[in] speed scan speed [m/s]
FR9DOF_IO_API std::string critical_speed_progress(double speed,
                                                  const CriticalSpeedRequest& request,
                                                  UnitSystem system, int evaluations);

/// @brief "note: the car is already unstable at --from ...; lower --from ..." when the
/// result is unstable_at_start, else "" (without "fr9dof: " and "\n").
FR9DOF_IO_API std::string critical_speed_note(const CriticalSpeedResult& result,
                                              const CriticalSpeedRequest& request,
                                              UnitSystem system);

}  // namespace fr9dof::io
