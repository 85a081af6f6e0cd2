#include "fr9dof/units.hpp"

namespace fr9dof {

double si_factor(Dimension dim, UnitSystem system) noexcept {
    if (system == UnitSystem::SI) return 1.0;
    constexpr double ft = us::foot_m;
    constexpr double lbf = us::pound_force_N;
    constexpr double slug = us::slug_kg;
    switch (dim) {
        case Dimension::dimensionless: return 1.0;
        case Dimension::length: return ft;
        case Dimension::mass: return slug;
        case Dimension::inertia: return slug * ft * ft;
        case Dimension::force: return lbf;
        case Dimension::force_length: return lbf * ft;
        case Dimension::force_length2: return lbf * ft * ft;
        case Dimension::linear_stiffness: return lbf / ft;
        case Dimension::angular_stiffness: return lbf * ft;
        case Dimension::linear_damping: return lbf / ft;
        case Dimension::angular_damping: return lbf * ft;
        case Dimension::speed: return ft;
        case Dimension::acceleration: return ft;
        case Dimension::frequency: return 1.0;
        case Dimension::spatial_frequency: return 1.0 / ft;
        case Dimension::alignment_psd_constant: return ft;
        case Dimension::crosslevel_psd_constant: return 1.0 / ft;
        case Dimension::length_psd: return ft * ft;
        case Dimension::angle_psd: return 1.0;
        case Dimension::force_psd: return lbf * lbf;
        case Dimension::length_per_length: return 1.0;
        case Dimension::pressure: return lbf / (ft * ft);
    }
    return 1.0;
}

std::string_view unit_label(Dimension dim, UnitSystem system) noexcept {
    const bool si = system == UnitSystem::SI;
    switch (dim) {
        case Dimension::dimensionless: return "-";
        case Dimension::length: return si ? "m" : "ft";
        case Dimension::mass: return si ? "kg" : "slug";
        case Dimension::inertia: return si ? "kg m^2" : "slug ft^2";
        case Dimension::force: return si ? "N" : "lb";
        case Dimension::force_length: return si ? "N m" : "lb ft";
        case Dimension::force_length2: return si ? "N m^2" : "lb ft^2";
        case Dimension::linear_stiffness: return si ? "N/m" : "lb/ft";
        case Dimension::angular_stiffness: return si ? "N m/rad" : "lb ft/rad";
        case Dimension::linear_damping: return si ? "N s/m" : "lb s/ft";
        case Dimension::angular_damping: return si ? "N m s/rad" : "lb ft s/rad";
        case Dimension::speed: return si ? "m/s" : "ft/s";
        case Dimension::acceleration: return si ? "m/s^2" : "ft/s^2";
        case Dimension::frequency: return "Hz";
        case Dimension::spatial_frequency: return si ? "rad/m" : "rad/ft";
        case Dimension::alignment_psd_constant: return si ? "m rad" : "ft rad";
        case Dimension::crosslevel_psd_constant: return si ? "rad^3/m" : "rad^3/ft";
        case Dimension::length_psd: return si ? "m^2/Hz" : "ft^2/Hz";
        case Dimension::angle_psd: return "rad^2/Hz";
        case Dimension::force_psd: return si ? "N^2/Hz" : "lb^2/Hz";
        case Dimension::length_per_length: return "-";
        case Dimension::pressure: return si ? "Pa" : "lb/ft^2";
    }
    return "?";
}

std::string_view to_string(UnitSystem system) noexcept {
    return system == UnitSystem::SI ? "SI" : "US";
}

}  // namespace fr9dof
