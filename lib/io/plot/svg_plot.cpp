// SVG plots, hand-written (no plotting library): log-log line plots with decade ticks and
// labels, minor grid lines, a title, labelled axes with units, and every speed of a run
// overlaid with one colour per speed and a legend. They are rendered from a results.json
// (results_to_json), so `run` and `plot` share this code and give the same files:
//   psd_<input>_<quantity>.svg  the manual's 12 PSD plots (front truck lateral and warp,
//                               car body lateral and roll, contact force axles 1 and 3)
//   transfer_<input>.svg        transfer magnitude of the 9 DOFs (3 x 3 panels)
//   transfer_<input>_forces.svg transfer magnitude of the 4 axle forces and 2 centerplate
//                               quantities (2 x 3 panels)
// On a log axis a value <= 0 (or below the lowest decade shown) is drawn on the bottom
// edge (clipped); a non-finite value (null in JSON) breaks the line.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "../detail.hpp"
#include "../output/number_text.hpp"
#include "fr9dof/io/track.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both
namespace detail {

/// Escapes & < > " for SVG text and attributes.
}  // namespace detail

std::string xml_escape(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

namespace detail {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Most decades shown on a y axis: PSDs have notches many decades deep that would
/// squeeze the interesting range into a strip.
constexpr int kMaxYDecades = 8;

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

void append_fixed2(std::string& out, double v) { append_fixed(out, v, 2); }

/// Appends a path command of 1-decimal numbers: path1(out, 'M', x, ' ', y, 'V', y2) writes
/// what fmt::format("M{:.1f} {:.1f}V{:.1f}", x, y, y2) does.
inline void path1_part(std::string& out, char c) { out += c; }
inline void path1_part(std::string& out, double v) { append_fixed(out, v, 1); }
template <class... Parts>
void path1(std::string& out, Parts... parts) {
    (path1_part(out, parts), ...);
}

struct Series {
    std::string label;
    std::vector<double> x, y;
    std::string color;
    std::string dash;  // stroke-dasharray, "" = solid (dashed: an unstable speed, only)
    std::vector<bool> marked;  // points drawn with a ring (unstable speeds of an RMS plot)
    std::string key;           // the speed alone, for a colour-scale legend ("40")
};

struct Panel {
    std::string title;
    std::string x_label;
    std::string y_label;
    std::vector<Series> series;
    bool linear_x = false;  // x axis linear (speed), else log (frequency)
    bool linear_y = false;  // y axis linear (signed values: time histories), else log
    std::string speed_unit;  // for a colour-scale legend
    /// A linear y axis is scaled by the points at x >= this (a start-up transient left
    /// out of the scale; its points are clipped at the edge); the x range before it is
    /// shaded and labelled `shade_label`.
    double scale_from_x = -std::numeric_limits<double>::infinity();
    std::string shade_label;
};

/// Runs of more speeds than this get a colour scale (dark blue to yellow, by speed order)
/// and a colour-bar legend with a few labelled speeds instead of one entry per speed.
constexpr std::size_t kMaxLegendEntries = 10;

/// The colour of speed k of n on a perceptually ordered scale (viridis, 5 stops).
std::string scale_colour(std::size_t k, std::size_t n) {
    static const double stops[][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98},
                                      {253, 231, 37}};
    const double t = n <= 1 ? 0.0 : 0.92 * static_cast<double>(k) / static_cast<double>(n - 1);
    const double u = t * 4;
    const int i = std::min(3, static_cast<int>(u));
    const double f = u - i;
    int c[3];
    for (int j = 0; j < 3; ++j)
        c[j] = static_cast<int>(std::lround(stops[i][j] + f * (stops[i + 1][j] - stops[i][j])));
    return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}


/// "ft^2/Hz" -> "ft²/Hz" for display.
std::string pretty_unit(std::string u) {
    for (std::size_t p; (p = u.find("^2")) != std::string::npos;) u.replace(p, 2, "\u00b2");
    return u;
}

std::string humanise(std::string_view name) {
    std::string s(name);
    std::replace(s.begin(), s.end(), '_', ' ');
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
}

std::string quantity_title(const std::string& name) {
    if (name == "front_truck_lateral") return "Front truck lateral displacement";
    if (name == "rear_truck_lateral") return "Rear truck lateral displacement";
    if (name == "car_body_lateral") return "Car body lateral displacement";
    if (name == "front_truck_warp") return "Front truck warp";
    if (name == "rear_truck_warp") return "Rear truck warp";
    if (name.rfind("axle_", 0) == 0 && name.size() > 6)
        return fmt::format("Lateral contact force, axle {}", name[5]);
    if (name == "centerplate_force_lateral_position")
        return "Lateral position of the resultant centerplate force";
    if (name == "centerplate_lateral_force") return "Lateral centerplate force";
    return humanise(name);
}

/// Plain tick text for a decade of x (frequencies): 0.01, 0.1, 1, 10, 100; else 10^n.
std::string decade_text(int e) {
    if (e >= -3 && e <= 4) {
        if (e >= 0)
            return fmt::format("{}", static_cast<long long>(std::llround(std::pow(10.0, e))));
        return fmt::format("{:.{}f}", std::pow(10.0, e), -e);
    }
    return "";
}

/// 10 with a superscript exponent, as SVG text content.
std::string power_of_ten(int e) {
    return fmt::format("10<tspan dy=\"-0.45em\" font-size=\"75%\">{}</tspan>",
                       e < 0 ? "\u2212" + std::to_string(-e) : std::to_string(e));
}

struct Range {
    double lo = 0, hi = 1;  // log10
};

/// The decimal logarithms of a panel's values, computed once per point: the ranges and the
/// lines use the same numbers. NaN where a value is not finite and positive (or, for y, its
/// x is not).
struct LogValues {
    std::vector<std::vector<double>> x, y;  // per series
};

LogValues log_values(const Panel& p) {
    LogValues l;
    l.x.resize(p.series.size());
    l.y.resize(p.series.size());
    for (std::size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (!p.linear_x) {
            l.x[k].resize(s.x.size());
            for (std::size_t i = 0; i < s.x.size(); ++i)
                l.x[k][i] = std::isfinite(s.x[i]) && s.x[i] > 0 ? std::log10(s.x[i]) : kNaN;
        }
        if (!p.linear_y) {
            l.y[k].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                l.y[k][i] = std::isfinite(s.y[i]) && s.y[i] > 0 ? std::log10(s.y[i]) : kNaN;
        }
    }
    return l;
}

Range x_range(const Panel& p, const LogValues& l) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (p.linear_x) {
        for (const auto& s : p.series)
            for (double x : s.x)
                if (std::isfinite(x)) {
                    lo = std::min(lo, x);
                    hi = std::max(hi, x);
                }
        if (!std::isfinite(lo)) return {0, 1};
        if (hi - lo < 1e-9 * std::max(1.0, std::fabs(hi))) return {lo - 1, hi + 1};
        const double pad = 0.03 * (hi - lo);
        return {lo - pad, hi + pad};
    }
    for (const auto& lx : l.x)
        for (double x : lx)
            if (!std::isnan(x)) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
    if (!std::isfinite(lo)) return {-1, 1};
    if (hi - lo < 1e-9) return {lo - 0.5, hi + 0.5};
    return {lo, hi};
}

