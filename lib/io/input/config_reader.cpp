// The reader of JSON configs (docs/config.md): the document from the one JSON reader
// (json_reader.cpp), then every key checked, converted to SI and located, the parameters
// against the rules (rules.cpp), the track tables, creep forms and sweep by their readers.
//
// The parameter keys of a config are not listed here: they are the `path`s of the library's
// parameter_fields() and track_fields(), read at run time (docs/config.md).
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "creep_config.hpp"
#include "input.hpp"
#include "json_reader.hpp"
#include "track_table.hpp"

namespace fr9dof::io {

namespace fs = std::filesystem;

namespace detail {

namespace {

using ojson = nlohmann::ordered_json;

/// The reader of one JSON config. Every problem goes to errors_; read() throws them together.
class JsonConfigReader {
public:
    JsonConfigReader(std::string_view text, std::string name)
        : text_(text), name_(std::move(name)) {}

    Study read() {
        Study cfg;
        cfg.source = name_;
        cfg.source_kind = "json";
        set_all_parameters_nan(cfg);

        auto doc = read_json_document(text_, name_, errors_);
        if (!doc) throw IoErrors(std::move(errors_));
        const ojson& root = doc->root;
        as_written_ = std::move(doc->written);
        read_root(root, cfg);
        if (!errors_.empty()) throw IoErrors(std::move(errors_));
        if (root.contains("sweep")) {
            try {
                cfg.sweep = read_sweep(nlohmann::json::parse(root.at("sweep").dump()), cfg, name_);
            } catch (const IoError& e) {
                errors_.push_back(e);
            }
            if (cfg.sweep)
                for (auto& e : sweep_errors(cfg, name_)) errors_.push_back(std::move(e));
            if (cfg.sweep) check_sweep_table_coverage(cfg, root.at("sweep"));
            if (!errors_.empty()) throw IoErrors(std::move(errors_));
        }
        // "optimize" last: its variables, objective and constraints refer to the parameters,
        // speeds and body points read above.
        if (root.contains("optimize")) {
            cfg.optimize = read_optimize(root.at("optimize"), cfg, name_, errors_);
            if (!errors_.empty()) throw IoErrors(std::move(errors_));
        }
        return cfg;
    }

private:
    // --- messages
    std::string where(const std::string& pointer) const {
        return pointer.empty() ? name_ : name_ + ": " + pointer;
    }
    void error(const std::string& pointer, const std::string& message) {
        errors_.push_back(pointer_error(name_, pointer, message));
    }
    // --- typed accessors
    bool expect_object(const ojson& v, const std::string& ptr, const std::string& what) {
        if (v.is_object()) return true;
        error(ptr, fmt::format("expected {}, got {}", what, describe_json(v)));
        return false;
    }

    void unknown_keys(const ojson& obj, const std::string& ptr,
                      const std::vector<std::string>& known) {
        for (const auto& item : obj.items()) {
            if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
            error(ptr + "/" + shown_pointer_token(item.key()),
                  fmt::format("unknown key '{}'{}", printable(item.key()),
                              did_you_mean(item.key(), known)));
        }
    }

    std::optional<double> number(const ojson& v, const std::string& ptr, const std::string& unit) {
        if (!v.is_number()) {
            error(ptr, fmt::format("expected a number{}, got {}",
                                   unit.empty() ? "" : " [" + unit + "]", describe_json(v)));
            return std::nullopt;
        }
        const double x = v.get<double>();
        if (!std::isfinite(x)) {
            error(ptr, "value is not finite");
            return std::nullopt;
        }
        return x;
    }

    std::optional<bool> boolean(const ojson& v, const std::string& ptr) {
        if (!v.is_boolean()) {
            error(ptr, fmt::format("expected true or false, got {}", describe_json(v)));
            return std::nullopt;
        }
        return v.get<bool>();
    }

    std::optional<std::string> string(const ojson& v, const std::string& ptr) {
        if (!v.is_string()) {
            error(ptr, fmt::format("expected a string, got {}", describe_json(v)));
            return std::nullopt;
        }
        return v.get<std::string>();
    }

