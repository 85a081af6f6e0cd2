// The "optimize" object of a JSON config (docs/config.md): read into a typed OptimizeSpec in
// SI (read_optimize, every problem located by its JSON pointer), checked against the
// library's rules (fr9dof::OptimizeProblem::problems()) and written back in any unit system
// (optimize_to_json).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fr9dof/io/optimize.hpp"
#include "fr9dof/io/units.hpp"
#include "input.hpp"
#include "json_reader.hpp"

namespace fr9dof::io {

namespace {

/// Factor SI -> config units of an objective term's quantity.
double term_factor(const ObjectiveTerm& t, UnitSystem us) {
    if (t.quantity == ObjectiveQuantity::sperling_wz) return 1.0;
    if (t.quantity == ObjectiveQuantity::iso2631_wd_rms)
        return 1.0 / si_factor(Dimension::acceleration, us);
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        if (names[std::size_t(q)] == t.name) return rms_from_si_multiplier(q, TrackInput::alignment, us);
    return 1.0;
}

}  // namespace

std::string_view term_key(ObjectiveQuantity q) noexcept {
    switch (q) {
        case ObjectiveQuantity::rms: return "rms";
        case ObjectiveQuantity::sperling_wz: return "sperling_wz";
        case ObjectiveQuantity::iso2631_wd_rms: return "iso2631_wd_rms";
    }
    return "rms";
}

std::string_view constraint_key(ConstraintKind k) noexcept {
    switch (k) {
        case ConstraintKind::critical_speed: return "critical_speed";
        case ConstraintKind::damping_ratio: return "damping_ratio";
        case ConstraintKind::lateral_to_vertical: return "lateral_to_vertical";
    }
    return "critical_speed";
}

double term_to_units(const ObjectiveTerm& t, double value_si, UnitSystem system) {
    return value_si * term_factor(t, system);
}

std::string term_unit(const ObjectiveTerm& t, UnitSystem system) {
    if (t.quantity == ObjectiveQuantity::sperling_wz) return "-";
    if (t.quantity == ObjectiveQuantity::iso2631_wd_rms)
        return std::string(unit_label(Dimension::acceleration, system));
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        if (names[std::size_t(q)] == t.name) return quantity_unit(q, system);
    return "-";
}

std::string constraint_unit(const DesignConstraint& c, UnitSystem system) {
    return c.kind == ConstraintKind::critical_speed
               ? std::string(unit_label(Dimension::speed, system))
               : std::string("-");
}

double constraint_to_units(const DesignConstraint& c, double value_si, UnitSystem system) {
    return c.kind == ConstraintKind::critical_speed ? speed_in_units(value_si, system) : value_si;
}

std::optional<Dimension> design_path_dimension(std::string_view path) {
    return detail::parameter_dimension(path);
}

OptimizeProblem optimize_problem(const Study& study) {
    FR9DOF_CHECK(study.optimize.has_value(), "optimize_problem: the study has no \"optimize\" object");
    OptimizeProblem p;
    p.vehicle = study.vehicle;
    p.track = study.track;
    p.creep = study.creep_form;
    p.f_hz = study.f_hz;
    p.analysis = study.analysis;
    if (study.ride) p.ride = *study.ride;
    p.variables = study.optimize->variables;
    p.objective = study.optimize->objective;
    p.constraints = study.optimize->constraints;
    return p;
}

OptimizeOptions optimize_options(const Study& study) {
    OptimizeOptions o;
    if (study.optimize) {
        o.algorithm = study.optimize->algorithm;
        o.max_evaluations = study.optimize->max_evaluations;
        o.x_tolerance = study.optimize->x_tolerance;
    }
    return o;
}

Study optimized_study(const Study& study, const OptimizeResult& result) {
    Study out = study;
    out.vehicle = result.vehicle;
    out.track = result.track;
    if (out.optimize)
        for (std::size_t j = 0; j < out.optimize->variables.size() && j < result.values.size(); ++j)
            out.optimize->variables[j].start = result.values[j];
    // A creep form's inputs a variable changed: the form is the design's.
    if (out.creep_form)
        for (std::size_t j = 0; j < result.values.size() && out.optimize; ++j)
            for (const auto& path : out.optimize->variables[j].paths)
                if (const CreepFormField* f = find_creep_form_field(path))
                    f->ref(*out.creep_form) = result.values[j];
    return out;
}

namespace detail {
namespace {

using ojson = nlohmann::ordered_json;

/// Reads the "optimize" object: where errors point, the unit system of values.
class OptimizeReader {
public:
    OptimizeReader(const Study& config, std::string name) : config_(config), name_(std::move(name)) {}