Range y_range(const Panel& p, const LogValues& l, bool* any) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (p.linear_y) {
        for (const auto& s : p.series)
            for (std::size_t i = 0; i < s.y.size() && i < s.x.size(); ++i)
                if (std::isfinite(s.y[i]) && std::isfinite(s.x[i]) && s.x[i] >= p.scale_from_x) {
                    lo = std::min(lo, s.y[i]);
                    hi = std::max(hi, s.y[i]);
                }
        *any = std::isfinite(lo);
        if (!*any) return {-1, 1};
        if (hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi)) || hi == lo) {
            const double d = std::max(1e-300, 0.5 * std::fabs(hi));
            return {lo - d, hi + d};
        }
        const double pad = 0.05 * (hi - lo);
        return {lo - pad, hi + pad};
    }
    for (std::size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        for (std::size_t i = 0; i < l.y[k].size(); ++i) {
            const double ly = l.y[k][i];
            if (!std::isnan(ly) && std::isfinite(s.x[i]) && s.x[i] > 0) {
                lo = std::min(lo, ly);
                hi = std::max(hi, ly);
            }
        }
    }
    *any = std::isfinite(lo);
    if (!*any) return {-1, 0};
    Range r{std::floor(lo), std::ceil(hi)};
    if (r.hi - r.lo < 1) r.hi = r.lo + 1;
    r.lo = std::max(r.lo, r.hi - kMaxYDecades);
    return r;
}

