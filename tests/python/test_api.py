# The Python module against the CLI of the same build: the same numbers (to 1e-12 relative,
# the reference being the CLI's own outputs), the documented shapes, dtypes and units, and
# errors raised as located exceptions.
import json
import math
import pickle

import numpy as np
import pytest

import fr9dof

REL = 1e-12


def cli_results(run_cli, config, tmp_path):
    out = tmp_path / "run"
    run_cli("run", config, "-o", out)
    return json.loads((out / "results.json").read_text())


@pytest.mark.parametrize("config", ["hopper.json", "hopper.deck", "hopper_si.json"])
def test_sample_rms_equal_cli_results_json(run_cli, examples, tmp_path, config):
    reference = cli_results(run_cli, examples / config, tmp_path)
    study = fr9dof.load(str(examples / config))
    results = fr9dof.analyse(study)
    assert len(results) == len(reference["runs"]) >= 1
    compared = 0
    for result, run in zip(results, reference["runs"]):
        assert result.speed_in(study) == pytest.approx(run["speed"], rel=REL)
        for name in ("alignment", "crosslevel"):
            rms = getattr(result, name).rms_in(study)
            for column, quantity in enumerate(fr9dof.quantities):
                expected = run[name]["rms"][quantity]
                assert rms[column] == pytest.approx(expected, rel=REL, abs=0), (name, quantity)
                compared += 1
        assert result.stable is run["stable"]
    assert compared == 32 * len(results)


def test_psd_and_transfer_equal_cli(run_cli, examples, tmp_path):
    run = cli_results(run_cli, examples / "hopper.json", tmp_path)["runs"][0]
    study = fr9dof.load(str(examples / "hopper.json"))
    r = fr9dof.analyse(study)[0]
    np.testing.assert_allclose(r.f_hz, run["frequencies_hz"], rtol=REL, atol=0)
    psd = r.alignment.psd_in(study)
    transfer = r.crosslevel.transfer_in(study)
    for c, q in enumerate(fr9dof.quantities):
        np.testing.assert_allclose(psd[:, c], run["alignment"]["psd"][q], rtol=REL, atol=0)
        if c < 15:
            np.testing.assert_allclose(np.abs(transfer[:, c]),
                                       run["crosslevel"]["transfer"][q]["magnitude"],
                                       rtol=REL, atol=0)


def test_published_sample_rms_within_printed_digits(examples):
    # tests/data/reference/rms.csv: front truck lateral 4.060E-03 ft, warp 1.040E-04 rad
    # (FR9DOF formulation, alignment, 40 ft/s) within one unit of the third digit.
    study = fr9dof.load(str(examples / "hopper.json"))
    assert study.formulation == "fr9dof"
    rms = fr9dof.analyse(study)[0].alignment.rms_in("US")
    assert abs(rms[0] - 4.060e-3) <= 0.01e-3
    assert abs(rms[2] - 1.040e-4) <= 0.01e-4


def test_shapes_dtypes_and_views(examples):
    study = fr9dof.load(str(examples / "hopper.json"))
    r = fr9dof.analyse(study, speeds=[30, 40])[1]
    n = len(study.f_hz)
    assert r.f_hz.shape == (n,) and r.f_hz.dtype == np.float64
    for resp in (r.alignment, r.crosslevel):
        assert resp.transfer.shape == (n, 15) and resp.transfer.dtype == np.complex128
        assert resp.psd.shape == (n, 16) and resp.psd.dtype == np.float64
        assert resp.rms.shape == (16,) and resp.cutoff_share.shape == (16,)
        assert not resp.psd.flags.writeable
        assert resp.psd.flags.f_contiguous  # column-major as the library's table
        # SI: the library's table itself (no copy); US: a converted read-only array
        assert resp.psd_in("SI")[0, 0] * fr9dof.from_si_factors(resp.input, "US")[0] ** 2 == \
            pytest.approx(resp.psd[0, 0], rel=REL)
    assert r.mass.shape == (9, 9) and r.mass[0, 0] > 0
    # The study's units (US): 40 ft/s; SI through the helper and the _m_per_s name
    # (40 ft/s = 12.192 m/s exactly)
    assert r.speed == 40 and r.unit_system == "US"
    assert r.speed_in("SI") == pytest.approx(12.192, rel=REL)
    assert r.speed_m_per_s == pytest.approx(12.192, rel=REL)
    # the RMS is the square root of the trapezoid integral of the PSD over f_hz (any units)
    psd = r.alignment.psd[:, 0]
    area = np.sum(0.5 * (psd[1:] + psd[:-1]) * np.diff(r.f_hz))
    assert r.alignment.rms[0] == pytest.approx(math.sqrt(area), rel=1e-9)
    # a view keeps its result alive
    psd_view = fr9dof.analyse(study)[0].alignment.psd
    expected = r.alignment.psd[:, 3].copy()
    del r
    np.testing.assert_array_equal(psd_view[:, 3], expected)
    # warnings and flags
    r40 = fr9dof.analyse(study)[0]
    assert all(isinstance(code, str) and isinstance(msg, str) for code, msg in r40.warnings)
    assert "band_cutoff" in [code for code, _ in r40.warnings]
    assert r40.stable is True
    study.check_stability = False
    assert fr9dof.analyse(study)[0].stable is None


