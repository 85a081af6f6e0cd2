/// @file io/problems.hpp
/// @brief The core's parameter problems (fr9dof::InvalidParameter) as located errors of an
/// input: the one text of a problem that every caller prints (the CLI, its `validate`,
/// the errors of a computation on a file's data), so that an embedder reports them alike.
///
/// A problem's value is its SI value as format_number() writes it (the computation's own
/// value, not converted back to the input's units: io::parameter_errors() does that for the
/// study's car and track, located at their JSON pointers).
#pragma once

#include <string>

#include "fr9dof/error.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/io/error.hpp"

namespace fr9dof::io {

/// @brief "FIELD: value V RULE" (e.g. "overlap: value 1 must be in [0, 1)"), V the
/// shortest decimal of the problem's value [SI].
FR9DOF_IO_API std::string problem_text(const ParameterProblem& problem);

/// @brief Every problem of `e` located at `file` ("FILE: FIELD: value V RULE", code 65);
/// e.what() at `file` when it lists none. A computation's problems on a file's data (the
/// spectra of a config, the records of a profile) are the file's.
/// @param[in] file the input as given (the place of each error)
FR9DOF_IO_API IoErrors located_problems(const InvalidParameter& e, const std::string& file);

}  // namespace fr9dof::io
