// The "sweep" object of a JSON config (docs/batch.md): read into a typed SweepSpec in SI
// (read_sweep), checked against every parameter variant (sweep_errors) and written back in
// any unit system (sweep_to_json). A config that loads has a sweep that runs.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "input.hpp"
#include "creep_config.hpp"
#include "fr9dof/creep.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/track_table.hpp"

namespace fr9dof::io::detail {
namespace {

/// Reads the "sweep" object of a config: where errors point, and the unit system of values.
class SweepReader {
public:
    SweepReader(const Study& config, std::string name) : config_(config), name_(std::move(name)) {}

    /// The sweep in SI. Every problem is collected, one per item (an unknown key, a speed, an
    /// axis, creep_scale): @throws IoError for one problem, IoErrors for several.
    SweepSpec read(const nlohmann::json& s) {
        SweepSpec spec;
        read_into(s, spec);
        if (errors_.size() == 1) throw IoError(errors_.front());
        if (!errors_.empty()) throw IoErrors(std::move(errors_));
        return spec;
    }

private:
    void read_into(const nlohmann::json& s, SweepSpec& spec) {
        if (!s.is_object()) fail("/sweep", "must be an object");
        for (const auto& [key, value] : s.items()) {
            (void)value;
            if (key != "speeds" && key != "parameters" && key != "creep_scale")
                note("/sweep/" + key,
                     "unknown key (expected \"speeds\", \"parameters\", \"creep_scale\")");
        }

        // Nothing is expanded beyond the case limit.
        if (!attempt([&] { refuse_too_many_cases(s); })) return;

        SweepDefinition& def = spec.definition;
        spec.speeds_given = s.contains("speeds");
        if (s.contains("speeds")) {
            // Checked here, in the config's units and at the value's pointer (the library
            // would say it in m/s at "/sweep").
            const auto& speeds = s.at("speeds");
            std::vector<double> listed;
            bool speeds_ok = attempt([&] { listed = number_list(speeds, "/sweep/speeds"); });
            const std::string unit(unit_label(Dimension::speed, config_.unit_system));
            for (std::size_t i = 0; i < listed.size(); ++i) {
                speeds_ok &= attempt([&] {
                    const std::string where =
                        speeds.is_array() ? fmt::format("/sweep/speeds/{}", i) : "/sweep/speeds";
                    const double v = listed[i];
                    if (!(v > 0.0))
                        fail(where, fmt::format("value {} {} must be > 0", format_number(v), unit));
                    const double si = to_si(v, Dimension::speed, config_.unit_system);
                    if (const std::string m = check_speed_range(si, config_.unit_system);
                        !m.empty())
                        fail(where, m);
                    def.speeds.push_back(si);
                });
            }
            if (speeds_ok && def.speeds.empty())
                note("/sweep/speeds", "no speeds: give sweep.speeds or speeds");
        } else {
            def.speeds = config_.speeds;
            if (def.speeds.empty()) note("/sweep/speeds", "no speeds: give sweep.speeds or speeds");
        }
        // A creep form: each case derives F11..F33 again from its car and its form inputs.
        def.creep = config_.creep_form;

        if (s.contains("parameters")) {
            const auto& p = s.at("parameters");
            if (p.is_object()) {
                // Object form: axes in the order of their names (JSON objects are unordered).
                for (const auto& [name, spec_of_axis] : p.items())
                    attempt([&, &name = name, &axis_spec = spec_of_axis] {
                        def.axes.push_back(
                            axis(name, axis_spec, "/sweep/parameters/" + escape(name)));
                    });
            } else if (p.is_array()) {
                // Array form: axes in the given order; each entry names "path" or "name"+"paths".
                for (std::size_t i = 0; i < p.size(); ++i) {
                    attempt([&] {
                        const std::string ptr = fmt::format("/sweep/parameters/{}", i);
                        const auto& axis_spec = p[i];
                        if (!axis_spec.is_object()) fail(ptr, "must be an object");
                        std::string name;
                        if (axis_spec.contains("name") && axis_spec.at("name").is_string())
                            name = axis_spec.at("name").get<std::string>();
                        else if (axis_spec.contains("path") && axis_spec.at("path").is_string())
                            name = axis_spec.at("path").get<std::string>();
                        else
                            fail(ptr, "needs \"path\" (or \"name\" with \"paths\")");
                        def.axes.push_back(axis(name, axis_spec, ptr));
                    });
                }
            } else {
                note("/sweep/parameters", "must be an object or an array");
            }
        }
        if (s.contains("creep_scale")) {
            attempt([&] {
                for (const auto& a : def.axes)
                    if (a.name == "creep_scale")
                        fail("/sweep/creep_scale",
                             "creep_scale is given twice (also in parameters)");
                def.axes.push_back(
                    creep_scale_axis(number_list(s.at("creep_scale"), "/sweep/creep_scale")));
            });
        }
    }

