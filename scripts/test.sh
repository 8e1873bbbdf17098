#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install dependencies, build (warnings are errors),
# run the whole CTest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release -j 2 "$@"
