// Located errors of JSON values (pointer_error) and the core's problems as located errors
// (io/problems.hpp: a computation's problems at the file whose data it ran on):
// the one path from a ParameterProblem (the core's
// validation, fr9dof/error.hpp) to an IoError at the parameter's place, for JSON configs,
// decks, sweeps, "optimize" and the Python module (input.hpp, "Core problems").
//
// A problem names its field by the exact path of parameter_fields() or track_fields() (the
// core's VehicleParams::problems() and TrackPsdParams::problems() do, and sweep and optimize
// variants prefix that path with "variant: "), so the leaf is found by that path whole: no
// matching of names by their tails or prefixes.
#include <fmt/core.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fr9dof/io/problems.hpp"
#include "input.hpp"

namespace fr9dof::io::detail {

IoError pointer_error(const std::string& file, const std::string& pointer,
                      const std::string& message) {
    return IoError(data_error, pointer.empty() ? file : file + ": " + pointer, message);
}

const ParameterLeaf* problem_leaf(std::string_view path) {
    for (const auto& l : parameter_leaves()) {
        const std::string_view library_path =
            l.vehicle != nullptr ? l.vehicle->path : l.track->path;
        if (library_path == path) return &l;
    }
    return nullptr;
}

std::vector<ParameterProblem> study_parameter_problems(const Study& study) {
    std::vector<ParameterProblem> problems = study.vehicle.problems();
    for (auto& p : study.track.constants.problems()) problems.push_back(std::move(p));
    return problems;
}

std::string problem_value(const ParameterProblem& p, const ParameterLeaf& leaf,
                          UnitSystem system) {
    return format_number(clean_from_si(p.value, leaf.dimension, system));
}

std::string problem_message(std::string_view value, std::string_view rule) {
    return fmt::format("value {} {}", value, rule);
}

IoError unlocated_problem(const ParameterProblem& p, const std::string& file) {
    return IoError(data_error, file,
                   fmt::format("{}: value {} [SI] {}", p.field, format_number(p.value), p.rule));
}

std::vector<IoError> located_parameter_errors(const Study& study, const std::string& file,
                                              bool say_unlocated, const LocateProblem& locate) {
    std::vector<IoError> errors;
    for (const auto& p : study_parameter_problems(study)) {
        if (const ParameterLeaf* leaf = problem_leaf(p.field)) {
            if (auto e = locate(p, *leaf)) errors.push_back(std::move(*e));
        } else if (say_unlocated) {
            errors.push_back(unlocated_problem(p, file));
        }
    }
    return errors;
}

}  // namespace fr9dof::io::detail

namespace fr9dof::io {

std::vector<IoError> parameter_errors(const Study& study, const std::string& file) {
    return detail::located_parameter_errors(
        study, file, true,
        [&](const ParameterProblem& p, const ParameterLeaf& leaf) -> std::optional<IoError> {
            return detail::pointer_error(file, leaf.pointer,
                                         detail::problem_message(
                                             detail::problem_value(p, leaf, study.unit_system),
                                             p.rule));
        });
}

std::string problem_text(const ParameterProblem& p) {
    return p.field + ": " + detail::problem_message(format_number(p.value), p.rule);
}

IoErrors located_problems(const InvalidParameter& e, const std::string& file) {
    std::vector<IoError> errors;
    for (const auto& p : e.problems()) errors.emplace_back(data_error, file, problem_text(p));
    if (errors.empty()) errors.emplace_back(data_error, file, e.what());
    return IoErrors(std::move(errors));
}

}  // namespace fr9dof::io
