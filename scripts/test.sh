#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install dependencies, build (warnings are errors),
# run the whole CTest suite. Builds every target (the library, the CLI, the tests, the
# benchmarks, the Python module and the firmware when their tools are installed).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release -j 2 "$@"
