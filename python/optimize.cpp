// fr9dof.optimize (include/fr9dof/optimize.hpp, io/optimize.hpp): the study's "optimize"
// object solved by NLopt, the result as `fr9dof optimize --json` gives it (a dict, values in
// the study's units) with the history as NumPy arrays and the optimized config's text.
// Ctrl-C stops the optimization after the evaluation at hand and returns the best design
// found (status "interrupted"), as the CLI does.
#include "bindings.hpp"

#include <pybind11/numpy.h>

#include "fr9dof/io/optimize.hpp"

namespace fr9dof::python {

namespace {
FR9DOF_PY_ARG(MaxEvaluationsTag, "max_evaluations",
              "an int or None (the config's optimize.max_evaluations)");
}  // namespace

void bind_optimize(py::module_& m) {
    m.def(
        "optimize",
        [](StudyArg study, const std::optional<Arg<int, MaxEvaluationsTag>>& max_evaluations_arg) {
            const std::optional<int> max_evaluations =
                max_evaluations_arg ? std::optional<int>(**max_evaluations_arg) : std::nullopt;
            const io::Study& s = study;
            if (!s.optimize)
                throw py::value_error(s.source.string() +
                                      ": /optimize: no \"optimize\" object in the study");
            const OptimizeProblem problem = io::optimize_problem(s);
            OptimizeOptions options = io::optimize_options(s);
            if (max_evaluations) {
                if (*max_evaluations < 1 || *max_evaluations > 100000)
                    throw py::value_error("max_evaluations: " + std::to_string(*max_evaluations) +
                                          " must be 1 .. 100000");
                options.max_evaluations = *max_evaluations;
            }
            bool interrupted = false;
            options.interrupted = [&interrupted] {
                py::gil_scoped_acquire gil;
                if (PyErr_CheckSignals() != 0) {
                    PyErr_Clear();  // kept: the result is the best design so far
                    interrupted = true;
                }
                return interrupted;
            };
            OptimizeResult r;
            {
                py::gil_scoped_release release;
                r = optimize(problem, options);
            }
            py::dict out = py::module_::import("json").attr("loads")(io::optimize_result_json(s, r));
            const std::size_t n = r.history.size(), nv = problem.variables.size();
            py::array_t<double> values({n, nv});
            py::array_t<double> objective(n);
            py::array_t<bool> feasible(n);
            auto v = values.mutable_unchecked<2>();
            auto f = objective.mutable_unchecked<1>();
            auto ok = feasible.mutable_unchecked<1>();
            const UnitSystem us = s.unit_system;
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t j = 0; j < nv; ++j) {
                    const auto dim = io::design_path_dimension(problem.variables[j].paths.front());
                    v(i, j) = from_si(r.history[i].values[j], dim.value_or(Dimension::dimensionless), us);
                }
                f(i) = r.history[i].objective;
                ok(i) = r.history[i].feasible;
            }
            py::dict history;
            history["values"] = values;
            history["objective"] = objective;
            history["feasible"] = feasible;
            out["history"] = history;
            out["optimized_config"] = io::write_config(io::optimized_study(s, r));
            return out;
        },
        py::arg("study"), py::kw_only(), py::arg("max_evaluations") = py::none(),
        "Optimize the study's car as its \"optimize\" object says (fr9dof optimize): a dict "
        "as `fr9dof optimize --json` prints it (variables, objective, terms, constraints with "
        "value and active, status, iterations; study units), 'history' (values (n, variables) "
        "in the variables' units, objective, feasible: NumPy arrays) and 'optimized_config' "
        "(the config text). Ctrl-C returns the best design found (status 'interrupted').");
}

}  // namespace fr9dof::python
