// results.json of a run, and the unit bookkeeping that every output shares.
//
// Everything in results.json is in the config's unit system (unit_system), with the unit
// of each number in "units". Non-finite numbers are written as null, each array or value
// concerned with a "non_finite_output" warning in its run (never silently).
#include <fmt/core.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "detail.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both
namespace detail {
namespace {

using nlohmann::json;

/// A unit label for a dimension; angles (dimensionless here) are "rad".
std::string base_unit(Dimension d, UnitSystem s) {
    if (d == Dimension::dimensionless) return "rad";
    return std::string(unit_label(d, s));
}

/// "ft" -> "ft^2", "lb ft" -> "(lb ft)^2".
std::string squared(const std::string& u) {
    if (u.find_first_of(" /*") != std::string::npos) return "(" + u + ")^2";
    return u + "^2";
}

Dimension track_dimension(TrackInput input) {
    return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
}

bool is_lateral(int dof) { return dof_dimension(dof) == Dimension::length; }

/// The generalised force of the equation of DOF i: a force or a moment.
Dimension equation_dimension(int dof) {
    return is_lateral(dof) ? Dimension::force : Dimension::force_length;
}

}  // namespace

std::string quantity_unit(int q, UnitSystem system) {
    return base_unit(quantity_dimension(q), system);
}
std::string quantity_psd_unit(int q, UnitSystem system) {
    return squared(quantity_unit(q, system)) + "/Hz";
}
std::string track_input_unit(TrackInput input, UnitSystem system) {
    return base_unit(track_dimension(input), system);
}
std::string track_input_psd_unit(TrackInput input, UnitSystem system) {
    return squared(track_input_unit(input, system)) + "/Hz";
}
std::string transfer_unit(int q, TrackInput input, UnitSystem system) {
    return quantity_unit(q, system) + "/" + track_input_unit(input, system);
}

double psd_from_si_multiplier(Dimension dim, UnitSystem system) {
    const double f = si_factor(dim, system);
    return 1.0 / (f * f);
}
double spectrum_from_si_multiplier(int column, TrackInput input, UnitSystem system) {
    const Dimension d =
        column == kTrackInputColumn ? track_dimension(input) : quantity_dimension(column);
    return psd_from_si_multiplier(d, system);
}
double rms_from_si_multiplier(int column, TrackInput input, UnitSystem system) {
    const Dimension d =
        column == kTrackInputColumn ? track_dimension(input) : quantity_dimension(column);
    return 1.0 / si_factor(d, system);
}
double transfer_from_si_multiplier(int q, TrackInput input, UnitSystem system) {
    return si_factor(track_dimension(input), system) / si_factor(quantity_dimension(q), system);
}

double matrix_from_si_multiplier(int row, int col, UnitSystem system) {
    return si_factor(dof_dimension(col), system) / si_factor(equation_dimension(row), system);
}

std::string matrix_unit(MatrixKind kind, int row, int col, UnitSystem s) {
    const bool lr = is_lateral(row), lc = is_lateral(col);
    const std::string force(unit_label(Dimension::force, s));
    switch (kind) {
        case MatrixKind::stiffness:
            if (lr && lc) return std::string(unit_label(Dimension::linear_stiffness, s));
            if (lr) return force + "/rad";
            if (lc) return force;
            return std::string(unit_label(Dimension::angular_stiffness, s));
        case MatrixKind::damping:
            if (lr && lc) return std::string(unit_label(Dimension::linear_damping, s));
            if (lr) return force + " s/rad";
            if (lc) return force + " s";
            return std::string(unit_label(Dimension::angular_damping, s));
        case MatrixKind::mass:
            if (lr && lc) return std::string(unit_label(Dimension::mass, s));
            if (lr || lc)
                return std::string(unit_label(Dimension::mass, s)) + " " +
                       std::string(unit_label(Dimension::length, s));
            return std::string(unit_label(Dimension::inertia, s));
    }
    return "";
}

Matrix9 matrix_in_units(const Matrix9& m_si, UnitSystem system) {
    Matrix9 m;
    for (int i = 0; i < kDofs; ++i)
        for (int j = 0; j < kDofs; ++j)
            m(i, j) = m_si(i, j) * matrix_from_si_multiplier(i, j, system);
    return m;
}

}  // namespace detail

