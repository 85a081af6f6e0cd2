// Labelled results: to_pandas() / to_xarray() of Response, SpeedResult, a list of results
// and SweepResult (docs/python.md "Labels"). Written in Python (the tables are NumPy arrays
// already; pandas and xarray are imported only when asked for, so that the module needs
// neither) and attached to the classes at import, so that inspect.signature sees them.
#include <pybind11/eval.h>

#include "bindings.hpp"

namespace fr9dof::python {

namespace {

const char* const kLabelsPy = R"PY(
import numpy as _np


def _require(name):
    try:
        return __import__(name)
    except ImportError as e:
        raise ImportError(
            f"{name} is needed for this: Debian python3-{name} (scripts/install-deps.sh), "
            f"or pip install {name}") from e


def _units(r):
    """{quantity: unit} of a Response's RMS columns."""
    return dict(zip(quantities, r.units()))


def _response_to_pandas(self):
    """The PSDs as a pandas DataFrame: index f_hz [Hz], one column per quantity
    (fr9dof.quantities) [unit^2/Hz]; attrs: input, speed, unit_system, units (of the RMS,
    the PSD's are their squares per Hz)."""
    pd = _require("pandas")
    df = pd.DataFrame(_np.array(self.psd), columns=list(quantities),
                      index=pd.Index(_np.array(self.f_hz), name="f_hz"))
    df.attrs.update(input=self.input, speed=self.speed, unit_system=self.unit_system,
                    units=_units(self))
    return df


def _response_to_xarray(self):
    """The PSDs as an xarray DataArray psd(f_hz, quantity) [unit^2/Hz] with the RMS as
    rms(quantity) [unit] in its coordinates; attrs as to_pandas()."""
    xr = _require("xarray")
    u = _units(self)
    da = xr.DataArray(_np.array(self.psd), dims=("f_hz", "quantity"),
                      coords={"f_hz": ("f_hz", _np.array(self.f_hz), {"units": "Hz"}),
                              "quantity": list(quantities),
                              "rms": ("quantity", _np.array(self.rms)),
                              "unit": ("quantity", [u[q] for q in quantities])},
                      name=f"{self.input}_psd",
                      attrs={"input": self.input, "speed": self.speed,
                             "unit_system": self.unit_system,
                             "units": "unit^2/Hz, unit per quantity (coordinate 'unit')"})
    return da


def _speed_results(results):
    """`results` as a non-empty list of SpeedResult, or the module's TypeError/ValueError
    naming the argument (as the C++ functions name theirs)."""
    if isinstance(results, (str, bytes, dict)) or not hasattr(results, "__iter__"):
        raise TypeError("results: expected a list of fr9dof.SpeedResult (fr9dof.analyse), "
                        f"got {_describe(results)}")
    results = list(results)
    for i, r in enumerate(results):
        if not isinstance(r, SpeedResult):
            raise TypeError(f"results[{i}]: expected a fr9dof.SpeedResult, got {_describe(r)}")
    if not results:
        raise ValueError("results: expected at least one SpeedResult")
    return results


def _result_to_pandas(self):
    """The RMS values as a pandas DataFrame: index input (alignment, crosslevel), one column
    per quantity [unit, attrs['units'][input][quantity]]; attrs: speed, unit_system."""
    return to_pandas([self])


def _result_to_xarray(self):
    """The results at this speed as an xarray Dataset (see fr9dof.to_xarray)."""
    return to_xarray([self])


def to_pandas(results):
    """RMS values of a list of SpeedResult (fr9dof.analyse) as a pandas DataFrame: index
    (speed, input), one column per quantity (fr9dof.quantities), in the results' unit
    system; attrs: unit_system, speed_unit, units {input: {quantity: unit}}."""
    pd = _require("pandas")
    results = _speed_results(results)
    us = results[0].unit_system
    rows, index = [], []
    for r in results:
        if r.unit_system != us:
            raise ValueError(f"results: mixed unit systems ({us} and {r.unit_system})")
        for name in ("alignment", "crosslevel"):
            rows.append(_np.array(getattr(r, name).rms))
            index.append((r.speed, name))
    df = pd.DataFrame(rows, columns=list(quantities),
                      index=pd.MultiIndex.from_tuples(index, names=["speed", "input"]))
    df.attrs.update(unit_system=us, speed_unit="ft/s" if us == "US" else "m/s",
                    units={n: _units(getattr(results[0], n)) for n in ("alignment", "crosslevel")})
    return df


def to_xarray(results):
    """A list of SpeedResult on one grid as an xarray Dataset in their unit system:
    rms(speed, input, quantity) [unit], psd(speed, input, f_hz, quantity) [unit^2/Hz],
    cutoff_share(speed, input, quantity) [-], stable(speed) (NaN when not checked),
    max_real_part(speed) [1/s]; coordinate unit(input, quantity) and attrs unit_system."""
    xr = _require("xarray")
    results = _speed_results(results)
    f = _np.array(results[0].f_hz)
    us = results[0].unit_system
    for i, r in enumerate(results):
        if r.unit_system != us:
            raise ValueError(f"results: mixed unit systems ({us} and {r.unit_system})")
        if len(r.f_hz) != len(f) or not _np.array_equal(r.f_hz, f):
            raise ValueError(f"results[{i}]: another frequency grid than results[0]'s")
    inputs = ["alignment", "crosslevel"]
    def stack(attr):
        return _np.array([[_np.array(getattr(getattr(r, n), attr)) for n in inputs] for r in results])
    speed_unit = "ft/s" if us == "US" else "m/s"
    units = [[u for u in getattr(results[0], n).units()] for n in inputs]
    stable = _np.array([_np.nan if r.stable is None else float(r.stable) for r in results])
    return xr.Dataset(
        {"rms": (("speed", "input", "quantity"), stack("rms")),
         "psd": (("speed", "input", "f_hz", "quantity"), stack("psd")),
         "cutoff_share": (("speed", "input", "quantity"), stack("cutoff_share"), {"units": "-"}),
         "stable": (("speed",), stable, {"description": "1 stable, 0 unstable, NaN not checked"}),
         "max_real_part": (("speed",), _np.array([r.max_real_part for r in results]),
                           {"units": "1/s"})},
        coords={"speed": ("speed", _np.array([r.speed for r in results]), {"units": speed_unit}),
                "input": inputs, "quantity": list(quantities),
                "f_hz": ("f_hz", f, {"units": "Hz"}),
                "unit": (("input", "quantity"), _np.array(units, dtype=object))},
        attrs={"unit_system": us,
               "units": "rms in coordinate 'unit', psd in unit^2/Hz"})


def _sweep_columns(self):
    cols = {"index": _np.array(self.index), "speed": _np.array(self.speed)}
    values = _np.array(self.axis_values)
    for k, name in enumerate(self.axis_names):
        cols[name] = values[:, k]
    cols["stable"] = _np.array(self.stable)
    cols["checked"] = _np.array(self.checked)
    cols["max_real_part"] = _np.array(self.max_real_part)
    for name in ("alignment", "crosslevel"):
        rms = _np.array(self.arrays[name + "_rms"])
        for c, q in enumerate(quantities):
            cols[f"{name}/{q}_rms"] = rms[:, c]
    return cols


def _sweep_to_pandas(self):
    """One row per case, summary.csv's columns: index, speed, the axes (axis_names),
    stable, checked, max_real_part, alignment/<quantity>_rms, crosslevel/<quantity>_rms,
    in the study's unit system (attrs units: {column: unit})."""
    pd = _require("pandas")
    df = pd.DataFrame(_sweep_columns(self))
    su = "ft/s" if self.unit_system == "US" else "m/s"
    units = {"index": "-", "speed": su, "stable": "-", "checked": "-", "max_real_part": "1/s"}
    header = self.csv_header.strip().split(",")
    for name in self.axis_names:
        units[name] = next((h.split("[")[-1].rstrip("]") for h in header if h.startswith(name + " [")), "")
    for name in ("alignment", "crosslevel"):
        for q, u in zip(quantities, rms_units(name, self.unit_system)):
            units[f"{name}/{q}_rms"] = u
    df.attrs.update(unit_system=self.unit_system, units=units)
    return df


def _sweep_to_xarray(self):
    """The sweep as an xarray Dataset over case: speed, the axes, stable, checked,
    max_real_part, rms(case, input, quantity) and, with a ride object,
    ride_*(case, point, ride_input); study units (attrs)."""
    xr = _require("xarray")
    su = "ft/s" if self.unit_system == "US" else "m/s"
    values = _np.array(self.axis_values)
    data = {"speed": (("case",), _np.array(self.speed), {"units": su}),
            "stable": (("case",), _np.array(self.stable)),
            "checked": (("case",), _np.array(self.checked)),
            "max_real_part": (("case",), _np.array(self.max_real_part), {"units": "1/s"}),
            "rms": (("case", "input", "quantity"),
                    _np.stack([self.arrays["alignment_rms"], self.arrays["crosslevel_rms"]], axis=1)),
            "cutoff_share": (("case", "input", "quantity"),
                             _np.stack([self.arrays["alignment_cutoff_share"],
                                        self.arrays["crosslevel_cutoff_share"]], axis=1))}
    for k, name in enumerate(self.axis_names):
        data[name] = (("case",), values[:, k])
    coords = {"case": _np.array(self.index), "input": ["alignment", "crosslevel"],
              "quantity": list(quantities),
              "unit": (("input", "quantity"),
                       _np.array([rms_units(n, self.unit_system) for n in ("alignment", "crosslevel")],
                                 dtype=object))}
    if "ride_points" in self.arrays:
        coords["point"] = list(self.arrays["ride_points"])
        coords["ride_input"] = ["alignment", "crosslevel", "combined"]
        for name, unit in (("ride_acceleration_rms", "m/s^2"), ("ride_sperling_wz", "-"),
                           ("ride_iso2631_wd_rms", "m/s^2"), ("ride_sperling_band_complete", "-"),
                           ("ride_iso2631_band_complete", "-")):
            data[name] = (("case", "point", "ride_input"), _np.array(self.arrays[name]),
                          {"units": unit})
    return xr.Dataset(data, coords=coords, attrs={"unit_system": self.unit_system})
)PY";

}  // namespace

