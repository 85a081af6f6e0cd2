#include "fr9dof/track_psd.hpp"

#include <cmath>
#include <string>

#include "fr9dof/units.hpp"

namespace fr9dof {

#define FR9DOF_TFIELD(path, sym, desc, dim, expr) \
    TrackField { path, sym, desc, dim, [](TrackPsdParams& t) -> double& { return expr; } }

const std::vector<TrackField>& track_fields() {
    static const std::vector<TrackField> f = {
        FR9DOF_TFIELD("track/alignment_constant", "AX", "centerline alignment psd coefficient",
                      Dimension::alignment_psd_constant, t.alignment_constant),
        FR9DOF_TFIELD("track/crosslevel_constant", "APHI", "cross level psd coefficient",
                      Dimension::crosslevel_psd_constant, t.crosslevel_constant),
        FR9DOF_TFIELD("track/rolloff_frequency", "OMGC", "psd roll off frequency",
                      Dimension::spatial_frequency, t.rolloff_frequency),
        FR9DOF_TFIELD("track/crosslevel_rolloff_frequency", "OMGS", "cross level psd constant",
                      Dimension::spatial_frequency, t.crosslevel_rolloff),
    };
    return f;
}
#undef FR9DOF_TFIELD

std::vector<ParameterProblem> TrackPsdParams::problems() const {
    std::vector<ParameterProblem> out;
    for (const auto& f : track_fields()) {
        const double v = f.get(*this);
        if (!std::isfinite(v))
            out.push_back({std::string(f.path), v, "must be a finite number"});
        else if (f.dimension == Dimension::spatial_frequency ? !(v > 0) : v < 0)
            out.push_back({std::string(f.path), v,
                           f.dimension == Dimension::spatial_frequency ? "must be > 0" : "must be >= 0"});
    }
    return out;
}

void TrackPsdParams::validate() const {
    auto p = problems();
    if (!p.empty()) throw InvalidParameter(std::move(p));
}

TrackPsdParams convert(const TrackPsdParams& t, UnitSystem from, UnitSystem to) {
    TrackPsdParams q = t;
    for (const auto& f : track_fields())
        f.ref(q) = from_si(to_si(f.get(t), f.dimension, from), f.dimension, to);
    return q;
}

double alignment_spatial_psd(const TrackPsdParams& t, double om) {
    return t.alignment_constant / (om * om * (1 + om * om / (t.rolloff_frequency * t.rolloff_frequency)));
}

double crosslevel_spatial_psd(const TrackPsdParams& t, double om) {
    const double oc2 = t.rolloff_frequency * t.rolloff_frequency;
    const double os2 = t.crosslevel_rolloff * t.crosslevel_rolloff;
    return t.crosslevel_constant * oc2 / ((om * om + oc2) * (om * om + os2));
}

double alignment_temporal_psd(const TrackPsdParams& t, double V, double f_hz) {
    // FR9DOF (listing 00256000): PAX = 2 pi AX V / W^2 / (1 + W^2 / V^2 / OMGC^2), W = 2 pi f.
    const double w = 2 * kPi * f_hz;
    const double w2 = w * w, v2 = V * V, oc2 = t.rolloff_frequency * t.rolloff_frequency;
    return 2 * kPi * t.alignment_constant * V / w2 / (1 + w2 / v2 / oc2);
}

double crosslevel_temporal_psd(const TrackPsdParams& t, double V, double f_hz, double c) {
    // FR9DOF: PAPHI = 1.28 pi APHI V^3 OMGC^2 / (W^2 + V^2 OMGS^2) / (W^2 + V^2 OMGC^2);
    // eq. (16) converted with 2 pi / V gives the same with 2 pi (docs/model.md D8).
    const double w = 2 * kPi * f_hz;
    const double w2 = w * w, v2 = V * V;
    const double oc2 = t.rolloff_frequency * t.rolloff_frequency;
    const double os2 = t.crosslevel_rolloff * t.crosslevel_rolloff;
    return c * kPi * t.crosslevel_constant * V * v2 * oc2 / (w2 + v2 * os2) / (w2 + v2 * oc2);
}

TrackPsdParams sample_track() {
    TrackPsdParams t{1.104e-7, 1.104e-7, 0.2513, 0.134};  // manual chapter 4, US units
    return convert(t, UnitSystem::US, UnitSystem::SI);
}

}  // namespace fr9dof