double speed_in_units(double speed_m_per_s, UnitSystem system) {
    const double v = from_si(speed_m_per_s, Dimension::speed, system);
    if (!std::isfinite(v)) return v;
    return std::stod(fmt::format("{:.12g}", v));
}

namespace detail {

std::string speed_tag(double v) {
    std::string s = fmt::format("{:.6f}", v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

}  // namespace detail

std::string_view input_name(TrackInput input) {
    return input == TrackInput::alignment ? "alignment" : "crosslevel";
}


std::vector<std::string> speed_tags(const Study& config,
                                    const std::vector<SpeedResult>& results) {
    std::vector<std::string> tags;
    std::set<std::string> used;
    for (const auto& r : results) {
        const std::string base = speed_tag(speed_in_units(r.speed, config.unit_system));
        std::string tag = base;
        for (int k = 2; used.count(tag) != 0; ++k) tag = fmt::format("{}_{}", base, k);
        used.insert(tag);
        tags.push_back(tag);
    }
    return tags;
}


std::vector<Warning> effective_warnings(const SpeedResult& r) {
    std::vector<Warning> w = r.warnings;
    if (r.stability.checked && !r.stability.stable) {
        bool reported = false;
        for (const auto& x : w) reported = reported || x.code == "unstable_speed";
        if (!reported) {
            Warning u;
            u.code = "unstable_speed";
            u.message = std::isfinite(r.stability.max_real_part)
                            ? fmt::format("unstable: an eigenvalue has real part {:.4g} 1/s >= 0",
                                          r.stability.max_real_part)
                            : std::string("unstable: an eigenvalue has a real part >= 0");
            w.insert(w.begin(), u);
        }
    }
    return w;
}

namespace detail {

namespace {

/// Builds JSON numbers, replacing non-finite values by null and recording where.
class NumberSink {
public:
    json number(double v, const std::string& where) {
        if (std::isfinite(v)) return v;
        note(where, 1);
        return nullptr;
    }
    template <class Range>
    json array(const Range& values, const std::string& where) {
        json a = json::array();
        int bad = 0;
        for (double v : values) {
            if (std::isfinite(v)) {
                a.push_back(v);
            } else {
                a.push_back(nullptr);
                ++bad;
            }
        }
        if (bad > 0) note(where, bad);
        return a;
    }
    /// The warnings found since the last take(), as results.json warning objects.
    json take() {
        json out = json::array();
        for (const auto& [where, n] : found_)
            out.push_back({{"code", "non_finite_output"},
                           {"message", fmt::format("{} non-finite value{} at {} written as null", n,
                                                   n == 1 ? "" : "s", where)},
                           {"frequency_hz", nullptr}});
        found_.clear();
        return out;
    }

private:
    void note(const std::string& where, int n) { found_.emplace_back(where, n); }
    std::vector<std::pair<std::string, int>> found_;
};

json matrix_json(const Matrix9& m, NumberSink& sink, const std::string& where) {
    json rows = json::array();
    for (int i = 0; i < kDofs; ++i) {
        std::vector<double> row(kDofs);
        for (int j = 0; j < kDofs; ++j) row[j] = m(i, j);
        rows.push_back(sink.array(row, fmt::format("{}/{}", where, i)));
    }
    return rows;
}

json matrix_units_json(MatrixKind kind, UnitSystem s) {
    json rows = json::array();
    for (int i = 0; i < kDofs; ++i) {
        json row = json::array();
        for (int j = 0; j < kDofs; ++j) row.push_back(matrix_unit(kind, i, j, s));
        rows.push_back(row);
    }
    return rows;
}

json input_units_json(TrackInput input, UnitSystem s) {
    json psd = json::object(), rms = json::object(), transfer = json::object();
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q) {
        const std::string n(names[q]);
        psd[n] = quantity_psd_unit(q, s);
        rms[n] = quantity_unit(q, s);
        transfer[n] = {{"magnitude", transfer_unit(q, input, s)}, {"phase_deg", "deg"}};
    }
    psd["track_input"] = track_input_psd_unit(input, s);
    rms["track_input"] = track_input_unit(input, s);
    return {{"psd", psd}, {"rms", rms}, {"transfer", transfer}, {"cutoff_share", "-"}};
}

json input_json(const Study& config, const SpeedResult& r, const InputResponse& resp,
                TrackInput input, NumberSink& sink, const std::string& where) {
    const UnitSystem s = config.unit_system;
    const auto n = static_cast<Index>(r.f_hz.size());
    if (resp.psd.rows() != n || resp.transfer.rows() != n) {
        throw std::logic_error(
            fmt::format("{}: {} frequencies but {} PSD rows and {} transfer rows", where, n,
                        resp.psd.rows(), resp.transfer.rows()));
    }
    const auto& names = quantity_names();
    json psd = json::object(), rms = json::object(), transfer = json::object(),
         cutoff = json::object();
    std::vector<double> column(static_cast<std::size_t>(n));
    for (int c = 0; c < kSpectra; ++c) {
        const std::string name =
            c == kTrackInputColumn ? std::string("track_input") : std::string(names[c]);
        const double k = spectrum_from_si_multiplier(c, input, s);
        for (Index i = 0; i < n; ++i) column[i] = resp.psd(i, c) * k;
        psd[name] = sink.array(column, where + "/psd/" + name);
        rms[name] =
            sink.number(resp.rms[c] * rms_from_si_multiplier(c, input, s), where + "/rms/" + name);
        cutoff[name] = sink.number(resp.cutoff_share[c], where + "/cutoff_share/" + name);
    }
    std::vector<double> phase(static_cast<std::size_t>(n));
    for (int q = 0; q < kQuantities; ++q) {
        const std::string name(names[q]);
        const double k = transfer_from_si_multiplier(q, input, s);
        for (Index i = 0; i < n; ++i) {
            const auto t = resp.transfer(i, q);
            column[i] = std::abs(t) * k;
            phase[i] = std::arg(t) * 180.0 / 3.14159265358979323846;
        }
        transfer[name] = {
            {"magnitude", sink.array(column, where + "/transfer/" + name + "/magnitude")},
            {"phase_deg", sink.array(phase, where + "/transfer/" + name + "/phase_deg")}};
    }
    return {{"psd", psd},
            {"rms", rms},
            {"transfer", transfer},
            {"cutoff_share", cutoff},
            {"band_hz", json::array({r.f_hz.empty() ? json(nullptr) : json(r.f_hz.front()),
                                     r.f_hz.empty() ? json(nullptr) : json(r.f_hz.back())})}};
}

json corrections_json(const Corrections& c) {
    json out = json::object();
    for (const auto& cf : correction_fields()) out[std::string(cf.name)] = c.*cf.member;
    return out;
}

json warning_json(const Warning& w) {
    return {{"code", w.code},
            {"message", w.message},
            {"frequency_hz", std::isfinite(w.frequency_hz) ? json(w.frequency_hz) : json(nullptr)}};
}

}  // namespace

nlohmann::json results_to_json(const Study& config, const std::vector<SpeedResult>& results) {
    using nlohmann::json;
    const UnitSystem s = config.unit_system;
    NumberSink sink;

    json j;
    j["fr9dof_version"] = version_string();
    j["transfer_kernel"] = transfer_kernel_version();
    j["formulation"] = std::string(to_string(config.analysis.model.formulation));
    j["corrections"] = corrections_json(config.analysis.model.corrections);
    j["unit_system"] = std::string(to_string(s));
    j["label"] = config.label;
    j["source"] = config.source.string();
    j["source_kind"] = config.source_kind;
    if (!config.deck_axle_layout.empty()) j["deck_axle_layout"] = config.deck_axle_layout;
    j["gravity"] =
        sink.number(from_si(config.analysis.model.gravity, Dimension::acceleration, s), "/gravity");
    j["grid"] = {{"kind", config.grid.kind},
                 {"fstart_hz", config.grid.fstart_hz},
                 {"fstop_hz", config.grid.fstop_hz},
                 {"points_per_decade", config.grid.points_per_decade},
                 {"points", config.f_hz.size()}};
    j["options"] = {{"check_stability", config.analysis.check_stability},
                    {"band_cutoff_warning", config.analysis.band_cutoff_warning},
                    {"ill_conditioned_rcond", config.analysis.ill_conditioned_rcond}};

    json quantities = json::array();
    for (const auto& n : quantity_names()) quantities.push_back(std::string(n));
    quantities.push_back("track_input");
    j["quantities"] = quantities;

    j["units"] = {{"speed", std::string(unit_label(Dimension::speed, s))},
                  {"frequency", "Hz"},
                  {"gravity", std::string(unit_label(Dimension::acceleration, s))},
                  {"alignment", input_units_json(TrackInput::alignment, s)},
                  {"crosslevel", input_units_json(TrackInput::crosslevel, s)},
                  {"matrices",
                   {{"M", matrix_units_json(MatrixKind::mass, s)},
                    {"C", matrix_units_json(MatrixKind::damping, s)},
                    {"K", matrix_units_json(MatrixKind::stiffness, s)}}}};

    // The parameters as run, in the config's units, nested by their JSON paths.
    json params = json::object();
    json param_units = json::object();
    for (const auto& f : parameter_fields()) {
        const auto ptr = json::json_pointer("/vehicle/" + std::string(f.path));
        params[ptr] = sink.number(from_si(f.get(config.vehicle), f.dimension, s),
                                  "/parameters" + ptr.to_string());
        param_units[ptr] = f.dimension == Dimension::dimensionless
                               ? std::string("-")
                               : std::string(unit_label(f.dimension, s));
    }
    for (const auto& f : track_fields()) {
        std::string path(f.path);
        if (path.rfind("track/", 0) != 0) path = "track/" + path;
        const auto ptr = json::json_pointer("/" + path);
        params[ptr] = sink.number(from_si(f.get(config.track), f.dimension, s),
                                  "/parameters" + ptr.to_string());
        param_units[ptr] = std::string(unit_label(f.dimension, s));
    }
    j["parameters"] = params;
    j["units"]["parameters"] = param_units;

    json top_warnings = json::array();
    for (const auto& w : config.warnings)
        top_warnings.push_back({{"code", "config"}, {"message", w}, {"frequency_hz", nullptr}});
    for (auto& w : sink.take()) top_warnings.push_back(w);

    const auto tags = speed_tags(config, results);
    json runs = json::array();
    for (std::size_t k = 0; k < results.size(); ++k) {
        const SpeedResult& r = results[k];
        const std::string where = fmt::format("/runs/{}", k);
        json run;
        run["speed"] = sink.number(speed_in_units(r.speed, s), where + "/speed");
        run["speed_tag"] = tags[k];
        run["stable"] = r.stability.checked ? json(r.stability.stable) : json(nullptr);
        run["stability"] = {{"checked", r.stability.checked},
                            {"stable", r.stability.stable},
                            {"max_real_part_per_s", std::isfinite(r.stability.max_real_part)
                                                        ? json(r.stability.max_real_part)
                                                        : json(nullptr)},
                            {"unstable_modes", r.stability.unstable_modes}};
        run["matrices"] = {
            {"M", matrix_json(matrix_in_units(r.model.mass, s), sink, where + "/matrices/M")},
            {"C", matrix_json(matrix_in_units(r.model.damping, s), sink, where + "/matrices/C")},
            {"K", matrix_json(matrix_in_units(r.model.stiffness, s), sink, where + "/matrices/K")}};
        run["frequencies_hz"] = sink.array(r.f_hz, where + "/frequencies_hz");
        run["rcond"] = sink.array(r.rcond, where + "/rcond");
        run["alignment"] =
            input_json(config, r, r.alignment, TrackInput::alignment, sink, where + "/alignment");
        run["crosslevel"] = input_json(config, r, r.crosslevel, TrackInput::crosslevel, sink,
                                       where + "/crosslevel");
        json warnings = json::array();
        for (const auto& w : effective_warnings(r)) warnings.push_back(warning_json(w));
        for (auto& w : sink.take()) warnings.push_back(w);
        run["warnings"] = warnings;
        runs.push_back(std::move(run));
    }
    j["runs"] = std::move(runs);
    j["warnings"] = top_warnings;
    return j;
}

}  // namespace detail

std::string results_json(const Study& study, const std::vector<SpeedResult>& results) {
    return detail::results_to_json(study, results).dump(2) + "\n";
}

}  // namespace fr9dof::io
