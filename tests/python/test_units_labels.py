# The module's one unit rule (docs/python.md "Units": every number in and out in the
# study's unit system), its labels (names, units, to_pandas/to_xarray), reprs, and the
# CLI's strictness: types, unit-system names, the plausible speeds, the grid limit, a
# config followed by NUL, results on another grid. References: the CLI of the same build
# (results.json, critical-speed --json, summary.csv) and exact conversions (1 ft = 0.3048 m).
import json
import math

import numpy as np
import pathlib

import pytest

import fr9dof

REL = 1e-12
FT = 0.3048


@pytest.fixture
def us_study(examples):
    return fr9dof.load(str(examples / "hopper.json"))


@pytest.fixture
def si_study(examples):
    return fr9dof.load(str(examples / "hopper_si.json"))


def test_results_in_the_study_units_like_the_cli(run_cli, examples, us_study, tmp_path):
    # The example: a range in ft/s gives a critical speed in ft/s (the CLI's value),
    # not 26.75 m/s.
    expected = json.loads(run_cli("critical-speed", examples / "hopper.json", "--from", 20, "--to", 400,
                                  "--json"))
    crit = expected["critical_speed"]
    crit = crit["value"] if isinstance(crit, dict) else crit
    c = fr9dof.critical_speed(us_study, 20, 400)
    assert c.unit_system == "US"
    assert c.critical_speed == pytest.approx(crit, rel=1e-9)
    assert c.critical_speed_m_per_s == pytest.approx(crit * FT, rel=1e-9)
    assert c.bracket_low <= c.critical_speed <= c.bracket_high
    assert 20 <= c.speeds.min() and c.speeds.max() <= 400
    # analyse: speed 40 ft/s is 40, the rms values are results.json's (ft, rad, lb)
    r = fr9dof.analyse(us_study, speeds=[40])[0]
    assert r.speed == 40 and r.unit_system == "US"
    assert r.speed_m_per_s == pytest.approx(40 * FT, rel=REL)
    run_cli("run", examples / "hopper.json", "-o", tmp_path / "run")
    run = json.loads((tmp_path / "run" / "results.json").read_text())["runs"][0]
    for name in ("alignment", "crosslevel"):
        resp = getattr(r, name)
        for c_, q in enumerate(fr9dof.quantities):
            assert resp.rms[c_] == pytest.approx(run[name]["rms"][q], rel=REL)
            assert resp.rms_of(q) == pytest.approx(run[name]["rms"][q], rel=REL)
        np.testing.assert_allclose(resp.psd[:, 0], run[name]["psd"][fr9dof.quantities[0]], rtol=REL)
    # SI helpers: exact factors (ft -> m, ft^2 -> m^2, lb/ft -> N/m for a force per alignment)
    a = r.alignment
    assert a.rms_in("SI")[0] == pytest.approx(a.rms[0] * FT, rel=REL)
    assert a.psd_in("SI")[5, 0] == pytest.approx(a.psd[5, 0] * FT**2, rel=REL)
    assert a.units()[0] == "ft" and a.units("SI")[0] == "m"
    assert a.rms_dict()["front_truck_lateral"] == a.rms[0]
    # modes: speed and length scale in ft
    m = fr9dof.modes(us_study, 40)
    assert m.speed == 40 and m.unit_system == "US"
    si = fr9dof.modes(fr9dof.load(str(examples / "hopper_si.json")), 40 * FT)
    assert si.speed == pytest.approx(40 * FT, rel=REL)
    assert m.modes[0].length_scale == pytest.approx(si.modes[0].length_scale / FT, rel=1e-9)


def test_si_study_gives_si_everywhere(si_study):
    assert si_study.unit_system == "SI"
    r = fr9dof.analyse(si_study)[0]
    assert r.unit_system == "SI" and r.speed == pytest.approx(40 * FT, rel=REL)
    # SI results are views of the library's tables (no copy), US ones new read-only arrays
    assert r.alignment.psd.flags.f_contiguous and not r.alignment.psd.flags.writeable
    assert r.alignment.units()[0] == "m"


def test_sweep_arrays_in_study_units(examples, tmp_path):
    doc = json.loads((examples / "hopper.json").read_text())
    doc["frequency_grid"]["points_per_decade"] = 10
    doc["sweep"] = {"speeds": [30, 40], "parameters": {"car_body/mass": {"values": [1000, 1200]}}}
    study = fr9dof.loads(json.dumps(doc), "sweep.json")
    r = fr9dof.sweep(study, threads=1, csv_rows=True)
    assert r.unit_system == "US"
    np.testing.assert_array_equal(np.sort(np.unique(r.speed)), [30, 40])  # ft/s
    np.testing.assert_allclose(np.sort(np.unique(r.axis_values[:, 0])), [1000, 1200], rtol=REL)  # slug
    header = r.csv_header.strip().split(",")
    rows = [row.strip().split(",") for row in sorted(r.csv_rows)]
    col = header.index(next(h for h in header if h.startswith("alignment/front_truck_lateral_rms [")))
    assert "[ft]" in header[col]
    np.testing.assert_allclose(r.alignment_rms[:, 0], [float(row[col]) for row in rows], rtol=5e-10)
    assert "speed" in dir(r) and "alignment_rms" in dir(r)
    assert repr(r).startswith("<fr9dof.SweepResult 4 of 4 cases")


