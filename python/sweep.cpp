// Sweeps (fr9dof/sweep.hpp): fr9dof.sweep runs a config's sweep or a shard of it; its
// SweepResult holds the cases' arrays and, when asked, summary.csv rows or cases.jsonl lines
// rendered by the I/O library (fr9dof/io/sweep_output.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

namespace {

/// A sweep stopped by a signal handler that raised (Ctrl-C: KeyboardInterrupt); the
/// exception is kept in `pending` until the GIL is held again.
struct Interrupted {};

struct SweepResult {
    io::Study study;
    SweepDefinition definition;
    SweepSummary summary;
    std::size_t shard_index = 0, shard_count = 1;
    std::vector<std::string> rows;  // summary.csv rows, when asked
    bool rows_kept = false;
    py::dict arrays;
    std::vector<std::string> errors;
    std::vector<std::vector<std::pair<std::string, std::string>>> warnings;
};

FR9DOF_PY_ARG(CsvRowsTag, "csv_rows", "True or False");
FR9DOF_PY_ARG(JsonlTag, "jsonl", "True or False");
FR9DOF_PY_ARG(AttributeTag, "name", "an attribute name (str)");

}  // namespace

void bind_sweep(py::module_& m) {
    py::class_<SweepResult, std::shared_ptr<SweepResult>>(
        m, "SweepResult",
        "The cases of a sweep's shard in increasing case index; arrays (cases, ...) [SI].")
        .def_property_readonly("cases_total", [](const SweepResult& r) { return r.summary.cases_total; })
        .def_property_readonly("cases_run", [](const SweepResult& r) { return r.summary.cases_run; })
        .def_property_readonly("unstable", [](const SweepResult& r) { return r.summary.unstable; })
        .def_property_readonly("failed", [](const SweepResult& r) { return r.summary.failed; })
        .def_property_readonly("threads", [](const SweepResult& r) { return r.summary.threads; })
        .def_property_readonly("shard", [](const SweepResult& r) {
            return py::make_tuple(r.shard_index, r.shard_count);
        }, "(index, count), 0-based index")
        .def_property_readonly("axis_names", [](const SweepResult& r) {
            std::vector<std::string> v;
            for (const auto& a : r.definition.axes) v.push_back(a.name);
            return v;
        })
        .def_property_readonly("errors", [](const SweepResult& r) { return r.errors; },
                               "per case: '' or why it failed")
        .def_property_readonly("warnings", [](const SweepResult& r) { return r.warnings; },
                               "per case: list of (code, message)")
        .def("__getattr__", [](const SweepResult& r, const Arg<std::string, AttributeTag>& name_arg) -> py::object {
            const std::string& name = *name_arg;
            if (r.arrays.contains(name)) return r.arrays[py::str(name)];
            throw py::attribute_error("SweepResult has no attribute " + name);
        }, py::arg("name"))
        .def("__dir__", [](py::object self) {
            // The class's names and the arrays', which __getattr__ serves (IDEs, dir()).
            py::list names = py::module_::import("builtins").attr("dir")(py::type::of(self));
            for (auto item : self.cast<const SweepResult&>().arrays) names.append(item.first);
            return names;
        })
        .def_property_readonly("unit_system", [](const SweepResult& r) {
            return std::string(to_string(r.study.unit_system));
        }, "'US' or 'SI': the study's, the units of speed, axis_values and the rms arrays")
        .def("__repr__", [](const SweepResult& r) {
            std::string axes;
            for (const auto& a : r.definition.axes) axes += (axes.empty() ? "" : ", ") + a.name;
            return "<fr9dof.SweepResult " + std::to_string(r.summary.cases_run) + " of " +
                   std::to_string(r.summary.cases_total) + " cases (shard " +
                   std::to_string(r.shard_index) + "/" + std::to_string(r.shard_count) + "), axes [" +
                   axes + "], " + std::to_string(r.summary.unstable) + " unstable, " +
                   std::to_string(r.summary.failed) + " failed, " +
                   std::string(to_string(r.study.unit_system)) + ">";
        })
        .def_property_readonly("arrays", [](const SweepResult& r) { return r.arrays; },
                               "the arrays by name (index, speed, axis_values, stable, checked, "
                               "max_real_part, alignment_rms, crosslevel_rms, "
                               "alignment_cutoff_share, crosslevel_cutoff_share)")
        .def_property_readonly("csv_header", [](const SweepResult& r) {
            return io::sweep_csv_header(r.study, r.definition);
        }, "summary.csv's header line (fr9dof sweep)")
        .def_property_readonly("csv_rows", [](const SweepResult& r) -> py::object {
            if (!r.rows_kept) return py::none();
            return py::cast(r.rows);
        }, "summary.csv rows of the cases (with csv_rows=True), each ending with a newline")
        .def("description_json", [](const SweepResult& r) {
            return io::sweep_description_json(r.study, r.definition, r.summary, r.shard_index,
                                              r.shard_count);
        }, "sweep.json of this shard");

    m.def(
        "sweep",
        [](StudyArg study, const std::optional<py::object>& shard_arg, const ThreadsArg& threads,
           const Arg<bool, CsvRowsTag>& csv_rows_arg, const Arg<bool, JsonlTag>& jsonl_arg) {
            const io::Study& s = study;
            const bool csv_rows = *csv_rows_arg;
            const bool jsonl = *jsonl_arg;
            std::optional<py::tuple> shard;
            if (shard_arg && !shard_arg->is_none()) {
                if (!py::isinstance<py::tuple>(*shard_arg) && !py::isinstance<py::list>(*shard_arg))
                    argument_type_error("shard", "a tuple (index, count) of ints or None", *shard_arg);
                shard = py::tuple(*shard_arg);
            }
            SweepOptions options;
            options.threads = *threads;
            options.analysis = s.analysis;
            options.ride = s.ride;  // the config's "ride" object: ride values per case
            if (shard) {
                if (shard->size() != 2) throw py::value_error("shard: expected (index, count)");
                for (int i = 0; i < 2; ++i)
                    if (!py::isinstance<py::int_>((*shard)[i]) || py::isinstance<py::bool_>((*shard)[i]))
                        throw py::type_error(std::string("shard: expected (index, count) of ints, ") +
                                             (i == 0 ? "index" : "count") + " is " +
                                             describe((*shard)[i]));
                const auto k = (*shard)[0].cast<long long>(), n = (*shard)[1].cast<long long>();
                if (n < 1 || k < 0 || k >= n)
                    throw io::IoError(io::usage, "shard",
                                      "(" + std::to_string(k) + ", " + std::to_string(n) +
                                          "): expected 0 <= index < count");
                options.shard_index = std::size_t(k);
                options.shard_count = std::size_t(n);
            }
            if (!s.sweep)
                input_error(source_name(s) + ": /sweep",
                            "no \"sweep\" object in the config (see docs/batch.md)");
            check_study(s, s.sweep->definition.speeds, s.f_hz);
            auto out = std::make_shared<SweepResult>();
            out->study = s;
            out->definition = s.sweep->definition;
            out->shard_index = options.shard_index;
            out->shard_count = options.shard_count;
            out->rows_kept = csv_rows || jsonl;
            const std::size_t naxes = out->definition.axes.size();
            std::vector<std::uint64_t> index;
            std::vector<double> speed, axis_values, max_re, rms_a, rms_c, cut_a, cut_c;
            std::vector<std::uint8_t> stable, checked;
            // Ride (with a "ride" object): (cases, points, 3 inputs), NaN / false for a
            // failed case.
            std::size_t npoints = 0;
            std::vector<std::string> point_names;
            if (out->study.ride) {
                for (const BodyPoint& p : out->study.ride->body_points.empty()
                                              ? default_body_points(out->study.vehicle)
                                              : out->study.ride->body_points)
                    point_names.push_back(p.name);
                npoints = point_names.size();
            }
            std::vector<double> ride_acc, ride_wz, ride_aw;
            // The study's units (docs/python.md "Units"): speed, value axes and rms as
            // summary.csv writes them; the ride indices are m/s^2 in both systems (as there).
            const UnitSystem us = out->study.unit_system;
            std::vector<double> axis_k;
            for (const auto& a : out->definition.axes) {
                const io::ParameterLeaf* leaf =
                    a.kind == AxisKind::scale || a.paths.empty() ? nullptr : io::find_parameter(a.paths.front());
                axis_k.push_back(leaf ? 1.0 / si_factor(leaf->dimension, us) : 1.0);
            }
            const py::array_t<double> ka = rms_multipliers(TrackInput::alignment, us);
            const py::array_t<double> kc = rms_multipliers(TrackInput::crosslevel, us);
            std::array<double, kSpectra> rms_ka{}, rms_kc{};
            for (int c = 0; c < kSpectra; ++c) {
                rms_ka[c] = ka.at(c);
                rms_kc[c] = kc.at(c);
            }
            std::optional<py::error_already_set> pending;  // what Ctrl-C raised
            std::vector<std::uint8_t> ride_wz_complete, ride_aw_complete;
            try {
                py::gil_scoped_release release;
                out->summary = run_sweep(  // on the copy: `s` may change meanwhile
                    out->study.vehicle, out->study.track, out->study.f_hz,
                    out->definition, options,
                    [&](const SweepCaseResult& r) {
                        {
                            // Ctrl-C within a case's time: the signal's Python handler runs
                            // here (on the calling thread, the GIL held for it); what it
                            // raises stops the sweep (run_sweep joins its workers).
                            py::gil_scoped_acquire gil;
                            if (PyErr_CheckSignals() != 0) {
                                pending.emplace();  // takes the exception and clears it
                                throw Interrupted{};
                            }
                        }
                        index.push_back(r.index);
                        speed.push_back(io::speed_in_units(r.speed, us));
                        for (std::size_t k = 0; k < r.axis_values.size(); ++k)
                            axis_values.push_back(r.axis_values[k] * (k < axis_k.size() ? axis_k[k] : 1.0));
                        max_re.push_back(r.stability.max_real_part);
                        stable.push_back(r.stability.stable);
                        checked.push_back(r.stability.checked);
                        for (int c = 0; c < kSpectra; ++c) {
                            rms_a.push_back(r.alignment_rms[c] * rms_ka[c]);
                            rms_c.push_back(r.crosslevel_rms[c] * rms_kc[c]);
                        }
                        cut_a.insert(cut_a.end(), r.alignment_cutoff_share.begin(),
                                     r.alignment_cutoff_share.end());
                        cut_c.insert(cut_c.end(), r.crosslevel_cutoff_share.begin(),
                                     r.crosslevel_cutoff_share.end());
                        for (std::size_t p = 0; p < npoints; ++p)
                            for (int i = 0; i < kExtendedInputs; ++i) {
                                const bool has = p < r.ride.size();
                                const double nan = std::numeric_limits<double>::quiet_NaN();
                                ride_acc.push_back(has ? r.ride[p].acceleration_rms[i] : nan);
                                ride_wz.push_back(has ? r.ride[p].sperling_wz[i].value : nan);
                                ride_aw.push_back(has ? r.ride[p].iso2631_wd_rms[i].value : nan);
                                ride_wz_complete.push_back(has && r.ride[p].sperling_wz[i].band_complete);
                                ride_aw_complete.push_back(has && r.ride[p].iso2631_wd_rms[i].band_complete);
                            }
                        out->errors.push_back(r.error);
                        std::vector<std::pair<std::string, std::string>> w;
                        for (const auto& x : r.warnings) w.emplace_back(x.code, x.message);
                        out->warnings.push_back(std::move(w));
                        if (jsonl)
                            out->rows.push_back(io::sweep_case_line(out->study, out->definition, r));
                        else if (csv_rows)
                            out->rows.push_back(io::sweep_csv_row(out->study, out->definition, r));
                    });
            } catch (const Interrupted&) {
                if (pending) throw std::move(*pending);
                throw;
            }
            const auto n = py::ssize_t(index.size());
            py::dict& a = out->arrays;
            a["index"] = owned_array(std::move(index), {n});
            a["speed"] = owned_array(std::move(speed), {n});
            a["axis_values"] = owned_array(std::move(axis_values), {n, py::ssize_t(naxes)});
            a["max_real_part"] = owned_array(std::move(max_re), {n});
            a["stable"] = owned_array(std::move(stable), {n}).attr("astype")("bool");
            a["checked"] = owned_array(std::move(checked), {n}).attr("astype")("bool");
            a["alignment_rms"] = owned_array(std::move(rms_a), {n, kSpectra});
            a["crosslevel_rms"] = owned_array(std::move(rms_c), {n, kSpectra});
            a["alignment_cutoff_share"] = owned_array(std::move(cut_a), {n, kSpectra});
            a["crosslevel_cutoff_share"] = owned_array(std::move(cut_c), {n, kSpectra});
            if (out->study.ride) {
                const std::vector<py::ssize_t> shape{n, py::ssize_t(npoints), kExtendedInputs};
                a["ride_points"] = py::cast(point_names);
                a["ride_acceleration_rms"] = owned_array(std::move(ride_acc), shape);
                a["ride_sperling_wz"] = owned_array(std::move(ride_wz), shape);
                a["ride_iso2631_wd_rms"] = owned_array(std::move(ride_aw), shape);
                a["ride_sperling_band_complete"] =
                    owned_array(std::move(ride_wz_complete), shape).attr("astype")("bool");
                a["ride_iso2631_band_complete"] =
                    owned_array(std::move(ride_aw_complete), shape).attr("astype")("bool");
            }
            return out;
        },
        py::arg("study"), py::arg("shard") = py::none(), py::kw_only(), py::arg("threads") = 0,
        py::arg("csv_rows") = false, py::arg("jsonl") = false,
        "Runs the study's sweep (its config's \"sweep\"), or the shard (index, count) of it "
        "(cases with case % count == index; the CLI's --shard K/N is (K-1, N)), on `threads` "
        "threads (0 = all cores), GIL released. csv_rows=True keeps each case's summary.csv "
        "row (jsonl=True: its cases.jsonl line instead), rendered by the I/O library as "
        "fr9dof sweep writes them. Arrays: index (cases,) uint64, speed (cases,) [m/s], "
        "axis_values (cases, axes) [factor or SI], stable/checked (cases,) bool, "
        "max_real_part (cases,) [1/s], alignment_rms/crosslevel_rms and *_cutoff_share "
        "(cases, 16) [SI]. With a \"ride\" object in the config also ride_points (names), "
        "ride_acceleration_rms [m/s^2], ride_sperling_wz [-], ride_iso2631_wd_rms [m/s^2] "
        "(cases, points, 3: alignment, crosslevel, combined; NaN for a failed case) and "
        "ride_sperling_band_complete / ride_iso2631_band_complete (same shape, bool).");
}

}  // namespace fr9dof::python
