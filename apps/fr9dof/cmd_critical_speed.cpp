// `fr9dof critical-speed CONFIG --from V1 --to V2 [--tol T] [--steps N]
//                        [--formulation fr9dof|corrected] [--json] [--loci] [--plot FILE.svg]`
//
// The lowest speed in [V1, V2] (config units) at which a mode's damping ratio crosses
// zero (fr9dof::critical_speed, docs/stability.md), the mode that goes unstable, and with
// --plot a hand-written SVG of the tracked modes: damping ratio and damped frequency
// against speed. With --json exactly one JSON object goes to stdout.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "fr9dof/stability.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct CriticalOptions {
    std::string config;
    double from = kNaN;  // [config units]
    double to = kNaN;    // [config units]
    double tol = 0.01;   // [config units]
    int steps = 100;
    std::string formulation;
    bool json = false;
    bool loci = false;
    std::string plot;
};

/// Speed [m/s] -> config units, 12 significant digits (results_json.cpp).
constexpr auto in_units = io::speed_in_units;

// ---------------------------------------------------------------------------------------
// The SVG plot (hand-written): two panels sharing the speed axis, a legend below.

using io::xml_escape;

/// "Nice" tick positions covering [lo, hi] (steps of 1, 2 or 5 times a power of ten).
std::vector<double> nice_ticks(double lo, double hi, int target = 6) {
    std::vector<double> ticks;
    if (!(hi > lo)) return {lo};
    const double raw = (hi - lo) / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * p;
        if (step >= raw) break;
    }
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    return ticks;
}

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
const char* const kDashes[] = {"", "8,4", "2,3", "10,3,2,3"};

struct Curve {
    std::string label;
    std::vector<double> x;          // speed [config units]
    std::vector<double> damping;    // [-], NaN breaks the line
    std::vector<double> frequency;  // damped frequency [Hz], NaN breaks the line
    bool critical = false;
};

struct Frame {
    double left, top, width, height;
    double x0, x1, y0, y1;
    double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
    double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void draw_axes(std::string& svg, const Frame& f, const std::string& title,
               const std::string& x_label, const std::string& y_label) {
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
        "stroke=\"#000\"/>\n",
        f.left, f.top, f.width, f.height);
    for (double t : nice_ticks(f.x0, f.x1, 8)) {
        const double x = f.px(t);
        svg += fmt::format(
            "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n"
            "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
            x, f.top, f.top + f.height, f.top + f.height + 16, t);
    }
    for (double t : nice_ticks(f.y0, f.y1, 6)) {
        const double y = f.py(t);
        svg += fmt::format(
            "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n"
            "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
            f.left, y, f.left + f.width, f.left - 6, y + 4, t);
    }
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
        "font-weight=\"bold\">{}</text>\n",
        f.left + f.width / 2, f.top - 8, xml_escape(title));
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       f.left + f.width / 2, f.top + f.height + 34, xml_escape(x_label));
    svg += fmt::format(
        "<text transform=\"translate({:.1f},{:.1f}) rotate(-90)\" "
        "text-anchor=\"middle\">{}</text>\n",
        f.left - 48, f.top + f.height / 2, xml_escape(y_label));
}

void draw_curve(std::string& svg, const Frame& f, const std::vector<double>& x,
                const std::vector<double>& y, const std::string& style) {
    std::string points;
    auto flush = [&] {
        if (!points.empty()) {
            svg += fmt::format("<polyline fill=\"none\" {} points=\"{}\"/>\n", style, points);
            points.clear();
        }
    };
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(y[k]) || y[k] < f.y0 || y[k] > f.y1) {
            flush();
            continue;
        }
        points += fmt::format("{}{:.2f},{:.2f}", points.empty() ? "" : " ", f.px(x[k]), f.py(y[k]));
    }
    flush();
}

