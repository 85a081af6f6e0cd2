// The parameter rules of the input wing, shared by JSON configs, decks and the Python module:
// parameter leaves (every scalar parameter under its JSON pointer; problems.cpp finds a core
// problem's leaf), speed ranges, FR9DOF grids, plausibility warnings, the limits of a
// run, and the tables both the config reader and writer walk (parameter groups, corrections,
// outputs, formulations).
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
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

#include "input.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both

// ==========================================================================================
// Parameter leaves

double ParameterLeaf::get(const Study& c) const {
    return vehicle != nullptr ? vehicle->get(c.vehicle) : track->get(c.track.constants);
}


void ParameterLeaf::set(Study& c, double value_si) const {
    if (vehicle != nullptr) {
        vehicle->ref(c.vehicle) = value_si;
    } else {
        track->ref(c.track.constants) = value_si;
    }
}


const double* ParameterLeaf::address(const Study& c) const {
    auto& m = const_cast<Study&>(c);
    return vehicle != nullptr ? &vehicle->ref(m.vehicle) : &track->ref(m.track.constants);
}


const std::vector<ParameterLeaf>& parameter_leaves() {
    static const std::vector<ParameterLeaf> leaves = [] {
        std::vector<ParameterLeaf> out;
        std::vector<std::vector<std::string>> original;
        // One leaf per field of the vehicle and track tables; `owner` is the leaf's pointer
        // member for the field's type (ParameterLeaf::vehicle or ParameterLeaf::track).
        auto add = [&](const auto& fields, auto owner) {
            for (const auto& f : fields) {
                ParameterLeaf leaf;
                leaf.symbol = f.symbol;
                leaf.description = f.description;
                leaf.dimension = f.dimension;
                leaf.*owner = &f;
                out.push_back(leaf);
                original.push_back(split_path(f.path));
            }
        };
        add(parameter_fields(), &ParameterLeaf::vehicle);
        add(track_fields(), &ParameterLeaf::track);
        // Numeric segments index arrays: renumber them 0.. in order, whatever base the
        // library uses ("axles/1" or "axles/0").
        std::map<std::string, std::set<long long>> indices;
        for (const auto& segs : original)
            for (std::size_t k = 0; k < segs.size(); ++k)
                if (all_digits(segs[k]) && segs[k].size() < 12)
                    indices[join(segs, k)].insert(std::stoll(segs[k]));
        for (std::size_t i = 0; i < out.size(); ++i) {
            const auto& segs = original[i];
            for (std::size_t k = 0; k < segs.size(); ++k) {
                std::string seg = segs[k];
                if (all_digits(seg) && seg.size() < 12) {
                    const auto& set = indices[join(segs, k)];
                    const auto pos = std::distance(set.begin(), set.find(std::stoll(seg)));
                    seg = std::to_string(pos);
                }
                out[i].segments.push_back(seg);
                out[i].pointer += "/" + escape_pointer_token(seg);
            }
        }
        return out;
    }();
    return leaves;
}

namespace detail {

void set_all_parameters_nan(Study& c) {
    for (const auto& l : parameter_leaves()) l.set(c, std::numeric_limits<double>::quiet_NaN());
}

// ==========================================================================================
// Shared rules

std::vector<ItemIssue> expand_speed_range(double from, double to, double step,
                                          std::vector<double>& speeds) {
    std::vector<ItemIssue> issues;
    speeds.clear();
    if (!(from > 0))
        issues.push_back({"from", fmt::format("value {} must be > 0", format_number(from))});
    if (!(to > 0)) issues.push_back({"to", fmt::format("value {} must be > 0", format_number(to))});
    if (step == 0) {
        issues.push_back({"step", "value 0 must not be 0: the speed range would never end"});
    } else if (to > from && step < 0) {
        issues.push_back(
            {"step", fmt::format("value {} must be > 0 for a range from {} up to {}: "
                                 "the speed range would never end",
                                 format_number(step), format_number(from), format_number(to))});
    } else if (to < from && step > 0) {
        issues.push_back(
            {"step", fmt::format("value {} gives no speeds from {} down to {}: a "
                                 "decreasing range needs a negative step",
                                 format_number(step), format_number(from), format_number(to))});
    }
    if (!issues.empty()) return issues;
    const double n = std::floor((to - from) / step + 1e-9) + 1;
    if (!std::isfinite(n) || n > static_cast<double>(kMaxSpeeds)) {
        issues.push_back(
            {"step",
             fmt::format("value {} gives {} speeds from {} to {}, more than the limit of {}",
                         format_number(step),
                         std::isfinite(n) ? format_number(n) : std::string("countless"),
                         format_number(from), format_number(to), kMaxSpeeds)});
        return issues;
    }
    const auto count = static_cast<std::size_t>(n);
    speeds.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        double v = from + static_cast<double>(i) * step;
        if (i + 1 == count && std::abs(v - to) <= 1e-9 * std::abs(to)) v = to;
        speeds.push_back(v);
    }
    return issues;
}