/// One panel (axes, grid, ticks, labels, lines) inside the box (x0, y0, w, h), which holds
/// the whole panel including its title and tick labels.
std::string render_panel(const Panel& p, double x0, double y0, double w, double h, double font) {
    bool any = false;
    const LogValues logs = log_values(p);
    const Range xr = x_range(p, logs), yr = y_range(p, logs, &any);
    // A linear y axis: ticks at 1, 2 or 5 x 10^n, about 6 over the axis, written with the
    // decimals of the step ("0.0015", "3500"; 3 significant digits beyond 1e6 or below
    // 1e-6); the left margin is as wide as the widest of them, so the axis label never
    // touches them.
    std::vector<std::pair<double, std::string>> y_ticks;
    std::size_t widest = 0;
    if (p.linear_y) {
        const double raw = (yr.hi - yr.lo) / 6;
        const double mag = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
        const bool plain = std::max(std::fabs(yr.lo), std::fabs(yr.hi)) < 1e6 && step >= 1e-6;
        for (double v = std::ceil(yr.lo / step) * step; v <= yr.hi + 1e-9 * step; v += step) {
            const double value = std::fabs(v) < 1e-9 * step ? 0.0 : v;
            std::string text = plain ? fmt::format("{:.{}f}", value, decimals)
                                     : fmt::format("{:.3g}", value);
            if (text.front() == '-') text = "\u2212" + text.substr(1);  // a minus sign, not a hyphen
            widest = std::max(widest, text.size() - (text.rfind("\u2212", 0) == 0 ? 2 : 0));
            y_ticks.emplace_back(v, std::move(text));
        }
    }
    const double left_em = p.linear_y ? std::max(5.2, 2.6 + 0.62 * static_cast<double>(widest)) : 5.2;
    const double left = x0 + left_em * font, right = x0 + w - 1.2 * font;
    const double top = y0 + 2.2 * font, bottom = y0 + h - 3.6 * font;
    const double pw = right - left, ph = bottom - top;
    auto px = [&](double lx) { return left + (lx - xr.lo) / (xr.hi - xr.lo) * pw; };
    auto py = [&](double ly) { return bottom - (ly - yr.lo) / (yr.hi - yr.lo) * ph; };

    std::string o;
    o += fmt::format("<g font-size=\"{:.1f}\">\n", font);
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-weight=\"bold\">{}</text>\n",
        (left + right) / 2, y0 + 1.3 * font, xml_escape(p.title));
    o += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"white\" "
        "stroke=\"none\"/>\n",
        left, top, pw, ph);
    o += fmt::format(
        "<clipPath id=\"clip{:.0f}_{:.0f}\"><rect x=\"{:.1f}\" y=\"{:.1f}\" "
        "width=\"{:.1f}\" height=\"{:.1f}\"/></clipPath>\n",
        x0, y0, left - 1, top - 1, pw + 2, ph + 2);
    std::string shade_text;
    if (p.linear_x && std::isfinite(p.scale_from_x) && p.scale_from_x > xr.lo) {
        const double shade_w = std::min(px(p.scale_from_x), right) - left;
        o += fmt::format(
            "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
            "fill=\"#eeeeee\" stroke=\"none\"/>\n",
            left, top, shade_w, ph);
        if (!p.shade_label.empty())  // drawn over the grid lines, below the curves
            shade_text = fmt::format(
                "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"80%\" fill=\"#666\">{}</text>\n",
                left + 0.3 * font, top + 1.1 * font, xml_escape(p.shade_label));
    }

    // Grid and ticks. Minor lines at 2..9 x 10^n where a decade is wide enough.
    const double x_decade_px = pw / (xr.hi - xr.lo), y_decade_px = ph / (yr.hi - yr.lo);
    std::string grid_minor, grid_major, ticks, labels;
    if (p.linear_x) {
        // Ticks at 1, 2 or 5 x 10^n, about 6 over the axis.
        const double raw = (xr.hi - xr.lo) / 6;
        const double mag = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        for (double v = std::ceil(xr.lo / step) * step; v <= xr.hi + 1e-9 * step; v += step) {
            const double X = px(v);
            path1(grid_major, 'M', X, ' ', top, 'V', bottom);
            path1(ticks, 'M', X, ' ', bottom, 'v', 0.5 * font);
            labels += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n",
                                  X, bottom + 1.6 * font, std::fabs(v) < 1e-9 * step ? 0.0 : v);
        }
    }
    for (int e = static_cast<int>(std::floor(xr.lo)); !p.linear_x && e <= static_cast<int>(std::ceil(xr.hi));
         ++e) {
        for (int m = 1; m <= 9; ++m) {
            const double lx = e + std::log10(static_cast<double>(m));
            if (lx < xr.lo - 1e-9 || lx > xr.hi + 1e-9) continue;
            const double X = px(lx);
            if (m == 1) {
                path1(grid_major, 'M', X, ' ', top, 'V', bottom);
                path1(ticks, 'M', X, ' ', bottom, 'v', 0.5 * font);
                std::string t = decade_text(e);
                labels += fmt::format(
                    "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", X,
                    bottom + 1.6 * font, t.empty() ? power_of_ten(e) : t);
            } else if (x_decade_px > 60) {
                path1(grid_minor, 'M', X, ' ', top, 'V', bottom);
                path1(ticks, 'M', X, ' ', bottom, 'v', 0.3 * font);
                const std::string value = decade_text(e).empty()
                                              ? std::string()
                                              : fmt::format("{:g}", m * std::pow(10.0, e));
                if ((m == 2 || m == 5) && x_decade_px > 160 && !value.empty()) {
                    labels += fmt::format(
                        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" fill=\"#555\" "
                        "font-size=\"85%\">{}</text>\n",
                        X, bottom + 1.5 * font, value);
                }
            }
        }
    }
    for (const auto& [v, text] : y_ticks) {
        const double Y = py(v);
        path1(grid_major, 'M', left, ' ', Y, 'H', right);
        path1(ticks, 'M', left, ' ', Y, 'h', -0.5 * font);
        labels += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
                              left - 0.7 * font, Y + 0.35 * font, text);
    }
    const int y_step = y_decade_px < 1.6 * font ? 2 : 1;  // label every other decade if tight
    for (int e = static_cast<int>(yr.lo); !p.linear_y && e <= static_cast<int>(yr.hi); ++e) {
        for (int m = 1; m <= 9; ++m) {
            const double ly = e + std::log10(static_cast<double>(m));
            if (ly < yr.lo - 1e-9 || ly > yr.hi + 1e-9) continue;
            const double Y = py(ly);
            if (m == 1) {
                path1(grid_major, 'M', left, ' ', Y, 'H', right);
                path1(ticks, 'M', left, ' ', Y, 'h', -0.5 * font);
                if ((e - static_cast<int>(yr.lo)) % y_step == 0)
                    labels += fmt::format(
                        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
                        left - 0.7 * font, Y + 0.35 * font, power_of_ten(e));
            } else if (y_decade_px > 80) {
                path1(grid_minor, 'M', left, ' ', Y, 'H', right);
            }
        }
    }
    if (!grid_minor.empty())
        o += fmt::format("<path d=\"{}\" stroke=\"#ececec\" stroke-width=\"0.8\" fill=\"none\"/>\n",
                         grid_minor);
    o += fmt::format("<path d=\"{}\" stroke=\"#c8c8c8\" stroke-width=\"1\" fill=\"none\"/>\n",
                     grid_major);
    o += shade_text;

    // The lines, clipped to the plot area.
    o += fmt::format(
        "<g clip-path=\"url(#clip{:.0f}_{:.0f})\" fill=\"none\" "
        "stroke-width=\"{:.2f}\" stroke-linejoin=\"round\">\n",
        x0, y0, std::max(1.2, font / 8));
    std::string rings;  // drawn over every line
    for (std::size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        std::string d;
        d.reserve(16 * std::min(s.x.size(), s.y.size()));
        bool pen_down = false;
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            const double x = s.x[i], y = s.y[i];
            if (!std::isfinite(x) || (x <= 0 && !p.linear_x) || std::isnan(y)) {
                pen_down = false;  // break the line at a missing value
                continue;
            }
            double ly = p.linear_y ? y
                        : (y > 0 && std::isfinite(y)) ? logs.y[k][i]
                                                      : (y > 0 ? yr.hi : yr.lo);
            if (!p.linear_y) ly = std::clamp(ly, yr.lo, yr.hi + 0.02);  // clipped to the bottom edge
            const double X = px(p.linear_x ? x : logs.x[k][i]), Y = py(ly);
            d += pen_down ? 'L' : 'M';
            append_fixed2(d, X);
            d += ' ';
            append_fixed2(d, Y);
            if (i < s.marked.size() && s.marked[i])
                fmt::format_to(std::back_inserter(rings),
                               "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.1f}\" stroke=\"{}\"/>\n", X,
                               Y, 0.45 * font, s.color);
            pen_down = true;
        }
        if (d.empty()) continue;
        o += fmt::format(
            "<path d=\"{}\" stroke=\"{}\"{}/>\n", d, s.color,
            s.dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", s.dash));
    }
    o += rings;
    o += "</g>\n";
    if (!any) {
        o += fmt::format(
            "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" fill=\"#888\">"
            "no {}values to plot</text>\n",
            (left + right) / 2, (top + bottom) / 2, p.linear_y ? "" : "positive ");
    }

    // Frame, ticks, tick labels, axis labels.
    o += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
        "stroke=\"#333\" stroke-width=\"1\"/>\n",
        left, top, pw, ph);
    o += fmt::format("<path d=\"{}\" stroke=\"#333\" stroke-width=\"1\" fill=\"none\"/>\n", ticks);
    o += labels;
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                     (left + right) / 2, bottom + 3.0 * font, xml_escape(p.x_label));
    const double ylx = x0 + 1.1 * font, yly = (top + bottom) / 2;
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
        "transform=\"rotate(-90 {:.1f} {:.1f})\">{}</text>\n",
        ylx, yly, ylx, yly, xml_escape(p.y_label));
    o += "</g>\n";
    return o;
}

