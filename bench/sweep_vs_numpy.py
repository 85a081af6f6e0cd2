#!/usr/bin/python3
"""Whole-process `fr9dof sweep` of 10^6 points against the vectorised NumPy pipeline (issue 22).

    /usr/bin/python3 bench/sweep_vs_numpy.py [FR9DOF_BINARY ...] [--pairs N] [--dump DUMP_MODEL]
    (DUMP_MODEL: default the example_dump_model of the first binary's build that has one)
        [--speeds N] [--freqs N] [--formulation fr9dof|corrected] [--threads T]

The sweep: the sample car (examples/hopper.json), N speeds (default 1000) from 5 to 45 m/s,
N log frequencies (default 1000) from 0.1 to 20 Hz, stability guard on, cases.jsonl,
summary.csv and sweep.json written, all CPUs (or --threads T), release build. The NumPy
pipeline (bench/numpy_reference.py's analyse(): batched numpy.linalg.solve, the 15
quantities, the PSDs, trapezoid RMS; no condition guard, no forces beyond those, no
eigenvalues) on the same model matrices at the same speeds and frequencies, one process,
BLAS on one thread (NumPy's batched solve is not parallel), malloc tuned for it (faster).
The matrices are example_dump_model's, of the corrected formulation: with --formulation
corrected the RMS values are compared with the sweep's (cases.jsonl, per column up to the
unit factor); the fr9dof formulation's model differs (docs/model.md deviations), so there
only the timing is compared (the work per point is the same).

Interleaved pairs (NumPy pass, then each binary), best of --pairs (default 3) for each;
the ratio is NumPy's best wall time over the sweep's best whole-process wall time. Several
binaries (e.g. a build before a change and after it) are timed in the same pairs, so their
ratio to each other is side by side. The RMS values of the sweep's cases.jsonl are compared
with NumPy's (corrected formulation only). Prints the load average before and after: run on an idle machine.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

# NumPy with glibc malloc told to keep freed memory (its ~1 MB temporaries are otherwise
# mmap'ed and page-faulted anew on every call: 3.6x slower here; docs/performance.md):
# the faster NumPy, so the ratio is the conservative one. The sweeps run without it.
TUNED = {"MALLOC_MMAP_THRESHOLD_": "268435456", "MALLOC_TRIM_THRESHOLD_": "1073741824"}
if os.environ.get("MALLOC_MMAP_THRESHOLD_") != TUNED["MALLOC_MMAP_THRESHOLD_"]:
    os.execve(sys.executable, [sys.executable] + sys.argv, {**os.environ, **TUNED})
CHILD_ENV = {k: v for k, v in os.environ.items() if k not in TUNED}
here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
sys.path.insert(0, here)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
import numpy as np  # noqa: E402
import numpy_reference as ref  # noqa: E402

FT = 0.3048


def parse(argv):
    opt = {"binaries": [], "pairs": 3, "dump": None, "speeds": 1000, "freqs": 1000,
           "formulation": "fr9dof", "threads": None}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--pairs", "--speeds", "--freqs", "--threads"):
            opt[a[2:]] = int(argv[i + 1]); i += 2
        elif a in ("--dump", "--formulation"):
            opt[a[2:]] = argv[i + 1]; i += 2
        elif a in ("-h", "--help"):
            print(__doc__); sys.exit(0)
        else:
            opt["binaries"].append(os.path.abspath(a)); i += 1
    if not opt["binaries"]:
        opt["binaries"] = [os.path.join(root, "build-perf", "bin", "fr9dof")]
    if opt["dump"] is None:
        # The model's matrices from the first build that has example_dump_model (a build of an
        # earlier version given first may have built only the CLI).
        beside = [os.path.join(os.path.dirname(os.path.dirname(b)), "example_dump_model")
                  for b in opt["binaries"]]
        found = [d for d in beside if os.access(d, os.X_OK)]
        if not found:
            sys.exit("sweep_vs_numpy: no example_dump_model in the build of any binary given ("
                     + ", ".join(beside) + "): build it (cmake --build DIR --target "
                     "example_dump_model) or name one with --dump")
        opt["dump"] = found[0]
    return opt


def main():
    o = parse(sys.argv[1:])
    tmp = tempfile.mkdtemp(prefix="fr9dof-sweep-bench.")
    speeds_m = list(np.linspace(5.0, 45.0, o["speeds"]))
    cfg = json.load(open(os.path.join(root, "examples", "hopper.json")))
    cfg.pop("$schema", None)
    cfg["formulation"] = o["formulation"]
    cfg["stability_check"] = True
    cfg["frequency_grid"] = {"kind": "log", "from_hz": 0.1, "to_hz": 20.0, "points": o["freqs"]}
    speeds_cfg = [v / FT for v in speeds_m] if cfg.get("unit_system", "US") == "US" else speeds_m
    cfg["speeds"] = [speeds_cfg[0]]
    cfg["sweep"] = {"speeds": speeds_cfg}
    cfg_path = os.path.join(tmp, "study.json")
    json.dump(cfg, open(cfg_path, "w"))

    # The NumPy side's model matrices (corrected formulation: what dump_model writes).
    dump = subprocess.run([o["dump"], "--speeds", ",".join("%.17g" % v for v in speeds_m),
                           "--grid", "log:%d" % o["freqs"]], check=True, capture_output=True)
    model_path = os.path.join(tmp, "model.json")
    open(model_path, "wb").write(dump.stdout)
    d, models = ref.load(model_path)
    f = np.array(d["f_hz"], dtype=float)
    w = 2 * np.pi * f

    def numpy_pass():
        t0 = time.perf_counter()
        out = [ref.analyse(m, d, f, w) for m in models]
        return time.perf_counter() - t0, out

    def sweep_run(binary, k):
        out = os.path.join(tmp, "out-%d" % k)
        cmd = [binary, "sweep", cfg_path, "-o", out, "--force"]
        if o["threads"]:
            cmd += ["--threads", str(o["threads"])]
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, env=CHILD_ENV, stdout=subprocess.DEVNULL)
        return time.perf_counter() - t0, out

    print("machine: %s, %d CPUs; load before: %s" % (
        open("/proc/cpuinfo").read().split("model name")[1].split("\n")[0].strip(": "),
        os.cpu_count(), open("/proc/loadavg").read().split()[:3]))
    print("sweep: %d speeds x %d log frequencies 0.1-20 Hz = %.3g points, formulation %s"
          % (o["speeds"], o["freqs"], o["speeds"] * o["freqs"], o["formulation"]))
    best_np = float("inf")
    best = [float("inf")] * len(o["binaries"])
    rms_np = None
    outs = [None] * len(o["binaries"])
    for pair in range(o["pairs"]):
        t, rms_np = numpy_pass()
        best_np = min(best_np, t)
        line = "pair %d: numpy %.3f s" % (pair + 1, t)
        for k, b in enumerate(o["binaries"]):
            t, outs[k] = sweep_run(b, k)
            best[k] = min(best[k], t)
            line += ", %s %.3f s (%.1fx)" % (os.path.relpath(b, root), t, best_np / t if t else 0)
        print(line, flush=True)
    print("load after: %s" % open("/proc/loadavg").read().split()[:3])
    print("best: numpy %.3f s wall (%.3g points/s)" % (best_np, o["speeds"] * o["freqs"] / best_np))
    for k, b in enumerate(o["binaries"]):
        # RMS check against NumPy, in the config's units: per column the ratio sweep/NumPy
        # is the unit factor (1, 1/0.3048, ...); its spread over the cases is the error.
        rows = []
        with open(os.path.join(outs[k], "cases.jsonl")) as fh:
            for line in fh:
                c = json.loads(line)
                rows.append([x if x is not None else np.nan
                             for x in c["rms"]["alignment"].values()][:15])
        ratio = np.array(rows) / np.array([r[0][:15] for r in rms_np])
        factor = np.nanmedian(ratio, axis=0)
        worst = float(np.nanmax(np.abs(ratio / factor - 1)))
        size = sum(os.path.getsize(os.path.join(outs[k], n)) for n in os.listdir(outs[k]))
        print("%s: best %.3f s wall = %.3g points/s = %.1fx numpy; outputs %.1f MB; "
              "rms vs numpy (alignment, relative) %.2g" % (
                  os.path.relpath(b, root), best[k], o["speeds"] * o["freqs"] / best[k],
                  best_np / best[k], size / 1e6, worst))
    if len(o["binaries"]) > 1:
        for k in range(1, len(o["binaries"])):
            print("side by side: %s / %s = %.3f" % (os.path.relpath(o["binaries"][0], root),
                                                    os.path.relpath(o["binaries"][k], root),
                                                    best[0] / best[k]))


if __name__ == "__main__":
    main()
