// The plot of `fr9dof critical-speed --plot` (io/plot.hpp): two panels sharing the speed
// axis, the damping ratio and the damped frequency of the tracked modes, a legend below;
// a recipe over the SVG engine (svg.hpp).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fr9dof/io/format.hpp"
#include "fr9dof/io/plot.hpp"
#include "fr9dof/io/units.hpp"
#include "svg.hpp"

namespace fr9dof::io {
namespace {

using namespace detail;


// Locus i: colour kPalette[i % 10], dash kDashes[i % 4] and marker shape kMarkers[i % 5],
// so that two loci that lie on each other (the trucks' in-phase and anti-phase kinematic
// modes) stay distinguishable: the dashes of one show the other, their markers sit at
// different speeds.
const char* const kDashes[] = {"", "8,4", "2,3", "10,3,2,3"};
constexpr int kMarkerShapes = 5;

/// A marker of shape `shape` (circle, square, triangle up, diamond, triangle down) at (x, y).
std::string marker(int shape, double x, double y, const std::string& colour) {
    constexpr double r = 3.6;
    const std::string paint = fmt::format("fill=\"{}\" stroke=\"#fff\" stroke-width=\"0.8\"", colour);
    switch (shape % kMarkerShapes) {
        case 0:
            return fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" {}/>\n", x, y, r, paint);
        case 1:
            return fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" {}/>\n",
                               x - r, y - r, 2 * r, 2 * r, paint);
        case 2:
            return fmt::format("<path d=\"M{:.1f} {:.1f}l{:.1f} {:.1f}h{:.1f}z\" {}/>\n", x, y - 1.2 * r, r,
                               2 * r, -2 * r, paint);
        case 3:
            return fmt::format("<path d=\"M{:.1f} {:.1f}l{:.1f} {:.1f}l{:.1f} {:.1f}l{:.1f} {:.1f}z\" {}/>\n",
                               x, y - 1.3 * r, 1.3 * r, 1.3 * r, -1.3 * r, 1.3 * r, -1.3 * r, -1.3 * r,
                               paint);
        default:
            return fmt::format("<path d=\"M{:.1f} {:.1f}l{:.1f} {:.1f}h{:.1f}z\" {}/>\n", x, y + 1.2 * r, r,
                               -2 * r, -2 * r, paint);
    }
}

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
    for (double t : covering_ticks(f.x0, f.x1, 8)) {
        const double x = f.px(t);
        svg += fmt::format(
            "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n"
            "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
            x, f.top, f.top + f.height, f.top + f.height + 16, t);
    }
    // At least two labelled ticks on each side of zero that the axis reaches beyond its
    // first tick (the negative damping of an unstable mode is what the plot is read for).
    std::vector<double> y_ticks;
    for (int target = 6; target <= 48; target *= 2) {
        y_ticks = covering_ticks(f.y0, f.y1, target);
        const auto below = std::count_if(y_ticks.begin(), y_ticks.end(), [](double t) { return t < 0; });
        if (!(f.y0 < 0 && f.y1 > 0) || below >= 2 || (below >= 1 && f.y0 > 2 * y_ticks.front()))
            break;
    }
    for (double t : y_ticks) {
        const double y = f.py(t);
        const std::string text = t < 0 ? "\u2212" + fmt::format("{:g}", -t) : fmt::format("{:g}", t);
        svg += fmt::format(
            "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n"
            "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
            f.left, y, f.left + f.width, f.left - 6, y + 4, text);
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
                const std::vector<double>& y, const std::string& style, int index, int count,
                const std::string& colour) {
    std::string points;
    auto flush = [&] {
        if (!points.empty()) {
            svg += fmt::format("<polyline fill=\"none\" {} points=\"{}\"/>\n", style, points);
            points.clear();
        }
    };
    std::string markers;
    // About 10 markers along the range, locus `index` of `count` offset by index / count of
    // a marker spacing.
    const std::size_t step = std::max<std::size_t>(1, x.size() / 10);
    const std::size_t offset = count > 0 ? step * std::size_t(index) / std::size_t(count) : 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(y[k]) || y[k] < f.y0 || y[k] > f.y1) {
            flush();
            continue;
        }
        if (!points.empty()) points += ' ';
        append_point(points, f.px(x[k]), f.py(y[k]), 2);
        if (k % step == offset % step) markers += marker(index, f.px(x[k]), f.py(y[k]), colour);
    }
    flush();
    svg += markers;
}

