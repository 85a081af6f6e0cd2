// The forced response (fr9dof/analysis.hpp): fr9dof.analyse at each speed, its SpeedResult
// and Response as read-only NumPy views of the library's tables, and results.json
// (fr9dof/io/results.hpp).
#include <complex>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../lib/detail/parallel.hpp"  // the library's one thread pool (header only)
#include "bindings.hpp"

namespace fr9dof::python {

namespace {

/// One speed's result and the unit system it speaks (the study's, docs/python.md "Units").
struct Result {
    std::shared_ptr<SpeedResult> r;
    UnitSystem us = UnitSystem::SI;
};

struct Response {
    std::shared_ptr<const SpeedResult> owner;
    TrackInput input;
    UnitSystem us = UnitSystem::SI;
    const InputResponse& r() const {
        return input == TrackInput::alignment ? owner->alignment : owner->crosslevel;
    }
};

/// Runs fn(i) for i in [0, n) on `threads` threads (0 = all cores): the library's one
/// parallel primitive (lib/detail/parallel.hpp); callers release the GIL.
using fr9dof::detail::parallel_for;

FR9DOF_PY_ARG(QuantityTag, "quantity",
              "a quantity name (str) of fr9dof.quantities, e.g. 'front_truck_lateral'");
FR9DOF_PY_ARG(ResultsTag, "results", "a list of fr9dof.SpeedResult (fr9dof.analyse)");
using QuantityArg = Arg<std::string, QuantityTag>;

/// A new read-only array.
template <class T>
py::array frozen(py::array_t<T, py::array::f_style> a) {
    a.attr("flags").attr("writeable") = false;
    return std::move(a);
}

py::array rms_array(const Response& r, UnitSystem us, py::handle base) {
    const auto& a = r.r().rms;
    if (us == UnitSystem::SI && base) return vector_view(a.data(), a.size(), base);
    py::array_t<double> k = rms_multipliers(r.input, us);
    py::array_t<double, py::array::f_style> out(kSpectra);
    for (int c = 0; c < kSpectra; ++c) out.mutable_at(c) = a[c] * k.at(c);
    return base ? frozen(std::move(out)) : py::array(std::move(out));
}

py::array psd_array(const Response& r, UnitSystem us, py::handle base) {
    const auto& t = r.r().psd;
    if (us == UnitSystem::SI && base) return table_view(t, base);
    py::array_t<double> k = psd_multipliers(r.input, us);
    const py::ssize_t n = t.rows();
    py::array_t<double, py::array::f_style> out({n, py::ssize_t(kSpectra)});
    for (int c = 0; c < kSpectra; ++c)
        for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, c) = t(i, c) * k.at(c);
    return base ? frozen(std::move(out)) : py::array(std::move(out));
}

py::array transfer_array(const Response& r, UnitSystem us, py::handle base) {
    const auto& t = r.r().transfer;
    if (us == UnitSystem::SI && base) return table_view(t, base);
    const py::ssize_t n = t.rows();
    py::array_t<std::complex<double>, py::array::f_style> out({n, py::ssize_t(kQuantities)});
    for (int q = 0; q < kQuantities; ++q) {
        const double k = io::transfer_from_si_multiplier(q, r.input, us);
        for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, q) = t(i, q) * k;
    }
    return base ? frozen(std::move(out)) : py::array(std::move(out));
}

/// The column of a quantity name (KeyError naming the names otherwise).
int column_of(const std::string& name) {
    for (int c = 0; c < kSpectra; ++c) {
        const std::string n = c == kTrackInputColumn ? std::string("track_input")
                                                     : std::string(quantity_names()[c]);
        if (n == name) return c;
    }
    throw py::key_error("quantity \"" + name + "\": expected one of fr9dof.quantities "
                        "(front_truck_lateral, ..., centerplate_lateral_force, track_input)");
}

std::string speed_text(const Result& r) {
    return io::format_number(io::speed_in_units(r.r->speed, r.us)) + " " +
           std::string(unit_label(Dimension::speed, r.us));
}

}  // namespace