/// The legend of many speeds: a colour bar (one cell per speed, in order) with about five
/// labelled speeds, and the dashed line of an unstable speed when there is one. Height
/// kScaleLegendHeight.
constexpr double kScaleLegendHeight = 70;
std::string scale_legend(const std::vector<Series>& series, const std::string& unit, double x,
                         double y, double width) {
    std::string o = "<g font-size=\"12\">\n";
    const std::size_t n = series.size();
    fmt::format_to(std::back_inserter(o), "<text x=\"{:.1f}\" y=\"{:.1f}\">Speed [{}], {} speeds</text>\n",
                   x, y, xml_escape(unit), n);
    const double bar_y = y + 8, bar_h = 12, cell = width / static_cast<double>(std::max<std::size_t>(n, 1));
    for (std::size_t k = 0; k < n; ++k)
        fmt::format_to(std::back_inserter(o),
                       "<rect x=\"{:.2f}\" y=\"{:.1f}\" width=\"{:.2f}\" height=\"{:.1f}\" fill=\"{}\"/>\n",
                       x + cell * static_cast<double>(k), bar_y, cell + 0.3, bar_h, series[k].color);
    const std::size_t labels = std::min<std::size_t>(n, 5);
    for (std::size_t i = 0; i < labels; ++i) {
        const std::size_t k = labels == 1 ? 0 : i * (n - 1) / (labels - 1);
        const double cx = x + cell * (static_cast<double>(k) + 0.5);
        fmt::format_to(std::back_inserter(o),
                       "<path d=\"M{:.1f} {:.1f}v4\" stroke=\"#333\"/><text x=\"{:.1f}\" y=\"{:.1f}\" "
                       "text-anchor=\"middle\">{}</text>\n",
                       cx, bar_y + bar_h, cx, bar_y + bar_h + 15, xml_escape(series[k].key));
    }
    const bool unstable = std::any_of(series.begin(), series.end(),
                                      [](const Series& s) { return !s.dash.empty(); });
    if (unstable)
        fmt::format_to(std::back_inserter(o),
                       "<path d=\"M{:.1f} {:.1f}h26\" stroke=\"#555\" stroke-width=\"2.5\" "
                       "stroke-dasharray=\"6,3\"/><text x=\"{:.1f}\" y=\"{:.1f}\">dashed: unstable "
                       "speed</text>\n",
                       x, bar_y + bar_h + 34, x + 32, bar_y + bar_h + 38);
    o += "</g>\n";
    return o;
}