    // --- the document
    void read_root(const ojson& root, Study& cfg) {
        if (!root.is_object()) {
            error("", fmt::format("a config must be a JSON object, got {}", describe_json(root)));
            return;
        }
        const ParamNode& tree = parameter_tree();
        std::vector<std::string> known = {
            "$schema",         "unit_system", "label",          "formulation", "corrections",
            "stability_check", "speeds",      "frequency_grid", "outputs",     "sweep",
            "band_cutoff_warning", "ride",        "optimize"};
        for (const auto& name : tree.names()) known.push_back(name);
        unknown_keys(root, "", known);

        if (root.contains("$schema")) string(root["$schema"], "/$schema");

        // unit_system first: every value depends on it.
        bool units_known = false;
        if (!root.contains("unit_system")) {
            error("/unit_system",
                  "missing: every config states its units, \"US\" (slug, ft, lb, "
                  "s, rad) or \"SI\" (kg, m, N, s, rad)");
        } else if (auto s = string(root["unit_system"], "/unit_system")) {
            if (*s == "US") {
                cfg.unit_system = UnitSystem::US;
                units_known = true;
            } else if (*s == "SI") {
                cfg.unit_system = UnitSystem::SI;
                units_known = true;
            } else {
                error("/unit_system", fmt::format("'{}' is not a unit system: use \"US\" (slug, "
                                                  "ft, lb, s, rad) or \"SI\" (kg, m, N, s, rad)",
                                                  printable(*s)));
            }
        }
        const UnitSystem us = cfg.unit_system;

        if (root.contains("label")) {
            if (auto s = string(root["label"], "/label")) {
                if (std::any_of(s->begin(), s->end(),
                                [](unsigned char c) { return c < 0x20 || c == 0x7F; }))
                    error("/label",
                          "the label must be one line of text without control characters");
                else if (const auto chars = static_cast<std::size_t>(std::count_if(
                             s->begin(), s->end(),
                             [](char c) { return !detail::is_continuation_byte(static_cast<unsigned char>(c)); }));
                         chars > kMaxLabelLength)
                    error("/label", fmt::format("the label has {} characters, more than the limit "
                                                "of {} (FR9DOF's card 4)",
                                                chars, kMaxLabelLength));
                else {
                    // Blanks at both ends are not part of a label (as on FR9DOF's card 4).
                    const auto first = s->find_first_not_of(' ');
                    cfg.label = first == std::string::npos
                                    ? std::string()
                                    : s->substr(first, s->find_last_not_of(' ') - first + 1);
                }
            }
        }

        Formulation formulation = Formulation::corrected;
        if (root.contains("formulation")) {
            if (auto s = string(root["formulation"], "/formulation")) {
                if (const auto f = formulation_from_string(*s)) {
                    formulation = *f;
                } else {
                    error(
                        "/formulation",
                        fmt::format("'{}' is not a formulation: use \"fr9dof\" or \"corrected\"{}",
                                    printable(*s), did_you_mean(*s, {"fr9dof", "corrected"})));
                }
            }
        }
        cfg.analysis.model = ModelOptions::for_formulation(formulation);
        if (root.contains("corrections")) read_corrections(root["corrections"], cfg);

        if (root.contains("stability_check"))
            if (auto b = boolean(root["stability_check"], "/stability_check"))
                cfg.analysis.check_stability = *b;
        if (root.contains("band_cutoff_warning"))
            if (auto x = number(root["band_cutoff_warning"], "/band_cutoff_warning", "")) {
                if (*x >= 0 && *x <= 1)
                    cfg.analysis.band_cutoff_warning = *x;
                else
                    error("/band_cutoff_warning",
                          fmt::format("value {} must be a share between 0 and 1 (1: never warn)",
                                      format_number(*x)));
            }

        if (root.contains("outputs")) read_outputs(root["outputs"], cfg);
        if (root.contains("ride") && units_known) read_ride(root["ride"], cfg, us);

        if (root.contains("sweep") && !root["sweep"].is_object())
            error("/sweep",
                  fmt::format("expected an object, got {}", describe_json(root["sweep"])));

        // Parameters.
        read_params(root, tree, "", cfg, us, true);
        if (creep_form_ != nullptr) read_creep_form(*creep_form_, name_, cfg, errors_);
        check_problems(cfg, us);

        // Speeds and grid.
        if (!root.contains("speeds"))
            error("/speeds", fmt::format("missing: a list of speeds [{}] or {{\"from\", \"to\", "
                                         "\"step\"}}",
                                         unit_label(Dimension::speed, us)));
        else
            read_speeds(root["speeds"], cfg, us);
        if (!root.contains("frequency_grid"))
            error("/frequency_grid",
                  "missing: {\"kind\": \"fr9dof\", \"fstart_hz\", "
                  "\"points_per_decade\", \"fstop_hz\"} or a log, linear or "
                  "list grid");
        else
            read_grid(root["frequency_grid"], cfg);

        check_table_coverage(cfg);

        if (!cfg.speeds.empty() && !cfg.f_hz.empty())
            if (auto m = check_evaluation_count(cfg.speeds.size(), cfg.f_hz.size(),
                                                cfg.ride ? cfg.ride->body_points.size() : 0);
                !m.empty())
                error("", m);

        if (units_known && errors_.empty()) {
            const std::string hint = us == UnitSystem::US ? "is \"unit_system\": \"US\" right?"
                                                          : "is \"unit_system\": \"SI\" right?";
            add_unit_plausibility_warnings(
                cfg, [this](const ParameterLeaf& l) { return where(l.pointer); }, hint);
        }
    }

