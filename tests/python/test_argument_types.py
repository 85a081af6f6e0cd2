# Every argument of every function, method and property setter of the module, given a value of
# the wrong type, raises the module's TypeError naming that argument and what it takes
# ("formulation: expected \"fr9dof\" or \"corrected\" (str), got int 3"), as the CLI names an
# option and its rule: never pybind11's "incompatible function arguments" listing. The table
# below has one wrong call per argument; test_every_argument_is_in_the_table reads the
# module's own signatures (pybind11's signature lines, inspect.signature for the functions
# written in Python) so that an argument added later without a check fails here.
import inspect
import pathlib
import re

import numpy as np
import pytest

import fr9dof

# Not a user's call: pickle's protocol, and the exception classes' constructors (the
# module raises them; their arguments are documented as the message's parts).
EXEMPT = {"Study.__setstate__", "InputError.__init__", "SingularSystemError.__init__"}


@pytest.fixture(scope="module")
def study(examples):
    return fr9dof.load(str(examples / "hopper.json"))


@pytest.fixture(scope="module")
def sweep_study(examples):
    return fr9dof.load(str(examples / "hopper-sweep.json"))


@pytest.fixture(scope="module")
def result(study):
    return fr9dof.analyse(study)[0]


@pytest.fixture(scope="module")
def critical(study):
    return fr9dof.critical_speed(study, 20, 400, steps=8)


@pytest.fixture(scope="module")
def cases(sweep_study):
    return {"study": sweep_study, "result": fr9dof.sweep(sweep_study, shard=(0, sweep_study.sweep_cases))}


@pytest.fixture
def table(study, sweep_study, result, critical, cases):
    return wrong_calls(study, sweep_study, result, critical, cases["result"])