std::vector<ItemIssue> build_fr9dof_grid(double fstart, double ppd, double fstop,
                                         std::vector<double>& f_hz) {
    std::vector<ItemIssue> issues;
    f_hz.clear();
    if (!(fstart > 0))
        issues.push_back({"fstart_hz", fmt::format("value {} must be > 0", format_number(fstart))});
    if (!(ppd >= 1) || ppd != std::floor(ppd))
        issues.push_back({"points_per_decade",
                          fmt::format("value {} must be a whole number >= 1", format_number(ppd))});
    if (fstart > 0 && !(fstop > fstart))
        issues.push_back({"fstop_hz", fmt::format("value {} must be > the start frequency {}",
                                                  format_number(fstop), format_number(fstart))});
    if (!issues.empty()) return issues;
    // FR9DOF: ppd steps through the first decade, then steps of 10^(0.5/ppd) up to the first
    // point above fstop.
    double estimate = ppd + 1;
    if (fstop > 10 * fstart) estimate += std::ceil(2 * ppd * std::log10(fstop / (10 * fstart))) + 1;
    if (!std::isfinite(estimate) || estimate > static_cast<double>(kMaxGridPoints)) {
        issues.push_back(
            {"points_per_decade",
             fmt::format("value {} gives about {} frequencies from {} to {} Hz, more "
                         "than the limit of {}",
                         format_number(ppd), format_number(std::round(estimate)),
                         format_number(fstart), format_number(fstop), kMaxGridPoints)});
        return issues;
    }
    try {
        f_hz = fr9dof_grid(fstart, static_cast<int>(ppd), fstop, kMaxGridPoints);
    } catch (const InvalidParameter& e) {
        for (const auto& p : e.problems())
            issues.push_back(
                {"", fmt::format("{}: value {} {}", p.field, format_number(p.value), p.rule)});
    } catch (const Error& e) {
        issues.push_back({"", detail::lower_first(e.what())});
    }
    return issues;
}

}  // namespace detail

std::string check_evaluation_count(std::size_t speeds, std::size_t frequencies,
                                   std::size_t body_points) {
    const double total = static_cast<double>(speeds) * static_cast<double>(frequencies);
    if (total > static_cast<double>(kMaxEvaluations))
        return fmt::format("{} speeds x {} frequencies = {} evaluations, more than the limit of {}",
                           speeds, frequencies, format_number(total), kMaxEvaluations);
    if (body_points > 0) {
        const double per_pair = kRunBytesPerPoint + double(body_points) * kRideBytesPerBodyPoint;
        const double ride_bytes = total * per_pair;
        if (ride_bytes > kMaxRunBytes)
            return fmt::format(
                "{} speeds x {} frequencies with {} ride body points need about {:.1f} GB of "
                "memory and output ({:.1f} kB per speed and frequency and {:.1f} kB more per "
                "body point), more than the limit of {:.0f} GiB; ask for fewer speeds, "
                "frequencies or body points",
                speeds, frequencies, body_points, ride_bytes / 1e9, kRunBytesPerPoint / 1e3,
                kRideBytesPerBodyPoint / 1e3, kMaxRunBytes / (1024.0 * 1024 * 1024));
    }
    const double bytes = total * kRunBytesPerPoint;
    if (bytes > kMaxRunBytes)
        return fmt::format("{} speeds x {} frequencies need about {:.1f} GB of memory and output "
                           "({:.1f} kB per speed and frequency), more than the limit of {:.0f} GiB; "
                           "ask for fewer speeds or frequencies",
                           speeds, frequencies, bytes / 1e9, kRunBytesPerPoint / 1e3,
                           kMaxRunBytes / (1024.0 * 1024 * 1024));
    return "";
}

std::string check_speed_range(double v, UnitSystem system) {
    if (v >= kMinSpeed && v <= kMaxSpeed) return "";
    const auto unit = unit_label(Dimension::speed, system);
    return fmt::format("speed {} {} is outside the plausible range {:g} .. {:g} {} ({:g} .. {:g} "
                       "m/s)",
                       format_number(speed_in_units(v, system)), unit,
                       speed_in_units(kMinSpeed, system), speed_in_units(kMaxSpeed, system), unit,
                       kMinSpeed, kMaxSpeed);
}