    void read_corrections(const ojson& v, Study& cfg) {
        if (!expect_object(v, "/corrections", "an object of true/false per correction")) return;
        std::vector<std::string> known;
        for (const auto& c : correction_table()) known.emplace_back(c.name);
        unknown_keys(v, "/corrections", known);
        for (const auto& c : correction_table()) {
            const std::string name(c.name);
            if (!v.contains(name)) continue;
            if (auto b = boolean(v[name], "/corrections/" + name))
                cfg.analysis.model.corrections.*c.member = *b;
        }
    }

    // "ride": body points [length], coherence [-], peak_duration_s [s] or peak_distance
    // [length] (docs/config.md).
    void read_ride(const ojson& v, Study& cfg, UnitSystem us) {
        if (!expect_object(v, "/ride", "an object (body_points, coherence, peak_duration_s or "
                                        "peak_distance)"))
            return;
        unknown_keys(v, "/ride", {"body_points", "coherence", "peak_duration_s", "peak_distance"});
        ExtendedOptions o;
        const std::string lu(unit_label(Dimension::length, us));
        if (v.contains("coherence"))
            if (auto x = number(v["coherence"], "/ride/coherence", "-")) {
                if (*x >= -1 && *x <= 1)
                    o.coherence = *x;
                else
                    error("/ride/coherence",
                          fmt::format("value {} must be in [-1, 1] (the coherence gamma of "
                                      "alignment and crosslevel; 0: independent)",
                                      format_number(*x)));
            }
        if (v.contains("peak_duration_s") && v.contains("peak_distance"))
            error("/ride/peak_distance", "give peak_duration_s or peak_distance, not both");
        if (v.contains("peak_duration_s"))
            if (auto x = number(v["peak_duration_s"], "/ride/peak_duration_s", "s")) {
                if (*x > 0)
                    o.peak_duration_s = *x;
                else
                    error("/ride/peak_duration_s",
                          fmt::format("value {} must be > 0 [s]", format_number(*x)));
            }
        if (v.contains("peak_distance"))
            if (auto x = number(v["peak_distance"], "/ride/peak_distance", lu)) {
                if (*x > 0)
                    o.peak_distance = to_si(*x, Dimension::length, us);
                else
                    error("/ride/peak_distance",
                          fmt::format("value {} must be > 0 [{}]", format_number(*x), lu));
            }
        if (v.contains("body_points")) {
            const ojson& a = v["body_points"];
            if (!a.is_array() || a.empty()) {
                error("/ride/body_points",
                      fmt::format("expected a non-empty list of {{\"name\", \"distance_ahead\", "
                                  "\"height_above_cg\"}} [{}], got {}",
                                  lu, describe_json(a)));
            } else {
                std::unordered_map<std::string, std::size_t> name_count, first_point, repeats;
                for (const auto& point : a)
                    if (point.is_object() && point.contains("name") && point["name"].is_string())
                        ++name_count[point["name"].get<std::string>()];
                for (std::size_t i = 0; i < a.size(); ++i) {
                    const std::string ptr = fmt::format("/ride/body_points/{}", i);
                    if (!expect_object(a[i], ptr, "an object {name, distance_ahead, height_above_cg}"))
                        continue;
                    unknown_keys(a[i], ptr, {"name", "distance_ahead", "height_above_cg"});
                    BodyPoint b;
                    bool ok = true;
                    for (const char* key : {"name", "distance_ahead", "height_above_cg"})
                        if (!a[i].contains(key)) {
                            error(ptr + "/" + key, "missing");
                            ok = false;
                        }
                    if (!ok) continue;
                    if (auto n = string(a[i]["name"], ptr + "/name")) {
                        const bool word = !n->empty() && n->size() <= 40 &&
                                          std::all_of(n->begin(), n->end(), [](unsigned char c) {
                                              return std::isalnum(c) != 0 || c == '_';
                                          });
                        if (!word)
                            error(ptr + "/name",
                                  fmt::format("'{}' must be 1-40 letters, digits or '_' (it "
                                              "names file columns)",
                                              printable(*n)));
                        // One message per repeated name, at its second point (linear: a
                        // map of the names seen, their count known from the first pass).
                        const auto [first, fresh] = first_point.emplace(*n, i);
                        if (!fresh && ++repeats[*n] == 1) {
                            const std::size_t times = name_count[*n];
                            error(ptr + "/name",
                                  times == 2
                                      ? fmt::format("'{}' is given twice (also "
                                                    "/ride/body_points/{}/name)",
                                                    printable(*n), first->second)
                                      : fmt::format("'{}' is given {} times (first "
                                                    "/ride/body_points/{}/name): each body "
                                                    "point needs its own name",
                                                    printable(*n), times, first->second));
                        }
                        b.name = *n;
                    }
                    for (const char* key : {"distance_ahead", "height_above_cg"})
                        if (auto x = number(a[i][key], ptr + "/" + key, lu)) {
                            const double si = to_si(*x, Dimension::length, us);
                            (key[0] == 'd' ? b.distance_ahead : b.height_above_cg) = si;
                            if (!(std::abs(si) <= kBodyPointReachM))
                                error(ptr + "/" + key,
                                      fmt::format("value {} {} is farther than {:g} {} (1000 km) "
                                                  "from the body c.g.: on no car, and its "
                                                  "accelerations' PSDs would overflow",
                                                  as_written(a[i][key], ptr + "/" + key), lu,
                                                  from_si(kBodyPointReachM, Dimension::length, us),
                                                  lu));
                        }
                    o.body_points.push_back(b);
                }
            }
        }
        cfg.ride = o;
    }