std::string legend(const std::vector<Series>& series, double x, double y, double font,
                   double row_height) {
    std::string o = fmt::format("<g font-size=\"{:.1f}\">\n", font);
    for (std::size_t i = 0; i < series.size(); ++i) {
        const double yy = y + static_cast<double>(i) * row_height;
        o += fmt::format(
            "<path d=\"M{:.1f} {:.1f}h{:.1f}\" stroke=\"{}\" stroke-width=\"2.5\"{}/>\n", x,
            yy - 0.35 * font, 2.2 * font, series[i].color,
            series[i].dash.empty() ? std::string()
                                   : fmt::format(" stroke-dasharray=\"{}\"", series[i].dash));
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", x + 2.8 * font, yy,
                         xml_escape(series[i].label));
    }
    o += "</g>\n";
    return o;
}

std::string svg_open(double w, double h) {
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
        "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"DejaVu Sans, Arial, Helvetica, "
        "sans-serif\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        w, h);
}

/// One plot with the legend on its right.
std::string render_single(const Panel& p, const std::string& subtitle) {
    const double font = 15, w = 1040, legend_w = 230;
    // Tall enough for the legend of a run with many speeds.
    const bool scale = p.series.size() > kMaxLegendEntries;
    const double h =
        scale ? 640.0
              : std::max(640.0, 34 + 3.4 * font + 22.0 * static_cast<double>(p.series.size()));
    std::string o = svg_open(w, h);
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"13\" "
        "fill=\"#444\">{}</text>\n",
        (w - legend_w) / 2, xml_escape(subtitle));
    o += render_panel(p, 0, 34, w - legend_w, h - 34, font);
    if (scale) {
        o += scale_legend(p.series, p.speed_unit, w - legend_w + 10, 34 + 3.4 * font, legend_w - 30);
    } else {
        o += legend(p.series, w - legend_w + 10, 34 + 3.4 * font, 13, 22);
    }
    o += "</svg>\n";
    return o;
}