def wrong_calls(study, sweep_study, result, critical, sweep_result):
    """{'function.argument': (call, the whole message as a regular expression)}: one wrong
    type per argument."""
    s, r, c = study, result, critical
    a = r.alignment
    formulation = r'formulation: expected "fr9dof" or "corrected" \(str\), got int 3$'
    threads = r"threads: expected an int >= 0 \(0: every CPU\), got "
    boolean = r": expected True or False, got "
    table = {
        "analyse.study": (lambda: fr9dof.analyse("hopper.json"), r"study: expected a fr9dof.Study, got str"),
        "analyse.speeds": (lambda: fr9dof.analyse(s, speeds="40"), r"speeds: expected a number or a sequence"),
        "analyse.grid": (lambda: fr9dof.analyse(s, grid={"a": 1}), r"grid: expected a number or a sequence"),
        "analyse.formulation": (lambda: fr9dof.analyse(s, formulation=3), formulation),
        "analyse.threads": (lambda: fr9dof.analyse(s, threads=2.0), threads + "float 2.0$"),
        "results_json.study": (lambda: fr9dof.results_json(None, [r]), r"study: expected a fr9dof.Study, got NoneType"),
        "results_json.results": (lambda: fr9dof.results_json(s, [1]),
                                 r"results: expected a list of fr9dof.SpeedResult \(fr9dof.analyse\), got list$"),
        "to_pandas.results": (lambda: fr9dof.to_pandas(3),
                              r"results: expected a list of fr9dof.SpeedResult \(fr9dof.analyse\), got int 3$"),
        "to_xarray.results": (lambda: fr9dof.to_xarray([r, "x"]),
                              r"results\[1\]: expected a fr9dof.SpeedResult, got str 'x'$"),
        "modes.study": (lambda: fr9dof.modes(3, 40), r"study: expected a fr9dof.Study, got int 3"),
        "modes.speed": (lambda: fr9dof.modes(s, "40"), r"speed: expected a number \[ft/s\], got str '40'$"),
        "modes.formulation": (lambda: fr9dof.modes(s, 40, formulation=3), formulation),
        "modes_json.study": (lambda: fr9dof.modes_json([], []), r"study: expected a fr9dof.Study, got list"),
        "modes_json.modes": (lambda: fr9dof.modes_json(s, 3), r"modes: expected a list of fr9dof.Modes \(fr9dof.modes\), got int 3$"),
        "modes_json.formulation": (lambda: fr9dof.modes_json(s, [], formulation=3), formulation),
        "critical_speed.study": (lambda: fr9dof.critical_speed(1.5, 20, 400), r"study: expected a fr9dof.Study, got float 1.5"),
        "critical_speed.v_from": (lambda: fr9dof.critical_speed(s, "20", 400), r"v_from: expected a number \[ft/s\], got str '20'$"),
        "critical_speed.v_to": (lambda: fr9dof.critical_speed(s, 20, None), r"v_to: expected a number \[ft/s\], got NoneType$"),
        "critical_speed.tolerance": (lambda: fr9dof.critical_speed(s, 20, 400, True),
                                     r"tolerance: expected a number \[ft/s\], got bool True$"),
        "critical_speed.steps": (lambda: fr9dof.critical_speed(s, 20, 400, steps=10.5), r"steps: expected an int, got float 10.5$"),
        "critical_speed.formulation": (lambda: fr9dof.critical_speed(s, 20, 400, formulation=3), formulation),
        "critical_speed_json.study": (lambda: fr9dof.critical_speed_json("x", c, 20, 400), r"study: expected a fr9dof.Study, got str 'x'"),
        "critical_speed_json.result": (lambda: fr9dof.critical_speed_json(s, r, 20, 400),
                                       r"result: expected a fr9dof.CriticalSpeed \(fr9dof.critical_speed\), got SpeedResult$"),
        "critical_speed_json.v_from": (lambda: fr9dof.critical_speed_json(s, c, "20", 400), r"v_from: expected a number \[ft/s\], got str"),
        "critical_speed_json.v_to": (lambda: fr9dof.critical_speed_json(s, c, 20, [400]), r"v_to: expected a number \[ft/s\], got list$"),
        "critical_speed_json.tolerance": (lambda: fr9dof.critical_speed_json(s, c, 20, 400, "0.01"),
                                          r"tolerance: expected a number \[ft/s\], got str '0.01'$"),
        "critical_speed_json.steps": (lambda: fr9dof.critical_speed_json(s, c, 20, 400, steps=8.0),
                                      r"steps: expected an int \(the coarse scan's speeds\), got float 8.0$"),
        "critical_speed_json.loci": (lambda: fr9dof.critical_speed_json(s, c, 20, 400, loci=1), "loci" + boolean + "int 1$"),
        "critical_speed_json.formulation": (lambda: fr9dof.critical_speed_json(s, c, 20, 400, formulation=3), formulation),
        "sweep.study": (lambda: fr9dof.sweep(pathlib.Path("x.json")), r"study: expected a fr9dof.Study, got PosixPath"),
        "sweep.shard": (lambda: fr9dof.sweep(sweep_study, shard=1), r"shard: expected a tuple \(index, count\) of ints or None, got int 1$"),
        "sweep.threads": (lambda: fr9dof.sweep(sweep_study, threads=-1), threads + "int -1$"),
        "sweep.csv_rows": (lambda: fr9dof.sweep(sweep_study, csv_rows="yes"), "csv_rows" + boolean + "str 'yes'$"),
        "sweep.jsonl": (lambda: fr9dof.sweep(sweep_study, jsonl=None), "jsonl" + boolean + "NoneType$"),
        "optimize.study": (lambda: fr9dof.optimize({}), r"study: expected a fr9dof.Study, got dict"),
        "optimize.max_evaluations": (lambda: fr9dof.optimize(s, max_evaluations=10.0),
                                     r"max_evaluations: expected an int or None .*, got float 10.0$"),
        "sensitivity.study": (lambda: fr9dof.sensitivity(b"x"), r"study: expected a fr9dof.Study, got bytes"),
        "sensitivity.speeds": (lambda: fr9dof.sensitivity(s, speeds=["40"]), r"speeds\[0\]: expected a number \[ft/s\], got str '40'$"),
        "sensitivity.parameters": (lambda: fr9dof.sensitivity(s, parameters="/car_body/mass"),
                                   r"parameters: expected a list of the config's parameter paths \(str\), .*got str '/car_body/mass'$"),
        "sensitivity.critical_from": (lambda: fr9dof.sensitivity(s, critical_from="1"), r"critical_from: expected a number \[ft/s\], got str '1'$"),
        "sensitivity.critical_to": (lambda: fr9dof.sensitivity(s, critical_to=False), r"critical_to: expected a number \[ft/s\], got bool False$"),
        "sensitivity.formulation": (lambda: fr9dof.sensitivity(s, formulation=3), formulation),
        "load.path": (lambda: fr9dof.load(3), r"path: expected a str or an os.PathLike \(pathlib.Path\) naming a config or a deck, got int 3$"),
        "loads.text": (lambda: fr9dof.loads(b"{}"), r"text: expected a str \(a config's or a deck's text\), got bytes$"),
        "loads.name": (lambda: fr9dof.loads("{}", name=None), r"name: expected a str \(the file name for messages\), got NoneType$"),
        "loads.kind": (lambda: fr9dof.loads("{}", kind=1), r'kind: expected "json" or "deck" \(str\), got int 1$'),
        "rms_units.input": (lambda: fr9dof.rms_units(0), r'input: expected "alignment" or "crosslevel" \(str\), got int 0$'),
        "rms_units.units": (lambda: fr9dof.rms_units("alignment", 1), r'units: expected "SI", "US" or a Study, got int'),
        "from_si_factors.input": (lambda: fr9dof.from_si_factors(None, "SI"), r'input: expected "alignment" or "crosslevel" \(str\), got NoneType$'),
        "from_si_factors.units": (lambda: fr9dof.from_si_factors("alignment", None), r'units: expected "SI", "US" or a Study, got NoneType'),
        "sample_car.units": (lambda: fr9dof.sample_car(2), r'units: expected "SI", "US" or a Study, got int'),
        "sample_track.units": (lambda: fr9dof.sample_track([]), r'units: expected "SI", "US" or a Study, got list'),
        "fr9dof_grid.fstart_hz": (lambda: fr9dof.fr9dof_grid("0.1"), r"fstart_hz: expected a number \[Hz\], got str '0.1'$"),
        "fr9dof_grid.points_per_decade": (lambda: fr9dof.fr9dof_grid(points_per_decade=40.0),
                                          r"points_per_decade: expected an int \(points per decade of frequency\), got float 40.0$"),
        "fr9dof_grid.fstop_hz": (lambda: fr9dof.fr9dof_grid(fstop_hz=None), r"fstop_hz: expected a number \[Hz\], got NoneType$"),
        "Study.__init__.car": (lambda: fr9dof.Study(car=[("/car_body/mass", 1)]), r"car: expected a dict \{JSON pointer: value\} or None, got list$"),
        "Study.__init__.track": (lambda: fr9dof.Study(track="x"), r"track: expected a dict \{JSON pointer: value\} or None, got str 'x'$"),
        "Study.__init__.unit_system": (lambda: fr9dof.Study(unit_system=1), r'unit_system: expected "SI" or "US" \(str\), got int 1$'),
        "Study.__init__.speeds": (lambda: fr9dof.Study(speeds="40"), r"speeds: expected a number or a sequence of numbers \[m/s\], got str"),
        "Study.__init__.grid": (lambda: fr9dof.Study(grid=[1, "2"]), r"grid\[1\]: expected a number \[Hz\], got str '2'$"),
        "Study.__init__.formulation": (lambda: fr9dof.Study(formulation=3), formulation),
        "Study.__init__.label": (lambda: fr9dof.Study(label=7), r"label: expected a str, got int 7$"),
        "Study.__deepcopy__.memo": (lambda: s.__deepcopy__(3), r"memo: expected a dict, got int 3$"),
        "Study.unit.path": (lambda: s.unit(3), r"path: expected a JSON pointer \(str\) such as '/car_body/mass'"),
        "Study.get.path": (lambda: s.get(["/car_body/mass"]), r"path: expected a JSON pointer \(str\) .*got list$"),
        "Study.set.path": (lambda: s.copy().set(1, 2.0), r"path: expected a JSON pointer \(str\) .*got int 1$"),
        "Study.set.value": (lambda: s.copy().set("/car_body/mass", "1102"), r"value of /car_body/mass: expected a number \[slug\], got str"),
        "Study.label": (lambda: setattr(s.copy(), "label", 3), r"label: expected a str, got int 3$"),
        "Study.unit_system": (lambda: setattr(s.copy(), "unit_system", None), r'unit_system: expected "SI" or "US" \(str\), got NoneType$'),
        "Study.formulation": (lambda: setattr(s.copy(), "formulation", 3), formulation),
        "Study.check_stability": (lambda: setattr(s.copy(), "check_stability", 0), "check_stability" + boolean + "int 0$"),
        "Study.speeds": (lambda: setattr(s.copy(), "speeds", "40"), r"speeds: expected a number or a sequence of numbers \[ft/s\]"),
        "Study.f_hz": (lambda: setattr(s.copy(), "f_hz", [1, None]), r"f_hz\[1\]: expected a number \[Hz\], got NoneType$"),
        "Response.rms_of.quantity": (lambda: a.rms_of(0), r"quantity: expected a quantity name \(str\) of fr9dof.quantities"),
        "Response.psd_of.quantity": (lambda: a.psd_of(None), r"quantity: expected a quantity name \(str\) .*got NoneType$"),
        "Response.rms_in.units": (lambda: a.rms_in(3), r'units: expected "SI", "US" or a Study, got int'),
        "Response.psd_in.units": (lambda: a.psd_in(None), r'units: expected "SI", "US" or a Study, got NoneType'),
        "Response.transfer_in.units": (lambda: a.transfer_in(1.0), r'units: expected "SI", "US" or a Study, got float'),
        "Response.units.units": (lambda: a.units(3), r'units: expected "SI", "US" or a Study, got int'),
        "SpeedResult.speed_in.units": (lambda: r.speed_in(True), r'units: expected "SI", "US" or a Study, got bool'),
        # Python's attribute syntax always passes a str: only a direct call can pass another
        "SweepResult.__getattr__.name": (lambda: type(sweep_result).__getattr__(sweep_result, 3),
                                         r"name: expected an attribute name \(str\), got int 3$"),
    }
    return table