    /// Runs one item's reading; its problem (the first) is kept and false returned.
    template <class F>
    bool attempt(F&& read_item) {
        return detail::attempt(errors_, std::forward<F>(read_item));
    }
    void note(const std::string& pointer, const std::string& message) {
        errors_.push_back(pointer_error(name_, pointer, message));
    }

    /// The number of values a list or range gives, from its form alone (nothing expanded);
    /// 1 for a malformed one (number_list() reports it).
    static double list_size(const nlohmann::json& j) {
        if (j.is_array()) return static_cast<double>(std::max<std::size_t>(j.size(), 1));
        if (!j.is_object()) return 1.0;
        if (j.contains("count") && j.at("count").is_number()) {
            const double n = j.at("count").get<double>();
            return n >= 1.0 ? std::floor(n) : 1.0;
        }
        if (j.contains("step") && j.contains("from") && j.contains("to") &&
            j.at("step").is_number() && j.at("from").is_number() && j.at("to").is_number()) {
            const double n = (j.at("to").get<double>() - j.at("from").get<double>()) /
                             j.at("step").get<double>();
            // expand_speed_range() refuses more than kMaxSpeeds values.
            return n >= 0.0 && std::isfinite(n)
                       ? std::min(std::floor(n) + 1.0, static_cast<double>(kMaxSpeeds))
                       : 1.0;
        }
        return 1.0;
    }

    /// The case limit from the sizes of the lists alone, before any is expanded (a range of
    /// 10^7 values would take 80 MB per axis and seconds to check).
    void refuse_too_many_cases(const nlohmann::json& s) const {
        const double speeds = s.contains("speeds")
                                  ? list_size(s.at("speeds"))
                                  : static_cast<double>(std::max<std::size_t>(config_.speeds.size(), 1));
        std::string sizes = fmt::format("{} speeds", format_number(speeds));
        double product = speeds;
        auto add = [&](const std::string& name, const nlohmann::json* list) {
            if (list == nullptr) return;
            const double n = list_size(*list);
            sizes += fmt::format(" x {} ({} values)", name, format_number(n));
            product *= n;
        };
        auto values_of = [](const nlohmann::json& spec) -> const nlohmann::json* {
            if (!spec.is_object()) return nullptr;
            if (spec.contains("scale")) return &spec.at("scale");
            if (spec.contains("values")) return &spec.at("values");
            return nullptr;
        };
        if (s.contains("parameters")) {
            const auto& p = s.at("parameters");
            if (p.is_object()) {
                for (const auto& [name, spec] : p.items()) add(name, values_of(spec));
            } else if (p.is_array()) {
                for (const auto& spec : p) {
                    std::string name = "axis";
                    if (spec.is_object() && spec.contains("name") && spec.at("name").is_string())
                        name = spec.at("name").get<std::string>();
                    else if (spec.is_object() && spec.contains("path") &&
                             spec.at("path").is_string())
                        name = spec.at("path").get<std::string>();
                    add(name, values_of(spec));
                }
            }
        }
        if (s.contains("creep_scale")) add("creep_scale", &s.at("creep_scale"));
        if (product > static_cast<double>(kMaxSweepCases))
            fail("/sweep", fmt::format("{} = {} cases, more than the limit of {}", sizes,
                                       format_number(product), kMaxSweepCases));
    }

    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
        throw pointer_error(name_, pointer, message);
    }

    static std::string escape(const std::string& key) {  // JSON pointer escaping (RFC 6901)
        std::string out;
        for (char c : key) {
            if (c == '~')
                out += "~0";
            else if (c == '/')
                out += "~1";
            else
                out += c;
        }
        return out;
    }

