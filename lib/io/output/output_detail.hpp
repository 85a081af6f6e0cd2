// Internals of the output wing (lib/io/output/*.cpp, lib/io/plot/*.cpp, the tests and
// benches that reach inside). Not installed. The public side: fr9dof/io/results.hpp,
// units.hpp (every unit label and factor), format.hpp; the fast number writers:
// number_text.hpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/extended_response.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/io/units.hpp"

namespace fr9dof::io::detail {

/// The name of an rms or PSD column as every file writes it (quantity_names(), or
/// "track_input" for kTrackInputColumn).
inline std::string column_name(int column) { return std::string(quantity_name(Quantity(column))); }

/// The speed as used in file names: "40", "40.5".
std::string speed_tag(double speed_in_config_units);

/// results.json as text, written without a DOM. The non-finite numbers written as null are
/// appended to `non_finite` ("speed 40 ft/s: 3 non-finite values at /runs/0/... written as
/// null") when it is given.
/// With `extended` (one per result, io::compute_extended) each run also gets an "extended"
/// object, "contents" and "units" an "extended" member (docs/cli.md); without it the text
/// is that of a run without a "ride" object, byte for byte.
std::string write_results_json(const Study& config, const std::vector<SpeedResult>& results,
                               std::vector<std::string>* non_finite,
                               const std::vector<ExtendedResponses>* extended = nullptr);


/// One RFC 4180 field: quoted when it holds a comma, a quote, CR or LF.
std::string csv_field(std::string_view text);

}  // namespace fr9dof::io::detail
