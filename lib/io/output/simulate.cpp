// `fr9dof simulate`'s recipe (io/simulate.hpp): the model and the track, the two time
// histories, the statistics and the band comparison, and the files of io/time_history.hpp.
#include "fr9dof/io/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fr9dof/analysis.hpp"
#include "fr9dof/error.hpp"
#include "fr9dof/io/problems.hpp"
#include "fr9dof/io/track_profile.hpp"
#include "fr9dof/stability.hpp"
#include "fr9dof/time_domain.hpp"

namespace fr9dof::io {

SimulationSetup prepare_simulation(const Study& study, const SimulateRequest& r) {
    const UnitSystem s = study.unit_system;
    const double V = r.speed_m_per_s;
    SimulationSetup setup;
    setup.request = r;
    setup.transient_s = std::isnan(r.transient_s) ? r.duration_s / 5 : r.transient_s;
    setup.model_options = model_options_with_override(study, r.formulation);
    setup.model = build_model(study.vehicle, V, setup.model_options);
    const StabilityFlag st = stability_flag(setup.model);
    if (!st.stable)
        throw IoError(data_error, r.config, simulate_unstable_problem(V, st.max_real_part, s));

    // The track: a profile CSV, or one synthesized at ds = V h.
    const auto& delays = setup.model.axle_delay_distance;
    const double longest = *std::max_element(delays.begin(), delays.end());
    if (!r.profile.empty()) {
        setup.profile = read_profile_csv(r.profile);
        if (auto m = profile_length_problem(setup.profile, V * r.duration_s + longest, s);
            !m.empty())
            throw IoError(data_error, r.profile, m);
        return setup;
    }
    // Each axle on samples of its own (the same track between the samples), so that none
    // sees a linearly interpolated input (issue 23).
    const double sign = setup.model_options.corrections.delay_lags ? -1.0 : 1.0;
    std::vector<double> offsets;
    for (double l : delays) offsets.push_back(sign * l);
    try {
        setup.profile = synthesize_track_profile(
            study.track, simulate_synthesis(V, r.duration_s, r.step_s, longest, r.seed), offsets);
    } catch (const InvalidParameter& e) {
        throw located_problems(e, r.config);  // the spectra are the config's
    }
    return setup;
}

SimulationHistories simulate_histories(const SimulationSetup& setup) {
    const SampledProfile ya = alignment_of(setup.profile), yc = crosslevel_of(setup.profile);
    SimulationOptions so;
    so.time_step = setup.request.step_s;
    so.duration = setup.request.duration_s;
    const SimulationResult ra = simulate(setup.model, TrackInput::alignment, ya, so);
    const SimulationResult rc = simulate(setup.model, TrackInput::crosslevel, yc, so);
    const auto qa = response_histories(setup.model, TrackInput::alignment, ya, ra);
    const auto qc = response_histories(setup.model, TrackInput::crosslevel, yc, rc);
    SimulationHistories h;
    h.combined = combine_histories(ra.t, setup.request.speed_m_per_s, qa, qc, ya, yc);
    h.t_s = ra.t;
    return h;
}

SimulateOutputs render_simulate_outputs(const Study& study, const SimulationSetup& setup,
                                        const SimulationHistories& h, const TimeHistoryRms& rms) {
    const SimulateRequest& r = setup.request;
    const UnitSystem s = study.unit_system;
    const double V = r.speed_m_per_s;
    const TrackProfileData& prof = setup.profile;
    SimulateOutputs out;
    out.rms = rms;
    // On the synthesized track the spectrum is known: the rms's error from its equivalent
    // bandwidth over the synthesis band (a profile's spectrum is not: batch means, said so).
    if (r.profile.empty()) {
        const double record = h.t_s.back() - setup.transient_s;
        const double n = double(prof.distance.size());
        out.rms = with_bandwidth_errors(
            out.rms, simulate_bandwidth_errors(study, setup.model_options, V, 1 / (n * r.step_s),
                                               0.5 / r.step_s, record));
    }
    SimulateDescription& run = out.run;
    run.config = r.config;
    run.label = study.label;
    run.unit_system = s;
    run.formulation = std::string(to_string(setup.model_options.formulation()));
    run.speed_m_per_s = V;
    run.duration_s = r.duration_s;
    run.step_s = r.step_s;
    run.transient_s = setup.transient_s;
    run.profile = r.profile;
    run.seed = r.seed;
    run.batches = kSimulateRmsBatches;
    // The frequency domain over the band the sampled track holds (docs/cli.md): like with like.
    out.band = simulate_band(V, prof.distance.size(), prof.distance[1] - prof.distance[0]);
    AnalysisOptions fo = study.analysis;
    fo.model = setup.model_options;
    fo.check_stability = false;  // prepare_simulation checked it
    const SpeedResult fd =
        analyse_speed(study.vehicle, study.track, V, simulate_band_grid(out.band), fo);
    const CombinedHistories& c = h.combined;
    out.files = {{"time_history.csv", render_time_history_csv(h.t_s, c.quantities, c.alignment_m,
                                                              c.crosslevel_rad, s, r.every)},
                 {"simulate_rms.csv", render_simulate_rms_csv(out.rms, s)},
                 {"time_history.svg", render_simulate_svg(run, h.t_s, c.quantities, c.alignment_m,
                                                          c.crosslevel_rad, r.every)}};
    out.text = render_simulate_summary(run, out.rms) +
               render_simulate_band_comparison(run, out.rms, out.band, fd);
    return out;
}

}  // namespace fr9dof::io