    std::optional<OptimizeSpec> read(const ojson& o, std::vector<IoError>& errors) {
        OptimizeSpec spec;
        read_into(o, spec);
        if (errors_.empty()) library_checks(spec);
        const bool ok = errors_.empty();
        for (auto& e : errors_) errors.push_back(std::move(e));
        if (!ok) return std::nullopt;
        return spec;
    }

private:
    UnitSystem us() const { return config_.unit_system; }

    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
        throw pointer_error(name_, pointer, message);
    }
    void note(const std::string& pointer, const std::string& message) {
        errors_.push_back(pointer_error(name_, pointer, message));
    }
    /// Runs one item's reading; its problem (the first) is kept and false returned.
    template <class F>
    bool attempt(F&& read_item) {
        return detail::attempt(errors_, std::forward<F>(read_item));
    }

    void unknown_keys(const ojson& obj, const std::string& ptr,
                      const std::vector<std::string>& known) {
        for (const auto& item : obj.items())
            if (std::find(known.begin(), known.end(), item.key()) == known.end())
                note(ptr + "/" + escape_pointer_token(item.key()),
                     fmt::format("unknown key '{}'{}", printable(item.key()),
                                 did_you_mean(item.key(), known)));
    }

    double number(const ojson& j, const std::string& ptr, const std::string& unit) const {
        if (!j.is_number())
            fail(ptr, fmt::format("expected a number{}, got {}",
                                  unit.empty() ? "" : " [" + unit + "]", describe_json(j)));
        const double x = j.get<double>();
        if (!std::isfinite(x)) fail(ptr, "value is not finite");
        return x;
    }

    std::vector<double> speeds(const ojson& j, const std::string& ptr) const {
        const std::string unit(unit_label(Dimension::speed, us()));
        if (!j.is_array() || j.empty())
            fail(ptr, fmt::format("expected a non-empty list of speeds [{}], got {}", unit,
                                  describe_json(j)));
        std::vector<double> out;
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string at = fmt::format("{}/{}", ptr, i);
            const double v = number(j[i], at, unit);
            if (!(v > 0)) fail(at, fmt::format("value {} {} must be > 0", format_number(v), unit));
            const double si = to_si(v, Dimension::speed, us());
            if (const std::string m = check_speed_range(si, us()); !m.empty()) fail(at, m);
            out.push_back(si);
        }
        return out;
    }

    std::vector<std::string> path_candidates() const {
        std::vector<std::string> out;
        for (const auto& f : parameter_fields()) out.emplace_back(f.path);
        for (const auto& f : track_fields()) out.emplace_back(f.path);
        if (config_.creep_form)
            for (const auto& f : creep_form_fields()) out.emplace_back(f.path);
        return out;
    }

