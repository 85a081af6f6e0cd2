#!/usr/bin/env bash
# Runs the C++ benchmarks and the NumPy reference (bench/numpy_reference.py) on the same
# computation, one after the other on this machine, and prints points/s per core, the
# C++/NumPy ratio and the 2-thread speedup of the 1,000 x 1,000 sweep.
#
#   bench/run_side_by_side.sh [BUILD_DIR] [--quick]
#
# BUILD_DIR (default build-perf) is configured as a Release build if it does not exist.
# --quick skips the 1,000 speeds x 1,000 frequencies sweep (about a minute on 2 cores).
# Needs Debian's python3-numpy, run with /usr/bin/python3. Run on an idle machine: the
# script prints the load average before and after, so that a loaded run can be spotted.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-perf
quick=0
for arg in "$@"; do
    case "$arg" in
        --quick) quick=1 ;;
        -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
        *) build="$arg" ;;
    esac
done
python=/usr/bin/python3
"$python" -c 'import numpy' 2>/dev/null || { echo "run_side_by_side: $python has no numpy (apt-get install python3-numpy)" >&2; exit 69; }

if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j 2 --target bench_frequency_point bench_sample_run bench_sweep \
    example_dump_model >/dev/null

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, $(grep -m1 'cpu MHz' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') MHz"
echo "build:   $build ($(grep -m1 CMAKE_BUILD_TYPE: "$build/CMakeCache.txt" | cut -d= -f2), FR9DOF_NATIVE=$(grep -m1 FR9DOF_NATIVE: "$build/CMakeCache.txt" | cut -d= -f2))"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

# The same model on both sides: the sample car at 12.192 m/s on 1,000 frequencies.
"$build/example_dump_model" --speeds 12.192 --grid log:1000 >"$tmp/model.json"
# NumPy twice: as installed, and with glibc malloc told to keep freed memory (its temporary
# arrays of ~1 MB are otherwise mmap'ed and page-faulted anew on every call, which costs a
# lot in this VM). The faster of the two is the reference, so the ratio is conservative.
"$python" bench/numpy_reference.py "$tmp/model.json" --json --repeat 5 --min-time 1 >"$tmp/numpy_default.json"
MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=1073741824 \
    "$python" bench/numpy_reference.py "$tmp/model.json" --json --repeat 5 --min-time 1 >"$tmp/numpy_tuned.json"

"$build/bench/bench_sample_run" --benchmark_filter='BM_sample_run|BM_analyse_speed' \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=json >"$tmp/run.json" 2>/dev/null
# The same with glibc malloc tuned as for NumPy: like for like with the tuned NumPy.
MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=1073741824 \
    "$build/bench/bench_sample_run" --benchmark_filter='BM_analyse_speed_no_stability' \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=json >"$tmp/run_tuned.json" 2>/dev/null
"$build/bench/bench_frequency_point" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=json >"$tmp/point.json" 2>/dev/null
# NumPy once more after the C++ runs (this VM's clock drifts by 20-40 % over minutes): the
# faster of the two tuned runs is the reference, so the ratio stays conservative.
MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=1073741824 \
    "$python" bench/numpy_reference.py "$tmp/model.json" --json --repeat 5 --min-time 1 >"$tmp/numpy_tuned2.json"
if [ "$quick" = 0 ]; then
    "$build/bench/bench_sweep" --benchmark_format=json >"$tmp/sweep.json" 2>/dev/null
fi
# Paired measurements for the ratio: this VM's speed drifts by 20-40 % over minutes, so
# NumPy and C++ are timed back to back, three times, and the ratio is taken per pair.
for pair in 1 2 3; do
    MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=1073741824 \
        "$python" bench/numpy_reference.py "$tmp/model.json" --json --repeat 3 --min-time 0.5 \
        >"$tmp/pair_numpy_$pair.json"
    MALLOC_MMAP_THRESHOLD_=268435456 MALLOC_TRIM_THRESHOLD_=1073741824 \
        "$build/bench/bench_sample_run" --benchmark_filter='BM_analyse_speed_(no_stability|reused)/' \
        --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
        --benchmark_format=json >"$tmp/pair_cpp_$pair.json" 2>/dev/null
    "$build/bench/bench_frequency_point" --benchmark_filter='BM_frequency_point|BM_transfer_solve$' \
        --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
        --benchmark_format=json >"$tmp/pair_point_$pair.json" 2>/dev/null
done
echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"

"$python" - "$tmp" "$quick" <<'EOF'
import json, os, statistics, sys
tmp, quick = sys.argv[1], sys.argv[2] == "1"

def medians(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
            out[b["run_name"]] = b
    return out

numpy_default = json.load(open(os.path.join(tmp, "numpy_default.json")))
numpy_tuned = max((json.load(open(os.path.join(tmp, n))) for n in ("numpy_tuned.json", "numpy_tuned2.json")),
                  key=lambda r: r["points_per_s"])
numpy = max(numpy_default, numpy_tuned, key=lambda r: r["points_per_s"])
run = medians(os.path.join(tmp, "run.json"))
run_tuned = medians(os.path.join(tmp, "run_tuned.json"))
point = medians(os.path.join(tmp, "point.json"))
np_rate = numpy["points_per_s"]

def row(name, rate, extra=""):
    print(f"  {name:<46} {rate:>12,.0f} points/s/core  {1e6 / rate:7.3f} us/point  "
          f"{rate / np_rate:6.1f}x numpy{extra}")

def flops(b):
    return (f"  {b['flop_per_s'] / 1e9:5.2f} GFLOP/s = {100 * b['frac_peak_avx512']:.1f} % "
            f"AVX-512 peak, {100 * b['frac_peak_sse2']:.1f} % SSE2 peak")

print()
print(f"NumPy {numpy['numpy_version']} reference (CPU time, 1 thread): "
      f"{numpy_default['points_per_s']:,.0f} points/s as installed, "
      f"{numpy_tuned['points_per_s']:,.0f} with malloc tuned; reference {np_rate:,.0f} "
      f"({numpy['us_per_point']:.2f} us/point; its RMS agree with fr9dof to "
      f"{numpy['max_rel_rms_error_vs_fr9dof']:.1e})")
print("C++ (median of 5 repetitions, CPU time); 'x numpy' against the faster NumPy:")
a = run["BM_analyse_speed_no_stability/1000"]
at = run_tuned["BM_analyse_speed_no_stability/1000"]
ar = run["BM_analyse_speed_reused/1000"]
row("analyse_speed, 1000 freqs, as installed", a["points_per_s"],
    f"  (like for like: {a['points_per_s'] / numpy_default['points_per_s']:.1f}x NumPy as installed)")
row("analyse_speed, 1000 freqs, malloc tuned", at["points_per_s"],
    f"  (like for like: {at['points_per_s'] / numpy_tuned['points_per_s']:.1f}x NumPy malloc tuned)")
row("analyse_speed into a reused result", ar["points_per_s"])
for name, b in sorted(run.items()):
    if name.startswith("BM_analyse_speed_version/"):
        row("  kernel " + name.split("/", 1)[1], b["points_per_s"])
s = run["BM_sample_run"]
row(f"sample run, {int(s['points'])} freqs, stability on", s["points_per_s"],
    f"  ({s['real_time']:.0f} {s['time_unit']} per run)")
for name in ("BM_frequency_point", "BM_transfer_solve", "BM_transfer_solve_single"):
    row(name, point[name]["points_per_s"], flops(point[name]))
for name, b in sorted(point.items()):
    if name.startswith("BM_transfer_solve_version/"):
        row("  " + name.split("/", 1)[1], b["points_per_s"], flops(b))
for name in ("BM_eigen_solve_rcond", "BM_solve_kernel", "BM_lu_only"):
    row(name + " (Eigen, before)", point[name]["points_per_s"], flops(point[name]))

print("Paired (NumPy malloc tuned, then C++, back to back; 3 pairs; ratio per pair, median):")
pairs = {}
for pair in (1, 2, 3):
    npr = json.load(open(os.path.join(tmp, f"pair_numpy_{pair}.json")))["points_per_s"]
    cpp = medians(os.path.join(tmp, f"pair_cpp_{pair}.json"))
    cpp.update(medians(os.path.join(tmp, f"pair_point_{pair}.json")))
    for name, b in cpp.items():
        pairs.setdefault(name, []).append(b["points_per_s"] / npr)
for name in ("BM_analyse_speed_no_stability/1000", "BM_analyse_speed_reused/1000",
             "BM_frequency_point", "BM_transfer_solve"):
    r = sorted(pairs.get(name, []))
    if r:
        print(f"  {name:<46} {statistics.median(r):5.1f}x numpy  (pairs: "
              + ", ".join(f"{x:.1f}" for x in r) + ")")

if not quick:
    runs = {}
    for b in json.load(open(os.path.join(tmp, "sweep.json")))["benchmarks"]:
        if b.get("run_type") == "iteration":
            runs.setdefault(int(b["threads"]), []).append(b)
    print("Sweep 1000 speeds x 1000 frequencies (run_sweep, stability on; median of 3, wall time):")
    med = {}
    for t, bs in sorted(runs.items()):
        secs = statistics.median(b["real_time"] for b in bs)
        rate = statistics.median(b["points_per_s_per_core"] for b in bs)
        cpu_rate = statistics.median(b["points_per_cpu_s"] for b in bs)
        med[t] = secs
        print(f"  {t} thread(s): {secs:6.2f} s wall, {rate:>10,.0f} points/s/core (wall), "
              f"{cpu_rate:>10,.0f} points per CPU-second = {cpu_rate / np_rate:4.1f}x numpy")
    if 1 in med and 2 in med:
        print(f"  2-thread speedup: {med[1] / med[2]:.2f}x")
EOF
