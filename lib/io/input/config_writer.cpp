// The writer of JSON configs: a Study as the config that reads back to the very same SI
// values (convert, the Python pickle), in a fixed key order with arrays of numbers on a line.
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
#include <utility>
#include <vector>

#include "creep_config.hpp"
#include "input.hpp"
#include "track_table.hpp"

namespace fr9dof::io {

namespace detail {

namespace {

void put_at(nlohmann::json& root, const std::vector<std::string>& segments, nlohmann::json value) {
    nlohmann::json* node = &root;
    for (const auto& seg : segments) {
        if (all_digits(seg)) {
            if (!node->is_array()) *node = nlohmann::json::array();
            const auto i = static_cast<std::size_t>(std::stoull(seg));
            while (node->size() <= i) node->push_back(nlohmann::json::object());
            node = &(*node)[i];
        } else {
            if (!node->is_object()) *node = nlohmann::json::object();
            node = &(*node)[seg];
        }
    }
    *node = std::move(value);
}

// Key orders for dump_config_json.
std::vector<std::string> preferred_order(const std::vector<std::string>& path) {
    if (path.empty()) {
        std::vector<std::string> order = {"$schema",         "unit_system",
                                          "label",           "formulation",
                                          "corrections",     "stability_check",
                                          "band_cutoff_warning", "outputs",
                                          "speeds",          "frequency_grid"};
        for (const auto& n : parameter_tree().names()) order.push_back(n);
        order.push_back("ride");
        order.push_back("sweep");
        order.push_back("optimize");
        return order;
    }
    if (path.size() == 1 && path[0] == "optimize")
        return {"variables", "objective", "constraints", "solver"};
    if (path.size() == 3 && path[0] == "optimize" && path[1] == "variables")
        return {"paths", "from", "to", "start"};
    if (path[0] == "optimize")
        return {"rms", "sperling_wz", "iso2631_wd_rms", "sum", "input", "weight", "at_least",
                "at_most", "from", "to", "speeds", "algorithm", "max_evaluations", "x_tolerance"};
    if (path.size() == 1 && path[0] == "ride")
        return {"body_points", "coherence", "peak_duration_s", "peak_distance"};
    if (path.size() == 3 && path[0] == "ride" && path[1] == "body_points") {
        return {"name", "distance_ahead", "height_above_cg"};
    }
    if (path.size() == 1 && path[0] == "frequency_grid")
        return {"kind",   "fstart_hz", "points_per_decade", "fstop_hz", "from_hz", "to_hz",
                "points", "f_hz"};
    if (path.size() == 1 && path[0] == "speeds") return {"from", "to", "step"};
    if (path.size() == 1 && path[0] == "outputs") {
        std::vector<std::string> order(std::begin(kOutputKeys), std::end(kOutputKeys));
        order.push_back("transfer");
        order.push_back("extended");
        return order;
    }
    if (path.size() == 1 && path[0] == "corrections") {
        std::vector<std::string> order;
        for (const auto& c : correction_table()) order.emplace_back(c.name);
        return order;
    }
    if (path[0] == "sweep") return {};
    const ParamNode* node = &parameter_tree();
    for (const auto& seg : path) {
        node = node->child(seg);
        if (node == nullptr) return {};
    }
    return node->names();
}

void dump_value(std::string& out, const nlohmann::json& v, int indent,
                std::vector<std::string>& path) {
    const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
    const std::string closing(static_cast<std::size_t>(indent), ' ');
    if (v.is_object()) {
        if (v.empty()) {
            out += "{}";
            return;
        }
        std::vector<std::string> keys;
        for (const auto& k : preferred_order(path))
            if (v.contains(k)) keys.push_back(k);
        for (const auto& item : v.items())
            if (std::find(keys.begin(), keys.end(), item.key()) == keys.end())
                keys.push_back(item.key());
        out += "{\n";
        for (std::size_t i = 0; i < keys.size(); ++i) {
            out += pad + nlohmann::json(keys[i]).dump() + ": ";
            path.push_back(keys[i]);
            dump_value(out, v[keys[i]], indent + 2, path);
            path.pop_back();
            out += i + 1 < keys.size() ? ",\n" : "\n";
        }
        out += closing + "}";
        return;
    }
    if (v.is_array()) {
        if (v.empty()) {
            out += "[]";
            return;
        }
        const bool scalars = std::all_of(
            v.begin(), v.end(), [](const nlohmann::json& e) { return !e.is_structured(); });
        if (scalars) {
            std::vector<std::string> items;
            std::size_t total = 0;
            for (const auto& e : v) {
                items.push_back(e.dump());
                total += items.back().size() + 2;
            }
            if (total + static_cast<std::size_t>(indent) < 90) {
                out += "[";
                for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
                out += "]";
                return;
            }
            out += "[\n" + pad;
            std::size_t column = pad.size();
            for (std::size_t i = 0; i < items.size(); ++i) {
                const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
                if (column > pad.size() && column + 1 + piece.size() > 96) {
                    out += "\n" + pad;
                    column = pad.size();
                } else if (column > pad.size()) {
                    out += " ";
                    ++column;
                }
                out += piece;
                column += piece.size();
            }
            out += "\n" + closing + "]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < v.size(); ++i) {
            out += pad;
            path.push_back(std::to_string(i));
            dump_value(out, v[i], indent + 2, path);
            path.pop_back();
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += closing + "]";
        return;
    }
    out += v.dump();
}

}  // namespace

std::string dump_config_json(const nlohmann::json& config) {
    std::string out;
    std::vector<std::string> path;
    dump_value(out, config, 0, path);
    out += "\n";
    return out;
}

nlohmann::json to_json_config(const Study& config) {
    const UnitSystem us = config.unit_system;
    nlohmann::json j = nlohmann::json::object();
    j["unit_system"] = std::string(to_string(us));
    j["label"] = config.label;
    const Formulation f = config.analysis.model.formulation();
    j["formulation"] = std::string(to_string(f));
    const Corrections defaults = Corrections::for_formulation(f);
    for (const auto& c : detail::correction_table())
        if (config.analysis.model.corrections.*c.member != defaults.*c.member)
            j["corrections"][std::string(c.name)] = config.analysis.model.corrections.*c.member;
    j["stability_check"] = config.analysis.check_stability;
    if (config.analysis.band_cutoff_warning != AnalysisOptions{}.band_cutoff_warning)
        j["band_cutoff_warning"] = config.analysis.band_cutoff_warning;
    for (std::size_t i = 0; i < std::size(detail::kOutputKeys); ++i)
        j["outputs"][detail::kOutputKeys[i]] = config.outputs.*detail::kOutputMembers[i];
    if (config.outputs.transfer) j["outputs"]["transfer"] = *config.outputs.transfer;
    if (config.outputs.tables) j["outputs"]["tables"] = *config.outputs.tables;
    // Only when given: configs without it (every example) convert unchanged.
    if (config.outputs.extended) j["outputs"]["extended"] = *config.outputs.extended;

    // Speeds: a range when they are evenly spaced (3 or more), else a list.
    std::vector<double> speeds;
    for (const double s : config.speeds) speeds.push_back(clean_from_si(s, Dimension::speed, us));
    bool range = speeds.size() >= 3;
    const double step =
        range ? clean_from_si(config.speeds[1] - config.speeds[0], Dimension::speed, us) : 0.0;
    if (range) {
        std::vector<double> expanded;
        const auto issues =
            detail::expand_speed_range(speeds.front(), speeds.back(), step, expanded);
        range = issues.empty() && expanded.size() == speeds.size();
        for (std::size_t i = 0; range && i < speeds.size(); ++i)
            range = std::abs(expanded[i] - speeds[i]) <= 1e-12 * std::abs(speeds[i]);
    }
    if (range) {
        j["speeds"] = {{"from", json_number(speeds.front())},
                       {"to", json_number(speeds.back())},
                       {"step", json_number(step)}};
    } else {
        j["speeds"] = nlohmann::json::array();
        for (const double s : speeds) j["speeds"].push_back(json_number(s));
    }

    const GridSpec& g = config.grid;
    nlohmann::json grid = {{"kind", g.kind}};
    if (g.kind == "fr9dof") {
        grid["fstart_hz"] = json_number(g.fstart_hz);
        grid["points_per_decade"] = g.points_per_decade;
        grid["fstop_hz"] = json_number(g.fstop_hz);
    } else if (g.kind == "list") {
        grid["f_hz"] = nlohmann::json::array();
        for (const double x : config.f_hz) grid["f_hz"].push_back(json_number(x));
    } else {
        grid["from_hz"] = json_number(g.fstart_hz);
        grid["to_hz"] = json_number(g.fstop_hz);
        grid["points"] = g.points;
    }
    j["frequency_grid"] = grid;

    for (const auto& leaf : parameter_leaves())
        detail::put_at(j, leaf.segments,
                       json_number(clean_from_si(leaf.get(config), leaf.dimension, us)));
    // A creep form that gives the study's F11..F33 is written as the form (a sweep may vary
    // its inputs); otherwise the four numbers above.
    if (auto form = creep_form_json(config)) j["creep"] = std::move(*form);

    if (config.ride) {
        const ExtendedOptions& o = *config.ride;
        nlohmann::json r = nlohmann::json::object();
        if (!o.body_points.empty()) {
            r["body_points"] = nlohmann::json::array();
            for (const BodyPoint& b : o.body_points)
                r["body_points"].push_back(
                    {{"name", b.name},
                     {"distance_ahead", json_number(clean_from_si(b.distance_ahead, Dimension::length, us))},
                     {"height_above_cg", json_number(clean_from_si(b.height_above_cg, Dimension::length, us))}});
        }
        r["coherence"] = json_number(o.coherence);
        if (o.peak_distance > 0)
            r["peak_distance"] = json_number(clean_from_si(o.peak_distance, Dimension::length, us));
        else
            r["peak_duration_s"] = json_number(o.peak_duration_s);
        j["ride"] = r;
    }
    if (config.track.alignment)
        j["track"]["alignment_table"] = nlohmann::json::parse(
            track_table_to_json(*config.track.alignment, TrackInput::alignment, us).dump());
    if (config.track.crosslevel)
        j["track"]["crosslevel_table"] = nlohmann::json::parse(
            track_table_to_json(*config.track.crosslevel, TrackInput::crosslevel, us).dump());
    if (config.sweep) j["sweep"] = sweep_to_json(*config.sweep, us);
    if (config.optimize) j["optimize"] = optimize_to_json(*config.optimize, us);
    return j;
}

}  // namespace detail

std::string write_config(const Study& study) {
    return detail::dump_config_json(detail::to_json_config(study));
}

}  // namespace fr9dof::io