namespace detail {

namespace {

struct PlausibleRange {
    double& (*ref)(VehicleParams&);
    double lo_si, hi_si;  // a range that covers real freight cars with a margin [SI]
};

const PlausibleRange kPlausibleRanges[] = {
    {[](VehicleParams& p) -> double& { return p.car_body_mass; }, 2.0e3, 1.46e5},
    {[](VehicleParams& p) -> double& { return p.wheelset_mass; }, 400, 3000},
    {[](VehicleParams& p) -> double& { return p.bolster_mass; }, 100, 2500},
    {[](VehicleParams& p) -> double& { return p.sideframe_mass; }, 80, 1500},
    {[](VehicleParams& p) -> double& { return p.semi_gauge; }, 0.4, 1.0},
    {[](VehicleParams& p) -> double& { return p.wheel_radius; }, 0.2, 0.7},
    {[](VehicleParams& p) -> double& { return p.semi_wheelbase; }, 0.5, 1.6},
    {[](VehicleParams& p) -> double& { return p.semi_sideframe_spacing; }, 0.6, 1.4},
    {[](VehicleParams& p) -> double& { return p.front_truck_distance; }, 2.0, 15.0},
    {[](VehicleParams& p) -> double& { return p.rear_truck_distance; }, 2.0, 15.0},
};

}  // namespace

void add_unit_plausibility_warnings(Study& c,
                                    const std::function<std::string(const ParameterLeaf&)>& where,
                                    const std::string& hint) {
    const UnitSystem given = c.unit_system;
    const UnitSystem other = given == UnitSystem::US ? UnitSystem::SI : UnitSystem::US;
    for (const auto& range : kPlausibleRanges) {
        const double* address = &range.ref(c.vehicle);
        const ParameterLeaf* leaf = nullptr;
        for (const auto& l : parameter_leaves())
            if (l.address(c) == address) leaf = &l;
        if (leaf == nullptr) continue;
        const double si = *address;
        if (!std::isfinite(si)) continue;
        const double value = clean_from_si(si, leaf->dimension, given);
        const double as_other_si = to_si(value, leaf->dimension, other);
        const bool plausible = si >= range.lo_si && si <= range.hi_si;
        const bool plausible_other = as_other_si >= range.lo_si && as_other_si <= range.hi_si;
        if (plausible || !plausible_other) continue;
        c.warnings.push_back(fmt::format(
            "{}: {} = {} {} looks like a value in {} units ({} {} would be {} {}): {}",
            where(*leaf), leaf->symbol, format_number(value), unit_label(leaf->dimension, given),
            to_string(other), format_number(value), unit_label(leaf->dimension, other),
            fmt::format("{:.4g}", clean_from_si(as_other_si, leaf->dimension, given)),
            unit_label(leaf->dimension, given), hint));
    }
}

}  // namespace detail

// ==========================================================================================
// The tables the config reader and writer share

namespace detail {


// The corrections' config keys come from the library's single table (D1..D9).
const std::vector<fr9dof::CorrectionField>& correction_table() { return fr9dof::correction_fields(); }

// "transfer" (unset = by the number of speeds) and "extended" (default false, written back
// only when true) are read and written beside these.
const char* const kOutputKeys[5] = {"report", "csv", "rms", "plots", "results_json"};
bool OutputSelection::*const kOutputMembers[5] = {&OutputSelection::report, &OutputSelection::csv,
                                                 &OutputSelection::rms, &OutputSelection::plots,
                                                 &OutputSelection::results_json};

std::optional<Formulation> parse_formulation(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return formulation_from_string(lower);
}


const ParamNode& parameter_tree() {
    static const ParamNode root = [] {
        ParamNode r;
        for (const auto& leaf : parameter_leaves()) {
            ParamNode* node = &r;
            for (const auto& seg : leaf.segments) {
                ParamNode* next = node->child(seg);
                if (next == nullptr) {
                    node->members.emplace_back(seg, ParamNode{});
                    next = &node->members.back().second;
                }
                node = next;
            }
            node->leaf = &leaf;
        }
        // Mark arrays (all members numeric) recursively.
        std::function<void(ParamNode&)> mark = [&](ParamNode& n) {
            n.is_array = !n.members.empty() &&
                         std::all_of(n.members.begin(), n.members.end(),
                                     [](const auto& m) { return all_digits(m.first); });
            for (auto& m : n.members) mark(m.second);
        };
        mark(r);
        return r;
    }();
    return root;
}

}  // namespace detail

ModelOptions model_options_with_override(const Study& study, const std::string& formulation) {
    if (formulation.empty()) return study.analysis.model;
    const auto f = parse_formulation(formulation);
    if (!f)  // once any name but "fr9dof" ran as "corrected"
        throw IoError(usage, "",
                      fmt::format("'{}' is not a formulation: use \"fr9dof\" or \"corrected\"{}",
                                  printable(formulation),
                                  did_you_mean(formulation, {"fr9dof", "corrected"})));
    ModelOptions o = ModelOptions::for_formulation(*f);
    o.gravity = study.analysis.model.gravity;  // a property of the study, not the formulation
    return o;
}

const ParameterLeaf* find_parameter(std::string_view pointer_or_path) {
    if (pointer_or_path.empty()) return nullptr;
    const std::string_view path =
        pointer_or_path.front() == '/' ? pointer_or_path.substr(1) : pointer_or_path;
    for (const auto& leaf : parameter_leaves())
        if (std::string_view(leaf.pointer).substr(1) == path) return &leaf;
    return nullptr;
}

}  // namespace fr9dof::io