std::string render_plot(const std::vector<Curve>& curves, double v_from, double v_to, double v_crit,
                        const std::string& unit, const std::string& title) {
    constexpr double width = 960, left = 80, right = 30, panel_h = 300, gap = 80, top = 60;
    const double plot_w = width - left - right;
    const double legend_top = top + 2 * panel_h + gap + 60;
    const double height = legend_top + 18.0 * static_cast<double>(curves.size() + 1) + 20;

    double z_lo = -0.05, z_hi = 0.0, f_hi = 0.0;
    for (const Curve& c : curves) {
        for (std::size_t k = 0; k < c.x.size(); ++k) {
            if (std::isfinite(c.damping[k])) {
                z_lo = std::min(z_lo, c.damping[k]);
                z_hi = std::max(z_hi, c.damping[k]);
            }
            if (std::isfinite(c.frequency[k])) f_hi = std::max(f_hi, c.frequency[k]);
        }
    }
    z_hi = std::min(1.0, z_hi) + 0.02;
    z_lo -= 0.02;
    if (!(f_hi > 0.0)) f_hi = 1.0;
    f_hi *= 1.05;

    const Frame damping{left, top, plot_w, panel_h, v_from, v_to, z_lo, z_hi};
    const Frame frequency{left, top + panel_h + gap, plot_w, panel_h, v_from, v_to, 0.0, f_hi};
    const std::string speed_label = fmt::format("speed [{}]", unit);

    std::string svg = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
        "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n"
        "<text x=\"{2:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" "
        "font-weight=\"bold\">{3}</text>\n",
        width, height, width / 2, xml_escape(title));
    draw_axes(svg, damping, "damping ratio of the tracked modes", speed_label, "damping ratio [-]");
    draw_axes(svg, frequency, "damped frequency of the tracked modes", speed_label,
              "damped frequency [Hz]");
    // Zero damping: the stability boundary.
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#000\" "
        "stroke-width=\"1.5\"/>\n",
        damping.left, damping.py(0.0), damping.left + damping.width, damping.py(0.0));
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">stable above, "
        "unstable below</text>\n",
        damping.left + damping.width - 4, damping.py(0.0) - 4);
    if (std::isfinite(v_crit)) {  // NaN: none in the range
        for (const Frame* f : {&damping, &frequency}) {
            svg += fmt::format(
                "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\" "
                "stroke-dasharray=\"6,4\"/>\n",
                f->px(v_crit), f->top, f->top + f->height);
        }
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">critical speed {:.5g} {}</text>\n",
                           damping.px(v_crit) + 4, damping.top + 14, v_crit, unit);
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const Curve& c = curves[i];
        const std::string dash = kDashes[(i / 10) % 4];
        const std::string style = fmt::format(
            "stroke=\"{}\" stroke-width=\"{}\"{}", kPalette[i % 10], c.critical ? 2.5 : 1.5,
            dash.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", dash));
        draw_curve(svg, damping, c.x, c.damping, style);
        draw_curve(svg, frequency, c.x, c.frequency, style);
        const double y = legend_top + 18.0 * static_cast<double>(i + 1);
        svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" {}/>\n",
                           left, y - 4, left + 30, y - 4, style);
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", left + 38, y,
                           xml_escape(c.label));
    }
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-weight=\"bold\">oscillatory modes "
        "whose damping ratio falls below 0.5 in the range (heavier line: the mode "
        "that goes unstable)</text>\n",
        left, legend_top);
    svg += "</svg>\n";
    return svg;
}

std::vector<Curve> plot_curves(const CriticalSpeedResult& r, UnitSystem units) {
    std::vector<double> x;
    for (double v : r.speeds) x.push_back(in_units(v, units));
    std::vector<Curve> curves;
    for (std::size_t l = 0; l < r.loci.size(); ++l) {
        const ModeLocus& locus = r.loci[l];
        Curve c;
        c.x = x;
        c.critical = static_cast<int>(l) == r.locus;
        c.damping.assign(x.size(), kNaN);
        c.frequency.assign(x.size(), kNaN);
        int oscillatory = 0;
        double min_zeta = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < x.size(); ++k) {
            if (!(locus.damped_frequency_hz[k] > 0.0)) continue;  // absent or real: not drawn
            ++oscillatory;
            c.damping[k] = locus.damping_ratio[k];
            c.frequency[k] = locus.damped_frequency_hz[k];
            min_zeta = std::min(min_zeta, locus.damping_ratio[k]);
        }
        if (!c.critical && (oscillatory < 2 || !(min_zeta < 0.5))) continue;
        c.label = fmt::format("{}{}", locus.description, c.critical ? " (goes unstable)" : "");
        curves.push_back(std::move(c));
    }
    // The mode that goes unstable first in the legend.
    std::stable_partition(curves.begin(), curves.end(), [](const Curve& c) { return c.critical; });
    return curves;
}

