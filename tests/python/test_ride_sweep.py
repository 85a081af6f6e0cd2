# A sweep of a config with a "ride" object through the Python module (docs/batch.md, "Ride
# indices"): its summary.csv rows are byte for byte `fr9dof sweep`'s, and the ride arrays
# are cases.jsonl's values.
import json
import math

import fr9dof

RIDE = {"body_points": [{"name": "cab_end", "distance_ahead": 20, "height_above_cg": 3},
                        {"name": "floor_mid", "distance_ahead": 0, "height_above_cg": -2.99}],
        "coherence": 0.3}
SWEEP = {"speeds": [40, 80], "creep_scale": [0.5, 1]}


def test_ride_sweep_equals_cli(examples, run_cli, tmp_path):
    doc = json.loads((examples / "hopper.json").read_text())
    doc["sweep"] = SWEEP
    doc["ride"] = RIDE
    config = tmp_path / "ride_sweep.json"
    config.write_text(json.dumps(doc))
    study = fr9dof.load(str(config))
    r = fr9dof.sweep(study, threads=2, csv_rows=True)
    out = tmp_path / "out"
    run_cli("sweep", config, "--threads", 1, "-o", out)
    assert (r.csv_header + "".join(r.csv_rows)).encode() == (out / "summary.csv").read_bytes()
    assert r.arrays["ride_points"] == ["cab_end", "floor_mid"]
    acc = r.arrays["ride_acceleration_rms"]
    assert acc.shape == (4, 2, 3)
    lines = [json.loads(line) for line in (out / "cases.jsonl").read_text().splitlines()]
    for k, line in enumerate(lines):
        for p, point in enumerate(line["ride"]):
            for i, name in enumerate(["alignment", "crosslevel", "combined"]):
                v = point[name]
                # JSON numbers round-trip: the same doubles
                assert acc[k, p, i] == v["acceleration_rms"]
                assert r.arrays["ride_sperling_wz"][k, p, i] == v["sperling_wz"]
                assert r.arrays["ride_iso2631_wd_rms"][k, p, i] == v["iso2631_wd_rms"]
                assert bool(r.arrays["ride_sperling_band_complete"][k, p, i]) == \
                    v["sperling_band_complete"]
                assert math.isfinite(v["sperling_wz"]) and v["acceleration_rms"] > 0


def test_sweep_without_ride_has_no_ride_arrays(examples, tmp_path):
    doc = json.loads((examples / "hopper.json").read_text())
    doc["sweep"] = SWEEP
    config = tmp_path / "plain_sweep.json"
    config.write_text(json.dumps(doc))
    r = fr9dof.sweep(fr9dof.load(str(config)), threads=1)
    assert "ride_acceleration_rms" not in r.arrays