    void read_outputs(const ojson& v, Study& cfg) {
        if (!expect_object(v, "/outputs", "an object of true/false per output")) return;
        std::vector<std::string> known(std::begin(kOutputKeys), std::end(kOutputKeys));
        known.push_back("transfer");
        known.push_back("tables");
        known.push_back("extended");
        unknown_keys(v, "/outputs", known);
        for (std::size_t i = 0; i < std::size(kOutputKeys); ++i) {
            if (!v.contains(known[i])) continue;
            if (auto b = boolean(v[known[i]], "/outputs/" + known[i]))
                cfg.outputs.*kOutputMembers[i] = *b;
        }
        if (v.contains("transfer"))
            if (auto b = boolean(v["transfer"], "/outputs/transfer")) cfg.outputs.transfer = *b;
        if (v.contains("tables"))
            if (auto b = boolean(v["tables"], "/outputs/tables")) cfg.outputs.tables = *b;
        if (v.contains("extended"))
            if (auto b = boolean(v["extended"], "/outputs/extended")) cfg.outputs.extended = *b;
    }

    void mark_bad(const ParamNode& node) {
        std::vector<const ParameterLeaf*> leaves;
        node.collect_leaves(leaves);
        for (const auto* l : leaves) bad_.insert(l->pointer);
    }

    void missing(const ParamNode& node, const std::string& ptr, UnitSystem us) {
        mark_bad(node);
        if (node.leaf != nullptr) {
            const auto& l = *node.leaf;
            error(ptr, fmt::format("missing parameter ({}: {} [{}]): physical parameters have no "
                                   "defaults",
                                   l.symbol, l.description, unit_label(l.dimension, us)));
            return;
        }
        std::vector<const ParameterLeaf*> leaves;
        node.collect_leaves(leaves);
        std::string symbols;
        for (std::size_t i = 0; i < leaves.size(); ++i) {
            if (i == 6) {
                symbols += ", ...";
                break;
            }
            symbols += (i ? ", " : "") + std::string(leaves[i]->symbol);
        }
        error(ptr, fmt::format("missing: {} parameter{} ({}): physical parameters have no defaults",
                               leaves.size(), leaves.size() == 1 ? "" : "s", symbols));
    }

