#!/usr/bin/env bash
# Build the release CLI and run the sample hopper car; results go to out/hopper.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j 2 --target fr9dof_cli
mkdir -p out
build-release/bin/fr9dof run examples/hopper.json -o out/hopper "$@"