// ---------------------------------------------------------------------------------------

void run_critical_speed(const CriticalOptions& o) {
    const io::Study config = io::load_study(o.config);
    const UnitSystem units = config.unit_system;
    const std::string unit(unit_label(Dimension::speed, units));
    const ModelOptions options = io::model_options_with_override(config, o.formulation);

    if (!std::isfinite(o.from) || o.from <= 0)
        throw CliError(usage, "--from", fmt::format("speed {:g} {} must be > 0", o.from, unit));
    if (!std::isfinite(o.to) || o.to <= o.from)
        throw CliError(usage, "--to",
                       fmt::format("speed {:g} {} must be greater than --from {:g} {}", o.to, unit,
                                   o.from, unit));
    if (!std::isfinite(o.tol) || o.tol <= 0)
        throw CliError(usage, "--tol", fmt::format("tolerance {:g} {} must be > 0", o.tol, unit));
    if (o.steps < 1 || o.steps > 100000)
        throw CliError(usage, "--steps", fmt::format("{} must be in 1 .. 100000", o.steps));
    // The plausible speed range bounds the coarse scan's step (at most 1000 m/s / steps)
    // and keeps the eigenvalue problem within the model's validity.
    if (auto m = io::check_speed_range(to_si(o.from, Dimension::speed, units), units); !m.empty())
        throw CliError(usage, "--from", m);
    if (auto m = io::check_speed_range(to_si(o.to, Dimension::speed, units), units); !m.empty())
        throw CliError(usage, "--to", m);
    if (!o.plot.empty()) {
        // Before the computation: never over an input, and into a folder that exists.
        io::refuse_output_is_input(o.plot, {fs::path(o.config), config.source});
        std::error_code ec;
        const fs::path dir = fs::path(o.plot).parent_path();
        if (!dir.empty() && !fs::is_directory(dir, ec))
            throw CliError(cant_create, o.plot,
                           fmt::format("cannot create file: the folder {} does not exist",
                                       dir.string()));
        if (fs::is_directory(o.plot, ec))
            throw CliError(cant_create, o.plot, "is a folder; --plot needs a file name");
    }
    print_input_warnings(config);

    // Progress on a terminal (as sweep): the scan speed, at most 5 updates a second.
    const bool show_progress = !quiet() && ::isatty(STDERR_FILENO) == 1;
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    CriticalSpeedProgress progress;
    if (show_progress) {
        progress = [&](double v, double, double, int evaluations) {
            const auto now = std::chrono::steady_clock::now();
            if (now - last < std::chrono::milliseconds(200)) return;
            last = now;
            fmt::print(stderr, "\rcritical-speed: scan at {:.6g} of {:g} .. {:g} {}, {} eigenvalue problems\x1b[K",
                       in_units(v, units), o.from, o.to, unit, evaluations);
            std::fflush(stderr);
        };
    }
    CriticalSpeedOptions search;
    search.model = options;
    search.tolerance_m_per_s = to_si(o.tol, Dimension::speed, units);
    search.coarse_steps = o.steps;
    search.progress = progress;
    const CriticalSpeedResult r = critical_speed(config.vehicle, to_si(o.from, Dimension::speed, units),
                                                 to_si(o.to, Dimension::speed, units), search);
    if (show_progress) fmt::print(stderr, "\r\x1b[K");

    const std::string formulation(to_string(options.formulation));
    if (!o.plot.empty()) {
        const double v_crit = r.critical_speed ? in_units(*r.critical_speed, units) : kNaN;
        const std::string title =
            fmt::format("{}{}modes against speed, formulation {}", config.label,
                        config.label.empty() ? "" : ": ", formulation);
        write_output_file(
            o.plot, render_plot(plot_curves(r, units), o.from, o.to, v_crit, unit, title));
    }

    if (o.json) {
        io::CriticalSpeedRequest request;
        request.from = o.from;
        request.to = o.to;
        request.tolerance = o.tol;
        request.steps = o.steps;
        request.loci = o.loci;
        fmt::print("{}", io::critical_speed_json(config, options, r, request));
    } else {
        fmt::print(
            "fr9dof critical-speed: {}{}formulation {}, {:g} .. {:g} {}, tolerance {:g} {}\n",
            config.label, config.label.empty() ? "" : ", ", formulation, o.from, o.to, unit, o.tol,
            unit);
        switch (r.status) {
            case CriticalSpeedStatus::found:
                fmt::print("critical speed: {:.6g} {} ({:.6g} m/s), bracket {:.6g} .. {:.6g} {}\n",
                           in_units(*r.critical_speed, units), unit, *r.critical_speed,
                           in_units(r.bracket_low, units), in_units(r.bracket_high, units), unit);
                fmt::print("unstable mode: {}, {:.4g} Hz\n", r.mode->description,
                           r.mode->damped_frequency_hz);
                break;
            case CriticalSpeedStatus::none_in_range:
                fmt::print("critical speed: none in the range (stable from {:g} to {:g} {})\n",
                           o.from, o.to, unit);
                break;
            case CriticalSpeedStatus::unstable_at_start:
                fmt::print("critical speed: below the range, already unstable at {:g} {}\n", o.from,
                           unit);
                fmt::print("least damped mode there: {}, {:.4g} Hz, damping ratio {:.4g}\n",
                           r.mode->description, r.mode->damped_frequency_hz, r.mode->damping_ratio);
                break;
        }
        fmt::print("{} eigenvalue problems, {} tracked modes, worst tracking MAC {:.3f}\n",
                   r.evaluations, r.loci.size(), r.min_tracking_mac);
    }
    if (r.status == CriticalSpeedStatus::unstable_at_start) {
        fmt::print(stderr,
                   "fr9dof: note: the car is already unstable at --from {:g} {}; lower --from to "
                   "find the critical speed\n",
                   o.from, unit);
    }
    if (!o.plot.empty()) fmt::print(stderr, "fr9dof: plot in {}\n", o.plot);
}

}  // namespace

