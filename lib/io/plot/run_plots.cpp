// The plots of a run (what `fr9dof run` and `fr9dof plot` draw), recipes over the SVG
// engine (svg.hpp):
//   rms_vs_speed.svg            RMS of every quantity against speed, both inputs (several
//                               speeds only; unstable speeds ringed)
//   psd_<input>_<quantity>.svg  the manual's 12 PSD plots (front truck lateral and warp,
//                               car body lateral and roll, contact force axles 1 and 3)
//   transfer_<input>.svg        transfer magnitude of the 9 DOFs (3 x 3 panels)
//   transfer_<input>_forces.svg transfer magnitude of the 4 axle forces and 2 centerplate
//                               quantities (2 x 3 panels)
// Every speed of a run is overlaid with one colour per speed and a legend (a colour scale
// beyond 10 speeds). The data: PlotData, from the results (plot_data below) or from a
// results.json (svg_plot.cpp), so that `run` and `plot` give the same files.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fr9dof/io/format.hpp"
#include "fr9dof/io/units.hpp"
#include "plot_detail.hpp"
#include "svg.hpp"

namespace fr9dof::io::detail {

namespace {


/// A value as results.json would give it back: non-finite numbers are null there, NaN here.
double finite_or_nan(double v) { return std::isfinite(v) ? v : kNaN; }

constexpr const char* kInputKeys[] = {"alignment", "crosslevel"};

/// One run as the plots show it: legend text, colour and dash.
struct RunStyle {
    std::string legend;
    std::string key;  // the speed alone
    std::string color, dash;
};

std::vector<RunStyle> run_styles(const PlotData& d) {
    std::vector<RunStyle> styles;
    const std::size_t n = d.runs.size();
    for (std::size_t k = 0; k < n; ++k) {
        const PlotRun& r = d.runs[k];
        RunStyle v;
        v.key = fmt::format("{:g}", r.speed);
        v.legend = fmt::format("V = {:g} {}{}", r.speed, d.speed_unit, r.unstable ? " (unstable)" : "");
        // Stable speeds are solid, unstable ones dashed: no other line style is used.
        v.color = n > kMaxLegendEntries ? scale_colour(k, n)
                                        : std::string(kPalette[k % std::size(kPalette)]);
        v.dash = r.unstable ? std::string("6,3") : std::string();
        styles.push_back(std::move(v));
    }
    return styles;
}

}  // namespace

PlotData plot_data(const Study& config, const std::vector<SpeedResult>& results) {
    const UnitSystem s = config.unit_system;
    const bool transfer = config.outputs.transfer_for(results.size());
    const auto& names = quantity_names();
    PlotData d;
    d.label = config.label;
    d.unit_system = std::string(to_string(s));
    d.formulation = std::string(to_string(config.analysis.model.formulation()));
    d.speed_unit = std::string(unit_label(Dimension::speed, s));
    for (int q = 0; q < kQuantities; ++q) d.rms_unit[std::size_t(q)] = quantity_unit(q, s);
    int psd_column[kPsdPlots];
    for (int i = 0; i < kPsdPlots; ++i) {
        psd_column[i] = int(std::find(names.begin(), names.end(), kPsdPlotQuantities[i]) - names.begin());
        for (int in = 0; in < 2; ++in)
            d.psd_unit[std::size_t(in)][std::size_t(i)] = quantity_psd_unit(psd_column[i], s);
    }
    for (int in = 0; in < 2; ++in)
        for (int q = 0; q < kQuantities; ++q)
            d.transfer_unit[std::size_t(in)][std::size_t(q)] =
                transfer_unit(q, in == 0 ? TrackInput::alignment : TrackInput::crosslevel, s);
    d.runs.reserve(results.size());
    for (const SpeedResult& r : results) {
        PlotRun run;
        run.speed = speed_in_units(r.speed, s);
        run.unstable = r.stability.checked && !r.stability.stable;
        run.f_hz.reserve(r.f_hz.size());
        for (double f : r.f_hz) run.f_hz.push_back(finite_or_nan(f));
        const auto n = static_cast<Index>(r.f_hz.size());
        for (int in = 0; in < 2; ++in) {
            const TrackInput input = in == 0 ? TrackInput::alignment : TrackInput::crosslevel;
            const InputResponse& resp = in == 0 ? r.alignment : r.crosslevel;
            PlotInput& p = run.inputs[std::size_t(in)];
            for (int q = 0; q < kQuantities; ++q)
                p.rms[std::size_t(q)] =
                    finite_or_nan(resp.rms[q] * rms_from_si_multiplier(q, input, s));
            for (int i = 0; i < kPsdPlots; ++i) {
                const int c = psd_column[i];
                const double k = spectrum_from_si_multiplier(c, input, s);
                std::vector<double>& v = p.psd[std::size_t(i)];
                v.assign(static_cast<std::size_t>(n), 0.0);  // rows missing: 0, as before
                for (Index j = 0; j < n && j < resp.psd.rows(); ++j)
                    v[std::size_t(j)] = finite_or_nan(resp.psd(j, c) * k);
            }
            p.has_transfer = transfer;
            if (!transfer) continue;
            for (int q = 0; q < kQuantities; ++q) {
                const double k = transfer_from_si_multiplier(q, input, s);
                std::vector<double>& v = p.transfer_magnitude[std::size_t(q)];
                v.assign(static_cast<std::size_t>(n), 0.0);
                for (Index j = 0; j < n && j < resp.transfer.rows(); ++j)
                    v[std::size_t(j)] = finite_or_nan(std::abs(resp.transfer(j, q)) * k);
            }
        }
        d.runs.push_back(std::move(run));
    }
    return d;
}
std::vector<OutputFile> render_plots(const PlotData& d) {
    const auto styles = run_styles(d);
    const std::string subtitle =
        fmt::format("{}{}formulation {}, {} units", d.label, d.label.empty() ? "" : "  |  ",
                    d.formulation, d.unit_system);
    std::vector<OutputFile> files;
    const std::string& speed_unit = d.speed_unit;
    const auto& names = quantity_names();

    // RMS versus speed, each quantity, both inputs, unstable speeds ringed: what a speed
    // study is read from. Only for runs of several speeds.
    if (d.runs.size() > 1) {
        std::vector<std::size_t> order(d.runs.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return d.runs[a].speed < d.runs[b].speed;
        });
        std::vector<Panel> panels;
        bool any_unstable = false;
        for (const PlotRun& r : d.runs) any_unstable = any_unstable || r.unstable;
        for (int qi = 0; qi < kQuantities; ++qi) {
            Panel p;
            p.linear_x = true;
            p.title = quantity_title(std::string(names[qi]));
            p.x_label = fmt::format("Speed [{}]", speed_unit);
            p.y_label = fmt::format("RMS [{}]", pretty_unit(d.rms_unit[std::size_t(qi)]));
            for (int in = 0; in < 2; ++in) {
                Series sr;
                sr.label = std::string(kInputKeys[in]) + " input";
                sr.color = in == 0 ? "#1f77b4" : "#d62728";
                sr.markers = true;  // the computed speeds: the line between them is no data
                for (std::size_t k : order) {
                    sr.x.push_back(d.runs[k].speed);
                    sr.y.push_back(d.runs[k].inputs[std::size_t(in)].rms[std::size_t(qi)]);
                    sr.marked.push_back(d.runs[k].unstable);
                }
                p.series.push_back(std::move(sr));
            }
            panels.push_back(std::move(p));
        }
        const std::string note =
            any_unstable ? "  |  ringed: unstable speed (not a stationary response)" : "";
        files.push_back({"rms_vs_speed.svg",
                         render_grid("RMS response versus speed, alignment and crosslevel inputs",
                                     subtitle + note, panels, 3)});
    }

