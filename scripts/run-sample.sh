#!/usr/bin/env bash
# The Quick start's first command: build the CLI alone (the `quick` preset: -O2, one
# transfer-kernel version, unity build of the I/O library and the CLI, no tests, no Python
# module) and run the sample hopper car of the
# FR9DOF manual; results go to out/hopper.
# One progress line per stage on stderr. Arguments are passed on to `fr9dof run`.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc 2>/dev/null || echo 2)
started=$SECONDS
stage() { printf 'run-sample: [%s] %s (%d s so far)\n' "$1" "$2" "$((SECONDS - started))" >&2; }

stage 1/4 "Debian packages (scripts/install-deps.sh; nothing to do when they are installed)"
bash scripts/install-deps.sh
log=$(mktemp)
trap 'rm -f "$log"' EXIT
stage 2/4 "configure: cmake --preset quick (build-quick/)"
cmake --preset quick >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
stage 3/4 "build: the fr9dof program and its two libraries, $jobs jobs (build-quick/)"
set +e
cmake --build --preset quick -j "$jobs" 2>&1 | tee "$log" |
    grep --line-buffered -E '^\[ *[0-9]+%\] (Building|Linking)' >&2
status=${PIPESTATUS[0]}
set -e
if [[ $status -ne 0 ]]; then
    cat "$log" >&2
    exit "$status"
fi
stage 4/4 "run: build-quick/bin/fr9dof run examples/hopper.json -o out/hopper"
build-quick/bin/fr9dof run examples/hopper.json -o out/hopper "$@"
printf 'run-sample: done in %d s. To type `fr9dof` as the docs do:\n  export PATH="%s/build-quick/bin:$PATH"\n' \
    "$((SECONDS - started))" "$PWD" >&2