def test_units_and_parameters(examples):
    study = fr9dof.load(str(examples / "hopper.json"))
    assert study.unit_system == "US"
    assert study.get("/car_body/mass") == 1102
    assert study.unit("/car_body/mass") == "slug"
    study.unit_system = "SI"
    assert study.get("/car_body/mass") == pytest.approx(1102 * 4.4482216152605 / 0.3048, rel=REL)
    assert study.unit("/car_body/mass") == "kg"
    np.testing.assert_allclose(study.speeds, [12.192], rtol=REL)
    study.unit_system = "US"
    study.set("/car_body/mass", 1500)
    assert study.get("/car_body/mass") == 1500
    assert fr9dof.sample_car("US")["/car_body/mass"] == pytest.approx(1102, rel=REL)
    assert fr9dof.rms_units("alignment", "US")[0] == "ft"
    assert fr9dof.rms_units("crosslevel", "SI")[-1] == "rad"


def test_study_from_dicts_equals_config(examples):
    # The sample car and track (US) with the config's formulation and grid give the
    # config's numbers.
    config = fr9dof.load(str(examples / "hopper.json"))
    study = fr9dof.Study(fr9dof.sample_car("US"), fr9dof.sample_track("US"), unit_system="US",
                         speeds=[40], formulation="fr9dof", grid=config.f_hz)
    a = fr9dof.analyse(study)[0].alignment.rms
    b = fr9dof.analyse(config)[0].alignment.rms
    np.testing.assert_allclose(a, b, rtol=REL, atol=0)


def test_threads_and_pickle_give_identical_numbers(examples):
    study = fr9dof.load(str(examples / "hopper.json"))
    speeds = [20, 40, 60, 80]
    one = fr9dof.analyse(study, speeds=speeds, threads=1)
    two = fr9dof.analyse(pickle.loads(pickle.dumps(study)), speeds=speeds, threads=2)
    for a, b in zip(one, two):
        np.testing.assert_array_equal(a.crosslevel.psd, b.crosslevel.psd)


def test_modes_and_critical_speed_equal_cli(run_cli, examples):
    config = examples / "hopper.json"
    study = fr9dof.load(str(config))
    modes = fr9dof.modes(study, 40)
    assert fr9dof.modes_json(study, [modes]) == run_cli("modes", config, "--speed", 40, "--json")
    assert modes.eigenvalues.dtype == np.complex128 and modes.modes[0].shape.shape == (9,)
    expected = json.loads(run_cli("critical-speed", config, "--from", 20, "--to", 400, "--json"))
    c = fr9dof.critical_speed(study, 20, 400)
    assert c.status == "found"
    doc = json.loads(fr9dof.critical_speed_json(study, c, 20, 400))
    assert doc == expected
    crit = expected["critical_speed"]
    crit = crit["value"] if isinstance(crit, dict) else crit
    assert c.critical_speed == pytest.approx(crit, rel=1e-9)  # ft/s, the study's units