def test_reprs(us_study):
    assert repr(us_study).startswith("<fr9dof.Study ")
    r = fr9dof.analyse(us_study)[0]
    assert repr(r) == "<fr9dof.SpeedResult 40 ft/s, %d frequencies, stable, US>" % len(r.f_hz)
    assert repr(r.alignment).startswith("<fr9dof.Response alignment at 40 ft/s, ")
    m = fr9dof.modes(us_study, 40)
    assert repr(m).startswith("<fr9dof.Modes at 40 ft/s: %d modes, " % len(m.modes))
    assert repr(m.modes[0]).startswith("<fr9dof.Mode ")
    c = fr9dof.critical_speed(us_study, 20, 400)
    assert repr(c).startswith("<fr9dof.CriticalSpeed found ") and "ft/s" in repr(c)


def test_to_pandas_and_xarray(us_study):
    pd = pytest.importorskip("pandas")
    xr = pytest.importorskip("xarray")
    results = fr9dof.analyse(us_study, speeds=[30, 40])
    df = fr9dof.to_pandas(results)
    assert list(df.columns) == fr9dof.quantities
    assert df.loc[(40, "alignment"), "front_truck_lateral"] == results[1].alignment.rms[0]
    assert df.attrs["units"]["crosslevel"]["track_input"] == "rad"
    psd = results[0].crosslevel.to_pandas()
    assert psd.index.name == "f_hz" and psd.shape == (len(results[0].f_hz), 16)
    assert psd["car_body_roll"].iloc[3] == results[0].crosslevel.psd_of("car_body_roll")[3]
    ds = fr9dof.to_xarray(results)
    assert ds["rms"].sel(speed=30, input="crosslevel", quantity="car_body_roll").item() == \
        results[0].crosslevel.rms_of("car_body_roll")
    assert ds["psd"].shape == (2, 2, len(results[0].f_hz), 16)
    assert ds["unit"].sel(input="alignment", quantity="axle_1_lateral_force").item() == "lb"
    assert ds["speed"].attrs["units"] == "ft/s"
    da = results[0].alignment.to_xarray()
    assert da.sel(quantity="front_truck_lateral").shape == (len(results[0].f_hz),)
    assert isinstance(results[0].to_pandas(), pd.DataFrame)
    assert isinstance(results[0].to_xarray(), xr.Dataset)


def test_types_refused_with_the_argument_named(us_study):
    with pytest.raises(TypeError, match=r"speeds\[0\]: expected a number \[ft/s\], got str '40'"):
        fr9dof.analyse(us_study, speeds=["40"])
    with pytest.raises(TypeError, match=r"speeds: expected a number or a sequence of numbers \[ft/s\], got str"):
        fr9dof.analyse(us_study, speeds="40")
    with pytest.raises(TypeError, match=r"speeds\[1\]: expected a number \[ft/s\], got bool True"):
        fr9dof.analyse(us_study, speeds=[40, True])
    with pytest.raises(TypeError, match=r"speeds: expected .*dtype <U2"):
        fr9dof.analyse(us_study, speeds=np.array(["40", "50"]))
    with pytest.raises(TypeError, match=r"speed: expected a number \[ft/s\], got str '40'"):
        fr9dof.modes(us_study, "40")
    with pytest.raises(TypeError, match=r"v_from: expected a number \[ft/s\], got str"):
        fr9dof.critical_speed(us_study, "20", 400)
    with pytest.raises(TypeError, match=r"steps: expected an int, got float"):
        fr9dof.critical_speed(us_study, 20, 400, steps=10.5)
    with pytest.raises(TypeError, match=r"value of /car_body/mass: expected a number \[slug\], got str"):
        us_study.set("/car_body/mass", "1102")
    with pytest.raises(TypeError, match=r"car\['/car_body/mass'\]: expected a number \[kg\], got str"):
        fr9dof.Study({"/car_body/mass": "x"})
    with pytest.raises(TypeError, match=r"grid\[2\]: expected a number \[Hz\], got NoneType"):
        fr9dof.analyse(us_study, grid=[1, 2, None])
    with pytest.raises(TypeError, match=r"shard: expected \(index, count\) of ints, index is str"):
        fr9dof.sweep(us_study, ("0", 2))
    # a study argument that is not a Study: the module's words, not pybind11's listing
    # of signatures ("incompatible function arguments"), for every function taking one
    path = str(pathlib.Path(us_study.source))
    shown = repr(path) if len(repr(path)) <= 40 else repr(path)[:37] + "..."  # describe()'s cut
    for call in (lambda x: fr9dof.analyse(x), lambda x: fr9dof.modes(x, 40),
                 lambda x: fr9dof.critical_speed(x, 20, 400), lambda x: fr9dof.sweep(x),
                 lambda x: fr9dof.sensitivity(x), lambda x: fr9dof.optimize(x),
                 lambda x: fr9dof.results_json(x, [])):
        with pytest.raises(TypeError) as e:
            call(path)
        assert str(e.value) == (f"study: expected a fr9dof.Study, got str {shown}: "
                                f"fr9dof.load({path!r}) reads a config or a deck")
    with pytest.raises(TypeError, match=r"^study: expected a fr9dof.Study, got PosixPath: "
                                        r"fr9dof.load\(PosixPath\('.*'\)\) reads"):
        fr9dof.analyse(pathlib.Path(path))
    with pytest.raises(TypeError, match=r"^study: expected a fr9dof.Study, got dict: "
                                        r"fr9dof.load\(path\) reads a config or a deck, "
                                        r"fr9dof.loads\(text\) a config's text$"):
        fr9dof.analyse({"car_body": {}})
    # numbers of every kind still pass
    a = fr9dof.analyse(us_study, speeds=[np.float32(40), 50, np.int64(60)])
    assert [r.speed for r in a] == [40, 50, 60]
    assert fr9dof.analyse(us_study, speeds=np.array([40]))[0].speed == 40
    assert fr9dof.analyse(us_study, speeds=40)[0].speed == 40