    /// [v, ...], {"from": a, "to": b, "count": n} (n points, ends included) or
    /// {"from": a, "to": b, "step": h} (as the config's speed ranges, end included).
    std::vector<double> number_list(const nlohmann::json& j, const std::string& ptr) const {
        std::vector<double> out;
        if (j.is_array()) {
            for (std::size_t i = 0; i < j.size(); ++i) {
                if (!j[i].is_number()) fail(fmt::format("{}/{}", ptr, i), "must be a number");
                out.push_back(j[i].get<double>());
            }
        } else if (j.is_object()) {
            for (const auto& [key, value] : j.items()) {
                (void)value;
                if (key != "from" && key != "to" && key != "count" && key != "step")
                    fail(ptr + "/" + escape(key),
                         "unknown key (expected \"from\", \"to\" and "
                         "\"count\" or \"step\")");
            }
            for (const char* key : {"from", "to"})
                if (!j.contains(key)) fail(ptr, fmt::format("range needs \"{}\"", key));
            if (j.contains("count") == j.contains("step"))
                fail(ptr, "range needs exactly one of \"count\" and \"step\"");
            const auto& from = j.at("from");
            const auto& to = j.at("to");
            if (!from.is_number()) fail(ptr + "/from", "must be a number");
            if (!to.is_number()) fail(ptr + "/to", "must be a number");
            const double a = from.get<double>(), b = to.get<double>();
            if (j.contains("step")) {
                if (!j.at("step").is_number()) fail(ptr + "/step", "must be a number");
                const auto issues =
                    expand_speed_range(a, b, j.at("step").get<double>(), out);
                if (!issues.empty()) fail(ptr + "/" + issues.front().item, issues.front().message);
            } else {
                // A whole number, also when written 1e3 (a JSON float).
                const auto& count = j.at("count");
                const double c = count.is_number() ? count.get<double>() : 0.0;
                if (!(c >= 1.0 && c <= double(kMaxSweepCases) && c == std::floor(c)))
                    fail(ptr + "/count",
                         fmt::format("value {} must be a whole number from 1 to {}",
                                     count.is_number() ? format_number(c) : count.dump(),
                                     kMaxSweepCases));
                const auto n = static_cast<std::size_t>(c);
                for (std::size_t i = 0; i < n; ++i)
                    out.push_back(n == 1 ? a : a + (b - a) * double(i) / double(n - 1));
            }
        } else {
            fail(ptr,
                 "must be an array of numbers or a range {\"from\", \"to\", \"count\" | \"step\"}");
        }
        if (out.empty()) fail(ptr, "must list at least one value");
        return out;
    }

    SweepAxis axis(const std::string& name, const nlohmann::json& spec,
                   const std::string& ptr) const {
        if (!spec.is_object()) fail(ptr, "must be an object with \"scale\" or \"values\"");
        if (name == "creep_scale") {
            if (!spec.contains("scale") || spec.contains("values") || spec.contains("paths"))
                fail(ptr, "creep_scale takes \"scale\" only");
            return creep_scale_axis(number_list(spec.at("scale"), ptr + "/scale"));
        }
        for (const auto& [key, value] : spec.items()) {
            (void)value;
            if (key != "scale" && key != "values" && key != "paths" && key != "path" &&
                key != "name")
                fail(ptr + "/" + escape(key),
                     "unknown key (expected \"scale\", \"values\", \"paths\", \"path\", \"name\")");
        }
        SweepAxis a;
        a.name = name;
        if (spec.contains("paths")) {
            const auto& paths = spec.at("paths");
            if (!paths.is_array() || paths.empty())
                fail(ptr + "/paths", "must be a non-empty array");
            for (std::size_t i = 0; i < paths.size(); ++i) {
                if (!paths[i].is_string())
                    fail(fmt::format("{}/paths/{}", ptr, i), "must be a string");
                a.paths.push_back(paths[i].get<std::string>());
            }
        } else if (spec.contains("path")) {
            if (!spec.at("path").is_string()) fail(ptr + "/path", "must be a string");
            a.paths.push_back(spec.at("path").get<std::string>());
        } else {
            a.paths.push_back(name);
        }
        std::optional<Dimension> dim;
        for (std::size_t i = 0; i < a.paths.size(); ++i) {
            const auto d = parameter_dimension(a.paths[i]);
            const std::string where =
                spec.contains("paths") ? fmt::format("{}/paths/{}", ptr, i) : ptr;
            if (!d)
                fail(where, fmt::format("\"{}\" is not a parameter path (see `fr9dof validate` or "
                                        "docs/config.md for the paths)",
                                        a.paths[i]));
            if (dim && *d != *dim)
                fail(where, "all paths of one axis must have the same dimension");
            dim = d;
            check_creep_path(a.paths[i], spec.contains("values"), where);
            check_table_path(name, a.paths[i], where);
        }
        const bool has_scale = spec.contains("scale"), has_values = spec.contains("values");
        if (has_scale == has_values) fail(ptr, "needs exactly one of \"scale\" and \"values\"");
        if (has_scale) {
            a.kind = AxisKind::scale;
            a.values = number_list(spec.at("scale"), ptr + "/scale");
        } else {
            a.kind = AxisKind::value;
            const std::vector<double> listed = number_list(spec.at("values"), ptr + "/values");
            for (std::size_t i = 0; i < listed.size(); ++i) {
                const double si = to_si(listed[i], *dim, config_.unit_system);
                if (std::isfinite(listed[i]) && !std::isfinite(si))
                    fail(spec.at("values").is_array() ? fmt::format("{}/values/{}", ptr, i)
                                                      : ptr + "/values",
                         fmt::format("value {} {} overflows the conversion to SI units ({}): "
                                     "the result is not a finite number",
                                     format_number(listed[i]),
                                     unit_label(*dim, config_.unit_system),
                                     unit_label(*dim, UnitSystem::SI)));
                a.values.push_back(si);
            }
        }
        return a;
    }

