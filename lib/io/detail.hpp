// Internal interface of the I/O library (lib/io/*.cpp, the fuzz targets and the tests that
// reach inside it). Not installed: nlohmann::json appears here and nowhere public. The input
// wing's declarations are in input/input.hpp (included here).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"
#include "input/input.hpp"  // the input wing's (configs, decks, rules, text)

namespace fr9dof::io::detail {

// ------------------------------------------------------------------------------------------
// Units of the outputs (results_json.cpp)

/// Unit of a response quantity q (0..14) itself, e.g. "ft", "rad", "lb".
std::string quantity_unit(int q, UnitSystem system);
/// Unit of the PSD of quantity q, e.g. "ft^2/Hz".
std::string quantity_psd_unit(int q, UnitSystem system);
/// Unit of the track input itself: alignment "ft" | "m", crosslevel "rad".
std::string track_input_unit(TrackInput input, UnitSystem system);
/// Unit of the track input PSD.
std::string track_input_psd_unit(TrackInput input, UnitSystem system);
/// Unit of the transfer function of q to the input, e.g. "ft/ft", "rad/ft", "lb/rad".
std::string transfer_unit(int q, TrackInput input, UnitSystem system);

/// Multiplier SI -> system for a PSD of dimension dim: 1/si_factor(dim)^2.
double psd_from_si_multiplier(Dimension dim, UnitSystem system);
/// Multiplier SI -> system for the PSD column c (0..14 quantities, 15 track input).
double spectrum_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// Multiplier SI -> system for the RMS column c (0..14 quantities, 15 track input).
double rms_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// Multiplier SI -> system for the transfer function of q to the input.
double transfer_from_si_multiplier(int q, TrackInput input, UnitSystem system);

/// Which matrix of the model.
enum class MatrixKind { mass, damping, stiffness };
/// Multiplier SI -> system of entry (i, j) of M, C or K (the same factor serves M, C, K).
double matrix_from_si_multiplier(int row, int col, UnitSystem system);
/// Unit label of entry (i, j) of M, C or K, e.g. "lb/ft", "lb ft/rad", "slug".
std::string matrix_unit(MatrixKind kind, int row, int col, UnitSystem system);
/// The matrix in the config's unit system.
Matrix9 matrix_in_units(const Matrix9& m_si, UnitSystem system);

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

/// The quantities of the PSD plots psd_<input>_<quantity>.svg (the manual's 12 plots).
inline constexpr std::string_view kPsdPlotQuantities[] = {
    "front_truck_lateral",  "front_truck_warp",     "car_body_lateral",
    "car_body_roll",        "axle_1_lateral_force", "axle_3_lateral_force"};
inline constexpr int kPsdPlots = 6;

/// What the plots draw, in the config's unit system: the part of results.json that
/// render_plots reads. Non-finite values are NaN (a break in a line).
struct PlotInput {
    std::array<double, kQuantities> rms{};  ///< [quantity unit]
    /// PSD of kPsdPlotQuantities[i] at each frequency [quantity unit^2/Hz]
    std::array<std::vector<double>, kPsdPlots> psd;
    /// |H| of every quantity at each frequency [quantity unit / input unit]; empty when
    /// the run has no transfer tables (has_transfer false)
    std::array<std::vector<double>, kQuantities> transfer_magnitude;
    bool has_transfer = false;
};
struct PlotRun {
    double speed = 0;       ///< [config speed unit]
    bool unstable = false;  ///< checked and found unstable
    std::vector<double> f_hz;
    std::array<PlotInput, 2> inputs;  ///< alignment, crosslevel
};
struct PlotData {
    std::string label;
    std::string formulation = "?", unit_system = "?";  ///< as written in the subtitle
    std::string speed_unit;                           ///< "ft/s", "m/s"
    std::array<std::string, kQuantities> rms_unit;    ///< per quantity ("ft", "rad", "lb")
    std::array<std::array<std::string, kPsdPlots>, 2> psd_unit;         ///< per input
    std::array<std::array<std::string, kQuantities>, 2> transfer_unit;  ///< per input
    std::vector<PlotRun> runs;
};

/// The plot data of a run's results, straight from the results (what `run` draws).
PlotData plot_data(const Study& config, const std::vector<SpeedResult>& results);

/// The plot data of a results.json value (what `plot` draws). Each run's unit system and
/// formulation (its own, or the file's for a results.json before format version 2) must be
/// the same: a file merged from runs in US and SI units, or of both formulations, is
/// refused, not drawn on wrong axes.
/// @throws IoError (65) with a JSON pointer when a key the plots need is missing or wrong
PlotData plot_data(const nlohmann::json& results, const std::string& source);

/// One RFC 4180 field: quoted when it holds a comma, a quote, CR or LF.
std::string csv_field(std::string_view text);

/// Every SVG plot of a run: rms_vs_speed.svg for several speeds, the 12 PSD plots, and the
/// transfer plots when every run has transfer magnitudes.
std::vector<OutputFile> render_plots(const PlotData& data);

/// One curve of render_curves_svg.
struct PlotCurve {
    std::string label;
    std::vector<double> x, y;
};

/// One log-log plot of curves (the body-point acceleration PSDs of io/ride.hpp) as SVG text;
/// non-finite and non-positive points are left out.
std::string render_curves_svg(const std::string& title, const std::string& subtitle,
                              const std::string& x_label, const std::string& y_label,
                              const std::vector<PlotCurve>& curves);

}  // namespace fr9dof::io::detail