    void read_params(const ojson& v, const ParamNode& node, const std::string& ptr, Study& cfg,
                     UnitSystem us, bool is_root) {
        if (node.leaf != nullptr) {
            const auto& l = *node.leaf;
            const auto x = number(v, ptr, std::string(unit_label(l.dimension, us)));
            if (!x) {
                bad_.insert(l.pointer);
                return;
            }
            const double si = to_si(*x, l.dimension, us);
            if (!std::isfinite(si)) {  // e.g. 1e308 slug: finite as written, not in kg
                error(ptr, fmt::format("value {} {} overflows the conversion to SI units ({}): "
                                       "the result is not a finite number",
                                       as_written(v, ptr), unit_label(l.dimension, us),
                                       unit_label(l.dimension, UnitSystem::SI)));
                bad_.insert(l.pointer);
                return;
            }
            l.set(cfg, si);
            written_[l.pointer] = as_written(v, ptr);
            return;
        }
        if (node.is_array) {
            if (!v.is_array()) {
                error(ptr, fmt::format("expected an array of {} objects, got {}",
                                       node.members.size(), describe_json(v)));
                mark_bad(node);
                return;
            }
            if (v.size() != node.members.size())
                error(ptr, fmt::format("expected {} elements (one per axle, front to rear), got {}",
                                       node.members.size(), v.size()));
            for (std::size_t i = 0; i < node.members.size(); ++i) {
                const std::string p = ptr + "/" + std::to_string(i);
                if (i < v.size())
                    read_params(v[i], node.members[i].second, p, cfg, us, false);
                else
                    mark_bad(node.members[i].second);
            }
            return;
        }
        if (ptr == "/creep" && is_creep_form(v)) {  // F11..F33 derived (creep_config.cpp)
            mark_bad(node);
            creep_form_ = &v;
            return;
        }
        if (!is_root) {
            if (!expect_object(v, ptr, "an object")) {
                mark_bad(node);
                return;
            }
            std::vector<std::string> names = node.names();
            if (ptr == "/track")  // tabulated spectra (lib/io/track_table.cpp)
                for (const char* t : {"alignment_table", "crosslevel_table"}) names.emplace_back(t);
            unknown_keys(v, ptr, names);
        }
        for (const auto& [name, child] : node.members) {
            const std::string p = ptr + "/" + escape_pointer_token(name);
            if (!v.contains(name))
                missing(child, p, us);
            else
                read_params(v[name], child, p, cfg, us, false);
        }
        if (ptr == "/track") read_track_tables(v, cfg);
    }

    // "/track/alignment_table", "/track/crosslevel_table" (docs/config.md "Tabulated spectra").
    void read_track_tables(const ojson& v, Study& cfg) {
        const auto dir = fs::path(name_).parent_path();
        auto err = [this](const std::string& p, const std::string& m) { error(p, m); };
        auto loc = [this](const IoError& e) { errors_.push_back(e); };
        if (v.contains("alignment_table"))
            detail::read_track_table(v["alignment_table"], "/track/alignment_table",
                                     TrackInput::alignment, dir, err, loc, cfg.track.alignment);
        if (v.contains("crosslevel_table"))
            detail::read_track_table(v["crosslevel_table"], "/track/crosslevel_table",
                                     TrackInput::crosslevel, dir, err, loc, cfg.track.crosslevel);
        // The file a table names, as written (outputs say where the spectrum came from).
        for (auto [key, file] : {std::pair{"alignment_table", &cfg.alignment_table_file},
                                 {"crosslevel_table", &cfg.crosslevel_table_file}})
            if (v.contains(key) && v[key].is_object() && v[key].contains("file") &&
                v[key]["file"].is_string())
                *file = v[key]["file"].get<std::string>();
    }

    // A table must define the spectrum over every speed's band 2 pi f / V (or have a
    // power-law tail there): checked here so that a run fails before it writes anything.
    void check_table_coverage(const Study& cfg) {
        if (cfg.speeds.empty() || cfg.f_hz.empty()) return;
        const auto [vmin, vmax] = std::minmax_element(cfg.speeds.begin(), cfg.speeds.end());
        // The band's extremes: the lowest frequency at the highest speed, the highest at the
        // lowest speed (fr9dof::table_coverage_gaps, the analysis' own check).
        const std::vector<TableGap> gaps =
            table_coverage_gaps(cfg.track, {*vmax, *vmin}, {cfg.f_hz.front(), cfg.f_hz.back()});
        const double l = to_si(1.0, Dimension::length, cfg.unit_system);
        for (const bool crosslevel : {false, true})
            for (const bool below : {true, false})
                for (const TableGap& g : gaps) {
                    if (g.crosslevel != crosslevel || g.lowest != below ||
                        g.speed_index != (below ? 0u : 1u))
                        continue;
                    const PsdTable& t = crosslevel ? *cfg.track.crosslevel : *cfg.track.alignment;
                    const char* side = below ? "below" : "above";
                    error(std::string("/") + g.table(),
                          fmt::format(
                              "the runs need the spectrum at {} rad/{} (2 pi f / V for the "
                              "grid's {} frequency and the {} speed) but the table covers "
                              "{} .. {} rad/{} and its \"{}\" rule is \"error\": widen the "
                              "table or give \"{}\": {{\"power_law_exponent\": p}}",
                              format_number(g.omega * l), unit_system_length(cfg.unit_system),
                              below ? "lowest" : "highest", below ? "highest" : "lowest",
                              format_number(t.omega.front() * l), format_number(t.omega.back() * l),
                              unit_system_length(cfg.unit_system), side, side));
                }
    }
    static const char* unit_system_length(UnitSystem s) { return s == UnitSystem::US ? "ft" : "m"; }

