#!/usr/bin/env bash
# Whole-process `fr9dof sweep` from 10^4 to 10^7 points: wall time, maximum RSS and output
# size per grid, and the memory check of issue 22 (100 speeds x 100,000 frequencies within
# 2x the maximum RSS of 100 x 1,000). The sample car (examples/hopper.json), formulation
# fr9dof, stability on, speeds 5-45 m/s, log frequencies 0.1-20 Hz, all CPUs.
#
#   bench/sweep_scaling.sh [FR9DOF_BINARY ...]     (default build-perf/bin/fr9dof)
#
# Several binaries are run one after the other per grid (side by side). Best of 3 per
# grid below 10^7 points, one run at 10^7 (GRIDS="SPEEDSxFREQS ..." picks grids). Prints the
# load average before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
bins=("$@")
[ ${#bins[@]} -gt 0 ] || bins=(build-perf/bin/fr9dof)
tmp=$(mktemp -d /tmp/fr9dof-scaling.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) CPUs"
printf '%-10s %-8s %-8s %-28s %9s %12s %10s\n' points speeds freqs binary "wall [s]" "max RSS [MB]" "out [MB]"
for grid in ${GRIDS:-10x1000 100x1000 1000x1000 100x100000 1000x10000}; do
    ns=${grid%x*}
    nf=${grid#*x}
    cfg="$tmp/study-$grid.json"
    /usr/bin/python3 - "$cfg" "$ns" "$nf" <<'PY'
import json, sys
cfg_path, ns, nf = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
c = json.load(open("examples/hopper.json"))
c.pop("$schema", None)
c["formulation"] = "fr9dof"
c["stability_check"] = True
c["frequency_grid"] = {"kind": "log", "from_hz": 0.1, "to_hz": 20.0, "points": nf}
sp = [(5 + 40 * i / max(ns - 1, 1)) / 0.3048 for i in range(ns)]  # ft/s
c["speeds"] = [sp[0]]
c["sweep"] = {"speeds": sp}
json.dump(c, open(cfg_path, "w"))
PY
    reps=3
    [ $((ns * nf)) -ge 10000000 ] && reps=1
    for b in "${bins[@]}"; do
        best=""
        rss=""
        for r in $(seq $reps); do
            rm -rf "$tmp/out"
            /usr/bin/time -f '%e %M' -o "$tmp/time" "$b" -q sweep "$cfg" -o "$tmp/out" >/dev/null
            read -r wall kb <"$tmp/time"
            if [ -z "$best" ] || awk "BEGIN{exit !($wall < $best)}"; then best=$wall; fi
            rss=$kb
        done
        size=$(du -sk "$tmp/out" | cut -f1)
        printf '%-10s %-8s %-8s %-28s %9s %12.1f %10.1f\n' "$((ns * nf))" "$ns" "$nf" "$b" "$best" \
            "$(awk "BEGIN{print $rss / 1024}")" "$(awk "BEGIN{print $size / 1024}")"
    done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