    void read_into(const ojson& o, OptimizeSpec& spec) {
        if (!o.is_object()) {
            note("/optimize", fmt::format("expected an object {{\"variables\", \"objective\", "
                                          "\"constraints\", \"solver\"}}, got {}",
                                          describe_json(o)));
            return;
        }
        unknown_keys(o, "/optimize", {"variables", "objective", "constraints", "solver"});
        if (!o.contains("variables"))
            note("/optimize/variables", "missing: a list of design variables {\"paths\", "
                                        "\"from\", \"to\", \"start\"}");
        else
            read_variables(o.at("variables"), spec);
        if (!o.contains("objective"))
            note("/optimize/objective",
                 "missing: {\"rms\": NAME, \"input\", \"speeds\"}, {\"sperling_wz\": POINT}, "
                 "{\"iso2631_wd_rms\": POINT} or {\"sum\": [...]}");
        else
            read_objective(o.at("objective"), spec);
        if (o.contains("constraints")) read_constraints(o.at("constraints"), spec);
        if (o.contains("solver")) read_solver(o.at("solver"), spec);
    }

    void read_variables(const ojson& a, OptimizeSpec& spec) {
        const std::string base = "/optimize/variables";
        if (!a.is_array() || a.empty()) {
            note(base, fmt::format("expected a non-empty list of design variables {{\"paths\", "
                                   "\"from\", \"to\", \"start\"}}, got {}",
                                   describe_json(a)));
            return;
        }
        const auto candidates = path_candidates();
        for (std::size_t j = 0; j < a.size(); ++j) {
            const std::string ptr = fmt::format("{}/{}", base, j);
            attempt([&] {
                const auto& v = a[j];
                if (!v.is_object())
                    fail(ptr, fmt::format("expected an object {{\"paths\", \"from\", \"to\", "
                                          "\"start\"}}, got {}",
                                          describe_json(v)));
                unknown_keys(v, ptr, {"paths", "path", "from", "to", "start"});
                DesignVariable d;
                std::vector<std::string> where;
                if (v.contains("paths") == v.contains("path"))
                    fail(ptr, "needs exactly one of \"paths\" (a list) and \"path\"");
                if (v.contains("paths")) {
                    const auto& ps = v.at("paths");
                    if (!ps.is_array() || ps.empty())
                        fail(ptr + "/paths", fmt::format("expected a non-empty list of parameter "
                                                         "paths, got {}",
                                                         describe_json(ps)));
                    for (std::size_t k = 0; k < ps.size(); ++k) {
                        if (!ps[k].is_string())
                            fail(fmt::format("{}/paths/{}", ptr, k),
                                 fmt::format("expected a parameter path, got {}", describe_json(ps[k])));
                        d.paths.push_back(ps[k].get<std::string>());
                        where.push_back(fmt::format("{}/paths/{}", ptr, k));
                    }
                } else {
                    if (!v.at("path").is_string())
                        fail(ptr + "/path", fmt::format("expected a parameter path, got {}",
                                                        describe_json(v.at("path"))));
                    d.paths.push_back(v.at("path").get<std::string>());
                    where.push_back(ptr + "/path");
                }
                std::optional<Dimension> dim;
                for (std::size_t k = 0; k < d.paths.size(); ++k) {
                    const auto dd = parameter_dimension(d.paths[k]);
                    const bool form_input = find_creep_form_field(d.paths[k]) != nullptr;
                    if (!dd || (form_input && !config_.creep_form))
                        fail(where[k],
                             fmt::format("\"{}\" is not a parameter path{}{}", printable(d.paths[k]),
                                         did_you_mean(d.paths[k], candidates),
                                         form_input ? " (an input of a creep form, but the "
                                                      "config's \"creep\" gives f11..f33)"
                                                    : ""));
                    if (dim && *dd != *dim)
                        fail(where[k], fmt::format("\"{}\" is in [{}] but the variable's first "
                                                   "path in [{}]: the paths of one variable share "
                                                   "one unit",
                                                   d.paths[k], unit_label(*dd, us()),
                                                   unit_label(*dim, us())));
                    for (std::size_t i = 0; i < spec.variables.size(); ++i)
                        for (const auto& other : spec.variables[i].paths)
                            if (other == d.paths[k])
                                fail(where[k], fmt::format("\"{}\" is already set by "
                                                           "/optimize/variables/{}",
                                                           d.paths[k], i));
                    dim = dd;
                }
                const std::string unit(unit_label(*dim, us()));
                for (const char* key : {"from", "to"})
                    if (!v.contains(key))
                        fail(ptr + "/" + key, fmt::format("missing: the {} bound [{}]",
                                                          std::string(key) == "from" ? "lower" : "upper",
                                                          unit));
                const double from = number(v.at("from"), ptr + "/from", unit);
                const double to = number(v.at("to"), ptr + "/to", unit);
                if (!(to > from))
                    fail(ptr + "/to",
                         fmt::format("value {} {} must be > from ({} {}): the bounds are {}",
                                     format_number(to), unit, format_number(from), unit,
                                     to == from ? "equal" : "reversed"));
                double start = 0;
                if (v.contains("start")) {
                    start = number(v.at("start"), ptr + "/start", unit);
                } else {
                    // The config's own value of the first path.
                    const ParameterLeaf* leaf = find_parameter(d.paths.front());
                    if (leaf == nullptr)
                        fail(ptr + "/start", fmt::format("missing: the start value [{}]", unit));
                    start = clean_from_si(leaf->get(config_), *dim, us());
                }
                if (start < from || start > to)
                    fail(ptr + "/start",
                         fmt::format("value {} {} lies outside the bounds [{}, {}] {}{}",
                                     format_number(start), unit, format_number(from),
                                     format_number(to), unit,
                                     v.contains("start") ? "" : " (the config's own value; give "
                                                                "\"start\")"));
                d.lower = to_si(from, *dim, us());
                d.upper = to_si(to, *dim, us());
                d.start = to_si(start, *dim, us());
                spec.variables.push_back(std::move(d));
            });
        }
    }