    // A sweep with its own "speeds" runs them, not the config's: each table must cover the
    // band 2 pi f / V of every sweep speed too (fr9dof::run_sweep would refuse it later,
    // unlocated). One error per table and side, at the sweep speed that needs the most.
    void check_sweep_table_coverage(const Study& cfg, const ojson& sweep) {
        const std::vector<double>& speeds = cfg.sweep->definition.speeds;
        if (!cfg.sweep->speeds_given || speeds.empty() || cfg.f_hz.empty() ||
            !sweep.contains("speeds"))
            return;  // the config's speeds: check_table_coverage did them
        const auto [vmin, vmax] = std::minmax_element(speeds.begin(), speeds.end());
        // Spatial frequencies in the config's units to 6 digits: what a reader compares, and
        // no conversion noise (3.048e-05 rad/ft, not 3.0480000000000006e-05).
        auto clean = [&](double om_si) {
            return fmt::format("{:.6g}", from_si(om_si, Dimension::spatial_frequency,
                                                 cfg.unit_system));
        };
        const char* len = unit_system_length(cfg.unit_system);
        const std::string vunit(unit_label(Dimension::speed, cfg.unit_system));
        const bool listed = sweep.at("speeds").is_array();
        // fr9dof::table_coverage_gaps: the analysis' own check, at every sweep speed.
        const std::vector<TableGap> gaps = table_coverage_gaps(cfg.track, speeds, cfg.f_hz);
        for (const bool crosslevel : {false, true}) {
            for (auto [v, side] : {std::pair{vmax, "below"}, {vmin, "above"}}) {
                const bool below = side == std::string("below");
                const auto i = static_cast<std::size_t>(v - speeds.begin());
                std::size_t outside = 0;
                const TableGap* gap = nullptr;
                for (const TableGap& g : gaps)
                    if (g.crosslevel == crosslevel && g.lowest == below) {
                        ++outside;
                        if (g.speed_index == i) gap = &g;
                    }
                if (gap == nullptr) continue;
                const PsdTable& t = crosslevel ? *cfg.track.crosslevel : *cfg.track.alignment;
                error(listed ? fmt::format("/sweep/speeds/{}", i) : std::string("/sweep/speeds"),
                      fmt::format(
                          "sweep speed {} {} needs the spectrum of /{} at {} rad/{} (2 pi f / V "
                          "for the grid's {} frequency) but the table covers {} .. {} rad/{} "
                          "and its \"{}\" rule is \"error\" ({} of the {} sweep speeds): widen "
                          "the table, give \"{}\": {{\"power_law_exponent\": p}} or change the "
                          "sweep's speeds",
                          format_number(speed_in_units(*v, cfg.unit_system)), vunit, gap->table(),
                          clean(gap->omega), len, below ? "lowest" : "highest",
                          clean(t.omega.front()), clean(t.omega.back()), len, side, outside,
                          speeds.size(), side));
            }
        }
    }

    void check_problems(Study& cfg, UnitSystem us) {
        // At the value's pointer, the value as written while it is still the one read; a
        // leaf whose value was refused already is not said twice.
        auto located = [&](const ParameterProblem& p,
                           const ParameterLeaf& l) -> std::optional<IoError> {
            if (bad_.count(l.pointer) != 0) return std::nullopt;
            std::string value = problem_value(p, l, us);
            if (auto it = written_.find(l.pointer);
                it != written_.end() &&
                (p.value == l.get(cfg) || (std::isnan(p.value) && std::isnan(l.get(cfg)))))
                value = it->second;
            return pointer_error(name_, l.pointer, problem_message(value, p.rule));
        };
        for (auto& e : located_parameter_errors(cfg, name_, bad_.empty(), located))
            errors_.push_back(std::move(e));
    }

