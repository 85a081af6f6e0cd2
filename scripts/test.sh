#!/usr/bin/env bash
# The project's single test command: install deps, the Quick start's sample run, configure
# (dev preset), build, run every test. Exits with ctest's status.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
# The Quick start's first command as a new user runs it: the quick preset (its unity build
# fails to compile when two files of one unit define the same file-local name) and the
# sample run into out/hopper.
bash scripts/run-sample.sh >/dev/null
cmake --preset dev
cmake --build --preset dev -j 2
exec ctest --test-dir build --output-on-failure
