#!/usr/bin/env python3
"""Time to results of `fr9dof run`, as the user waits for it (issue 12).

Runs the whole command, side by side and interleaved, with every default output and with
`--outputs none`: the sample run (examples/hopper.json, 40 ft/s) and a 100-speed run
(2, 4, ..., 200 ft/s). Prints the best wall time of each (of --repeat runs, default 15),
the ratios against their targets (3x for the sample, 5x for 100 speeds), and the load
average before and after (a busy machine inflates the ratios: run it on an idle one).

    /usr/bin/python3 bench/time_to_results.py [FR9DOF_BINARY] [--repeat N] [--sync]

FR9DOF_BINARY defaults to build-release/bin/fr9dof (the release preset). --sync adds the
CLI's --sync (every file and folder fsync'ed) to the runs with outputs.
"""
import os
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
args = sys.argv[1:]
repeat = 15
sync = False
binary = os.path.join(root, "build-release", "bin", "fr9dof")
i = 0
while i < len(args):
    if args[i] == "--repeat":
        repeat = int(args[i + 1]); i += 2; continue
    if args[i] == "--sync":
        sync = True; i += 1; continue
    if args[i] in ("-h", "--help"):
        print(__doc__); sys.exit(0)
    binary = args[i]; i += 1
if not os.access(binary, os.X_OK):
    sys.exit(f"time_to_results: no fr9dof program at {binary} (cmake --preset release && "
             f"cmake --build --preset release)")

config = os.path.join(root, "examples", "hopper.json")
speeds = ",".join(str(v) for v in range(2, 201, 2))
tmp = tempfile.mkdtemp(prefix="fr9dof-ttr-")
extra = ["--sync"] if sync else []
cases = {
    "sample, all outputs": ["run", config, "-q", "--force", "-o", f"{tmp}/s"] + extra,
    "sample, --outputs none": ["run", config, "-q", "--force", "-o", f"{tmp}/sn", "--outputs", "none"],
    "100 speeds, default outputs": ["run", config, "-q", "--force", "-o", f"{tmp}/h", "--speed", speeds] + extra,
    "100 speeds, --outputs none": ["run", config, "-q", "--force", "-o", f"{tmp}/hn", "--speed", speeds, "--outputs", "none"],
}
load_before = open("/proc/loadavg").read().split()[:3]
best = {k: float("inf") for k in cases}
for _ in range(repeat):
    for name, a in cases.items():
        t = time.perf_counter()
        subprocess.run([binary] + a, check=True)
        best[name] = min(best[name], time.perf_counter() - t)
load_after = open("/proc/loadavg").read().split()[:3]
size = lambda d: sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d))
print(f"fr9dof: {binary}; best of {repeat}, wall time of the whole command{' (--sync)' if sync else ''}")
for name, t in best.items():
    print(f"  {name:<30} {t * 1000:8.1f} ms")
for label, a, b, target in (("sample", "sample, all outputs", "sample, --outputs none", 3),
                            ("100 speeds", "100 speeds, default outputs", "100 speeds, --outputs none", 5)):
    r = best[a] / best[b]
    print(f"  {label:<10} ratio {r:5.2f}  (target {target}x: {'met' if r <= target else 'MISSED'})")
print(f"  files: sample {len(os.listdir(tmp + '/s'))} ({size(tmp + '/s') / 1e6:.1f} MB), "
      f"100 speeds {len(os.listdir(tmp + '/h'))} ({size(tmp + '/h') / 1e6:.1f} MB)")
print(f"  load average before {' '.join(load_before)}, after {' '.join(load_after)}")
subprocess.run(["rm", "-rf", tmp])