void bind_labels(py::module_& m) {
    py::dict ns;
    ns["__name__"] = "fr9dof";
    ns["quantities"] = m.attr("quantities");
    ns["rms_units"] = m.attr("rms_units");
    ns["SpeedResult"] = m.attr("SpeedResult");
    // The TypeErrors' one description of a value, as the C++ functions write it.
    ns["_describe"] = py::cpp_function([](py::handle h) { return describe(h); });
    py::exec(kLabelsPy, ns, ns);
    const auto attach = [&](const char* cls, const char* name, const char* fn) {
        py::object f = ns[fn];
        f.attr("__name__") = name;
        f.attr("__qualname__") = std::string(cls) + "." + name;
        f.attr("__module__") = "fr9dof";
        py::setattr(m.attr(cls), name, f);
    };
    attach("Response", "to_pandas", "_response_to_pandas");
    attach("Response", "to_xarray", "_response_to_xarray");
    attach("SpeedResult", "to_pandas", "_result_to_pandas");
    attach("SpeedResult", "to_xarray", "_result_to_xarray");
    attach("SweepResult", "to_pandas", "_sweep_to_pandas");
    attach("SweepResult", "to_xarray", "_sweep_to_xarray");
    for (const char* name : {"to_pandas", "to_xarray"}) {
        ns[name].attr("__module__") = "fr9dof";
        m.attr(name) = ns[name];
    }
}

}  // namespace fr9dof::python
