/// @file track_psd.hpp
/// @brief Track irregularity spectra: manual eqs. (15) and (16), spatial and temporal.
///
/// Spatial, single sided, Omega the spatial frequency [rad/m]:
///   alignment  S_a(Omega) = A_a / [Omega^2 (1 + Omega^2/Omega_c^2)]            [m^2/(rad/m)]
///   crosslevel S_s(Omega) = A_s Omega_c^2 / [(Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2)] [rad^2/(rad/m)]
/// Temporal at speed V, f [Hz], w = 2 pi f = Omega V:  S(f) = (2 pi / V) S(w / V).
/// FR9DOF converts the crosslevel PSD with 1.28 pi instead of 2 pi (docs/model.md D8).
#pragma once

#include <string_view>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/error.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof {

/// @brief Parameters of the track spectra (FR9DOF card 3), SI.
struct FR9DOF_API TrackPsdParams {
    double alignment_constant;     ///< AX = A_a [m rad]
    double crosslevel_constant;    ///< APHI = A_s [rad^3/m]
    double rolloff_frequency;      ///< OMGC = Omega_c [rad/m]
    double crosslevel_rolloff;     ///< OMGS = Omega_s [rad/m]

    std::vector<ParameterProblem> problems() const;
    void validate() const;  ///< @throws InvalidParameter
};

/// @brief S_a(Omega) [m^2/(rad/m)], eq. (15). @param[in] omega_spatial [rad/m], > 0
FR9DOF_API double alignment_spatial_psd(const TrackPsdParams& t, double omega_spatial);
/// @brief S_s(Omega) [rad^2/(rad/m)], eq. (16). @param[in] omega_spatial [rad/m], >= 0
FR9DOF_API double crosslevel_spatial_psd(const TrackPsdParams& t, double omega_spatial);

/// @brief Temporal alignment PSD [m^2/Hz] at f [Hz], speed [m/s].
FR9DOF_API double alignment_temporal_psd(const TrackPsdParams& t, double speed, double f_hz);
/// @brief Temporal crosslevel PSD [rad^2/Hz] at f [Hz], speed [m/s].
/// @param[in] conversion_factor_over_pi 2 for eq. (16) (default); FR9DOF used 1.28
FR9DOF_API double crosslevel_temporal_psd(const TrackPsdParams& t, double speed, double f_hz,
                               double conversion_factor_over_pi = 2.0);

/// @brief Description of one track parameter (as ParameterField in vehicle.hpp).
struct TrackField {
    std::string_view path;         ///< JSON path, e.g. "track/alignment_constant"
    std::string_view symbol;       ///< FR9DOF symbol, e.g. "AX"
    std::string_view description;  ///< e.g. "centerline alignment PSD coefficient"
    Dimension dimension;
    double& (*ref)(TrackPsdParams&);
    double get(const TrackPsdParams& t) const { return ref(const_cast<TrackPsdParams&>(t)); }
};
/// @brief AX, APHI, OMGC, OMGS in card order.
FR9DOF_API const std::vector<TrackField>& track_fields();
/// @brief Converts every track field between unit systems.
FR9DOF_API TrackPsdParams convert(const TrackPsdParams& t, UnitSystem from, UnitSystem to);

/// @brief The sample run's track (manual chapter 4), SI.
FR9DOF_API TrackPsdParams sample_track();

}  // namespace fr9dof