    void read_speeds(const ojson& v, Study& cfg, UnitSystem us) {
        const std::string unit(unit_label(Dimension::speed, us));
        std::vector<double> speeds;
        if (v.is_array()) {
            if (v.empty()) {
                error("/speeds", "the list of speeds is empty");
                return;
            }
            if (v.size() > kMaxSpeeds) {
                error("/speeds",
                      fmt::format("{} speeds, more than the limit of {}", v.size(), kMaxSpeeds));
                return;
            }
            bool ok = true;
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::string p = "/speeds/" + std::to_string(i);
                auto x = number(v[i], p, unit);
                if (!x) {
                    ok = false;
                    continue;
                }
                if (!(*x > 0)) {
                    error(p, fmt::format("value {} must be > 0", as_written(v[i], p)));
                    ok = false;
                    continue;
                }
                if (auto m = check_speed_range(to_si(*x, Dimension::speed, us), us); !m.empty()) {
                    error(p, m);
                    ok = false;
                    continue;
                }
                speeds.push_back(*x);
            }
            if (!ok) return;
        } else if (v.is_object()) {
            unknown_keys(v, "/speeds", {"from", "to", "step"});
            double values[3] = {0, 0, 0};
            const char* keys[3] = {"from", "to", "step"};
            bool ok = true;
            for (int i = 0; i < 3; ++i) {
                const std::string p = std::string("/speeds/") + keys[i];
                if (!v.contains(keys[i])) {
                    error(p, fmt::format("missing: a speed range needs \"from\", \"to\" and "
                                         "\"step\" [{}] (the end is included)",
                                         unit));
                    ok = false;
                } else if (auto x = number(v[keys[i]], p, unit)) {
                    values[i] = *x;
                } else {
                    ok = false;
                }
            }
            if (!ok) return;
            for (const auto& issue : expand_speed_range(values[0], values[1], values[2], speeds))
                error("/speeds/" + issue.item, issue.message);
            if (speeds.empty()) return;
            for (int k = 0; k < 2; ++k)
                if (auto m = check_speed_range(to_si(values[k], Dimension::speed, us), us);
                    !m.empty()) {
                    error(std::string("/speeds/") + (k == 0 ? "from" : "to"), m);
                    speeds.clear();
                }
            if (speeds.empty()) return;
        } else {
            error("/speeds", fmt::format("expected a list of speeds [{}] or {{\"from\", \"to\", "
                                         "\"step\"}}, got {}",
                                         unit, describe_json(v)));
            return;
        }
        for (const double s : speeds) cfg.speeds.push_back(to_si(s, Dimension::speed, us));
    }

    void read_grid(const ojson& v, Study& cfg) {
        static const std::vector<std::string> kinds = {"fr9dof", "log", "linear", "list"};
        if (!expect_object(v, "/frequency_grid", "an object with a \"kind\"")) return;
        if (!v.contains("kind")) {
            error("/frequency_grid/kind",
                  "missing: one of \"fr9dof\", \"log\", \"linear\", \"list\"");
            return;
        }
        auto kind = string(v["kind"], "/frequency_grid/kind");
        if (!kind) return;
        if (std::find(kinds.begin(), kinds.end(), *kind) == kinds.end()) {
            error("/frequency_grid/kind",
                  fmt::format("'{}' is not a grid kind: use \"fr9dof\", \"log\", \"linear\" or "
                              "\"list\"{}",
                              printable(*kind), did_you_mean(*kind, kinds)));
            return;
        }
        std::vector<std::string> keys;
        if (*kind == "fr9dof") {
            keys = {"fstart_hz", "points_per_decade", "fstop_hz"};
        } else if (*kind == "list") {
            keys = {"f_hz"};
        } else {
            keys = {"from_hz", "to_hz", "points"};
        }
        std::vector<std::string> known = keys;
        known.insert(known.begin(), "kind");
        for (const auto& item : v.items()) {
            if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
            static const std::vector<std::string> all = {
                "fstart_hz", "points_per_decade", "fstop_hz", "from_hz", "to_hz", "points", "f_hz"};
            std::string note = did_you_mean(item.key(), known);
            if (std::find(all.begin(), all.end(), item.key()) != all.end())
                note = fmt::format(" (it belongs to another kind of grid, not \"{}\")", *kind);
            error("/frequency_grid/" + shown_pointer_token(item.key()),
                  fmt::format("unknown key '{}'{}", printable(item.key()), note));
        }
        GridSpec spec;
        spec.kind = *kind;
        if (*kind == "list") {
            read_grid_list(v, cfg, spec);
            return;
        }
        double values[3] = {0, 0, 0};
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            const std::string p = "/frequency_grid/" + keys[i];
            if (!v.contains(keys[i])) {
                error(p, fmt::format("missing: a \"{}\" grid needs {}, {} and {}", *kind, keys[0],
                                     keys[1], keys[2]));
                ok = false;
            } else if (auto x = number(v[keys[i]], p, i == 1 ? "" : "Hz")) {
                values[i] = *x;
            } else {
                ok = false;
            }
        }
        if (!ok) return;
        std::vector<double> f;
        if (*kind == "fr9dof") {
            for (const auto& issue : build_fr9dof_grid(values[0], values[1], values[2], f))
                error("/frequency_grid" + (issue.item.empty() ? "" : "/" + issue.item),
                      issue.message);
            if (f.empty()) return;
            spec.fstart_hz = values[0];
            spec.points_per_decade = static_cast<int>(values[1]);
            spec.fstop_hz = values[2];
        } else {
            const double f0 = values[0], f1 = values[1], n = values[2];
            bool good = true;
            if (!(f0 > 0)) {
                error("/frequency_grid/from_hz",
                      fmt::format("value {} must be > 0", as_written(v["from_hz"], "/frequency_grid/from_hz")));
                good = false;
            }
            if (f0 > 0 && !(f1 > f0)) {
                error("/frequency_grid/to_hz", fmt::format("value {} must be > from_hz ({})",
                                                           as_written(v["to_hz"], "/frequency_grid/to_hz"),
                                                           as_written(v["from_hz"], "/frequency_grid/from_hz")));
                good = false;
            }
            if (!(n >= 2) || n != std::floor(n)) {
                error("/frequency_grid/points",
                      fmt::format("value {} must be a whole number >= 2", as_written(v["points"], "/frequency_grid/points")));
                good = false;
            } else if (n > static_cast<double>(kMaxGridPoints)) {
                error("/frequency_grid/points",
                      fmt::format("value {} is more than the limit of {} frequencies",
                                  v["points"].dump(), kMaxGridPoints));
                good = false;
            }
            if (!good) return;
            try {
                f = *kind == "log" ? log_grid(f0, f1, static_cast<std::size_t>(n))
                                   : linear_grid(f0, f1, static_cast<std::size_t>(n));
            } catch (const Error& e) {
                error("/frequency_grid", detail::lower_first(e.what()));
                return;
            }
            spec.fstart_hz = f0;
            spec.fstop_hz = f1;
            spec.points = static_cast<std::size_t>(n);
        }
        cfg.grid = spec;
        cfg.f_hz = std::move(f);
    }

