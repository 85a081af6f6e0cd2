// The units of every output: include/fr9dof/io/units.hpp (the one table of labels and
// factors; the factors themselves are the core's si_factor() and
// matrix_entry_from_si_multiplier()).
#include "fr9dof/io/units.hpp"

#include <fmt/core.h>

#include <cmath>
#include <string>

#include "fr9dof/io/format.hpp"
#include "fr9dof/response.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof::io {

namespace {

bool is_lateral(int dof) { return dof_dimension(dof) == Dimension::length; }

}  // namespace

std::string output_unit(Dimension d, UnitSystem s) {
    if (d == Dimension::dimensionless) return "rad";
    return std::string(unit_label(d, s));
}

std::string squared_unit(const std::string& u) {
    if (u.find_first_of(" /*") != std::string::npos) return "(" + u + ")^2";
    return u + "^2";
}

Dimension track_input_dimension(TrackInput input) {
    return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
}

Dimension spectrum_column_dimension(int column, TrackInput input) {
    return column == kTrackInputColumn ? track_input_dimension(input) : quantity_dimension(column);
}

std::string quantity_unit(int q, UnitSystem system) {
    return output_unit(quantity_dimension(q), system);
}
std::string quantity_psd_unit(int q, UnitSystem system) {
    return squared_unit(quantity_unit(q, system)) + "/Hz";
}
std::string track_input_unit(TrackInput input, UnitSystem system) {
    return output_unit(track_input_dimension(input), system);
}
std::string track_input_psd_unit(TrackInput input, UnitSystem system) {
    return squared_unit(track_input_unit(input, system)) + "/Hz";
}
std::string spectrum_column_unit(int column, TrackInput input, UnitSystem system) {
    return output_unit(spectrum_column_dimension(column, input), system);
}
std::string transfer_unit(int q, TrackInput input, UnitSystem system) {
    return quantity_unit(q, system) + "/" + track_input_unit(input, system);
}

double psd_from_si_multiplier(Dimension dim, UnitSystem system) {
    const double f = si_factor(dim, system);
    return 1.0 / (f * f);
}
double spectrum_from_si_multiplier(int column, TrackInput input, UnitSystem system) {
    return psd_from_si_multiplier(spectrum_column_dimension(column, input), system);
}
double rms_from_si_multiplier(int column, TrackInput input, UnitSystem system) {
    return 1.0 / si_factor(spectrum_column_dimension(column, input), system);
}
double transfer_from_si_multiplier(int q, TrackInput input, UnitSystem system) {
    return si_factor(track_input_dimension(input), system) / si_factor(quantity_dimension(q), system);
}

std::string matrix_unit(MatrixKind kind, int row, int col, UnitSystem s) {
    const bool lr = is_lateral(row), lc = is_lateral(col);
    const std::string force(unit_label(Dimension::force, s));
    switch (kind) {
        case MatrixKind::stiffness:
            if (lr && lc) return std::string(unit_label(Dimension::linear_stiffness, s));
            if (lr) return force + "/rad";
            if (lc) return force;
            return std::string(unit_label(Dimension::angular_stiffness, s));
        case MatrixKind::damping:
            if (lr && lc) return std::string(unit_label(Dimension::linear_damping, s));
            if (lr) return force + " s/rad";
            if (lc) return force + " s";
            return std::string(unit_label(Dimension::angular_damping, s));
        case MatrixKind::mass:
            if (lr && lc) return std::string(unit_label(Dimension::mass, s));
            if (lr || lc)
                return std::string(unit_label(Dimension::mass, s)) + " " +
                       std::string(unit_label(Dimension::length, s));
            return std::string(unit_label(Dimension::inertia, s));
    }
    return "";
}

Matrix9 matrix_in_units(const Matrix9& m_si, UnitSystem system) {
    Matrix9 m;
    for (int i = 0; i < kDofs; ++i)
        for (int j = 0; j < kDofs; ++j) m(i, j) = m_si(i, j) * matrix_entry_from_si_multiplier(i, j, system);
    return m;
}

double speed_in_units(double speed_m_per_s, UnitSystem system) {
    const double v = from_si(speed_m_per_s, Dimension::speed, system);
    if (!std::isfinite(v)) return v;
    return std::stod(fmt::format("{:.12g}", v));
}

std::string speed_text(double speed_m_per_s, UnitSystem s) {
    return fmt::format("{:g} {}", speed_in_units(speed_m_per_s, s), unit_label(Dimension::speed, s));
}

}  // namespace fr9dof::io
