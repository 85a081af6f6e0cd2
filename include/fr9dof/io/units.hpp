/// @file io/units.hpp
/// @brief The units of every number fr9dof writes: for each dimension its label and its
/// SI -> file factor, US customary and SI (the one table; the core's fr9dof/units.hpp holds
/// the unit definitions and si_factor()).
///
/// Conventions of every output (results.json, CSV, report.txt, ride files, plots, Python):
/// - angles are dimensionless in the core and labelled "rad";
/// - a PSD of a quantity of unit u is in u^2/Hz ("(lb ft)^2/Hz" for a compound unit), and
///   its value is the SI value times 1 / si_factor(u)^2;
/// - a transfer function of quantity q to track input i is in unit(q)/unit(i) and its value
///   the SI value times si_factor(i) / si_factor(q);
/// - entry (i, j) of M, C or K is a generalised force of equation i (a force for the lateral
///   rows 0, 3, 6, a moment otherwise) per unit of DOF j (a length or an angle): its value
///   is the SI value times fr9dof::matrix_entry_from_si_multiplier(i, j), the inverse of
///   fr9dof::matrix_entry_si_factor(i, j).
/// Spectrum columns are numbered as SpeedResult's tables: 0..14 the quantities of
/// fr9dof::quantity_names(), 15 (kTrackInputColumn) the track input itself.
#pragma once

#include <string>

#include "fr9dof/analysis.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/matrix.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof::io {

/// @brief The label of `dim` in outputs: unit_label(), but "rad" for a dimensionless value
/// (every dimensionless output is an angle).
FR9DOF_IO_API std::string output_unit(Dimension dim, UnitSystem system);

/// @brief The square of a unit label: "ft" -> "ft^2", "lb ft" -> "(lb ft)^2".
FR9DOF_IO_API std::string squared_unit(const std::string& unit);

/// @brief The dimension of a track input: length (alignment) or angle (crosslevel).
FR9DOF_IO_API Dimension track_input_dimension(TrackInput input);

/// @brief The dimension of spectrum column c (0..14 the quantities, 15 the track input).
FR9DOF_IO_API Dimension spectrum_column_dimension(int column, TrackInput input);

/// @brief Unit of a response quantity q (0..14) itself, e.g. "ft", "rad", "lb".
FR9DOF_IO_API std::string quantity_unit(int q, UnitSystem system);
/// @brief Unit of the PSD of quantity q, e.g. "ft^2/Hz".
FR9DOF_IO_API std::string quantity_psd_unit(int q, UnitSystem system);
/// @brief Unit of the track input itself: alignment "ft" | "m", crosslevel "rad".
FR9DOF_IO_API std::string track_input_unit(TrackInput input, UnitSystem system);
/// @brief Unit of the track input PSD: "ft^2/Hz" | "m^2/Hz" | "rad^2/Hz".
FR9DOF_IO_API std::string track_input_psd_unit(TrackInput input, UnitSystem system);
/// @brief Unit of spectrum column c itself (0..14 quantities, 15 the track input).
FR9DOF_IO_API std::string spectrum_column_unit(int column, TrackInput input, UnitSystem system);
/// @brief Unit of the transfer function of q to the input, e.g. "ft/ft", "rad/ft", "lb/rad".
FR9DOF_IO_API std::string transfer_unit(int q, TrackInput input, UnitSystem system);

/// @brief Multiplier SI -> system for a PSD of dimension dim: 1/si_factor(dim)^2.
FR9DOF_IO_API double psd_from_si_multiplier(Dimension dim, UnitSystem system);
/// @brief Multiplier SI -> system for the PSD column c (0..14 quantities, 15 track input).
FR9DOF_IO_API double spectrum_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// @brief Multiplier SI -> system for the RMS column c (0..14 quantities, 15 track input).
FR9DOF_IO_API double rms_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// @brief Multiplier SI -> system for the transfer function of q to the input.
FR9DOF_IO_API double transfer_from_si_multiplier(int q, TrackInput input, UnitSystem system);

/// @brief Which matrix of the model.
enum class MatrixKind { mass, damping, stiffness };
/// @brief Unit label of entry (i, j) of M, C or K, e.g. "lb/ft", "lb ft/rad", "slug".
FR9DOF_IO_API std::string matrix_unit(MatrixKind kind, int row, int col, UnitSystem system);
/// @brief The matrix M, C or K [SI] in `system`: entry (i, j) times
/// fr9dof::matrix_entry_from_si_multiplier(i, j) (the same factor serves M, C and K).
FR9DOF_IO_API Matrix9 matrix_in_units(const Matrix9& m_si, UnitSystem system);

/// @brief The speed [m/s] in `system`, rounded to 12 significant digits (no conversion
/// noise): 12.192 m/s -> 40 ft/s. (Also declared in io/study.hpp.)
FR9DOF_IO_API double speed_in_units(double speed_m_per_s, UnitSystem system);

/// @brief The speed [m/s] as the console prints it: speed_in_units() in %g and its unit
/// ("40 ft/s").
FR9DOF_IO_API std::string speed_text(double speed_m_per_s, UnitSystem system);

}  // namespace fr9dof::io
