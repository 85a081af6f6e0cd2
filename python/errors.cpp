// fr9dof.Error, InputError, NoInputError, SingularSystemError: classes defined in Python at
// import, raised with attributes by one translator from the libraries' exceptions
// (fr9dof/error.hpp, fr9dof/io/error.hpp; docs/python.md "Errors").
#include <pybind11/eval.h>

#include <exception>
#include <string>

#include "bindings.hpp"

namespace fr9dof::python {

namespace {

// Exceptions: classes defined in Python at import (see kExceptionsPy), raised with attributes.

py::handle g_error, g_input_error, g_no_input_error, g_singular_error;

const char* const kExceptionsPy = R"PY(
class Error(RuntimeError):
    """Base class of every error of fr9dof (C++ fr9dof::Error)."""

class InputError(Error, ValueError):
    """A bad config, deck, parameter, speed or grid.

    Attributes: where (the place of the first problem: "FILE:LINE:COL", "FILE: /json/pointer",
    a parameter pointer or ""), errors (every problem, located, as the CLI prints them),
    code (the sysexits code the CLI exits with: 65 data, 66 no input, 64 usage),
    problems (list of (parameter, value, rule); value in the study's units when a study is
    concerned, else SI)."""
    def __init__(self, message, where="", errors=None, code=65, problems=None):
        super().__init__(message)
        self.where = where
        self.errors = list(errors) if errors else [message]
        self.code = code
        self.problems = list(problems) if problems else []

class NoInputError(InputError, FileNotFoundError):
    """An input file that is missing or unreadable (code 66)."""

class SingularSystemError(Error, ArithmeticError):
    """A singular system matrix; attribute frequency_hz [Hz] (inf for a singular M)."""
    def __init__(self, message, frequency_hz=float("nan")):
        super().__init__(message)
        self.frequency_hz = frequency_hz
)PY";

void translate(std::exception_ptr p) {
    auto set = [](py::handle cls, const std::string& message, py::dict kw) {
        py::object exc = cls(message, **kw);
        PyErr_SetObject(cls.ptr(), exc.ptr());
    };
    try {
        std::rethrow_exception(p);
    } catch (const io::IoErrors& e) {
        py::list errors;
        for (const auto& err : e.errors()) errors.append(err.located());
        py::dict kw;
        kw["where"] = e.errors().empty() ? std::string() : e.errors().front().where();
        kw["errors"] = errors;
        kw["code"] = 65;
        const std::string msg = e.errors().size() > 1
                                    ? std::string(e.what()) + " (and " +
                                          std::to_string(e.errors().size() - 1) + " more)"
                                    : std::string(e.what());
        set(g_input_error, msg, kw);
    } catch (const io::IoError& e) {
        py::dict kw;
        kw["where"] = e.where();
        kw["errors"] = py::make_tuple(e.located());
        kw["code"] = static_cast<int>(e.code());
        set(e.code() == io::no_input ? g_no_input_error : g_input_error, e.located(), kw);
    } catch (const InvalidParameter& e) {
        py::list errors, problems;
        for (const auto& pr : e.problems()) {
            errors.append(pr.field + ": value " + py::repr(py::float_(pr.value)).cast<std::string>() +
                          " [SI] " + pr.rule);
            problems.append(py::make_tuple(pr.field, pr.value, pr.rule));
        }
        py::dict kw;
        kw["where"] = e.problems().empty() ? std::string() : e.problems().front().field;
        kw["errors"] = errors;
        kw["problems"] = problems;
        set(g_input_error, e.what(), kw);
    } catch (const SingularSystem& e) {
        py::dict kw;
        kw["frequency_hz"] = e.frequency_hz();
        set(g_singular_error, e.what(), kw);
    } catch (const Error& e) {
        set(g_error, e.what(), py::dict());
    }
}

}  // namespace

void bind_errors(py::module_& m) {
    py::dict ns;
    ns["__name__"] = "fr9dof";
    py::exec(kExceptionsPy, ns, ns);
    for (const char* name : {"Error", "InputError", "NoInputError", "SingularSystemError"}) {
        ns[name].attr("__module__") = "fr9dof";
        m.attr(name) = ns[name];
    }
    g_error = py::object(ns["Error"]).release();
    g_input_error = py::object(ns["InputError"]).release();
    g_no_input_error = py::object(ns["NoInputError"]).release();
    g_singular_error = py::object(ns["SingularSystemError"]).release();
    py::register_exception_translator(translate);
}

}  // namespace fr9dof::python
