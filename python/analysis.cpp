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

struct Response {
    std::shared_ptr<const SpeedResult> owner;
    TrackInput input;
    const InputResponse& r() const {
        return input == TrackInput::alignment ? owner->alignment : owner->crosslevel;
    }
};

/// Runs fn(i) for i in [0, n) on `threads` threads (0 = all cores): the library's one
/// parallel primitive (lib/detail/parallel.hpp); callers release the GIL.
using fr9dof::detail::parallel_for;

}  // namespace

void bind_analysis(py::module_& m) {
    py::class_<Response>(m, "Response",
                         "The response to one track input at one speed (SI; read-only NumPy views).")
        .def_property_readonly("input", [](const Response& r) {
            return std::string(io::input_name(r.input));
        })
        .def_property_readonly(
            "transfer", [](py::object self) { return table_view(self.cast<Response&>().r().transfer, self); },
            "(n, 15) complex128: transfer functions of the 15 quantities per unit input "
            "[SI unit per m of alignment or per rad of crosslevel], rows = f_hz.")
        .def_property_readonly(
            "psd", [](py::object self) { return table_view(self.cast<Response&>().r().psd, self); },
            "(n, 16) float64: PSDs of the 15 quantities and of the track input [SI unit^2/Hz].")
        .def_property_readonly(
            "rms",
            [](py::object self) {
                const auto& a = self.cast<Response&>().r().rms;
                return vector_view(a.data(), a.size(), self);
            },
            "(16,) float64: RMS over the band [SI unit] (columns fr9dof.quantities).")
        .def_property_readonly(
            "cutoff_share",
            [](py::object self) {
                const auto& a = self.cast<Response&>().r().cutoff_share;
                return vector_view(a.data(), a.size(), self);
            },
            "(16,) float64: share of each column's variance outside the band [-].")
        .def(
            "rms_in",
            [](const Response& r, py::object units) {
                py::array_t<double> k = rms_multipliers(r.input, unit_system_of(units), 1);
                auto out = py::array_t<double>(kSpectra);
                for (int c = 0; c < kSpectra; ++c) out.mutable_at(c) = r.r().rms[c] * k.at(c);
                return out;
            },
            py::arg("units"), "RMS in 'SI', 'US' or a Study's units (fr9dof run's rms values).")
        .def(
            "psd_in",
            [](const Response& r, py::object units) {
                py::array_t<double> k = rms_multipliers(r.input, unit_system_of(units), 2);
                const auto& t = r.r().psd;
                const py::ssize_t n = t.rows();
                py::array_t<double, py::array::f_style> out({n, py::ssize_t(kSpectra)});
                for (int c = 0; c < kSpectra; ++c)
                    for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, c) = t(i, c) * k.at(c);
                return out;
            },
            py::arg("units"), "(n, 16) PSDs in a unit system (a new array).")
        .def(
            "transfer_in",
            [](const Response& r, py::object units) {
                const UnitSystem us = unit_system_of(units);
                const auto& t = r.r().transfer;
                const py::ssize_t n = t.rows();
                py::array_t<std::complex<double>, py::array::f_style> out({n, py::ssize_t(kQuantities)});
                for (int q = 0; q < kQuantities; ++q) {
                    const double k = si_factor(track_dimension(r.input), us) /
                                     si_factor(quantity_dimension(q), us);
                    for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, q) = t(i, q) * k;
                }
                return out;
            },
            py::arg("units"), "(n, 15) transfer functions in a unit system (a new array).")
        .def(
            "units", [](const Response& r, py::object units) {
                std::vector<std::string> out;
                for (int c = 0; c < kSpectra; ++c)
                    out.push_back(unit_name(column_dimension(c, r.input), unit_system_of(units)));
                return out;
            },
            py::arg("units") = "SI", "Unit labels of the 16 RMS columns in a unit system.");

    py::class_<SpeedResult, std::shared_ptr<SpeedResult>>(
        m, "SpeedResult", "Everything computed at one speed; arrays are read-only views [SI].")
        .def_property_readonly("speed", [](const SpeedResult& r) { return r.speed; }, "Speed [m/s].")
        .def("speed_in", [](const SpeedResult& r, py::object units) {
                 return io::speed_in_units(r.speed, unit_system_of(units));
             }, py::arg("units"), "Speed in a unit system (12 significant digits, as the CLI).")
        .def_property_readonly(
            "f_hz", [](py::object self) {
                const auto& r = self.cast<SpeedResult&>();
                return vector_view(r.f_hz.data(), r.f_hz.size(), self);
            }, "(n,) float64: the grid [Hz].")
        .def_property_readonly("alignment", [](std::shared_ptr<SpeedResult> r) {
            return Response{r, TrackInput::alignment};
        }, "Response to alignment [per m].")
        .def_property_readonly("crosslevel", [](std::shared_ptr<SpeedResult> r) {
            return Response{r, TrackInput::crosslevel};
        }, "Response to crosslevel [per rad].")
        .def_property_readonly(
            "rcond", [](py::object self) {
                const auto& r = self.cast<SpeedResult&>();
                return vector_view(r.rcond.data(), r.rcond.size(), self);
            }, "(n,) reciprocal condition of the system matrix per frequency [-].")
        .def_property_readonly(
            "warnings",
            [](const SpeedResult& r) {
                std::vector<std::pair<std::string, std::string>> out;
                for (const auto& w : io::effective_warnings(r)) out.emplace_back(w.code, w.message);
                return out;
            },
            "List of (code, message): singular_frequency, ill_conditioned, band_cutoff, "
            "unstable_speed (as results.json).")
        .def_property_readonly(
            "stable",
            [](const SpeedResult& r) -> std::optional<bool> {
                if (!r.stability.checked) return std::nullopt;
                return r.stability.stable;
            },
            "True/False from the eigenvalue guard, None when the study's check is off.")
        .def_property_readonly("max_real_part", [](const SpeedResult& r) {
            return r.stability.max_real_part;
        }, "Largest Re(s) of the eigenvalues [1/s] (NaN when not checked).")
        .def_property_readonly("unstable_modes", [](const SpeedResult& r) {
            return r.stability.unstable_modes;
        })
        .def_property_readonly("mass", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.mass, self);
        }, "(9, 9) M [kg, kg m, kg m^2].")
        .def_property_readonly("damping", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.damping, self);
        }, "(9, 9) C(V) [N s/m, N s, N m s].")
        .def_property_readonly("stiffness", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.stiffness, self);
        }, "(9, 9) K [N/m, N, N m].")
        .def("__repr__", [](const SpeedResult& r) {
            return "<fr9dof.SpeedResult " + shortest(r.speed) + " m/s, " +
                   std::to_string(r.f_hz.size()) + " frequencies>";
        });

    m.def(
        "analyse",
        [](const io::Study& s, std::optional<py::object> speeds, std::optional<py::object> grid,
           std::optional<std::string> formulation, unsigned threads) {
            const std::vector<double> v = speeds_si_of(s, speeds);
            const std::vector<double> f = grid_of(s, grid);
            const AnalysisOptions options = analysis_options(s, formulation);
            check_study(s, v, f);
            std::vector<std::shared_ptr<SpeedResult>> out(v.size());
            for (auto& r : out) r = std::make_shared<SpeedResult>();
            // Copies (small structs): another Python thread may change the study meanwhile.
            const VehicleParams car = s.vehicle;
            const TrackSpectra track = s.track;  // eqs. 15-16 or the tables
            {
                py::gil_scoped_release release;
                parallel_for(v.size(), threads, [&](std::size_t i) {
                    analyse_speed(car, track, v[i], f, options, *out[i]);  // in place, no copy
                });
            }
            return out;
        },
        py::arg("study"), py::arg("speeds") = py::none(), py::arg("grid") = py::none(),
        py::kw_only(), py::arg("formulation") = py::none(), py::arg("threads") = 1,
        "The forced response at each speed (study units; default the study's speeds) on a "
        "grid [Hz] (default the study's), as fr9dof run computes it: a list of SpeedResult. "
        "threads: speeds computed in parallel (0 = all cores); the GIL is released.");
    m.def(
        "results_json",
        [](const io::Study& s, const std::vector<std::shared_ptr<SpeedResult>>& results) {
            std::vector<SpeedResult> copy;  // the renderer takes values (small next to the JSON)
            for (const auto& r : results) copy.push_back(*r);
            py::gil_scoped_release release;
            return io::results_json(s, copy);
        },
        py::arg("study"), py::arg("results"), "results.json of fr9dof run for these results (text).");
}

}  // namespace fr9dof::python
