// fr9dof.Study (fr9dof/io/study.hpp): a config's car, track, speeds, grid and sweep, read and
// written in its unit system and checked, located as a config's problems are, before it is
// computed; fr9dof.load and fr9dof.loads (fr9dof/io/config.hpp).
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

[[noreturn]] void input_error(const std::string& where, const std::string& message) {
    throw io::IoErrors({io::IoError(io::data_error, where, message)});
}

const io::ParameterLeaf& leaf_of(const std::string& path) {
    const io::ParameterLeaf* leaf = io::find_parameter(path);
    if (leaf == nullptr)
        input_error(path, "unknown parameter \"" + path +
                              "\" (the JSON pointers of a config, e.g. /car_body/mass; "
                              "fr9dof.parameters() lists them)");
    return *leaf;
}

void study_type_error(py::handle h) {
    std::string message = "study: expected a fr9dof.Study, got " + describe(h);
    if (py::isinstance<py::str>(h) || py::hasattr(h, "__fspath__"))
        message += ": fr9dof.load(" + std::string(py::repr(h)) + ") reads a config or a deck";
    else
        message += ": fr9dof.load(path) reads a config or a deck, fr9dof.loads(text) a config's text";
    throw py::type_error(message);
}

void argument_type_error(const char* name, const char* expected, py::handle got) {
    throw py::type_error(std::string(name) + ": expected " + expected + ", got " + describe(got));
}

std::string source_name(const io::Study& s) {
    return s.source.empty() ? std::string("<study>") : s.source.string();
}

void check_study(const io::Study& s, const std::vector<double>& speeds_si,
                 const std::vector<double>& f_hz, const char* speeds_argument, bool grid_argument) {
    const std::string src = source_name(s);
    const std::string speeds_at =
        speeds_argument != nullptr ? "argument " + std::string(speeds_argument) : src + ": /speeds";
    const bool one_speed = speeds_argument != nullptr && std::string_view(speeds_argument) == "speed";
    const auto speed_at = [&](std::size_t i) {
        if (one_speed) return speeds_at;
        return speeds_argument != nullptr ? speeds_at + "[" + std::to_string(i) + "]"
                                          : speeds_at + "/" + std::to_string(i);
    };
    const std::string grid_at = grid_argument ? std::string("argument grid") : src + ": /frequency_grid";
    // The car's and the track's problems located as a config's (the input wing's one path).
    std::vector<io::IoError> errors = io::parameter_errors(s, src);
    const std::string unit(unit_label(Dimension::speed, s.unit_system));
    if (speeds_si.empty()) errors.emplace_back(io::data_error, speeds_at, "no speed to compute");
    if (speeds_si.size() > io::kMaxSpeeds)
        errors.emplace_back(io::data_error, speeds_at,
                            std::to_string(speeds_si.size()) + " speeds, more than the limit of " +
                                std::to_string(io::kMaxSpeeds));
    for (std::size_t i = 0; i < speeds_si.size() && i <= io::kMaxSpeeds; ++i) {
        if (!(std::isfinite(speeds_si[i]) && speeds_si[i] > 0)) {
            errors.emplace_back(io::data_error, speed_at(i),
                                "value " + io::format_number(from_si(speeds_si[i], Dimension::speed, s.unit_system)) +
                                    " " + unit + " must be > 0");
        } else if (auto m = io::check_speed_range(speeds_si[i], s.unit_system); !m.empty()) {
            // The CLI's rule (1e9 ft/s is no speed of a freight car; the eigenvalue problem
            // and the band at such speeds are meaningless).
            errors.emplace_back(io::data_error, speed_at(i), m);
        }
    }
    if (f_hz.size() > io::kMaxGridPoints)
        errors.emplace_back(io::data_error, grid_at,
                            std::to_string(f_hz.size()) + " frequencies, more than the limit of " +
                                std::to_string(io::kMaxGridPoints) + " of a config");
    try {
        validate_grid(f_hz);
    } catch (const InvalidParameter& e) {
        for (const auto& p : e.problems()) {
            // validate_grid names a point "frequency_grid/K": the argument's grid[K].
            const std::string prefix = "frequency_grid/";
            if (grid_argument && p.field.compare(0, prefix.size(), prefix) == 0)
                errors.emplace_back(io::data_error, grid_at + "[" + p.field.substr(prefix.size()) + "]",
                                    "value " + io::format_number(p.value) + " Hz " + p.rule);
            else
                errors.emplace_back(io::data_error, grid_at,
                                    p.field + ": value " + io::format_number(p.value) + " Hz " + p.rule);
        }
    } catch (const Error& e) {
        errors.emplace_back(io::data_error, grid_at, e.what());
    }
    if (errors.empty()) {
        const std::string limit = io::check_evaluation_count(speeds_si.size(), f_hz.size());
        if (!limit.empty()) errors.emplace_back(io::data_error, src, limit);
    }
    if (!errors.empty()) throw io::IoErrors(std::move(errors));
}

