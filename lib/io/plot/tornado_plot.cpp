// Tornado plots of `fr9dof sensitivity` (fr9dof/io/sensitivity.hpp): the parameters ranked
// by their largest |elasticity|, one bar per input, on the SVG engine (svg.hpp).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "../output/output_detail.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/sensitivity.hpp"
#include "fr9dof/io/units.hpp"
#include "svg.hpp"

namespace fr9dof::io {
namespace {

struct Bars {
    std::string title, subtitle;
    std::vector<std::string> labels;           // one per parameter
    std::vector<std::vector<double>> values;   // [series][parameter]
    std::vector<std::string> series;           // legend
};

std::string render(const Bars& b) {
    const std::size_t n = b.labels.size(), m = b.series.size();
    // Ranked by the largest |value| over the series.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto size_of = [&](std::size_t i) {
        double x = 0;
        for (const auto& s : b.values)
            if (std::isfinite(s[i])) x = std::max(x, std::fabs(s[i]));
        return x;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t c) { return size_of(a) > size_of(c); });
    double lim = 0;
    for (std::size_t i = 0; i < n; ++i) lim = std::max(lim, size_of(i));
    if (!(lim > 0)) lim = 1;
    const std::vector<double> ticks = detail::covering_ticks(-lim, lim, 6);
    const double lo = std::min(-lim, ticks.front()), hi = std::max(lim, ticks.back());
    std::size_t label_chars = 10;
    for (const auto& l : b.labels) label_chars = std::max(label_chars, l.size());
    const double left = 20 + 7.0 * double(label_chars), right = 40, top = 70;
    const double row = 8.0 + 10.0 * double(m), width = 1040;
    const double plot_w = width - left - right, height = top + row * double(n) + 70;
    const auto X = [&](double v) { return left + (v - lo) / (hi - lo) * plot_w; };
    std::string o = detail::svg_open(width, height);
    o += fmt::format("<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">{}</text>\n",
                     width / 2, xml_escape(b.title));
    o += fmt::format("<text x=\"{:.1f}\" y=\"44\" text-anchor=\"middle\" font-size=\"12\" "
                     "fill=\"#444\">{}</text>\n",
                     width / 2, xml_escape(b.subtitle));
    const double bottom = top + row * double(n);
    for (double t : ticks) {
        if (t < lo - 1e-12 * (hi - lo) || t > hi + 1e-12 * (hi - lo)) continue;
        o += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                         "stroke=\"{3}\" stroke-width=\"1\"/>\n",
                         X(t), top, bottom, t == 0 ? "#444" : "#ddd");
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"11\">{}</text>\n",
                         X(t), bottom + 16, detail::shortest(std::fabs(t) < 1e-12 * lim ? 0.0 : t));
    }
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"12\">"
                     "elasticity (p/y) dy/dp [-]</text>\n",
                     left + plot_w / 2, bottom + 36);
    for (std::size_t r = 0; r < n; ++r) {
        const std::size_t i = order[r];
        const double y0 = top + row * double(r);
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" font-size=\"11\">{}</text>\n",
                         left - 6, y0 + row / 2 + 4, xml_escape(b.labels[i]));
        for (std::size_t s = 0; s < m; ++s) {
            const double v = b.values[s][i];
            if (!std::isfinite(v)) continue;
            const double x0 = X(std::min(0.0, v)), x1 = X(std::max(0.0, v));
            o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"8\" fill=\"{}\"/>\n",
                             x0, y0 + 4 + 10.0 * double(s), std::max(0.5, x1 - x0),
                             detail::kPalette[s % detail::kPaletteSize]);
        }
    }
    // Legend below the axis title.
    double lx = left;
    for (std::size_t s = 0; s < m; ++s) {
        o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" height=\"8\" fill=\"{}\"/>\n", lx,
                         bottom + 48, detail::kPalette[s % detail::kPaletteSize]);
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n", lx + 16,
                         bottom + 56, xml_escape(b.series[s]));
        lx += 24 + 7.0 * double(b.series[s].size()) + 20;
    }
    o += detail::kSvgClose;
    return o;
}

}  // namespace

std::vector<OutputFile> render_tornado_svgs(const Study& study, const SensitivityStudy& s,
                                            const std::vector<int>& quantities) {
    std::vector<OutputFile> out;
    const UnitSystem us = study.unit_system;
    std::vector<std::string> labels;
    for (const auto& p : s.parameters) labels.push_back(p.path);
    for (const SpeedSensitivity& r : s.runs) {
        for (int q : quantities) {
            Bars b;
            const std::string name(quantity_names()[std::size_t(q)]);
            b.title = detail::quantity_title(name) + ": rms sensitivity";
            b.subtitle = fmt::format("{} at {}, {} formulation", study.label.empty() ? "car" : study.label,
                                     speed_text(r.speed, us),
                                     to_string(s.model.formulation()));
            b.labels = labels;
            b.series = {"alignment", "crosslevel", "combined"};
            for (const RmsSensitivity* rs : {&r.alignment, &r.crosslevel, &r.combined}) {
                std::vector<double> v;
                for (std::size_t i = 0; i < s.parameters.size(); ++i) v.push_back(rs->elasticity[i][q]);
                b.values.push_back(v);
            }
            out.push_back({fmt::format("tornado_{}_v{}.svg", name,
                                       detail::speed_tag(speed_in_units(r.speed, us))),
                           render(b)});
        }
    }
    if (s.critical.found) {
        Bars b;
        b.title = "Critical speed: sensitivity";
        b.subtitle = fmt::format("{}: critical speed {}", study.label.empty() ? "car" : study.label,
                                 speed_text(s.critical.critical_speed, us));
        b.labels = labels;
        b.series = {"critical speed"};
        b.values.push_back(s.critical.elasticity);
        out.push_back({"tornado_critical_speed.svg", render(b)});
    }
    return out;
}

}  // namespace fr9dof::io
