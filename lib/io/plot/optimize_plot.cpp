// convergence.svg of `fr9dof optimize` (io/optimize.hpp): three panels against the evaluation
// number, each with its legend on the right: the objective of every evaluation and the best
// feasible so far; each constraint's relative margin (>= 0: it holds); each variable scaled to
// its bounds [0, 1]. A recipe over the SVG engine (svg.hpp).
#include <fmt/core.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "fr9dof/io/format.hpp"
#include "fr9dof/io/optimize.hpp"
#include "svg.hpp"

namespace fr9dof::io {
namespace {

using namespace detail;

std::string side_legend(const std::vector<Series>& series, double x, double y) {
    std::string o = "<g font-size=\"13\">\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
        const double yy = y + 22.0 * static_cast<double>(i);
        fmt::format_to(std::back_inserter(o),
                       "<path d=\"M{:.1f} {:.1f}h28\" stroke=\"{}\" stroke-width=\"2.5\"{}/>\n"
                       "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
                       x, yy - 4.5, series[i].color,
                       series[i].dash.empty() ? std::string()
                                              : fmt::format(" stroke-dasharray=\"{}\"", series[i].dash),
                       x + 36, yy, xml_escape(series[i].label));
    }
    o += "</g>\n";
    return o;
}

}  // namespace

std::string render_optimize_convergence_svg(const Study& s, const OptimizeResult& r) {
    FR9DOF_CHECK(s.optimize.has_value(), "render_optimize_convergence_svg: no \"optimize\"");
    const OptimizeSpec& o = *s.optimize;
    std::vector<double> x;
    for (const auto& e : r.history) x.push_back(e.index);

    std::vector<Panel> panels(3);
    Panel& obj = panels[0];
    obj.title = "Objective";
    obj.x_label = "evaluation";
    obj.y_label = "objective";
    obj.linear_x = obj.linear_y = true;
    Series each{"each evaluation", x, {}, kPalette[0], "4,3", {}, ""};
    Series feasible{"feasible evaluations", x, {}, kPalette[2], "", {}, ""};
    Series best{"best feasible so far", x, {}, kPalette[1], "", {}, ""};
    double b = kNaN;
    for (const auto& e : r.history) {
        each.y.push_back(e.error.empty() ? e.objective : kNaN);
        feasible.y.push_back(e.feasible ? e.objective : kNaN);
        if (e.feasible && (std::isnan(b) || e.objective < b)) b = e.objective;
        best.y.push_back(b);
    }
    obj.series = {each, feasible, best};

    Panel& con = panels[1];
    con.title = "Constraint margins (>= 0: the constraint holds)";
    con.x_label = "evaluation";
    con.y_label = "relative margin [-]";
    con.linear_x = con.linear_y = true;
    for (std::size_t i = 0; i < o.constraints.size(); ++i) {
        const DesignConstraint& c = o.constraints[i];
        Series m{fmt::format("{} {}", i + 1, std::string(constraint_key(c.kind))), x, {},
                 kPalette[i % kPaletteSize], "", {}, ""};
        for (const auto& e : r.history) {
            const double v = e.constraints[i];
            const double scale = c.kind == ConstraintKind::damping_ratio
                                     ? std::max(std::abs(c.bound), 0.01)
                                     : (std::abs(c.bound) > 0 ? std::abs(c.bound) : 1.0);
            m.y.push_back(c.kind == ConstraintKind::lateral_to_vertical ? (c.bound - v) / scale
                                                                        : (v - c.bound) / scale);
        }
        con.series.push_back(std::move(m));
    }
    Series zeta{"stability at the objective speeds (zeta / 0.01)", x, {},
                kPalette[(o.constraints.size()) % kPaletteSize], "2,3", {}, ""};
    for (const auto& e : r.history) zeta.y.push_back(e.objective_speeds_damping / 0.01);
    con.series.push_back(std::move(zeta));
    Series zero{"zero", {x.front(), x.back()}, {0.0, 0.0}, "#000", "1,2", {}, ""};
    con.series.push_back(std::move(zero));

    Panel& var = panels[2];
    var.title = "Design variables scaled to their bounds";
    var.x_label = "evaluation";
    var.y_label = "(value - from) / (to - from) [-]";
    var.linear_x = var.linear_y = true;
    for (std::size_t k = 0; k < o.variables.size(); ++k) {
        const DesignVariable& v = o.variables[k];
        Series sv{fmt::format("{} {}", k + 1, v.paths.front()), x, {}, kPalette[k % kPaletteSize], "",
                  {}, ""};
        for (const auto& e : r.history) sv.y.push_back((e.values[k] - v.lower) / (v.upper - v.lower));
        var.series.push_back(std::move(sv));
    }

    const double w = 1040, legend_w = 300, ph = 300, head = 40;
    std::string out = svg_open(w, head + ph * 3);
    out += fmt::format(
        "<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" fill=\"#444\">{}</text>\n",
        (w - legend_w) / 2,
        xml_escape(fmt::format("{}: {} after {} evaluations ({})", s.label.empty() ? "optimize" : s.label,
                               std::string(to_string(r.status)), r.evaluations,
                               std::string(to_string(o.algorithm)))));
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const double y0 = head + ph * static_cast<double>(k);
        out += render_panel(panels[k], 0, y0, w - legend_w, ph, 13);
        out += side_legend(panels[k].series, w - legend_w + 10, y0 + 50);
    }
    out += kSvgClose;
    return out;
}

}  // namespace fr9dof::io