    std::optional<ExtendedInput> input_of(const ojson& t, const std::string& ptr,
                                          ExtendedInput fallback) {
        if (!t.contains("input")) return fallback;
        const auto& j = t.at("input");
        const std::vector<std::string> inputs = {"alignment", "crosslevel", "combined"};
        if (j.is_string())
            for (std::size_t i = 0; i < inputs.size(); ++i)
                if (j.get<std::string>() == inputs[i]) return ExtendedInput(i);
        fail(ptr + "/input",
             fmt::format("{} is not an input: \"alignment\", \"crosslevel\" or \"combined\"{}",
                         describe_json(j),
                         j.is_string() ? did_you_mean(j.get<std::string>(), inputs) : ""));
    }

    ObjectiveTerm term(const ojson& t, const std::string& ptr, bool in_sum, double& weight) {
        if (!t.is_object()) fail(ptr, fmt::format("expected an object, got {}", describe_json(t)));
        std::vector<std::string> known = {"rms", "sperling_wz", "iso2631_wd_rms", "input", "weight"};
        if (!in_sum) known.push_back("speeds"), known.push_back("sum");
        unknown_keys(t, ptr, known);
        ObjectiveTerm out;
        int kinds = 0;
        for (const auto q : {ObjectiveQuantity::rms, ObjectiveQuantity::sperling_wz,
                             ObjectiveQuantity::iso2631_wd_rms}) {
            const std::string key(term_key(q));
            if (!t.contains(key)) continue;
            ++kinds;
            out.quantity = q;
            const auto& j = t.at(key);
            if (!j.is_string())
                fail(ptr + "/" + key, fmt::format("expected a name, got {}", describe_json(j)));
            out.name = j.get<std::string>();
            if (q == ObjectiveQuantity::rms) {
                std::vector<std::string> names;
                for (auto n : quantity_names()) names.emplace_back(n);
                if (std::find(names.begin(), names.end(), out.name) == names.end())
                    fail(ptr + "/rms", fmt::format("\"{}\" is not a response quantity (the rms "
                                                   "names of results.json){}",
                                                   printable(out.name), did_you_mean(out.name, names)));
            } else {
                if (out.name == "max") {
                    out.name.clear();
                } else {
                    const auto points = config_.ride && !config_.ride->body_points.empty()
                                            ? config_.ride->body_points
                                            : default_body_points(config_.vehicle);
                    std::vector<std::string> names = {"max"};
                    for (const auto& b : points) names.push_back(b.name);
                    if (std::find(names.begin(), names.end(), out.name) == names.end())
                        fail(ptr + "/" + key,
                             fmt::format("\"{}\" is not a body point (the config's \"ride\" "
                                         "body points, or \"max\" for the largest){}",
                                         printable(out.name), did_you_mean(out.name, names)));
                }
            }
        }
        if (kinds != 1)
            fail(ptr, kinds == 0 ? "unknown objective: give one of \"rms\": NAME, "
                                   "\"sperling_wz\": POINT | \"max\", \"iso2631_wd_rms\": POINT | "
                                   "\"max\"" + std::string(in_sum ? "" : " or \"sum\": [...]")
                                 : "give one quantity per term (\"rms\", \"sperling_wz\" or "
                                   "\"iso2631_wd_rms\")");
        const auto in = input_of(t, ptr, out.quantity == ObjectiveQuantity::rms
                                             ? ExtendedInput::alignment
                                             : ExtendedInput::combined);
        out.input = *in;
        weight = 1.0;
        if (t.contains("weight")) {
            weight = number(t.at("weight"), ptr + "/weight", "");
            if (!(weight > 0))
                fail(ptr + "/weight", fmt::format("value {} must be > 0", format_number(weight)));
        }
        out.weight = weight * term_factor(out, us());
        return out;
    }