def signature_arguments(obj):
    """Argument names of a pybind11 function (its signature line) or a Python one."""
    if inspect.isfunction(obj):
        return [p for p in inspect.signature(obj).parameters if p != "self"]
    line = obj.__doc__.splitlines()[0]
    inner = line[line.index("(") + 1:line.rindex(")")]
    names, depth, cur = [], 0, ""
    for ch in inner + ",":
        depth += ch in "([{"
        depth -= ch in ")]}"
        if ch == "," and depth == 0:
            name = cur.split(":")[0].split("=")[0].strip()
            if name and name not in ("self", "*"):
                names.append(name)
            cur = ""
        else:
            cur += ch
    return names


def module_arguments():
    """{'function.argument'} of every public function, method and property setter."""
    out = set()
    for name in dir(fr9dof):
        obj = getattr(fr9dof, name)
        if name.startswith("_"):
            continue
        if isinstance(obj, type):
            for member, v in vars(obj).items():
                qual = f"{name}.{member}"
                if qual in EXEMPT or (member.startswith("__") and member not in (
                        "__init__", "__getattr__", "__deepcopy__", "__setstate__")):
                    continue
                if isinstance(v, property):
                    if v.fset is not None:
                        out.add(qual)  # the value assigned (arg1 of the setter)
                    continue
                if callable(v) and (inspect.isfunction(v) or v.__doc__):
                    if member == "__init__" and "type(self)" in (v.__doc__ or ""):
                        continue  # not constructible from Python: no arguments
                    out.update(f"{qual}.{a}" for a in signature_arguments(v))
        elif callable(obj):
            out.update(f"{name}.{a}" for a in signature_arguments(obj))
    return out