void register_critical_speed_command(CLI::App& app) {
    auto o = std::make_shared<CriticalOptions>();
    CLI::App* cmd = app.add_subcommand(
        "critical-speed",
        "The lowest speed in a range at which a mode of the car becomes unstable (its damping\n"
        "ratio crosses zero), found by tracking the modes across speed and bisection");
    cmd->add_option("CONFIG", o->config, "JSON config (.json) or FR9DOF card deck")->required();
    cmd->add_option("--from", o->from,
                    "lowest speed of the range, in the config's unit system (ft/s for US, m/s "
                    "for SI)")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--to", o->to, "highest speed of the range, in the config's unit system")
        ->required()
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--tol", o->tol,
                    "width of the final bracket, in the config's unit system (default 0.01)")
        ->check(CLI::Validator(check_number_text, "NUMBER"));
    cmd->add_option("--steps", o->steps,
                    "least number of coarse speed steps, equal in log speed (default 100; at "
                    "least 100 per decade); a step is halved where the damping approaches zero "
                    "or the mode tracking needs it");
    cmd->add_option("--formulation", o->formulation,
                    "override the config's formulation (resets the corrections to its defaults)")
        ->check(CLI::IsMember({"fr9dof", "corrected"}));
    cmd->add_flag("--json", o->json, "print one JSON object on stdout");
    cmd->add_flag("--loci", o->loci, "with --json: add the tracked modes at every speed");
    cmd->add_option("--plot", o->plot,
                    "write an SVG plot of damping ratio and damped frequency against speed");
    cmd->callback([o] { run_critical_speed(*o); });
}

}  // namespace fr9dof::cli