    /// An axis on a creep form's input needs that form; an axis on F11..F33 that the form
    /// derives may scale them (the case's derived values), not set them.
    void check_creep_path(const std::string& path, bool values, const std::string& where) const {
        const auto& src = config_.creep_form;
        if (const CreepFormField* f = find_creep_form_field(path)) {
            if (!src)
                fail(where, fmt::format("\"{}\" is an input of a creep form, but the config's "
                                        "\"creep\" gives the four numbers f11..f33: write "
                                        "\"creep\": {{\"from\": \"manual\" | \"kalker\", ...}} "
                                        "to vary it, or sweep creep/f11.. or creep_scale",
                                        path));
            if (f->kalker_only && src->theory != CreepForm::Theory::kalker)
                fail(where, fmt::format("\"{}\" is an input of the \"kalker\" creep form only; "
                                        "the config's creep form is \"{}\"",
                                        path, creep_theory_name(src->theory)));
            return;
        }
        if (src && values && path.rfind("creep/f", 0) == 0)
            fail(where, fmt::format("\"{}\" is derived by the config's \"{}\" creep form: "
                                    "\"values\" would contradict it; sweep the form's inputs "
                                    "(creep/wheel_load, creep/factor, ...) or \"scale\" the "
                                    "derived coefficients",
                                    path, creep_theory_name(src->theory)));
    }

    /// An axis on a track constant that the config's tables replace in every equation it
    /// enters (AX with an alignment table, APHI or OMGS with a crosslevel table, OMGC with
    /// both) would change nothing (fr9dof::tables_replacing, sweep.hpp).
    void check_table_path(const std::string& axis, const std::string& path,
                          const std::string& where) const {
        if (!config_.track.tabulated()) return;
        std::string tables = tables_replacing(config_.track, path);
        if (tables.empty()) return;
        for (std::size_t at = 0; (at = tables.find("track/", at)) != std::string::npos; at += 7)
            tables.insert(at, "/");  // JSON pointers
        fail(where,
             fmt::format("{}\"{}\" enters only the spectra that {} replace{}: the axis would "
                         "change nothing (sweep a constant of an input without a table, or "
                         "remove the table to sweep eqs. 15-16)",
                         axis == path ? std::string() : fmt::format("axis \"{}\": ", axis), path,
                         tables, tables.find(" and ") == std::string::npos ? "s" : ""));
    }

    const Study& config_;
    std::string name_;
    std::vector<IoError> errors_;
};


std::optional<Dimension> axis_dimension(const SweepAxis& axis) {
    return parameter_dimension(axis.paths.front());
}

/// True for the axis creep_scale_axis() makes (its name and its four paths).
bool is_creep_scale_axis(const SweepAxis& axis) {
    const SweepAxis creep = creep_scale_axis({1.0});
    return axis.name == creep.name && axis.paths == creep.paths && axis.kind == AxisKind::scale;
}

}  // namespace

