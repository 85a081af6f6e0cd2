// The SVG engine: svg.hpp.
#include "svg.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "fr9dof/io/format.hpp"

namespace fr9dof::io::detail {

std::string svg_open(double w, double h, const SvgStyle& style) {
    std::string o = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
        "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"{2}\"",
        w, h, style.font_family);
    if (style.font_size > 0) o += fmt::format(" font-size=\"{:g}\"", style.font_size);
    o += fmt::format(">\n<rect width=\"100%\" height=\"100%\" fill=\"{}\"/>\n", style.background);
    return o;
}

double rounded_tick_step(double raw) {
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    return raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
}

std::vector<double> covering_ticks(double lo, double hi, int target) {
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

namespace {

/// Most decades shown on a y axis: PSDs have notches many decades deep that would
/// squeeze the interesting range into a strip.
constexpr int kMaxYDecades = 8;

void append_fixed2(std::string& out, double v) { append_fixed(out, v, 2); }

std::string humanise(std::string_view name) {
    std::string s(name);
    std::replace(s.begin(), s.end(), '_', ' ');
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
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

/// The ticks of a linear y axis: 1, 2 or 5 x 10^n, about 6 over the axis, written with the
/// decimals of the step ("0.0015", "3500"; 3 significant digits beyond 1e6 or below
/// 1e-6); `widest` the most characters of one (a minus sign counted once).
std::vector<std::pair<double, std::string>> linear_y_ticks(const Range& yr, std::size_t* widest) {
    std::vector<std::pair<double, std::string>> y_ticks;
    *widest = 0;
    const double raw = (yr.hi - yr.lo) / 6;
    const double step = rounded_tick_step(raw);
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    const bool plain = std::max(std::fabs(yr.lo), std::fabs(yr.hi)) < 1e6 && step >= 1e-6;
    for (double v = std::ceil(yr.lo / step) * step; v <= yr.hi + 1e-9 * step; v += step) {
        const double value = std::fabs(v) < 1e-9 * step ? 0.0 : v;
        std::string text = plain ? fmt::format("{:.{}f}", value, decimals) : fmt::format("{:.3g}", value);
        if (text.front() == '-') text = "\u2212" + text.substr(1);  // a minus sign, not a hyphen
        *widest = std::max(*widest, text.size() - (text.rfind("\u2212", 0) == 0 ? 2 : 0));
        y_ticks.emplace_back(v, std::move(text));
    }
    return y_ticks;
}

double auto_left_em(bool linear_y, std::size_t widest) {
    return linear_y ? std::max(5.2, 2.6 + 0.62 * static_cast<double>(widest)) : 5.2;
}

/// m x 10^e as tick text: "2×10^-3" with a superscript exponent.
std::string times_power_of_ten(int m, int e) {
    return fmt::format("{}\u00d7{}", m, power_of_ten(e));
}

}  // namespace

double panel_left_em(const Panel& p) {
    if (p.left_em > 0) return p.left_em;
    if (!p.linear_y) return auto_left_em(false, 0);
    bool any = false;
    const Range yr = y_range(p, LogValues{}, &any);  // a linear axis reads no logarithms
    std::size_t widest = 0;
    linear_y_ticks(yr, &widest);
    return auto_left_em(true, widest);
}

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
/// One panel (axes, grid, ticks, labels, lines) inside the box (x0, y0, w, h), which holds
/// the whole panel including its title and tick labels.
std::string render_panel(const Panel& p, double x0, double y0, double w, double h, double font) {
    bool any = false;
    const LogValues logs = log_values(p);
    const Range xr = x_range(p, logs), yr = y_range(p, logs, &any);
    // A linear y axis: the left margin is as wide as the widest tick label, so the axis
    // label never touches them (or the grid's common margin, Panel::left_em).
    std::vector<std::pair<double, std::string>> y_ticks;
    std::size_t widest = 0;
    if (p.linear_y) y_ticks = linear_y_ticks(yr, &widest);
    const double left_em = p.left_em > 0 ? p.left_em : auto_left_em(p.linear_y, widest);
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
        const double step = rounded_tick_step(raw);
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
                // Few decades: 2 and 5 x 10^n labelled too, so that a value can be read.
                if ((m == 2 || m == 5) && yr.hi - yr.lo <= 2 + 1e-9) {
                    path1(ticks, 'M', left, ' ', Y, 'h', -0.3 * font);
                    labels += fmt::format(
                        "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" fill=\"#555\" "
                        "font-size=\"85%\">{}</text>\n",
                        left - 0.7 * font, Y + 0.3 * font, times_power_of_ten(m, e));
                }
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
    bool clipped = false;
    const double tri = 0.32 * font;
    auto floor_mark = [&](double X, const std::string& colour) {
        // A small triangle pointing down, its tip on the bottom edge: the line goes below
        // the floor here.
        fmt::format_to(std::back_inserter(rings),
                       "<path d=\"M{:.2f} {:.2f}l{:.2f} {:.2f}h{:.2f}z\" fill=\"{}\" stroke=\"none\"/>\n",
                       X, bottom, -tri, -1.6 * tri, 2 * tri, colour);
    };
    for (std::size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        std::string d;
        d.reserve(16 * std::min(s.x.size(), s.y.size()));
        bool pen_down = false;
        // The previous point (a log axis cuts a line where it crosses the floor).
        bool have_prev = false, prev_below = false, marked_excursion = false;
        double prev_x = 0, prev_ly = 0;
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            const double x = s.x[i], y = s.y[i];
            if (!std::isfinite(x) || (x <= 0 && !p.linear_x) || std::isnan(y)) {
                pen_down = false;  // break the line at a missing value
                have_prev = false;
                continue;
            }
            const double X = px(p.linear_x ? x : logs.x[k][i]);
            double Y;
            if (p.linear_y) {
                Y = py(y);
            } else {
                // log10, or below the floor (a value <= 0 or more than 8 decades down)
                const double ly = !(y > 0)           ? yr.lo - 1
                                  : std::isfinite(y) ? std::min(logs.y[k][i], yr.hi)
                                                     : yr.hi;
                const bool below = ly < yr.lo;
                if (below) {
                    clipped = true;
                    if (have_prev && !prev_below) {
                        // down through the floor: the line ends on the bottom edge
                        const double t = y > 0 ? (prev_ly - yr.lo) / (prev_ly - ly) : 1.0;
                        const double Xc = prev_x + t * (X - prev_x);
                        d += 'L';
                        append_fixed2(d, Xc);
                        d += ' ';
                        append_fixed2(d, bottom);
                        floor_mark(Xc, s.color);
                        marked_excursion = true;
                    } else if (!have_prev) {
                        marked_excursion = false;  // a line that starts below the floor
                    }
                    pen_down = false;
                    have_prev = true;
                    prev_below = true;
                    prev_x = X;
                    prev_ly = ly;
                    continue;
                }
                if (have_prev && prev_below) {
                    // back up through the floor: the line starts on the bottom edge
                    const double t = prev_ly > yr.lo - 1 ? (yr.lo - prev_ly) / (ly - prev_ly) : 0.0;
                    const double Xc = prev_x + t * (X - prev_x);
                    d += 'M';
                    append_fixed2(d, Xc);
                    d += ' ';
                    append_fixed2(d, bottom);
                    if (!marked_excursion) floor_mark(Xc, s.color);
                    pen_down = true;
                }
                have_prev = true;
                prev_below = false;
                marked_excursion = false;
                prev_x = X;
                prev_ly = ly;
                Y = py(ly);
            }
            d += pen_down ? 'L' : 'M';
            append_fixed2(d, X);
            d += ' ';
            append_fixed2(d, Y);
            if (s.markers)
                fmt::format_to(std::back_inserter(rings),
                               "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.1f}\" fill=\"{}\" stroke=\"none\"/>\n",
                               X, Y, 0.24 * font, s.color);
            if (i < s.marked.size() && s.marked[i])
                fmt::format_to(std::back_inserter(rings),
                               "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.1f}\" stroke=\"{}\"/>\n", X,
                               Y, 0.45 * font, s.color);
            pen_down = true;
        }
        if (d.empty()) continue;
        o += fmt::format(
            "<path d=\"{}\" stroke=\"{}\"{}{}/>\n", d, s.color,
            s.dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", s.dash),
            s.width > 0 ? fmt::format(" stroke-width=\"{:.2f}\"", s.width) : std::string());
    }
    o += rings;
    o += "</g>\n";
    if (clipped && any)
        o += fmt::format(
            "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" fill=\"#555\" font-size=\"80%\">"
            "\u25bc below {} not drawn</text>\n",
            right, bottom + 3.0 * font, power_of_ten(static_cast<int>(yr.lo)));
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

namespace {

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
        if (series[i].markers)
            o += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\"/>\n",
                             x + 1.1 * font, yy - 0.35 * font, 0.3 * font, series[i].color);
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", x + 2.8 * font, yy,
                         xml_escape(series[i].label));
    }
    o += "</g>\n";
    return o;
}


}  // namespace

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
    // One left margin for every panel: the axes of a column align, and so do the plot
    // areas of a row (time histories with tick labels of different widths).
    double left_em = 0;
    for (const Panel& p : panels) left_em = std::max(left_em, panel_left_em(p));
    for (int k = 0; k < static_cast<int>(panels.size()); ++k) {
        Panel p = panels[static_cast<std::size_t>(k)];
        if (p.left_em <= 0) p.left_em = left_em;
        o += render_panel(p, pw * (k % cols), head + ph * (k / cols), pw, ph, font);
    }
    o += "</svg>\n";
    return o;
}

}  // namespace fr9dof::io::detail
