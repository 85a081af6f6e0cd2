# A sweep over a tabulated track (docs/config.md "Tabulated spectra", docs/batch.md) through
# the Python module: its summary.csv rows are byte for byte `fr9dof sweep`'s, each case's
# rms equals fr9dof.analyse on the same study (which uses the tables too) to 1e-12, and a
# table scaled by 4 doubles every rms of its input (linearity in the input PSD); a pickled
# study sweeps the same rows.
import json
import math
import pickle

import numpy as np
import pytest

import fr9dof

AX, APHI, OMGC, OMGS = 1.104e-7, 1.104e-7, 0.2513, 0.134  # the sample track, US units


def alignment_psd(w):  # eq. 15 [ft^2/(rad/ft)], w [rad/ft]
    return AX / (w * w * (1 + w * w / OMGC ** 2))


def crosslevel_psd(w):  # eq. 16 [rad^2/(rad/ft)]
    return APHI * OMGC ** 2 / ((w * w + OMGC ** 2) * (w * w + OMGS ** 2))


def table_config(examples, tmp_path, name, scale=1.0, sweep=None):
    doc = json.loads((examples / "hopper.json").read_text())
    doc.pop("$schema", None)
    w = [1e-4 * 10 ** (6 * i / 299) for i in range(300)]  # rad/ft
    # A bump of +60 % around 0.15 rad/ft: not eq. 15.
    doc["track"]["alignment_table"] = {
        "spatial_frequency_unit": "rad/ft", "psd_unit": "ft^2/(rad/ft)", "sided": "one",
        "points": [[x, scale * alignment_psd(x) * (1 + 0.6 * math.exp(-math.log(x / 0.15) ** 2 / 0.2))]
                   for x in w]}
    csv = "spatial_frequency [rad/ft],crosslevel_psd [rad^2/(rad/ft)]\n"
    csv += "".join(f"{x!r},{scale * crosslevel_psd(x)!r}\n" for x in w)
    (tmp_path / f"{name}.csv").write_text(csv)
    doc["track"]["crosslevel_table"] = {"file": f"{name}.csv", "sided": "one"}
    doc["sweep"] = sweep or {"speeds": [30, 60, 90], "creep_scale": [0.5, 1.0]}
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(doc))
    return path


def test_table_sweep_equals_cli_and_analyse(examples, run_cli, tmp_path):
    config = table_config(examples, tmp_path, "tab")
    study = fr9dof.load(str(config))
    assert study.sweep_cases == 6
    r = fr9dof.sweep(study, threads=2, csv_rows=True)
    assert r.failed == 0
    assert ",alignment_spectrum,crosslevel_spectrum," in r.csv_header
    assert r.csv_rows[0].split(",")[3:5] == ["table:inline", "table:tab.csv"]
    out = tmp_path / "out"
    run_cli("sweep", config, "--threads", 1, "-o", out)
    assert (r.csv_header + "".join(r.csv_rows)).encode() == (out / "summary.csv").read_bytes()
    assert json.loads(r.description_json())["track"]["crosslevel"]["source"] == "tab.csv"
    # A pickled study (what Dask ships to its workers) keeps the tables and their sources.
    # (The config writes the tables inline in its units: the values may round in the last
    # bit on the way back, hence 1e-12 on the rms, not the same bytes.)
    again = fr9dof.sweep(pickle.loads(pickle.dumps(study)), threads=1, csv_rows=True)
    assert [row.split(",")[:5] for row in again.csv_rows] == [row.split(",")[:5] for row in r.csv_rows]
    np.testing.assert_allclose(again.arrays["alignment_rms"], r.arrays["alignment_rms"],
                               rtol=1e-12, atol=0)

    # creep_scale 1 (the last axis, cases 3..5): exactly analyse on the study's tables.
    direct = fr9dof.analyse(study, speeds=[30, 60, 90])
    a = r.arrays
    for k, d in enumerate(direct):
        np.testing.assert_allclose(a["alignment_rms"][3 + k], d.alignment.rms, rtol=1e-12, atol=0)
        np.testing.assert_allclose(a["crosslevel_rms"][3 + k], d.crosslevel.rms, rtol=1e-12, atol=0)

    # The tables are used: four times the PSD, twice every rms (the model is linear).
    four = fr9dof.sweep(fr9dof.load(str(table_config(examples, tmp_path, "four", scale=4.0))),
                        threads=1)
    np.testing.assert_allclose(four.arrays["alignment_rms"], 2 * a["alignment_rms"],
                               rtol=1e-12, atol=0)
    np.testing.assert_allclose(four.arrays["crosslevel_rms"], 2 * a["crosslevel_rms"],
                               rtol=1e-12, atol=0)


def test_table_sweep_refuses_a_replaced_constant(examples, tmp_path):
    config = table_config(examples, tmp_path, "bad", sweep={
        "parameters": {"track/alignment_constant": {"scale": [1, 2]}}})
    with pytest.raises(fr9dof.InputError, match=r"/sweep/parameters/track~1alignment_constant: "
                                                r"\"track/alignment_constant\" enters only"):
        fr9dof.load(str(config))