std::vector<double> speeds_si_of(const io::Study& s, const std::optional<py::object>& speeds) {
    if (!speeds || speeds->is_none()) return s.speeds;
    std::vector<double> v =
        array_to_vector(*speeds, "speeds", std::string(unit_label(Dimension::speed, s.unit_system)));
    for (double& x : v) x = to_si(x, Dimension::speed, s.unit_system);
    return v;
}

std::vector<double> grid_of(const io::Study& s, const std::optional<py::object>& grid) {
    if (!grid || grid->is_none()) return s.f_hz;
    return array_to_vector(*grid, "grid", "Hz");
}

Formulation formulation_arg(const std::string& name) {
    // The library's one parser, exact as a config's "formulation" (no case folding).
    if (const auto f = formulation_from_string(name)) return *f;
    throw py::value_error("formulation \"" + name + "\": expected \"fr9dof\" or \"corrected\"");
}

AnalysisOptions analysis_options(const io::Study& s, const std::optional<std::string>& formulation) {
    AnalysisOptions a = s.analysis;
    if (formulation) {
        formulation_arg(*formulation);  // refused here as a ValueError, in Python's words
        a.model = io::model_options_with_override(s, *formulation);
    }
    return a;
}

AnalysisOptions analysis_options(const io::Study& s, const FormulationArg& formulation) {
    return analysis_options(s, formulation ? std::optional<std::string>(**formulation) : std::nullopt);
}

namespace {

FR9DOF_PY_ARG(CarTag, "car", "a dict {JSON pointer: value} or None");
FR9DOF_PY_ARG(TrackTag, "track", "a dict {JSON pointer: value} or None");
FR9DOF_PY_ARG(UnitSystemTag, "unit_system", "\"SI\" or \"US\" (str)");
FR9DOF_PY_ARG(LabelTag, "label", "a str");
FR9DOF_PY_ARG(PathTag, "path", "a JSON pointer (str) such as '/car_body/mass' (fr9dof.parameters())");
FR9DOF_PY_ARG(CheckStabilityTag, "check_stability", "True or False");
FR9DOF_PY_ARG(MemoTag, "memo", "a dict");
FR9DOF_PY_ARG(TextTag, "text", "a str (a config's or a deck's text)");
FR9DOF_PY_ARG(NameTag, "name", "a str (the file name for messages)");
FR9DOF_PY_ARG(KindTag, "kind", "\"json\" or \"deck\" (str)");
using DictArg = std::optional<py::dict>;

}  // namespace

/// `path` of fr9dof.load: a str or an os.PathLike (pathlib.Path) naming a file.
struct FilePathArg {
    std::string path;
};

}  // namespace fr9dof::python