/// Panels in a grid, sharing one legend below the title.
std::string render_grid(const std::string& title, const std::string& subtitle,
                        const std::vector<Panel>& panels, int cols) {
    const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
    const double font = 12.5, pw = 420, ph = 320;
    const std::vector<Series>& series = panels.empty() ? std::vector<Series>{} : panels[0].series;
    const double w = pw * cols;
    const double entry_w = 235;  // wide enough for "V = 100.5 ft/s (unstable)"
    const int legend_cols = std::max(
        1, std::min(static_cast<int>(series.size()), static_cast<int>((w - 20) / entry_w)));
    const bool scale = series.size() > kMaxLegendEntries;
    const int legend_rows = (static_cast<int>(series.size()) + legend_cols - 1) / legend_cols;
    const double head = scale ? 58 + kScaleLegendHeight : 58 + 22.0 * legend_rows;
    const double h = head + ph * rows;
    std::string o = svg_open(w, h);
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"18\" "
        "font-weight=\"bold\">{}</text>\n",
        w / 2, xml_escape(title));
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"44\" text-anchor=\"middle\" font-size=\"13\" "
        "fill=\"#444\">{}</text>\n",
        w / 2, xml_escape(subtitle));
    // Legend in rows of legend_cols entries, centred.
    const double lx0 = (w - entry_w * legend_cols) / 2 + 10;
    if (scale)
        o += scale_legend(series, panels.front().speed_unit, w / 2 - 200, 68, 400);
    for (int i = 0; !scale && i < static_cast<int>(series.size()); ++i) {
        std::vector<Series> one{series[static_cast<std::size_t>(i)]};
        o += legend(one, lx0 + entry_w * (i % legend_cols), 68 + 22.0 * (i / legend_cols), 13, 22);
    }
    for (int k = 0; k < static_cast<int>(panels.size()); ++k) {
        o += render_panel(panels[static_cast<std::size_t>(k)], pw * (k % cols),
                          head + ph * (k / cols), pw, ph, font);
    }
    o += "</svg>\n";
    return o;
}

// ---------------------------------------------------------------------------------------
// What the plots need: from the results of a run, or read from a results.json

/// A value as results.json would give it back: non-finite numbers are null there, NaN here.
double finite_or_nan(double v) { return std::isfinite(v) ? v : kNaN; }

class Reader {
public:
    Reader(const json& j, std::string source) : j_(j), source_(std::move(source)) {}