/// Whether any locus passes through the box [x0, x1] x [y0, y1] [px] of a frame.
bool box_hits_curves(const std::vector<Curve>& curves, const Frame& f, double x0, double x1, double y0,
                     double y1) {
    for (const Curve& c : curves) {
        for (std::size_t k = 0; k + 1 < c.x.size(); ++k) {
            const double a = c.damping[k], b = c.damping[k + 1];
            if (!std::isfinite(a) || !std::isfinite(b)) continue;
            const double xa = f.px(c.x[k]), xb = f.px(c.x[k + 1]);
            if (std::max(xa, xb) < x0 || std::min(xa, xb) > x1) continue;
            const double ya = f.py(a), yb = f.py(b);
            if (std::max(ya, yb) >= y0 - 3 && std::min(ya, yb) <= y1 + 3) return true;
        }
    }
    return false;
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
    const std::string speed_label = fmt::format("Speed [{}]", unit);

    SvgStyle style;
    style.font_size = 12;  // the engine's font family, as every plot
    style.background = "#fff";
    std::string svg = svg_open(width, height, style);
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" "
        "font-weight=\"bold\">{}</text>\n",
        width / 2, xml_escape(title));
    draw_axes(svg, damping, "Damping ratio of the tracked modes", speed_label, "Damping ratio [-]");
    draw_axes(svg, frequency, "Damped frequency of the tracked modes", speed_label,
              "Damped frequency [Hz]");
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
        // The label beside the dashed line where no locus passes (right of it, else left,
        // from the top down); failing that, on a white box at the top.
        const std::string text = fmt::format("critical speed {:.5g} {}", v_crit, unit);
        const double tw = 6.6 * static_cast<double>(text.size()) + 6, X = damping.px(v_crit);
        bool placed = false;
        for (double y = damping.top + 16; !placed && y < damping.top + damping.height - 8; y += 8) {
            for (int side = 0; side < 2 && !placed; ++side) {
                const double x0 = side == 0 ? X + 4 : X - 4 - tw, x1 = x0 + tw;
                if (x0 < damping.left + 2 || x1 > damping.left + damping.width - 2) continue;
                if (std::fabs(y - 4 - damping.py(0.0)) < 16) continue;  // the zero line's own text
                if (box_hits_curves(curves, damping, x0, x1, y - 12, y + 3)) continue;
                svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\"{}>{}</text>\n", side == 0 ? x0 : x1, y,
                                   side == 0 ? "" : " text-anchor=\"end\"", xml_escape(text));
                placed = true;
            }
        }
        if (!placed)
            svg += fmt::format(
                "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"16\" fill=\"#fff\" "
                "fill-opacity=\"0.9\"/><text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
                X + 2, damping.top + 3, tw, X + 5, damping.top + 15, xml_escape(text));
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const Curve& c = curves[i];
        const std::string dash = kDashes[i % 4];
        const std::string style = fmt::format(
            "stroke=\"{}\" stroke-width=\"{}\"{}", kPalette[i % 10], c.critical ? 2.5 : 1.5,
            dash.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", dash));
        const int n = static_cast<int>(curves.size());
        draw_curve(svg, damping, c.x, c.damping, style, static_cast<int>(i), n, kPalette[i % 10]);
        draw_curve(svg, frequency, c.x, c.frequency, style, static_cast<int>(i), n, kPalette[i % 10]);
        const double y = legend_top + 18.0 * static_cast<double>(i + 1);
        svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" {}/>\n",
                           left, y - 4, left + 30, y - 4, style);
        svg += marker(static_cast<int>(i), left + 15, y - 4, kPalette[i % 10]);
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", left + 38, y,
                           xml_escape(c.label));
    }
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-weight=\"bold\">oscillatory modes "
        "whose damping ratio falls below 0.5 in the range (heavier line: the mode "
        "that goes unstable)</text>\n",
        left, legend_top);
    svg += kSvgClose;
    return svg;
}

std::vector<Curve> plot_curves(const CriticalSpeedResult& r, UnitSystem units) {
    std::vector<double> x;
    for (double v : r.speeds) x.push_back(speed_in_units(v, units));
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

}  // namespace

std::string render_critical_speed_svg(const Study& study, const ModelOptions& options,
                                      const CriticalSpeedResult& r,
                                      const CriticalSpeedRequest& request) {
    const UnitSystem units = study.unit_system;
    const double v_crit = r.critical_speed ? speed_in_units(*r.critical_speed, units) : kNaN;
    const std::string title = fmt::format("{}{}modes against speed, formulation {}", study.label,
                                          study.label.empty() ? "" : ": ",
                                          to_string(options.formulation()));
    return render_plot(plot_curves(r, units), request.from, request.to, v_crit,
                       std::string(unit_label(Dimension::speed, units)), title);
}

}  // namespace fr9dof::io