def test_unit_system_names_as_the_cli(us_study):
    r = fr9dof.analyse(us_study)[0]
    with pytest.raises(ValueError, match=r'unit system "us": expected "SI" or "US" \(did you mean "US"\?\)'):
        r.alignment.rms_in("us")
    with pytest.raises(ValueError, match=r'unit system "si"'):
        fr9dof.Study(unit_system="si")
    with pytest.raises(ValueError, match=r'unit system "si"'):
        fr9dof.rms_units("alignment", "si")
    with pytest.raises(TypeError, match=r"units: expected \"SI\", \"US\" or a Study, got int"):
        r.alignment.rms_in(3)


def test_implausible_speeds_refused_as_the_cli(us_study):
    # The CLI refuses 1e9 ft/s (check_speed_range); the module computed at 3e8 m/s and
    # said "stable".
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.analyse(us_study, speeds=[40, 1e9])
    assert e.value.where == "argument speeds[1]", e.value.where  # the argument, not the config
    assert "outside the plausible range" in e.value.errors[0] and "ft/s" in e.value.errors[0]
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.modes(us_study, 1e9)
    assert e.value.where == "argument speed", e.value.where
    assert "outside the plausible range" in e.value.errors[0]
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.critical_speed(us_study, 20, 1e9)
    assert e.value.code == 64 and e.value.where == "argument v_to", e.value.where
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.critical_speed(us_study, 20, 400, steps=100001)
    assert e.value.where == "argument steps", e.value.where


def test_frequency_limit_as_configs(us_study):
    grid = np.linspace(0.1, 20, 100001)
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.analyse(us_study, grid=grid)
    assert "100001 frequencies, more than the limit of 100000" in e.value.errors[0]
    with pytest.raises(fr9dof.InputError):
        us_study.f_hz = grid
    with pytest.raises(fr9dof.InputError):
        fr9dof.Study(grid=grid)
    assert len(fr9dof.analyse(us_study, speeds=[40], grid=grid[:100000:1000])[0].f_hz) == 100


def test_loads_refuses_nul_and_garbage(examples):
    text = (examples / "hopper.json").read_text()
    with pytest.raises(fr9dof.InputError) as e:
        fr9dof.loads(text + "\0\0garbage", "padded.json")
    lines = text.count("\n")
    assert e.value.where.startswith(f"padded.json:{lines + 1}:"), e.value.where
    with pytest.raises(fr9dof.InputError):
        fr9dof.loads(text + "garbage", "tail.json")
    assert fr9dof.loads(text, "ok.json").unit_system == "US"


def test_results_json_refuses_results_on_another_grid(us_study):
    other = fr9dof.analyse(us_study, grid=[0.5, 1.0, 2.0])
    with pytest.raises(ValueError, match=r"results\[0\]: computed on a grid of 3 frequencies .* not the study's"):
        fr9dof.results_json(us_study, other)
    same = fr9dof.analyse(us_study)
    doc = json.loads(fr9dof.results_json(us_study, same))
    assert len(doc["runs"][0]["frequencies_hz"]) == len(us_study.f_hz)


def test_study_arrays_are_arrays(us_study):
    assert isinstance(us_study.f_hz, np.ndarray) and isinstance(us_study.speeds, np.ndarray)
    assert us_study.f_hz[0] == pytest.approx(0.1, rel=REL)
