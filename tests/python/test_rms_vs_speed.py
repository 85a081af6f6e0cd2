# examples/python/rms_vs_speed.py with the Agg backend (MPLBACKEND=Agg): it writes a PNG, and
# the RMS it plots are the CLI's results.json values for the same speeds (to 1e-12).
import json
import importlib.util
import os

import pytest


def test_rms_vs_speed_writes_png_with_cli_numbers(examples, run_cli, tmp_path):
    assert os.environ.get("MPLBACKEND", "Agg").lower() == "agg"
    spec = importlib.util.spec_from_file_location("rms_vs_speed",
                                                  examples / "python" / "rms_vs_speed.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)

    png = tmp_path / "rms.png"
    assert example.main([str(examples / "hopper.json"), "--from", "20", "--to", "60",
                         "--step", "10", "-o", str(png)]) == 0
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000

    import fr9dof
    study = fr9dof.load(str(examples / "hopper.json"))
    speeds, rms, _ = example.rms_vs_speed(study, [20, 40, 60])
    out = tmp_path / "cli"
    run_cli("run", examples / "hopper.json", "--speed", 20, "--speed", 40, "--speed", 60,
            "-o", out)
    runs = json.loads((out / "results.json").read_text())["runs"]
    checked = 0
    for i, run in enumerate(runs):
        assert run["speed"] == speeds[i]
        for name in ("alignment", "crosslevel"):
            for c, q in enumerate(fr9dof.quantities):
                assert rms[name][i, c] == pytest.approx(run[name]["rms"][q], rel=1e-12, abs=0)
                checked += 1
    assert checked == 3 * 2 * 16