    void read_objective(const ojson& o, OptimizeSpec& spec) {
        const std::string ptr = "/optimize/objective";
        attempt([&] {
            if (!o.is_object())
                fail(ptr, fmt::format("expected an object, got {}", describe_json(o)));
            if (o.contains("sum")) {
                unknown_keys(o, ptr, {"sum", "speeds"});
                const auto& s = o.at("sum");
                if (!s.is_array() || s.empty())
                    fail(ptr + "/sum", fmt::format("expected a non-empty list of terms, got {}",
                                                   describe_json(s)));
                for (std::size_t k = 0; k < s.size(); ++k)
                    attempt([&] {
                        double w = 1;
                        spec.objective.terms.push_back(
                            term(s[k], fmt::format("{}/sum/{}", ptr, k), true, w));
                        spec.weights.push_back(w);
                    });
            } else {
                double w = 1;
                spec.objective.terms.push_back(term(o, ptr, false, w));
                spec.weights.push_back(w);
            }
            spec.speeds_given = o.contains("speeds");
            if (spec.speeds_given)
                spec.objective.speeds = speeds(o.at("speeds"), ptr + "/speeds");
            else if (config_.speeds.empty())
                fail(ptr + "/speeds", "missing: the speeds of the objective");
            else
                spec.objective.speeds = config_.speeds;
        });
    }

