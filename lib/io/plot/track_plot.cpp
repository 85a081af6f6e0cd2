// The track-psd plot (io/plot.hpp): two log-log panels with decade grids, a recipe over
// the SVG engine (svg.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fr9dof/io/format.hpp"
#include "fr9dof/io/plot.hpp"
#include "svg.hpp"

namespace fr9dof::io {

namespace {

using detail::append_point;

std::string panel(const std::string& title, const std::string& ylabel,
                  const std::vector<TrackCurve>& curves, double xs, double ys, double x0,
                  double y0, double w, double h) {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& c : curves)
        for (std::size_t i = 0; i < c.x.size(); ++i)
            if (c.x[i] > 0 && c.y[i] > 0 && std::isfinite(c.y[i])) {
                xmin = std::min(xmin, c.x[i] * xs), xmax = std::max(xmax, c.x[i] * xs);
                ymin = std::min(ymin, c.y[i] * ys), ymax = std::max(ymax, c.y[i] * ys);
            }
    std::string o;
    const double L = 80, R = 20, T = 40, B = 50;
    const double pw = w - L - R, ph = h - T - B;
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
                     x0 + L + pw / 2, y0 + 24, xml_escape(title));
    o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
                     "stroke=\"#444\"/>\n",
                     x0 + L, y0 + T, pw, ph);
    if (!(xmax > xmin) || !(ymax > ymin)) return o;
    const int ex0 = int(std::floor(std::log10(xmin))), ex1 = int(std::ceil(std::log10(xmax)));
    const int ey1 = int(std::ceil(std::log10(ymax)));
    const int ey0 = std::max(int(std::floor(std::log10(ymin))), ey1 - 10);
    auto px = [&](double x) { return x0 + L + pw * (std::log10(x) - ex0) / std::max(1, ex1 - ex0); };
    auto py = [&](double y) {
        const double t = (std::log10(std::max(y, std::pow(10.0, ey0))) - ey0) / std::max(1, ey1 - ey0);
        return y0 + T + ph * (1 - t);
    };
    for (int e = ex0; e <= ex1; ++e)
        o += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
                         "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\" font-size=\"12\">1e{4}</text>\n",
                         px(std::pow(10.0, e)), y0 + T, y0 + T + ph, y0 + T + ph + 16, e);
    for (int e = ey0; e <= ey1; ++e)
        o += fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
                         "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\" font-size=\"12\">1e{5}</text>\n",
                         x0 + L, x0 + L + pw, py(std::pow(10.0, e)), x0 + L - 6,
                         py(std::pow(10.0, e)) + 4, e);
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                     x0 + L + pw / 2, y0 + h - 12, "spatial frequency [rad/" +
                     std::string(xs == 1 ? "m" : "ft") + "]");
    o += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" text-anchor=\"middle\" font-size=\"13\" "
                     "transform=\"rotate(-90 {0:.1f} {1:.1f})\">{2}</text>\n",
                     x0 + 16, y0 + T + ph / 2, xml_escape(ylabel));
    double ly = y0 + T + 18;
    for (const auto& c : curves) {
        std::string pts;
        for (std::size_t i = 0; i < c.x.size(); ++i)
            if (c.x[i] > 0 && c.y[i] > 0 && std::isfinite(c.y[i])) {
                append_point(pts, px(c.x[i] * xs), py(c.y[i] * ys), 1);
                pts += ' ';
            }
        o += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"{} points=\"{}\"/>\n",
                         c.color, c.dash.empty() ? "" : " stroke-dasharray=\"" + c.dash + "\"", pts);
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" font-size=\"12\" fill=\"{}\">{}</text>\n",
                         x0 + L + pw - 8, ly, c.color, xml_escape(c.label));
        ly += 16;
    }
    return o;
}

}  // namespace

std::string render_track_psd_svg(const std::string& title, const std::vector<TrackCurve>& alignment,
                                 const std::vector<TrackCurve>& crosslevel, UnitSystem system) {
    const double l = to_si(1.0, Dimension::length, system);  // [m] per length unit
    const char* u = system == UnitSystem::US ? "ft" : "m";
    const double w = 1040, h = 520;
    std::string o = detail::svg_open(w, h);
    o += fmt::format(
        "<text x=\"{:.1f}\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" fill=\"#444\">{}</text>\n",
        w / 2, xml_escape(title));
    o += panel("alignment", fmt::format("PSD [{0}^2/(rad/{0})], one-sided", u), alignment, l,
               1 / (l * l * l), 0, 20, w / 2, h - 20);
    o += panel("crosslevel", fmt::format("PSD [rad^2/(rad/{})], one-sided", u), crosslevel, l,
               1 / l, w / 2, 20, w / 2, h - 20);
    o += detail::kSvgClose;
    return o;
}

}  // namespace fr9dof::io