void bind_analysis(py::module_& m) {
    py::class_<Response>(m, "Response",
                         "The response to one track input at one speed, in the study's unit "
                         "system (unit_system; read-only arrays).")
        .def_property_readonly("input", [](const Response& r) {
            return std::string(io::input_name(r.input));
        }, "'alignment' or 'crosslevel'")
        .def_property_readonly("unit_system", [](const Response& r) {
            return std::string(to_string(r.us));
        }, "'US' or 'SI': the study's, the units of transfer, psd and rms")
        .def_property_readonly("speed", [](const Response& r) {
            return io::speed_in_units(r.owner->speed, r.us);
        }, "Speed [ft/s or m/s: the study's units].")
        .def_property_readonly(
            "f_hz", [](py::object self) {
                const auto& r = *self.cast<const Response&>().owner;
                return vector_view(r.f_hz.data(), r.f_hz.size(), self);
            }, "(n,) float64: the grid [Hz], the rows of transfer and psd.")
        .def_property_readonly(
            "transfer", [](py::object self) {
                const auto& r = self.cast<const Response&>();
                return transfer_array(r, r.us, self);
            },
            "(n, 15) complex128: transfer functions of the 15 quantities per unit input "
            "[quantity unit per ft or m of alignment, per rad of crosslevel], rows = f_hz.")
        .def_property_readonly(
            "psd", [](py::object self) {
                const auto& r = self.cast<const Response&>();
                return psd_array(r, r.us, self);
            },
            "(n, 16) float64: PSDs of the 15 quantities and of the track input [unit^2/Hz] "
            "(columns fr9dof.quantities, units units()).")
        .def_property_readonly(
            "rms", [](py::object self) {
                const auto& r = self.cast<const Response&>();
                return rms_array(r, r.us, self);
            },
            "(16,) float64: RMS over the band [unit] (columns fr9dof.quantities, units units()); "
            "results.json's rms values.")
        .def_property_readonly(
            "cutoff_share",
            [](py::object self) {
                const auto& a = self.cast<Response&>().r().cutoff_share;
                return vector_view(a.data(), a.size(), self);
            },
            "(16,) float64: share of each column's variance outside the band [-].")
        .def(
            "rms_of", [](const Response& r, const QuantityArg& quantity) {
                const int c = column_of(*quantity);
                return r.r().rms[c] * io::rms_from_si_multiplier(c, r.input, r.us);
            },
            py::arg("quantity"), "The RMS of one quantity by name [its unit, units()].")
        .def(
            "psd_of", [](py::object self, const QuantityArg& quantity) {
                const auto& r = self.cast<const Response&>();
                const int c = column_of(*quantity);
                py::array all = psd_array(r, r.us, self);
                return py::object(all[py::make_tuple(py::slice(py::none(), py::none(), py::none()), c)]);
            },
            py::arg("quantity"), "(n,) PSD of one quantity by name [its unit^2/Hz].")
        .def(
            "rms_dict", [](const Response& r) {
                py::dict d;
                for (int c = 0; c < kSpectra; ++c)
                    d[py::str(c == kTrackInputColumn ? std::string("track_input")
                                                     : std::string(quantity_names()[c]))] =
                        r.r().rms[c] * io::rms_from_si_multiplier(c, r.input, r.us);
                return d;
            },
            "{quantity: RMS} in the study's units (the names of fr9dof.quantities).")
        .def(
            "rms_in", [](const Response& r, py::object units) {
                return rms_array(r, unit_system_of(units), py::handle());
            },
            py::arg("units"), "(16,) RMS in 'SI', 'US' or a Study's units (a new array).")
        .def(
            "psd_in", [](const Response& r, py::object units) {
                return psd_array(r, unit_system_of(units), py::handle());
            },
            py::arg("units"), "(n, 16) PSDs in a unit system (a new array).")
        .def(
            "transfer_in", [](const Response& r, py::object units) {
                return transfer_array(r, unit_system_of(units), py::handle());
            },
            py::arg("units"), "(n, 15) transfer functions in a unit system (a new array).")
        .def(
            "units", [](const Response& r, std::optional<py::object> units) {
                const UnitSystem us = (units && !units->is_none()) ? unit_system_of(*units) : r.us;
                std::vector<std::string> out;
                for (int c = 0; c < kSpectra; ++c) out.push_back(io::spectrum_column_unit(c, r.input, us));
                return out;
            },
            py::arg("units") = py::none(),
            "Unit labels of the 16 RMS columns (default: this response's unit system).")
        .def("__repr__", [](const Response& r) {
            return "<fr9dof.Response " + std::string(io::input_name(r.input)) + " at " +
                   io::format_number(io::speed_in_units(r.owner->speed, r.us)) + " " +
                   std::string(unit_label(Dimension::speed, r.us)) + ", " +
                   std::to_string(r.owner->f_hz.size()) + " frequencies, " +
                   std::string(to_string(r.us)) + ">";
        });

    py::class_<Result>(
        m, "SpeedResult",
        "Everything computed at one speed, in the study's unit system (unit_system); "
        "arrays are read-only.")
        .def_property_readonly("unit_system", [](const Result& r) {
            return std::string(to_string(r.us));
        }, "'US' or 'SI': the study's, the units of speed and of the responses")
        .def_property_readonly("speed", [](const Result& r) {
            return io::speed_in_units(r.r->speed, r.us);
        }, "Speed [ft/s or m/s: the study's units, 12 significant digits as the CLI].")
        .def_property_readonly("speed_m_per_s", [](const Result& r) { return r.r->speed; },
                               "Speed [m/s] (the value computed with).")
        .def("speed_in", [](const Result& r, py::object units) {
                 return io::speed_in_units(r.r->speed, unit_system_of(units));
             }, py::arg("units"), "Speed in a unit system (12 significant digits, as the CLI).")
        .def_property_readonly(
            "f_hz", [](py::object self) {
                const auto& r = *self.cast<Result&>().r;
                return vector_view(r.f_hz.data(), r.f_hz.size(), self);
            }, "(n,) float64: the grid [Hz].")
        .def_property_readonly("alignment", [](const Result& r) {
            return Response{r.r, TrackInput::alignment, r.us};
        }, "Response to alignment [per ft or m].")
        .def_property_readonly("crosslevel", [](const Result& r) {
            return Response{r.r, TrackInput::crosslevel, r.us};
        }, "Response to crosslevel [per rad].")
        .def_property_readonly(
            "rcond", [](py::object self) {
                const auto& r = *self.cast<Result&>().r;
                return vector_view(r.rcond.data(), r.rcond.size(), self);
            }, "(n,) reciprocal condition of the system matrix per frequency [-].")
        .def_property_readonly(
            "warnings",
            [](const Result& r) {
                std::vector<std::pair<std::string, std::string>> out;
                for (const auto& w : io::effective_warnings(*r.r)) out.emplace_back(w.code, w.message);
                return out;
            },
            "List of (code, message): singular_frequency, ill_conditioned, band_cutoff, "
            "unstable_speed (as results.json).")
        .def_property_readonly(
            "stable",
            [](const Result& r) -> std::optional<bool> {
                if (!r.r->stability.checked) return std::nullopt;
                return r.r->stability.stable;
            },
            "True/False from the eigenvalue guard, None when the study's check is off.")
        .def_property_readonly("max_real_part", [](const Result& r) {
            return r.r->stability.max_real_part;
        }, "Largest Re(s) of the eigenvalues [1/s] (NaN when not checked).")
        .def_property_readonly("unstable_modes", [](const Result& r) {
            return r.r->stability.unstable_modes;
        }, "Number of eigenvalues with Re(s) > 0.")
        .def_property_readonly("mass", [](py::object self) {
            return fixed_view(self.cast<Result&>().r->model.mass, self);
        }, "(9, 9) M [SI: kg, kg m, kg m^2] (the model's matrices are SI in both systems).")
        .def_property_readonly("damping", [](py::object self) {
            return fixed_view(self.cast<Result&>().r->model.damping, self);
        }, "(9, 9) C(V) [SI: N s/m, N s, N m s].")
        .def_property_readonly("stiffness", [](py::object self) {
            return fixed_view(self.cast<Result&>().r->model.stiffness, self);
        }, "(9, 9) K [SI: N/m, N, N m].")
        .def("__repr__", [](const Result& r) {
            return "<fr9dof.SpeedResult " + speed_text(r) + ", " +
                   std::to_string(r.r->f_hz.size()) + " frequencies, " +
                   (r.r->stability.checked ? (r.r->stability.stable ? "stable" : "UNSTABLE")
                                           : "stability not checked") +
                   ", " + std::string(to_string(r.us)) + ">";
        });

    m.def(
        "analyse",
        [](StudyArg study, std::optional<py::object> speeds, std::optional<py::object> grid,
           const FormulationArg& formulation, const ThreadsArg& threads) {
            const io::Study& s = study;
            const std::vector<double> v = speeds_si_of(s, speeds);
            const std::vector<double> f = grid_of(s, grid);
            const AnalysisOptions options = analysis_options(s, formulation);
            check_study(s, v, f, speeds && !speeds->is_none() ? "speeds" : nullptr,
                        grid && !grid->is_none());
            std::vector<std::shared_ptr<SpeedResult>> out(v.size());
            for (auto& r : out) r = std::make_shared<SpeedResult>();
            // Copies (small structs): another Python thread may change the study meanwhile.
            const VehicleParams car = s.vehicle;
            const TrackSpectra track = s.track;  // eqs. 15-16 or the tables
            {
                py::gil_scoped_release release;
                parallel_for(v.size(), *threads, [&](std::size_t i) {
                    analyse_speed(car, track, v[i], f, options, *out[i]);  // in place, no copy
                });
            }
            std::vector<Result> results;
            for (auto& r : out) results.push_back(Result{std::move(r), s.unit_system});
            return results;
        },
        py::arg("study"), py::arg("speeds") = py::none(), py::arg("grid") = py::none(),
        py::kw_only(), py::arg("formulation") = py::none(), py::arg("threads") = 1,
        "The forced response at each speed (study units; default the study's speeds) on a "
        "grid [Hz] (default the study's), as fr9dof run computes it: a list of SpeedResult "
        "in the study's units. threads: speeds computed in parallel (0 = all cores); the GIL "
        "is released.");
    m.def(
        "results_json",
        [](StudyArg study, const Arg<std::vector<Result>, ResultsTag>& results_arg) {
            const std::vector<Result>& results = *results_arg;
            const io::Study& s = study;
            // results.json has one grid, the study's, in its header: results on another grid
            // would contradict it. (Units: the results hold SI; it is written in the study's.)
            std::vector<SpeedResult> copy;  // the renderer takes values (small next to the JSON)
            for (std::size_t i = 0; i < results.size(); ++i) {
                const SpeedResult& r = *results[i].r;
                if (r.f_hz != s.f_hz)
                    throw py::value_error(
                        "results[" + std::to_string(i) + "]: computed on a grid of " +
                        std::to_string(r.f_hz.size()) + " frequencies (" +
                        (r.f_hz.empty() ? std::string("none")
                                        : io::format_number(r.f_hz.front()) + " .. " + io::format_number(r.f_hz.back())) +
                        " Hz) that is not the study's (" + std::to_string(s.f_hz.size()) +
                        " frequencies" +
                        (s.f_hz.empty() ? std::string()
                                        : ", " + io::format_number(s.f_hz.front()) + " .. " + io::format_number(s.f_hz.back())) +
                        " Hz): results.json has the study's grid; analyse with the study's grid "
                        "or set study.f_hz");
                copy.push_back(r);
            }
            py::gil_scoped_release release;
            return io::results_json(s, copy);
        },
        py::arg("study"), py::arg("results"), "results.json of fr9dof run for these results (text).");
}

}  // namespace fr9dof::python