    const json& at(const std::string& pointer) const {
        const json::json_pointer ptr(pointer);
        if (!j_.contains(ptr))
            throw IoError(data_error, source_ + ": " + pointer, "missing in results file");
        return j_.at(ptr);
    }
    bool has(const std::string& pointer) const { return j_.contains(json::json_pointer(pointer)); }
    std::string text(const std::string& pointer, const std::string& fallback) const {
        const json::json_pointer ptr(pointer);
        if (!j_.contains(ptr) || !j_.at(ptr).is_string()) return fallback;
        return j_.at(ptr).get<std::string>();
    }
    double number(const std::string& pointer) const {
        const json& v = at(pointer);
        if (!v.is_number())
            throw IoError(data_error, source_ + ": " + pointer, "expected a number");
        return v.get<double>();
    }
    /// A number, NaN for null (a non-finite value written as null).
    double number_or_nan(const std::string& pointer) const {
        return at(pointer).is_null() ? kNaN : number(pointer);
    }
    /// An array of numbers; null entries become NaN.
    std::vector<double> numbers(const std::string& pointer) const {
        const json& v = at(pointer);
        if (!v.is_array())
            throw IoError(data_error, source_ + ": " + pointer, "expected an array of numbers");
        std::vector<double> out;
        out.reserve(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (v[i].is_null()) {
                out.push_back(kNaN);
            } else if (v[i].is_number()) {
                out.push_back(v[i].get<double>());
            } else {
                throw IoError(data_error, fmt::format("{}: {}/{}", source_, pointer, i),
                               "expected a number or null");
            }
        }
        return out;
    }

    const std::string& source() const { return source_; }

private:
    const json& j_;
    std::string source_;
};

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
    d.formulation = std::string(to_string(config.analysis.model.formulation));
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

PlotData plot_data(const json& results, const std::string& source) {
    const Reader rd(results, source);
    const json& runs = rd.at("/runs");
    if (!runs.is_array()) throw IoError(data_error, source + ": /runs", "expected an array");
    PlotData d;
    d.label = rd.text("/label", "");
    d.formulation = rd.text("/formulation", "?");
    d.unit_system = rd.text("/unit_system", "?");
    d.speed_unit = rd.text("/units/speed", "");
    const std::string file_units = rd.text("/unit_system", "");
    const std::string file_formulation = rd.text("/formulation", "");
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        d.rms_unit[std::size_t(q)] = rd.text(fmt::format("/units/alignment/rms/{}", names[q]), "?");
    for (int in = 0; in < 2; ++in) {
        for (int i = 0; i < kPsdPlots; ++i)
            d.psd_unit[std::size_t(in)][std::size_t(i)] =
                rd.text(fmt::format("/units/{}/psd/{}", kInputKeys[in], kPsdPlotQuantities[i]), "?");
        for (int q = 0; q < kQuantities; ++q)
            d.transfer_unit[std::size_t(in)][std::size_t(q)] = rd.text(
                fmt::format("/units/{}/transfer/{}/magnitude", kInputKeys[in], names[q]), "?");
    }
    std::string first_units, first_formulation;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::string prefix = fmt::format("/runs/{}", k);
        const std::string units = rd.text(prefix + "/unit_system", file_units);
        const std::string formulation = rd.text(prefix + "/formulation", file_formulation);
        if (k == 0) {
            first_units = units;
            first_formulation = formulation;
        } else if (units != first_units) {
            throw IoError(data_error, source + ": " + prefix + "/unit_system",
                          fmt::format("unit system \"{}\" differs from \"{}\" of /runs/0: "
                                      "plot does not mix unit systems in one figure (plot each "
                                      "run's results.json on its own)",
                                      units, first_units));
        } else if (formulation != first_formulation) {
            throw IoError(data_error, source + ": " + prefix + "/formulation",
                          fmt::format("formulation \"{}\" differs from \"{}\" of /runs/0: "
                                      "plot does not mix formulations in one figure",
                                      formulation, first_formulation));
        }
        PlotRun run;
        run.speed = rd.number(prefix + "/speed");
        const json& r = runs[k];
        run.unstable = r.is_object() && r.contains("stable") && r["stable"].is_boolean() &&
                       !r["stable"].get<bool>();
        run.f_hz = rd.numbers(prefix + "/frequencies_hz");
        d.runs.push_back(std::move(run));
    }
    // The RMS values only for a plot of several speeds, the transfer magnitudes only when
    // every run has them: what is not drawn is not required.
    for (std::size_t k = 0; k < d.runs.size(); ++k) {
        const std::string prefix = fmt::format("/runs/{}", k);
        for (int in = 0; in < 2; ++in) {
            PlotInput& p = d.runs[k].inputs[std::size_t(in)];
            if (d.runs.size() > 1)
                for (int q = 0; q < kQuantities; ++q)
                    p.rms[std::size_t(q)] = rd.number_or_nan(
                        fmt::format("{}/{}/rms/{}", prefix, kInputKeys[in], names[q]));
            for (int i = 0; i < kPsdPlots; ++i)
                p.psd[std::size_t(i)] = rd.numbers(
                    fmt::format("{}/{}/psd/{}", prefix, kInputKeys[in], kPsdPlotQuantities[i]));
        }
    }
    for (int in = 0; in < 2; ++in) {
        bool all = true;
        for (std::size_t k = 0; k < d.runs.size() && all; ++k)
            all = rd.has(fmt::format("/runs/{}/{}/transfer", k, kInputKeys[in]));
        if (!all) continue;
        for (std::size_t k = 0; k < d.runs.size(); ++k) {
            PlotInput& p = d.runs[k].inputs[std::size_t(in)];
            p.has_transfer = true;
            for (int q = 0; q < kQuantities; ++q)
                p.transfer_magnitude[std::size_t(q)] = rd.numbers(fmt::format(
                    "/runs/{}/{}/transfer/{}/magnitude", k, kInputKeys[in], names[q]));
        }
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

std::string render_curves_svg(const std::string& title, const std::string& subtitle,
                              const std::string& x_label, const std::string& y_label,
                              const std::vector<PlotCurve>& curves) {
    Panel p;
    p.title = title;
    p.x_label = x_label;
    p.y_label = y_label;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        Series s;
        s.label = curves[i].label;
        for (std::size_t k = 0; k < curves[i].x.size() && k < curves[i].y.size(); ++k)
            if (std::isfinite(curves[i].y[k]) && curves[i].y[k] > 0) {
                s.x.push_back(curves[i].x[k]);
                s.y.push_back(curves[i].y[k]);
            }
        s.color = kPalette[i % std::size(kPalette)];
        p.series.push_back(std::move(s));
    }
    return render_single(p, subtitle);
}

}  // namespace detail

