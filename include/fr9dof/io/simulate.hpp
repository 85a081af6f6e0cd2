/// @file io/simulate.hpp
/// @brief `fr9dof simulate` as library calls (docs/cli.md "simulate", docs/model.md section
/// 11), so that a program embedding the library runs it and writes the same files as the CLI:
///
///     SimulationSetup setup = prepare_simulation(study, request);  // model, track
///     SimulationHistories h = simulate_histories(setup);            // the time domain
///     TimeHistoryRms rms = time_history_rms(h.t_s, h.combined.quantities, setup.transient_s);
///     SimulateOutputs out = render_simulate_outputs(study, setup, h, rms);
///
/// The steps are apart so that a caller checks and locks its output folder after the inputs
/// are read (prepare_simulation's errors are the inputs') and before the long computation,
/// and says in its own words when the transient leaves too few samples for the rms
/// (time_history_rms's InvalidParameter).
///
/// The track: a profile CSV (request.profile), or one synthesized from the study's spectra
/// at ds = V h (simulate_synthesis()), each axle on samples of its own, so that none sees a
/// linearly interpolated input (issue 23). The statistics: the rms after the transient
/// with its batch-means error; on a synthesized track, whose spectrum is known, the larger
/// of that and the equivalent-bandwidth error over the synthesis band
/// (simulate_bandwidth_errors()). The comparison printed after the summary: the frequency
/// domain at V over the band the sampled track holds (simulate_band()), like with like.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/io/time_history.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof::io {

/// @brief One simulation as `fr9dof simulate` takes it (its options, in SI).
struct SimulateRequest {
    std::string config;        ///< the config as given: where its errors are located; the summary's first line
    double speed_m_per_s = 0;  ///< V [m/s], > 0
    double duration_s = 0;     ///< T [s], > 0
    double step_s = 2e-3;      ///< h [s], > 0
    /// t0 [s]: the rms over t >= t0; NaN: T / 5
    double transient_s = std::numeric_limits<double>::quiet_NaN();
    std::size_t every = 1;     ///< time_history.csv and its plot: every n-th sample [-], >= 1
    std::uint64_t seed = 1;    ///< of the synthesized track (simulate_synthesis())
    std::string profile;       ///< a profile CSV (read_profile_csv()); "": synthesize the track
    std::string formulation;   ///< "" the study's model options, else model_options_with_override()
};

/// @brief The model at V and the track it runs on, read or synthesized [SI].
struct SimulationSetup {
    SimulateRequest request;
    double transient_s = 0;      ///< t0 [s], the request's or T / 5
    ModelOptions model_options;  ///< the study's, or the request's formulation's
    VehicleModel model;          ///< build_model() at V
    TrackProfileData profile;    ///< the profile read, or synthesized (simulate_synthesis())
};

/// @brief The model and the track of a request, checked before any long work.
/// @throws IoError 65 at request.config when the car is unstable at V
/// (simulate_unstable_problem()); read_profile_csv()'s errors, and IoError 65 at
/// request.profile when the profile is shorter than V T plus the axle spread
/// (profile_length_problem()); IoErrors 65 at request.config (located_problems()) when the
/// study's spectra break the synthesis' rules; InvalidParameter as build_model
FR9DOF_IO_API SimulationSetup prepare_simulation(const Study& study, const SimulateRequest& request);

/// @brief The time histories of a setup: the responses to alignment and to crosslevel
/// (fr9dof::simulate, response_histories) added, and the track under axle 1.
struct SimulationHistories {
    std::vector<double> t_s;     ///< sample times [s], 0 .. T at h
    CombinedHistories combined;  ///< per sample the 15 quantities [SI] and the track under axle 1
};

/// @throws InvalidParameter as fr9dof::simulate
FR9DOF_IO_API SimulationHistories simulate_histories(const SimulationSetup& setup);

/// @brief What `fr9dof simulate` writes and prints.
struct SimulateOutputs {
    SimulateDescription run;        ///< the run, as the summary and the plot state it
    TimeHistoryRms rms;             ///< the rms given, with bandwidth errors on a synthesized track [SI]
    SimulateBand band;              ///< of the frequency-domain comparison [Hz]
    std::vector<OutputFile> files;  ///< time_history.csv, simulate_rms.csv, time_history.svg
    std::string text;               ///< the summary and the band comparison (what simulate prints)
};

/// @brief The files and the printed text of a simulation.
/// @param[in] rms time_history_rms(histories.t_s, histories.combined.quantities,
/// setup.transient_s) [SI]
/// @throws InvalidParameter as analyse_speed
FR9DOF_IO_API SimulateOutputs render_simulate_outputs(const Study& study,
                                                      const SimulationSetup& setup,
                                                      const SimulationHistories& histories,
                                                      const TimeHistoryRms& rms);

}  // namespace fr9dof::io