    void read_constraints(const ojson& a, OptimizeSpec& spec) {
        const std::string base = "/optimize/constraints";
        if (!a.is_array()) {
            note(base, fmt::format("expected a list of constraints, got {}", describe_json(a)));
            return;
        }
        const std::vector<std::string> kinds = {"critical_speed", "damping_ratio",
                                                "lateral_to_vertical"};
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string ptr = fmt::format("{}/{}", base, i);
            attempt([&] {
                const auto& c = a[i];
                if (!c.is_object() || c.size() != 1)
                    fail(ptr, fmt::format("expected an object of one constraint "
                                          "({{\"critical_speed\": {{\"at_least\": V}}}}, "
                                          "\"damping_ratio\" or \"lateral_to_vertical\"), got {}",
                                          describe_json(c)));
                const std::string key = c.items().begin().key();
                const auto it = std::find(kinds.begin(), kinds.end(), key);
                if (it == kinds.end())
                    fail(ptr + "/" + escape_pointer_token(key),
                         fmt::format("unknown constraint '{}'{}", printable(key),
                                     did_you_mean(key, kinds)));
                const auto& v = c.at(key);
                const std::string at = ptr + "/" + key;
                if (!v.is_object()) fail(at, fmt::format("expected an object, got {}", describe_json(v)));
                DesignConstraint d;
                d.kind = ConstraintKind(it - kinds.begin());
                const std::string su(unit_label(Dimension::speed, us()));
                if (d.kind == ConstraintKind::critical_speed) {
                    unknown_keys(v, at, {"at_least", "from", "to"});
                    if (!v.contains("at_least")) fail(at + "/at_least", fmt::format("missing: the least critical speed [{}]", su));
                    const double b = number(v.at("at_least"), at + "/at_least", su);
                    if (!(b > 0)) fail(at + "/at_least", fmt::format("value {} {} must be > 0", format_number(b), su));
                    d.bound = to_si(b, Dimension::speed, us());
                    if (const std::string m = check_speed_range(d.bound, us()); !m.empty()) fail(at + "/at_least", m);
                    double from = b / 4, to = b * 4;
                    if (v.contains("from")) from = number(v.at("from"), at + "/from", su);
                    if (v.contains("to")) to = number(v.at("to"), at + "/to", su);
                    if (!(from > 0)) fail(at + "/from", fmt::format("value {} {} must be > 0", format_number(from), su));
                    if (!(to > from)) fail(at + "/to", fmt::format("value {} {} must be > from ({} {})", format_number(to), su, format_number(from), su));
                    if (b < from || b > to)
                        fail(at + "/at_least", fmt::format("value {} {} lies outside the search range [{}, {}] {}", format_number(b), su, format_number(from), format_number(to), su));
                    d.search_from = to_si(from, Dimension::speed, us());
                    d.search_to = to_si(to, Dimension::speed, us());
                    if (const std::string m = check_speed_range(d.search_to, us()); !m.empty()) fail(at + "/to", m);
                    if (const std::string m = check_speed_range(d.search_from, us()); !m.empty()) fail(at + "/from", m);
                } else if (d.kind == ConstraintKind::damping_ratio) {
                    unknown_keys(v, at, {"at_least", "speeds"});
                    if (!v.contains("at_least")) fail(at + "/at_least", "missing: the least damping ratio [-]");
                    d.bound = number(v.at("at_least"), at + "/at_least", "-");
                    if (!(d.bound > -1 && d.bound < 1)) fail(at + "/at_least", fmt::format("value {} must lie in (-1, 1)", format_number(d.bound)));
                    if (!v.contains("speeds")) fail(at + "/speeds", fmt::format("missing: the speeds [{}]", su));
                    d.speeds = speeds(v.at("speeds"), at + "/speeds");
                } else {
                    unknown_keys(v, at, {"at_most", "speeds", "input"});
                    if (!v.contains("at_most")) fail(at + "/at_most", "missing: the largest L/V [-]");
                    d.bound = number(v.at("at_most"), at + "/at_most", "-");
                    if (!(d.bound > 0)) fail(at + "/at_most", fmt::format("value {} must be > 0", format_number(d.bound)));
                    if (!v.contains("speeds")) fail(at + "/speeds", fmt::format("missing: the speeds [{}]", su));
                    d.speeds = speeds(v.at("speeds"), at + "/speeds");
                    d.input = *input_of(v, at, ExtendedInput::combined);
                }
                spec.constraints.push_back(std::move(d));
            });
        }
    }