std::string render_time_history_svg(const std::string& title, const std::string& subtitle,
                                    const std::string& curve_label, const std::vector<double>& t_s,
                                    const std::vector<TimePanel>& panels, double transient_s) {
    // More than 4000 samples: the minimum and maximum of each of 2000 buckets, in time order,
    // so that the envelope of a long record is drawn and no peak is lost.
    constexpr std::size_t kBuckets = 2000;
    std::vector<detail::Panel> out;
    for (const TimePanel& tp : panels) {
        detail::Panel p;
        p.title = tp.title;
        p.x_label = "time [s]";
        p.y_label = tp.y_label;
        p.linear_x = p.linear_y = true;
        if (transient_s > 0) {
            p.scale_from_x = transient_s;
            p.shade_label = "start-up transient";
        }
        detail::Series s;
        s.label = curve_label;
        s.color = detail::kPalette[0];
        const std::size_t n = std::min(t_s.size(), tp.y.size());
        if (n <= 2 * kBuckets) {
            s.x.assign(t_s.begin(), t_s.begin() + std::ptrdiff_t(n));
            s.y.assign(tp.y.begin(), tp.y.begin() + std::ptrdiff_t(n));
        } else {
            for (std::size_t b = 0; b < kBuckets; ++b) {
                const std::size_t i0 = b * n / kBuckets, i1 = (b + 1) * n / kBuckets;
                std::size_t lo = i0, hi = i0;
                for (std::size_t i = i0; i < i1; ++i) {
                    if (tp.y[i] < tp.y[lo]) lo = i;
                    if (tp.y[i] > tp.y[hi]) hi = i;
                }
                for (std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
                    s.x.push_back(t_s[i]);
                    s.y.push_back(tp.y[i]);
                }
            }
        }
        p.series.push_back(std::move(s));
        out.push_back(std::move(p));
    }
    return detail::render_grid(title, subtitle, out, 2);
}

std::string quantity_title(std::string_view quantity_name) {
    return detail::quantity_title(std::string(quantity_name));
}

}  // namespace fr9dof::io
