/// @file io/ride.hpp
/// @brief Files and text of the extended responses and ride indices (docs/cli.md "ride"):
/// what `fr9dof ride` prints and what `fr9dof run` writes when the config has a "ride"
/// object (ride.json, ride.csv, extended_rms.csv, the report's ride section and the
/// body-point acceleration PSD plots).
///
/// Units: ride quantities (body-fixed lateral acceleration, its PSD, Wz, a_w) are SI in
/// every unit system, as the standards define them ([m/s^2], [(m/s^2)^2/Hz]); speeds and
/// body-point coordinates follow the config's unit system; extended_rms.csv states each
/// row's unit in the config's system.
#pragma once

#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/extended_response.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io {

/// @brief Whether a run of the study writes the extended responses (and, with a "ride"
/// object, the ride files): OutputSelection::extended, unset meaning "when the config has
/// a ride object".
inline bool extended_outputs(const Study& study) {
    return study.outputs.extended.value_or(study.ride.has_value());
}

/// @brief The study's ride options (defaults when the config has no "ride" object).
FR9DOF_IO_API ExtendedOptions ride_options(const Study& study);

/// @brief extended_responses of every result with ride_options(study).
FR9DOF_IO_API std::vector<ExtendedResponses> compute_extended(
    const Study& study, const std::vector<SpeedResult>& results);

/// @brief The ride document (format "fr9dof-ride", version 1): per speed and body point and
/// input (alignment, crosslevel, combined) `f_hz`, `acceleration_psd` (body-fixed),
/// `acceleration_rms`, `sperling_wz`, `iso2631_wd_rms` with their comfort wording, band
/// flags; per speed the rms, zero up-crossing rate and expected maximum of every extended
/// quantity, and the L/V indicators; a "units" object. Non-finite numbers are null and
/// listed in the run's warnings.
FR9DOF_IO_API std::string ride_json(const Study& study,
                                    const std::vector<ExtendedResponses>& extended);

/// @brief The table `fr9dof ride` prints and the report's ride section: per speed and body
/// point the acceleration rms, Wz and a_w of each input, then the scales.
FR9DOF_IO_API std::string render_ride_text(const Study& study,
                                           const std::vector<ExtendedResponses>& extended);

/// @brief The report's table of the extended quantities (not the 15 FR9DOF ones): per speed
/// and quantity its unit (config units), rms per input and the expected maximum over T of
/// the combined input.
FR9DOF_IO_API std::string render_extended_text(const Study& study,
                                               const std::vector<ExtendedResponses>& extended);

/// @brief ride.csv: one row per speed, body point and input (CRLF). Numbers as in rms.csv:
/// 10 significant digits, an empty field for a non-finite value.
FR9DOF_IO_API std::string render_ride_csv(const Study& study,
                                          const std::vector<ExtendedResponses>& extended);

/// @brief extended_rms.csv: one row per speed, input and quantity: unit, rms, zero
/// up-crossing rate, peak factor, expected maximum over T (CRLF). Numbers as in rms.csv:
/// 10 significant digits, an empty field for a non-finite value.
FR9DOF_IO_API std::string render_extended_rms_csv(const Study& study,
                                                  const std::vector<ExtendedResponses>& extended);

/// @brief extended_psd_v<tag>.csv of one speed (CRLF): frequency_hz, then per input
/// (alignment, crosslevel, combined) and extended quantity beyond FR9DOF's 15 (DOF
/// velocities and accelerations, suspension deflections, body points)
/// `<input>/<quantity>_psd [unit^2/Hz]` in the config's units; with the transfer columns
/// included also `<input>/<quantity>_transfer_magnitude [unit/input unit]` and
/// `_transfer_phase [deg]` of the alignment and crosslevel inputs.
FR9DOF_IO_API std::string render_extended_psd_csv(const Study& study,
                                                  const ExtendedResponses& extended,
                                                  TransferColumns transfer);

/// @brief The extended outputs of a run as files: ride.json, ride.csv, extended_rms.csv
/// and one plot ride_psd_v<tag>.svg per speed (the body-point acceleration PSDs).
FR9DOF_IO_API std::vector<OutputFile> render_ride_outputs(
    const Study& study, const std::vector<SpeedResult>& results,
    const std::vector<ExtendedResponses>& extended);

}  // namespace fr9dof::io