std::optional<Dimension> parameter_dimension(std::string_view path) {
    for (const auto& f : parameter_fields())
        if (f.path == path) return f.dimension;
    for (const auto& f : track_fields())
        if (f.path == path) return f.dimension;
    if (const CreepFormField* f = find_creep_form_field(path)) return f->dimension;
    return std::nullopt;
}

SweepSpec read_sweep(const nlohmann::json& sweep, const Study& study, const std::string& name) {
    return SweepReader(study, name).read(sweep);
}

namespace {

/// sweep_problems() in time bounded by the config, not by the number of variants. A rule
/// of VehicleParams / TrackPsdParams reads one field, but for the car body's XIC23^2 <
/// XIC2 XIC3 and, with a creep form, the derived F11..F33 (the form's inputs, the masses
/// of the static wheel load, the rolling radius, the scaled coefficients). Axes that touch
/// the same field or the same coupled rule form a group; a rule's outcome in a variant
/// depends only on the variant's values of its group's axes. So every group's product of
/// values is checked on its own (the other axes at the base values): the same bad variants
/// are found, named by the axes that make them bad, in the sum of the groups' products of
/// checks instead of their product. A small sweep (at most 100,000 variants) is checked
/// whole, as before.
std::vector<ParameterProblem> bounded_sweep_problems(const Study& study,
                                                     const SweepDefinition& def) {
    std::size_t variants = 1;
    for (const auto& a : def.axes) variants *= std::max<std::size_t>(a.values.size(), 1);
    if (def.axes.size() < 2 || variants <= 100000)
        return sweep_problems(study.vehicle, study.track, def);
    auto key_of = [&](const std::string& path) -> std::string {
        if (path == "car_body/yaw_inertia" || path == "car_body/roll_inertia" ||
            path == "car_body/product_of_inertia")
            return "(car body inertia)";
        if (def.creep && (path.rfind("creep/", 0) == 0 || path == "car_body/mass" ||
                          path == "bolster/mass" || path == "sideframe/mass" ||
                          path == "wheelset/mass" || path == "wheelset/rolling_radius"))
            return "(creep form)";
        return path;
    };
    // Union-find over the axes by the keys of their paths.
    const std::size_t n = def.axes.size();
    std::vector<std::size_t> parent(n);
    for (std::size_t k = 0; k < n; ++k) parent[k] = k;
    auto root = [&](std::size_t k) {
        while (parent[k] != k) k = parent[k] = parent[parent[k]];
        return k;
    };
    std::map<std::string, std::size_t> owner;
    for (std::size_t k = 0; k < n; ++k)
        for (const auto& path : def.axes[k].paths) {
            const auto [it, fresh] = owner.emplace(key_of(path), k);
            if (!fresh) parent[root(k)] = root(it->second);
        }
    std::map<std::size_t, std::vector<std::size_t>> groups;  // root -> axes, in order
    for (std::size_t k = 0; k < n; ++k) groups[root(k)].push_back(k);
    std::vector<ParameterProblem> out;
    std::set<std::string> seen;  // the problems every group repeats (speeds, tables)
    bool first = true;
    for (const auto& [r, members] : groups) {
        SweepDefinition part;
        part.speeds = first ? def.speeds : std::vector<double>{def.speeds.front()};
        part.creep = def.creep;
        for (const std::size_t k : members) part.axes.push_back(def.axes[k]);
        first = false;
        for (auto& p : sweep_problems(study.vehicle, study.track, part)) {
            const std::string id = fmt::format("{}|{}|{}", p.field, p.rule, p.value);
            if (!seen.insert(id).second) continue;
            out.push_back(std::move(p));
        }
    }
    return out;
}

}  // namespace

