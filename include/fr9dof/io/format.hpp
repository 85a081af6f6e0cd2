/// @file io/format.hpp
/// @brief Number and unit-system texts shared by every file and message of fr9dof.
#pragma once

#include <string>
#include <string_view>

#include "fr9dof/export.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof::io {

/// @brief Shortest decimal that round-trips (fmt's "{}"), e.g. "1102", "3.81e+06",
/// "1.104e-07"; "nan", "inf", "-inf" for non-finite values.
FR9DOF_IO_API std::string format_number(double v);

/// @brief Fortran E format with `digits` significant digits and a leading zero, as the
/// FR9DOF listing prints: fortran_e(1102, 4) == "0.1102E+04", fortran_e(-48000, 3) ==
/// "-0.480E+05", fortran_e(0, 4) == "0.0". Non-finite: "NaN", "Inf".
FR9DOF_IO_API std::string fortran_e(double value, int digits);

/// @brief Escapes & < > " for SVG (XML) text and attributes.
FR9DOF_IO_API std::string xml_escape(std::string_view text);

/// @brief The unit system with its units for messages: "US (slug, ft, lb, s, rad)".
FR9DOF_IO_API std::string describe_unit_system(UnitSystem s);

/// @brief Versions of the libraries the I/O library was built with, e.g. "fmt 9.1.0,
/// nlohmann_json 3.11.2".
FR9DOF_IO_API std::string dependency_versions();

}  // namespace fr9dof::io
