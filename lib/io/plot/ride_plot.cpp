// The ride plot (io/ride.hpp): the body points' acceleration PSDs, one log-log panel over
// the SVG engine (svg.hpp).
#include <cmath>
#include <iterator>
#include <string>

#include "plot_detail.hpp"
#include "svg.hpp"

namespace fr9dof::io::detail {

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
}  // namespace fr9dof::io::detail