std::vector<IoError> sweep_errors(const Study& study, const std::string& name) {
    std::vector<IoError> out;
    if (!study.sweep) return out;
    const UnitSystem us = study.unit_system;
    const SweepDefinition& def = study.sweep->definition;
    // The case count, from the axis sizes alone (the variants are not enumerated): beyond
    // kMaxSweepCases the sweep is refused before any variant is checked.
    {
        std::string sizes = fmt::format("{} speeds", def.speeds.size());
        double product = static_cast<double>(std::max<std::size_t>(def.speeds.size(), 1));
        for (const auto& a : def.axes) {
            sizes += fmt::format(" x {} ({} values)", a.name, a.values.size());
            product *= static_cast<double>(a.values.size());
        }
        if (product > static_cast<double>(kMaxSweepCases)) {
            out.emplace_back(data_error, name + ": /sweep",
                             fmt::format("{} = {} cases, more than the limit of {}", sizes,
                                         format_number(product), kMaxSweepCases));
            return out;
        }
    }
    // The library names a variant "axis=value[, axis=value...]: field" with SI values; say it
    // in the config's units, as the user wrote the sweep.
    auto in_units = [&](const std::string& label) {
        std::string text;
        std::size_t start = 0;
        while (start < label.size()) {
            std::size_t end = label.find(", ", start);
            if (end == std::string::npos) end = label.size();
            const std::string item = label.substr(start, end - start);
            const auto eq = item.rfind('=');
            std::string shown = item;
            if (eq != std::string::npos) {
                for (const auto& a : def.axes) {
                    if (a.name != item.substr(0, eq) || a.kind != AxisKind::value) continue;
                    if (const auto dim = axis_dimension(a)) {
                        const double si = std::strtod(item.c_str() + eq + 1, nullptr);
                        shown = fmt::format("{}={}", a.name,
                                            format_number(clean_from_si(si, *dim, us)));
                        if (*dim != Dimension::dimensionless)  // no "-" for a pure number
                            shown += " " + std::string(unit_label(*dim, us));
                    }
                }
            }
            text += (text.empty() ? "" : ", ") + shown;
            start = end + 2;
        }
        return text;
    };
    for (const auto& p : bounded_sweep_problems(study, def)) {
        std::string value = format_number(p.value);
        const auto colon = p.field.rfind(": ");
        const std::string field = colon == std::string::npos ? p.field : p.field.substr(colon + 2);
        const std::string variant =
            colon == std::string::npos ? std::string() : in_units(p.field.substr(0, colon)) + ": ";
        if (const ParameterLeaf* leaf = problem_leaf(field)) {
            value = fmt::format("{} {}", problem_value(p, *leaf, us),
                                unit_label(leaf->dimension, us));
            out.emplace_back(data_error, name + ": /sweep",
                             fmt::format("{}{}: value {} {}", variant, leaf->pointer.substr(1),
                                         value, p.rule));
        } else if (const CreepFormField* f = find_creep_form_field(field)) {
            value = format_number(clean_from_si(p.value, f->dimension, us));
            if (f->dimension != Dimension::dimensionless)
                value += " " + std::string(unit_label(f->dimension, us));
            out.emplace_back(data_error, name + ": /sweep",
                             fmt::format("{}{}: value {} {}", variant, field, value, p.rule));
        } else {
            out.emplace_back(data_error, name + ": /sweep",
                             fmt::format("{}{}: value {} {}", variant, field, value, p.rule));
        }
    }
    return out;
}

nlohmann::json sweep_to_json(const SweepSpec& sweep, UnitSystem system) {
    nlohmann::json j = nlohmann::json::object();
    const SweepDefinition& def = sweep.definition;
    if (sweep.speeds_given) {
        j["speeds"] = nlohmann::json::array();
        for (double v : def.speeds)
            j["speeds"].push_back(json_number(clean_from_si(v, Dimension::speed, system)));
    }
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t k = 0; k < def.axes.size(); ++k) {
        const SweepAxis& a = def.axes[k];
        nlohmann::json values = nlohmann::json::array();
        const auto dim = axis_dimension(a);
        for (double v : a.values)
            values.push_back(json_number(a.kind == AxisKind::scale || !dim
                                             ? v
                                             : clean_from_si(v, *dim, system)));
        if (is_creep_scale_axis(a)) {
            if (k + 1 == def.axes.size()) {  // the config's own form: last in case order
                j["creep_scale"] = std::move(values);
            } else {
                parameters.push_back({{"name", a.name}, {"scale", std::move(values)}});
            }
            continue;
        }
        nlohmann::json axis = nlohmann::json::object();
        if (a.paths.size() == 1 && a.paths.front() == a.name) {
            axis["path"] = a.name;
        } else {
            axis["name"] = a.name;
            axis["paths"] = a.paths;
        }
        axis[a.kind == AxisKind::scale ? "scale" : "values"] = std::move(values);
        parameters.push_back(std::move(axis));
    }
    if (!parameters.empty()) j["parameters"] = std::move(parameters);
    return j;
}

}  // namespace fr9dof::io::detail