    for (int in = 0; in < 2; ++in) {
        const std::string input = kInputKeys[in];
        const std::string input_text = input + " input";
        for (int i = 0; i < kPsdPlots; ++i) {
            const std::string q(kPsdPlotQuantities[i]);
            Panel p;
            p.speed_unit = speed_unit;
            p.title = fmt::format("{} PSD, {}", quantity_title(q), input_text);
            p.x_label = "Frequency [Hz]";
            p.y_label = fmt::format("PSD [{}]", pretty_unit(d.psd_unit[std::size_t(in)][std::size_t(i)]));
            p.series.reserve(d.runs.size());
            for (std::size_t k = 0; k < d.runs.size(); ++k) {
                const RunStyle& v = styles[k];
                p.series.push_back({v.legend, d.runs[k].f_hz,
                                    d.runs[k].inputs[std::size_t(in)].psd[std::size_t(i)], v.color,
                                    v.dash, {}, v.key});
            }
            files.push_back({fmt::format("psd_{}_{}.svg", input, q), render_single(p, subtitle)});
        }

        // Transfer magnitudes: the 9 DOFs, then the forces and centerplate quantities.
        // Runs without transfer tables (a lean speed study) get no transfer plots.
        const bool has_transfer =
            !d.runs.empty() && std::all_of(d.runs.begin(), d.runs.end(), [&](const PlotRun& r) {
                return r.inputs[std::size_t(in)].has_transfer;
            });
        if (!has_transfer) continue;
        auto transfer_panels = [&](int first, int last) {
            std::vector<Panel> panels;
            for (int qi = first; qi < last; ++qi) {
                Panel p;
                p.speed_unit = speed_unit;
                p.title = quantity_title(std::string(names[qi]));
                p.x_label = "Frequency [Hz]";
                p.y_label = fmt::format(
                    "|H| [{}]", pretty_unit(d.transfer_unit[std::size_t(in)][std::size_t(qi)]));
                for (std::size_t k = 0; k < d.runs.size(); ++k) {
                    const RunStyle& v = styles[k];
                    p.series.push_back(
                        {v.legend, d.runs[k].f_hz,
                         d.runs[k].inputs[std::size_t(in)].transfer_magnitude[std::size_t(qi)],
                         v.color, v.dash, {}, v.key});
                }
                panels.push_back(std::move(p));
            }
            return panels;
        };
        files.push_back(
            {fmt::format("transfer_{}.svg", input),
             render_grid(fmt::format("Transfer function magnitudes of the 9 DOFs, {}", input_text),
                         subtitle, transfer_panels(0, kDofs), 3)});
        files.push_back(
            {fmt::format("transfer_{}_forces.svg", input),
             render_grid(fmt::format("Transfer function magnitudes of the forces, {}", input_text),
                         subtitle, transfer_panels(kDofs, kQuantities), 3)});
    }
    return files;
}
}  // namespace fr9dof::io::detail
