# fr9dof.sensitivity against the CLI's `fr9dof sensitivity --json` (the same document, the
# same numbers) and its arrays against the document's entries and against central
# differences of fr9dof.analyse on configs with one parameter moved (study units).
import json
import subprocess

import numpy as np
import pytest

import fr9dof

PARAMS = ["car_body/mass", "front_suspension/lateral_stiffness", "creep/scale"]


def test_sensitivity_equals_the_cli(examples, cli):
    s = fr9dof.load(str(examples / "hopper.json"))
    r = fr9dof.sensitivity(s, [40, 70], PARAMS, critical_from=40, critical_to=400)
    done = subprocess.run([cli, "sensitivity", str(examples / "hopper.json"), "--speed", "40,70",
                           "--parameters", ",".join(PARAMS), "--from", "40", "--to", "400", "--json"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    doc = json.loads(done.stdout)
    arrays = r.pop("arrays")
    assert r == doc
    assert arrays["parameters"] == PARAMS
    assert list(arrays["speeds"]) == [40, 70]
    d, e = arrays["derivative"], arrays["elasticity"]
    assert d.shape == (2, 3, 16, 3) and e.shape == d.shape
    q = arrays["quantities"].index("car_body_lateral")
    i = arrays["inputs"].index("crosslevel")
    assert d[1, i, q, 1] == doc["runs"][1]["derivative"]["crosslevel"]["car_body_lateral"][PARAMS[1]]
    # Combined has no track_input column: NaN there, as the document has none.
    assert np.isnan(d[0, 2, arrays["quantities"].index("track_input"), 0])
    assert arrays["critical_speed_derivative"][1] == doc["critical_speed"]["derivative"][PARAMS[1]]


def test_sensitivity_derivative_against_central_differences(examples):
    base = json.loads(open(examples / "hopper.json").read())
    base.pop("$schema", None)
    s = fr9dof.loads(json.dumps(base), "hopper.json")
    r = fr9dof.sensitivity(s, [40], ["front_suspension/lateral_stiffness"])
    arrays = r["arrays"]
    q = fr9dof.quantities.index("car_body_lateral")
    k = base["front_suspension"]["lateral_stiffness"]
    h = 1e-5 * k

    def rms(value):
        c = json.loads(json.dumps(base))
        c["front_suspension"]["lateral_stiffness"] = value
        again = fr9dof.loads(json.dumps(c), "moved.json")
        return fr9dof.analyse(again, speeds=[40])[0].alignment.rms_in(again)[q]

    fd = (rms(k + h) - rms(k - h)) / (2 * h)
    exact = arrays["derivative"][0, 0, q, 0]
    assert exact == pytest.approx(fd, rel=1e-6)
    y = r["runs"][0]["rms"]["alignment"]["car_body_lateral"]
    assert arrays["elasticity"][0, 0, q, 0] == pytest.approx(k / y * exact, rel=1e-12)


def test_sensitivity_errors_name_the_parameter(examples):
    s = fr9dof.load(str(examples / "hopper.json"))
    with pytest.raises(fr9dof.Error, match="car_body/mas"):
        fr9dof.sensitivity(s, [40], ["car_body/mas"])
    with pytest.raises(ValueError, match="speeds"):
        fr9dof.sensitivity(s, [-1], PARAMS)