    void read_grid_list(const ojson& v, Study& cfg, GridSpec& spec) {
        const std::string ptr = "/frequency_grid/f_hz";
        if (!v.contains("f_hz")) {
            error(ptr, "missing: a \"list\" grid needs f_hz, a list of frequencies [Hz]");
            return;
        }
        const ojson& list = v["f_hz"];
        if (!list.is_array()) {
            error(ptr,
                  fmt::format("expected a list of frequencies [Hz], got {}", describe_json(list)));
            return;
        }
        if (list.empty()) {
            error(ptr, "the frequency grid is empty");
            return;
        }
        if (list.size() == 1) {
            error(ptr, "1 frequency: a grid needs at least 2 (the rms values integrate the PSDs "
                       "over the grid)");
            return;
        }
        if (list.size() > kMaxGridPoints) {
            error(ptr, fmt::format("{} frequencies, more than the limit of {}", list.size(),
                                   kMaxGridPoints));
            return;
        }
        std::vector<double> f;
        bool ok = true;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string p = ptr + "/" + std::to_string(i);
            auto x = number(list[i], p, "Hz");
            if (!x) {
                ok = false;
                continue;
            }
            if (!(*x > 0)) {
                error(p, fmt::format("value {} must be > 0", as_written(list[i], p)));
                ok = false;
            } else if (!f.empty() && !(*x > f.back())) {
                error(p, fmt::format("value {} must be > the previous frequency {}: the list must "
                                     "increase",
                                     as_written(list[i], p), format_number(f.back())));
                ok = false;
            }
            f.push_back(*x);
        }
        if (!ok) return;
        try {
            validate_grid(f);
        } catch (const Error& e) {
            error(ptr, detail::lower_first(e.what()));
            return;
        }
        spec.fstart_hz = f.front();
        spec.fstop_hz = f.back();
        spec.points = f.size();
        cfg.grid = spec;
        cfg.f_hz = std::move(f);
    }

    std::string_view text_;
    std::string name_;
    std::vector<IoError> errors_;
    std::set<std::string> bad_;                   // leaves already reported
    std::map<std::string, std::string> written_;  // leaf pointer -> value as written
    std::map<std::string, std::string> as_written_;  // pointer -> number text, where it differs

    /// A number as the user wrote it (1e-400, not the 0.0 it reads as).
    std::string as_written(const ojson& v, const std::string& ptr) const {
        if (const auto it = as_written_.find(ptr); it != as_written_.end()) return it->second;
        return v.dump();
    }
    const ojson* creep_form_ = nullptr;           // the "creep" form, read after the car
};

}  // namespace

}  // namespace detail

Study parse_config(std::string_view text, const std::string& name) {
    return detail::JsonConfigReader(text, name).read();
}

}  // namespace fr9dof::io