    void read_solver(const ojson& s, OptimizeSpec& spec) {
        const std::string ptr = "/optimize/solver";
        attempt([&] {
            if (!s.is_object()) fail(ptr, fmt::format("expected an object, got {}", describe_json(s)));
            unknown_keys(s, ptr, {"algorithm", "max_evaluations", "x_tolerance"});
            if (s.contains("algorithm")) {
                const std::vector<std::string> names = {"cobyla", "slsqp", "mma"};
                const auto& a = s.at("algorithm");
                const auto it = a.is_string() ? std::find(names.begin(), names.end(), a.get<std::string>())
                                              : names.end();
                if (it == names.end())
                    fail(ptr + "/algorithm",
                         fmt::format("{} is not an algorithm: \"cobyla\", \"slsqp\" or \"mma\"{}",
                                     describe_json(a),
                                     a.is_string() ? did_you_mean(a.get<std::string>(), names) : ""));
                spec.algorithm = OptimizeAlgorithm(it - names.begin());
                spec.algorithm_given = true;
            }
            if (s.contains("max_evaluations")) {
                const double n = number(s.at("max_evaluations"), ptr + "/max_evaluations", "");
                if (!(n >= 1 && n <= 100000 && n == std::floor(n)))
                    fail(ptr + "/max_evaluations",
                         fmt::format("value {} must be a whole number from 1 to 100000", format_number(n)));
                spec.max_evaluations = int(n);
            }
            if (s.contains("x_tolerance")) {
                const double x = number(s.at("x_tolerance"), ptr + "/x_tolerance", "");
                if (!(x > 0 && x < 1))
                    fail(ptr + "/x_tolerance",
                         fmt::format("value {} must lie in (0, 1) (a share of each variable's range)",
                                     format_number(x)));
                spec.x_tolerance = x;
            }
        });
    }

    /// The library's own rules (parameters at the bounds and start, the analysis, ...).
    void library_checks(const OptimizeSpec& spec) {
        Study s = config_;
        s.optimize = spec;
        const OptimizeProblem p = optimize_problem(s);
        OptimizeOptions o = optimize_options(s);
        auto problems = p.problems();
        for (auto& q : o.problems()) problems.push_back(std::move(q));
        for (auto& q : algorithm_problems(p, o)) problems.push_back(std::move(q));
        for (const auto& q : problems) {
            // "variables[0].paths[1]" -> /optimize/variables/0/paths/1, the rest at /optimize.
            std::string pointer = "/optimize";
            std::string field = q.field;
            const auto colon = field.rfind(": ");
            std::string variant;
            if (colon != std::string::npos) {
                variant = field.substr(0, colon + 2);
                field = field.substr(colon + 2);
            }
            std::string rest = field;
            if (variant.empty() &&
                (rest.rfind("variables", 0) == 0 || rest.rfind("objective", 0) == 0 ||
                 rest.rfind("constraints[", 0) == 0 || rest.rfind("algorithm", 0) == 0)) {
                std::string ptr;
                for (char c : rest) {
                    if (c == '[' || c == '.') ptr += '/';
                    else if (c != ']') ptr += c;
                }
                if (ptr == "algorithm") ptr = "solver/algorithm";
                pointer += "/" + ptr;
                note(pointer, q.rule);
            } else {
                const ParameterLeaf* leaf = problem_leaf(field);
                std::string value = format_number(q.value);
                std::string shown = field;
                if (leaf != nullptr) {
                    value = fmt::format("{} {}", problem_value(q, *leaf, us()),
                                        unit_label(leaf->dimension, us()));
                    shown = leaf->pointer.substr(1);
                }
                // The variant names the variable as "variables[j]=value" in SI.
                std::string where = variant;
                if (const auto eq = where.find("variables["); eq != std::string::npos) {
                    const auto close = where.find(']', eq);
                    if (close != std::string::npos) pointer += "/variables/" + where.substr(eq + 10, close - eq - 10);
                }
                const bool at_bounds = variant.rfind("bounds: ", 0) == 0;
                note(pointer, fmt::format("{}{}: value {} {}", at_bounds ? "at a bound of the variable: " : "at the start design: ",
                                          shown, value, q.rule));
            }
        }
    }

