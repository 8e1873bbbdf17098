#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install dependencies, build, run the paper's
# scenario with the dead-band fix and write its results under results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
./build/release/quadtwist run paper-deadband --out results/paper-deadband "$@"
