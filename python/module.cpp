// The Python module `fr9dof` (docs/python.md): the core library and the I/O library from
// NumPy, one file per topic (bindings.hpp lists them). Results of the core are moved once
// into a heap object owned by a Python object; their tables are returned as read-only NumPy
// views of it (no copy), so that a SpeedResult's arrays live as long as any view of them.
// The GIL is released while the library computes. Errors of the libraries become Python
// exceptions with their places.
#include "bindings.hpp"

PYBIND11_MODULE(fr9dof, m) {
    m.doc() =
        "fr9dof: linear lateral forced response of a rail freight car (9 DOF, successor of "
        "FRA FR9DOF).\n\nOne unit rule, the CLI's: every number in and out is in the study's "
        "unit system (study.unit_system, 'US': slug, ft, lb, s, rad or 'SI': kg, m, N, s, rad), "
        "frequencies in Hz (names *_hz), rates in 1/s; results carry unit_system and units(), "
        "*_in(units) convert, *_m_per_s give SI speeds. See docs/python.md.";
    m.attr("__version__") = fr9dof::version_string();

    // The order matters: a signature names a Python class only when it is bound before it.
    fr9dof::python::bind_errors(m);
    fr9dof::python::bind_units(m);
    fr9dof::python::bind_parameters(m);
    fr9dof::python::bind_study(m);
    fr9dof::python::bind_analysis(m);
    fr9dof::python::bind_stability(m);
    fr9dof::python::bind_sweep(m);
    fr9dof::python::bind_optimize(m);
    fr9dof::python::bind_sensitivity(m);
    fr9dof::python::bind_labels(m);
}