def test_errors_are_located_exceptions(examples, tmp_path):
    with pytest.raises(fr9dof.NoInputError) as e:
        fr9dof.load(str(tmp_path / "missing.json"))
    assert e.value.code == 66 and isinstance(e.value, FileNotFoundError)
    assert "missing.json" in e.value.where

    text = (examples / "hopper.json").read_text()
    bad = text.replace('"mass": 1102', '"mass": -5').replace('"semi_gauge": 2.46', '"semi_gauge": "x"')
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.loads(bad, "bad.json")
    assert isinstance(e.value, ValueError) and e.value.code == 65
    assert len(e.value.errors) >= 2
    assert any(err.startswith("bad.json: /car_body/mass") and "-5" in err and "> 0" in err
               for err in e.value.errors), e.value.errors
    assert any("/truck_geometry/semi_gauge" in err for err in e.value.errors), e.value.errors

    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.loads("{\n  \"unit_system\": \"US\",\n  oops\n}", "syntax.json")
    assert e.value.where.startswith("syntax.json:3:"), e.value.where

    study = fr9dof.load(str(examples / "hopper.json"))
    study.set("/front_suspension/lateral_stiffness", -10)
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.analyse(study)
    assert e.value.where.endswith("hopper.json: /front_suspension/lateral_stiffness")
    assert "value -10 must be >= 0" in e.value.errors[0]

    with pytest.raises(fr9dof.InputError) as e:
        study.get("/car_body/mas")
    assert e.value.where == "/car_body/mas"
    # Speeds and grids given as arguments are located at the argument, not in the config.
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.analyse(fr9dof.load(str(examples / "hopper.json")), speeds=[40, -1])
    assert e.value.where == "argument speeds[1]", e.value.where
    assert "value -1 ft/s must be > 0" in e.value.errors[0], e.value.errors
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.analyse(fr9dof.load(str(examples / "hopper.json")), grid=[1.0, 0.5])
    assert e.value.where == "argument grid[1]", e.value.where
    assert "value 0.5 Hz must be greater than the previous point" in e.value.errors[0]
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.modes(fr9dof.load(str(examples / "hopper.json")), -3)
    assert e.value.where == "argument speed", e.value.where
    with pytest.raises(ValueError) as e:
        fr9dof.sensitivity(fr9dof.load(str(examples / "hopper.json")), speeds=[40, -1])
    assert str(e.value) == "argument speeds[1]: value -1 ft/s must be > 0"
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.sweep(study)
    assert e.value.where.endswith(": /sweep")


def test_gil_released_during_analyse(examples):
    # Deterministic, not timed: with a switch interval of 100 s the interpreter never takes
    # the GIL from the worker by itself, so the main thread can count during the worker's
    # call only if the call released the GIL. Held, the count during the call is exactly 0.
    import sys
    import threading
    import time
    study = fr9dof.load(str(examples / "hopper.json"))
    speeds = np.linspace(10, 110, 50)
    state = {"count": 0, "during": None, "done": False}
    started = threading.Event()

    def work():
        started.set()
        before = state["count"]
        fr9dof.analyse(study, speeds=speeds)
        state["during"] = state["count"] - before
        state["done"] = True

    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        started.wait()
        while not state["done"]:
            state["count"] += 1
            time.sleep(0.0005)  # releases the GIL for the worker when its call returns
        worker.join()
    finally:
        sys.setswitchinterval(old)
    assert state["during"] > 0, state


def test_signatures_name_python_types():
    # python/module.cpp binds the topics in an order where every class comes before the
    # functions that take or return it: a signature then names the Python class (Study,
    # SpeedResult, list[Modes], ...), not a C++ type (fr9dof::io::Study).
    docs = {}
    for name, value in vars(fr9dof).items():
        if isinstance(value, type):
            for member, attr in vars(value).items():
                if isinstance(attr, property):
                    attr = attr.fget
                if callable(attr) and attr.__doc__:
                    docs[f"{name}.{member}"] = attr.__doc__
        elif callable(value) and value.__doc__:
            docs[name] = value.__doc__
    assert {"load", "analyse", "sweep", "Study.__init__", "SpeedResult.alignment"} <= docs.keys()
    cxx = {name: doc.splitlines()[0] for name, doc in docs.items() if "::" in doc}
    assert not cxx, cxx
