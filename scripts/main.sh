#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install dependencies, build, reproduce the
# paper (its scenario under both model readings, the dead-band fix, the baselines, figures)
# and write results/reproduce/report.md. Only the CLI is built (not the tests, the firmware
# or the Python module): `bash scripts/test.sh` builds and runs everything.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release --target quadtwist_cli
./build/release/quadtwist reproduce --out results/reproduce "$@"
