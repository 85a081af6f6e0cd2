#!/usr/bin/env bash
# The project's single test command: install deps, configure (dev preset),
# build, run every test. Exits with ctest's status.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake --preset dev
cmake --build --preset dev -j 2
exec ctest --test-dir build --output-on-failure