    const Study& config_;
    std::string name_;
    std::vector<IoError> errors_;
};

}  // namespace

std::optional<OptimizeSpec> read_optimize(const ojson& optimize, const Study& study,
                                          const std::string& name, std::vector<IoError>& errors) {
    return OptimizeReader(study, name).read(optimize, errors);
}

nlohmann::json optimize_to_json(const OptimizeSpec& spec, UnitSystem system) {
    nlohmann::json j = nlohmann::json::object();
    nlohmann::json vars = nlohmann::json::array();
    for (const DesignVariable& v : spec.variables) {
        const Dimension dim = parameter_dimension(v.paths.front()).value_or(Dimension::dimensionless);
        nlohmann::json o = nlohmann::json::object();
        o["paths"] = v.paths;
        o["from"] = json_number(clean_from_si(v.lower, dim, system));
        o["to"] = json_number(clean_from_si(v.upper, dim, system));
        o["start"] = json_number(clean_from_si(v.start, dim, system));
        vars.push_back(std::move(o));
    }
    j["variables"] = std::move(vars);
    static const char* const inputs[] = {"alignment", "crosslevel", "combined"};
    auto term_json = [&](const ObjectiveTerm& t, double weight) {
        nlohmann::json o = nlohmann::json::object();
        o[std::string(term_key(t.quantity))] =
            t.quantity != ObjectiveQuantity::rms && t.name.empty() ? std::string("max") : t.name;
        o["input"] = inputs[int(t.input)];
        if (weight != 1.0) o["weight"] = json_number(weight);
        return o;
    };
    nlohmann::json objective;
    if (spec.objective.terms.size() == 1) {
        objective = term_json(spec.objective.terms.front(), spec.weights.front());
    } else {
        objective["sum"] = nlohmann::json::array();
        for (std::size_t k = 0; k < spec.objective.terms.size(); ++k)
            objective["sum"].push_back(term_json(spec.objective.terms[k], spec.weights[k]));
    }
    if (spec.speeds_given) {
        objective["speeds"] = nlohmann::json::array();
        for (double v : spec.objective.speeds)
            objective["speeds"].push_back(json_number(clean_from_si(v, Dimension::speed, system)));
    }
    j["objective"] = std::move(objective);
    if (!spec.constraints.empty()) {
        nlohmann::json cs = nlohmann::json::array();
        for (const DesignConstraint& c : spec.constraints) {
            nlohmann::json o = nlohmann::json::object();
            auto speeds = [&] {
                nlohmann::json a = nlohmann::json::array();
                for (double v : c.speeds) a.push_back(json_number(clean_from_si(v, Dimension::speed, system)));
                return a;
            };
            if (c.kind == ConstraintKind::critical_speed) {
                o["at_least"] = json_number(clean_from_si(c.bound, Dimension::speed, system));
                o["from"] = json_number(clean_from_si(c.search_from, Dimension::speed, system));
                o["to"] = json_number(clean_from_si(c.search_to, Dimension::speed, system));
            } else if (c.kind == ConstraintKind::damping_ratio) {
                o["at_least"] = json_number(c.bound);
                o["speeds"] = speeds();
            } else {
                o["at_most"] = json_number(c.bound);
                o["speeds"] = speeds();
                o["input"] = inputs[int(c.input)];
            }
            cs.push_back({{std::string(constraint_key(c.kind)), std::move(o)}});
        }
        j["constraints"] = std::move(cs);
    }
    nlohmann::json solver = nlohmann::json::object();
    solver["algorithm"] = std::string(to_string(spec.algorithm));
    solver["max_evaluations"] = spec.max_evaluations;
    solver["x_tolerance"] = json_number(spec.x_tolerance);
    j["solver"] = std::move(solver);
    return j;
}

}  // namespace detail
}  // namespace fr9dof::io