namespace pybind11::detail {
template <>
struct type_caster<fr9dof::python::FilePathArg> {
    PYBIND11_TYPE_CASTER(fr9dof::python::FilePathArg, const_name("Union[str, os.PathLike]"));
    bool load(handle src, bool /*convert*/) {
        object text = reinterpret_borrow<object>(src);
        if (!isinstance<str>(src) && hasattr(src, "__fspath__"))
            text = module_::import("os").attr("fspath")(src);
        if (!isinstance<str>(text))
            fr9dof::python::argument_type_error(
                "path", "a str or an os.PathLike (pathlib.Path) naming a config or a deck", src);
        value.path = text.cast<std::string>();
        return true;
    }
};
}  // namespace pybind11::detail

namespace fr9dof::python {
namespace {

io::Study new_study(const std::optional<Arg<py::dict, CarTag>>& car_arg,
                    const std::optional<Arg<py::dict, TrackTag>>& track_arg,
                    const Arg<std::string, UnitSystemTag>& unit_system,
                    const std::optional<py::object>& speeds, const std::optional<py::object>& grid,
                    const Arg<std::string, FormulationTag>& formulation,
                    const Arg<std::string, LabelTag>& label) {
    const DictArg car = car_arg ? DictArg(**car_arg) : std::nullopt;
    const DictArg track = track_arg ? DictArg(**track_arg) : std::nullopt;
    io::Study s;
    s.source_kind = "python";
    s.label = *label;
    s.unit_system = parse_unit_system(*unit_system);
    s.vehicle = sample_hopper_car();
    s.track = TrackSpectra(sample_track());
    s.analysis.model = ModelOptions::for_formulation(formulation_arg(*formulation));
    for (const auto* d : {&car, &track}) {
        if (!*d) continue;
        for (auto item : **d) {
            if (!py::isinstance<py::str>(item.first))
                throw py::type_error(std::string(d == &car ? "car" : "track") +
                                     ": expected JSON pointers (str) as keys, got " +
                                     describe(item.first));
            const std::string path = py::str(item.first);
            const io::ParameterLeaf& leaf = leaf_of(path);
            if ((d == &car) != (leaf.vehicle != nullptr))
                input_error(path, d == &car ? "a track parameter in car=" : "a car parameter in track=");
            const double value = number_arg(item.second, (d == &car ? "car[" : "track[") +
                                                             std::string(py::repr(item.first)) + "]",
                                            std::string(unit_label(leaf.dimension, s.unit_system)));
            leaf.set(s, to_si(value, leaf.dimension, s.unit_system));
        }
    }
    s.speeds = (speeds && !speeds->is_none()) ? speeds_si_of(s, speeds)
                                              : std::vector<double>{40.0 * us::foot_m};
    if (grid && !grid->is_none()) {
        s.f_hz = array_to_vector(*grid, "grid", "Hz");
        s.grid.kind = "list";
    } else {
        s.f_hz = fr9dof_grid(s.grid.fstart_hz, s.grid.points_per_decade, s.grid.fstop_hz);
    }
    check_study(s, s.speeds, s.f_hz);
    return s;
}

}  // namespace

void bind_study(py::module_& m) {
    py::class_<io::Study> study(m, "Study",
                                "A study: car, track, speeds, grid, formulation and an optional "
                                "sweep. Values are kept in SI; get/set/speeds use the study's unit "
                                "system. Picklable (as its JSON config).");
    study
        .def(py::init(&new_study), py::arg("car") = py::none(), py::arg("track") = py::none(),
             py::kw_only(), py::arg("unit_system") = "SI", py::arg("speeds") = py::none(),
             py::arg("grid") = py::none(), py::arg("formulation") = "corrected",
             py::arg("label") = "",
             "A study from dicts {JSON pointer: value} in `unit_system` (missing parameters "
             "are the sample car's and track's), speeds in `unit_system` (default 40 ft/s), "
             "grid [Hz] (default FR9DOF's 0.1-20 Hz, 40 per decade). Raises InputError.")
        .def_property_readonly("source", [](const io::Study& s) { return s.source.string(); })
        .def_property_readonly("source_kind", [](const io::Study& s) { return s.source_kind; })
        .def_property(
            "label", [](const io::Study& s) { return s.label; },
            [](io::Study& s, const Arg<std::string, LabelTag>& label) { s.label = *label; },
            "The study's label (the config's \"label\"; the report's title).")
        .def_property(
            "unit_system", [](const io::Study& s) { return std::string(to_string(s.unit_system)); },
            [](io::Study& s, const Arg<std::string, UnitSystemTag>& u) { s.unit_system = parse_unit_system(*u); },
            "'US' or 'SI': the units of get/set/speeds and of the CLI outputs. Setting it "
            "converts nothing stored (values are SI), only how they are read and written.")
        .def(
            "unit", [](const io::Study& s, const Arg<std::string, PathTag>& path_arg) {
                const std::string& path = *path_arg;
                return std::string(unit_label(leaf_of(path).dimension, s.unit_system));
            },
            py::arg("path"), "Unit label of a parameter in the study's unit system ('-' dimensionless).")
        .def(
            "get", [](const io::Study& s, const Arg<std::string, PathTag>& path_arg) {
                const std::string& path = *path_arg;
                const auto& leaf = leaf_of(path);
                return from_si(leaf.get(s), leaf.dimension, s.unit_system);
            },
            py::arg("path"), "The value of a parameter (JSON pointer, e.g. '/car_body/mass') in study units.")
        .def(
            "set", [](io::Study& s, const Arg<std::string, PathTag>& path_arg, py::object value) {
                const std::string& path = *path_arg;
                const auto& leaf = leaf_of(path);
                const double v = number_arg(value, "value of " + path,
                                            std::string(unit_label(leaf.dimension, s.unit_system)));
                leaf.set(s, to_si(v, leaf.dimension, s.unit_system));
            },
            py::arg("path"), py::arg("value"),
            "Sets a parameter in study units; checked when the study is computed (InputError).")
        .def(
            "parameters",
            [](const io::Study& s) { return params_dict(&s.vehicle, &s.track.constants, s.unit_system); },
            "Every parameter as {JSON pointer: value} in study units.")
        .def_property(
            "speeds",
            [](const io::Study& s) {
                std::vector<double> v;
                for (double x : s.speeds) v.push_back(from_si(x, Dimension::speed, s.unit_system));
                return owned_array(std::move(v), {py::ssize_t(s.speeds.size())});
            },
            [](io::Study& s, py::object v) { s.speeds = speeds_si_of(s, v); },
            "Speeds of the study [ft/s or m/s: study units] (a new array; assign to change).")
        .def_property(
            "f_hz",
            [](const io::Study& s) {
                std::vector<double> f = s.f_hz;
                return owned_array(std::move(f), {py::ssize_t(s.f_hz.size())});
            },
            [](io::Study& s, py::object v) {
                std::vector<double> f = array_to_vector(v, "f_hz", "Hz");
                validate_grid(f);
                if (f.size() > io::kMaxGridPoints)
                    input_error(source_name(s) + ": /frequency_grid",
                                std::to_string(f.size()) + " frequencies, more than the limit of " +
                                    std::to_string(io::kMaxGridPoints) + " of a config");
                s.f_hz = std::move(f);
                s.grid.kind = "list";
            },
            "The frequency grid [Hz] (a new array, like speeds; assign a strictly increasing "
            "sequence to change it).")
        .def_property(
            "formulation",
            [](const io::Study& s) { return std::string(to_string(s.analysis.model.formulation())); },
            [](io::Study& s, const Arg<std::string, FormulationTag>& f) {
                s.analysis = analysis_options(s, std::optional<std::string>(*f));
            },
            "'fr9dof' or 'corrected'; setting it takes that formulation's corrections.")
        .def_property(
            "check_stability", [](const io::Study& s) { return s.analysis.check_stability; },
            [](io::Study& s, const Arg<bool, CheckStabilityTag>& b) { s.analysis.check_stability = *b; },
            "Run the eigenvalue guard at each speed (SpeedResult.stable is None when off).")
        .def_property_readonly("has_sweep", [](const io::Study& s) { return s.sweep.has_value(); })
        .def_property_readonly(
            "sweep_cases",
            [](const io::Study& s) -> std::optional<std::size_t> {
                if (!s.sweep) return std::nullopt;
                return case_count(s.sweep->definition);
            },
            "Number of cases of the config's sweep, or None.")
        .def_property_readonly("warnings", [](const io::Study& s) { return s.warnings; },
                               "Located warnings of the input (as the CLI prints them).")
        .def(
            "validate",
            [](const io::Study& s) { check_study(s, s.speeds, s.f_hz); },
            "Raises InputError listing every problem of the car, track, speeds and grid.")
        .def("to_config", &io::write_config, "The study as a JSON config (text) in its unit system.")
        .def("copy", [](const io::Study& s) { return io::Study(s); })
        .def("__copy__", [](const io::Study& s) { return io::Study(s); })
        .def("__deepcopy__", [](const io::Study& s, const Arg<py::dict, MemoTag>&) { return io::Study(s); },
             py::arg("memo"))
        .def("__repr__",
             [](const io::Study& s) {
                 return "<fr9dof.Study " + source_name(s) + " (" + std::string(to_string(s.unit_system)) +
                        ", " + std::to_string(s.speeds.size()) + " speeds, " +
                        std::to_string(s.f_hz.size()) + " frequencies)>";
             })
        .def(py::pickle(
            [](const io::Study& s) {
                // The config writes tables inline: the files they came from travel apart, so
                // that a pickled study's sweep outputs name them as the original's do.
                return py::make_tuple(io::write_config(s), s.source.string(), s.source_kind,
                                      s.alignment_table_file, s.crosslevel_table_file);
            },
            [](py::tuple t) {
                io::Study s = io::parse_config(t[0].cast<std::string>(), t[1].cast<std::string>());
                s.source = t[1].cast<std::string>();
                s.source_kind = t[2].cast<std::string>();
                if (t.size() >= 5) {
                    s.alignment_table_file = t[3].cast<std::string>();
                    s.crosslevel_table_file = t[4].cast<std::string>();
                }
                return s;
            }));

    m.def(
        "load",
        [](const FilePathArg& path) {
            py::gil_scoped_release release;
            return io::load_study(path.path);
        },
        py::arg("path"),
        "Reads a JSON config (.json) or an FR9DOF deck (any other name) through the I/O "
        "library. Raises NoInputError (missing file) or InputError (every problem, located).");
    m.def(
        "loads",
        [](const Arg<std::string, TextTag>& text_arg, const Arg<std::string, NameTag>& name_arg,
           const Arg<std::string, KindTag>& kind_arg) {
            const std::string& text = *text_arg;
            const std::string& name = *name_arg;
            const std::string& kind = *kind_arg;
            if (kind != "json" && kind != "deck")
                throw py::value_error("kind \"" + kind + "\": expected \"json\" or \"deck\"");
            // A text is a config or a deck whole: a NUL and what follows it are not (a
            // reader that stops at the NUL would take a truncated or padded file as good).
            if (const auto nul = text.find('\0'); nul != std::string::npos) {
                std::size_t line = 1, col = 1;
                for (std::size_t i = 0; i < nul; ++i) {
                    if (text[i] == '\n') {
                        ++line;
                        col = 1;
                    } else {
                        ++col;
                    }
                }
                input_error(name + ":" + std::to_string(line) + ":" + std::to_string(col),
                            "a NUL character (byte 0) in the text: a config or deck is text, "
                            "nothing may follow its end");
            }
            io::Study s = io::load_study_from_string(
                text, name, kind == "json" ? io::InputKind::json : io::InputKind::deck);
            s.source = name;
            return s;
        },
        py::arg("text"), py::arg("name") = "<string>", py::arg("kind") = "json",
        "Parses a config or deck from text; `name` is the file name used in messages.");
}

}  // namespace fr9dof::python
