#!/usr/bin/env bash
# Byte-for-byte comparison of every command's files and console text between two builds of
# the CLI (e.g. the build before a refactor and the one after it):
#
#   bash scripts/compare-outputs.sh NEW_FR9DOF BASE_FR9DOF [WORK_DIR]
#
# Each case runs with both binaries in its own folder (WORK_DIR/new/<case>, WORK_DIR/base/<case>),
# capturing stdout, stderr and the exit code next to the files the command writes; then the
# two trees are compared with diff -r. Exit 0 when every byte agrees, 1 otherwise (the
# differing files are listed). Paths in the console text are the same for both runs, since
# each runs in a folder of the same relative name.
set -uo pipefail

if [[ $# -lt 2 ]]; then
    echo "usage: $0 NEW_FR9DOF BASE_FR9DOF [WORK_DIR]" >&2
    exit 64
fi
new_bin=$(readlink -f "$1")
base_bin=$(readlink -f "$2")
root=$(cd "$(dirname "$0")/.." && pwd)
work=${3:-$(mktemp -d /tmp/fr9dof-compare.XXXXXX)}
mkdir -p "$work"
work=$(readlink -f "$work")

# ----------------------------------------------------------------------------------------
# Inputs: the examples, and variants of the sample car with a ride object, tabulated track
# spectra and a Kalker creep form (written by python3 from examples/hopper.json).
inputs="$work/inputs"
rm -rf "$inputs"
mkdir -p "$inputs"
cp "$root"/examples/hopper.json "$root"/examples/hopper.deck "$root"/examples/hopper_si.json \
   "$root"/examples/hopper-sweep.json "$inputs"/
python3 - "$inputs" <<'PY'
import json, sys, os
d = sys.argv[1]
base = json.load(open(os.path.join(d, "hopper.json")))
base.pop("$schema", None)
def put(name, cfg):
    json.dump(cfg, open(os.path.join(d, name), "w"), indent=2)
ride = dict(base)
ride["speeds"] = [40, 70]
ride["ride"] = {"body_points": [
    {"name": "floor_front", "distance_ahead": 16.85, "height_above_cg": -2.99},
    {"name": "cab_roof", "distance_ahead": 0, "height_above_cg": 4.0}],
    "coherence": 0.3, "peak_duration_s": 3600}
put("ride.json", ride)
tables = dict(base)
tables["speeds"] = [30, 40, 60]
tables["formulation"] = "corrected"
tr = dict(base["track"])
tr["alignment_table"] = {"spatial_frequency_unit": "cycles/ft", "psd_unit": "ft^2/(cycles/ft)",
    "sided": "one", "points": [[0.0005, 0.2], [0.01, 1e-3], [0.1, 2e-5], [0.5, 2e-7]],
    "below": {"power_law_exponent": -2}, "above": {"power_law_exponent": -3}}
tables["track"] = tr
put("tables.json", tables)
creep = dict(base)
creep.pop("wheel_rail", None) if False else None
creep["creep"] = {"from": "kalker", "wheel_load": "static", "factor": 1,
    "rail_crown_radius": 0.8333333, "wheel_profile_radius": None,
    "youngs_modulus": 4.32e9, "poisson_ratio": 0.25}
put("creep.json", creep)
many = dict(base)
many["speeds"] = {"from": 2, "to": 200, "step": 2}
put("many.json", many)
unstable = dict(base)
unstable["speeds"] = [40, 150]
put("unstable.json", unstable)
PY
# The creep form replaces the four numbers: drop them if the example has them.
python3 - "$inputs/creep.json" <<'PY'
import json, sys
p = sys.argv[1]
c = json.load(open(p))
wr = c.get("wheel_rail", {})
for k in ("f11", "f12", "f22", "f33", "creep"):
    wr.pop(k, None)
for k in list(c):
    if k in ("f11", "f12", "f22", "f33"):
        c.pop(k)
json.dump(c, open(p, "w"), indent=2)
PY

# ----------------------------------------------------------------------------------------
# The cases: name, then the arguments (run inside the case's folder; "IN" is the inputs).
cases=(
    "run_sample|run IN/hopper.json -o out"
    "run_deck|run IN/hopper.deck -o out"
    "run_si|run IN/hopper_si.json -o out"
    "run_corrected_two|run IN/hopper.json --formulation corrected --speed 40 --speed 60 -o out"
    "run_many|run IN/many.json -o out"
    "run_many_all|run IN/hopper.json --speed 20,40,60,80,100 --outputs all -o out"
    "run_speeds_rms_plots|run IN/hopper.json --speed 20,30,40,50,60,70,80 --outputs rms,plots -o out"
    "run_unstable|run IN/unstable.json -o out"
    "run_ride|run IN/ride.json -o out"
    "run_tables|run IN/tables.json -o out"
    "run_creep|run IN/creep.json -o out"
    "run_none|run IN/hopper.json --outputs none -o out"
    "validate_json|validate IN/hopper.json"
    "validate_deck|validate IN/hopper.deck"
    "validate_sweep|validate IN/hopper-sweep.json"
    "validate_tables|validate IN/tables.json"
    "convert_deck_json|convert IN/hopper.deck -o hopper.json"
    "convert_json_deck|convert IN/hopper.json -o hopper.deck"
    "convert_si_us|convert IN/hopper_si.json -o us.json"
    "convert_tables|convert IN/tables.json -o t.json"
    "convert_creep|convert IN/creep.json -o c.json"
    "convert_sweep|convert IN/hopper-sweep.json -o s.json"
    "modes|modes IN/hopper.json --speed 40"
    "modes_json|modes IN/hopper.json --speed 40 --json"
    "modes_si|modes IN/hopper_si.json --speed 12.192"
    "ride|ride IN/hopper.json --speed 40,70"
    "ride_json|ride IN/ride.json --json"
    "critical_speed|critical-speed IN/hopper.json --from 20 --to 400"
    "critical_speed_json|critical-speed IN/hopper.json --from 20 --to 400 --json"
    "critical_speed_plot|critical-speed IN/hopper.json --from 20 --to 400 --plot cs.svg"
    "sweep|sweep IN/hopper-sweep.json -o out"
    "creep|creep IN/hopper.json"
    "creep_kalker|creep IN/creep.json"
    "creep_json|creep IN/creep.json --json"
    "synthesize|track-psd --synthesize IN/hopper.json --length 20000 --step 1 --seed 7 -o profile.csv"
    "track_psd|track-psd --synthesize IN/hopper.json --length 20000 --step 1 --seed 7 -o profile.csv && FR9DOF track-psd profile.csv -o fit"
    "simulate|simulate IN/hopper.json --speed 40 --duration 60 -o out"
    "simulate_seed|simulate IN/hopper.json --speed 60 --duration 30 --seed 3 -o out"
    "plot|run IN/hopper.json --speed 40,60 -o r && FR9DOF plot r/results.json -o replot"
    "plot_many|run IN/many.json --outputs results_json -o r && FR9DOF plot r/results.json -o replot"
    "help|--help"
    "version_run_help|run --help"
)
# Every bad input of the test data: the error text and the exit code.
for f in "$root"/tests/data/bad_inputs/*; do
    b=$(basename "$f")
    cp "$f" "$inputs/bad_$b"
    cases+=("bad_${b}|validate IN/bad_$b")
done

run_cases() {
    local bin=$1 dir=$2
    rm -rf "$dir"
    mkdir -p "$dir"
    for c in "${cases[@]}"; do
        local name=${c%%|*} args=${c#*|}
        mkdir -p "$dir/$name"
        (
            cd "$dir/$name" || exit 1
            # The same argv[0] and input paths for both builds (help texts print argv[0]).
            ln -s "$inputs" IN
            ln -s "$bin" fr9dof
            cmd=${args//FR9DOF/./fr9dof}
            eval "./fr9dof $cmd" >stdout.txt 2>stderr.txt </dev/null
            echo $? >exit_code.txt
            rm -f IN fr9dof
            # Elapsed times are not outputs ("0.07 s" in the sweep's summary line).
            sed -i -E 's/, [0-9]+(\.[0-9]+)? s, /, <time> s, /' stdout.txt stderr.txt
        )
    done
}

echo "compare-outputs: ${#cases[@]} cases; base $base_bin" >&2
run_cases "$base_bin" "$work/base"
echo "compare-outputs: new $new_bin" >&2
run_cases "$new_bin" "$work/new"

# Versions and timings are not outputs: --version texts may differ only when asked.
if diff -r "$work/base" "$work/new" >"$work/diff.txt" 2>&1; then
    files=$(find "$work/base" -type f | wc -l)
    echo "compare-outputs: identical: ${#cases[@]} cases, $files files ($work)"
    exit 0
fi
echo "compare-outputs: DIFFERENT ($work/diff.txt):"
grep -E '^(diff|Only in|Binary)' "$work/diff.txt" | head -40
exit 1
