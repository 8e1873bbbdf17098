#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install dependencies, build (warnings are errors),
# run the whole CTest suite. Builds every target (the library, the CLI, the tests, the
# benchmarks, the Python module and the firmware when their tools are installed).
# The library is the profile-guided one (docs/performance.md#pgo): the first run trains it
# (scripts/pgo.sh, about 3 minutes on 2 cores), later runs reuse build/pgo-profile.
# QUADTWIST_PGO=OFF bash scripts/test.sh builds and tests the plain one instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [[ ${QUADTWIST_PGO:-use} == OFF ]]; then
  cmake --preset release -DQUADTWIST_PGO=OFF
else
  [[ -e build/pgo-profile/stamp ]] || bash scripts/pgo.sh
  cmake --preset release -DQUADTWIST_PGO=use -DQUADTWIST_PGO_DIR="$PWD/build/pgo-profile"
fi
cmake --build --preset release
ctest --preset release -j 2 "$@"
