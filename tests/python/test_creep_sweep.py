# A sweep over the inputs of a creep form (docs/batch.md, docs/config.md) through the Python
# module: its summary.csv rows are byte for byte `fr9dof sweep`'s (the CLI of the same
# build), the axis is named with its unit, and a pickled study (what Dask ships to its
# workers) keeps the form and gives the same rows.
import json
import pickle

import fr9dof

KALKER_US = {"from": "kalker", "wheel_load": "static", "factor": 1,
             "rail_crown_radius": 10 / 12, "wheel_profile_radius": None,
             "youngs_modulus": 30e6 * 144, "poisson_ratio": 0.25}
SWEEP = {"speeds": [40, 80],
         "parameters": [{"path": "creep/wheel_load", "values": [6000, 9000]},
                        {"path": "creep/factor", "scale": [0.5, 1]}]}


def test_creep_form_sweep_equals_cli(examples, run_cli, tmp_path):
    doc = json.loads((examples / "hopper.json").read_text())
    doc["creep"] = KALKER_US
    doc["sweep"] = SWEEP
    config = tmp_path / "kalker_sweep.json"
    config.write_text(json.dumps(doc))
    study = fr9dof.load(str(config))
    assert study.sweep_cases == 8
    r = fr9dof.sweep(study, threads=2, csv_rows=True)
    assert r.axis_names == ["creep/wheel_load", "creep/factor"]
    assert r.csv_header.startswith("case,speed [ft/s],creep/wheel_load [lb],creep/factor [-],")
    out = tmp_path / "out"
    run_cli("sweep", config, "--threads", 1, "-o", out)
    assert (r.csv_header + "".join(r.csv_rows)).encode() == (out / "summary.csv").read_bytes()
    # The pickled study keeps the form (to_config writes it) and runs the same cases.
    back = pickle.loads(pickle.dumps(study))
    assert json.loads(back.to_config())["creep"]["from"] == "kalker"
    again = fr9dof.sweep(back, threads=1, csv_rows=True)
    assert again.csv_rows == r.csv_rows