def test_every_argument_is_in_the_table(table):
    arguments = module_arguments()
    assert len(arguments) >= 60  # the module's 60-odd arguments were found
    missing = sorted(arguments - set(table))
    assert not missing, f"arguments without a wrong-type case here: {missing}"
    stale = sorted(set(table) - arguments)
    assert not stale, f"cases for arguments the module does not have: {stale}"


def test_every_argument_refuses_a_wrong_type_in_the_modules_words(table):
    checked = 0
    for key, (call, message) in table.items():
        with pytest.raises(TypeError) as e:
            call()
        text = str(e.value)
        assert "incompatible" not in text, f"{key}: pybind11's listing: {text}"
        assert len(text.splitlines()) == 1, f"{key}: {text}"
        assert re.match(message, text), f"{key}: {text!r} does not match {message!r}"
        checked += 1
    assert checked == len(table) >= 60


def test_right_types_still_pass(study, result, cases):
    # what the checks must not refuse: NumPy integers and floats, a Path, a list for shard
    assert fr9dof.analyse(study, speeds=[np.float64(40)], threads=np.int64(1))[0].speed == 40
    assert fr9dof.load(pathlib.Path(study.source)).source == study.source
    assert fr9dof.fr9dof_grid(np.float32(0.1), np.int64(10), 1)[0] == pytest.approx(0.1, rel=1e-7)
    assert result.alignment.rms_of("front_truck_lateral") == result.alignment.rms[0]
    sw = cases["study"]
    assert fr9dof.sweep(sw, shard=[1, sw.sweep_cases], threads=np.uint8(1)).cases_run == 1
    assert cases["result"].speed.shape == (1,)
    st = study.copy()
    st.check_stability = np.bool_(False)
    assert st.check_stability is False
