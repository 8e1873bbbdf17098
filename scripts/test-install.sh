#!/usr/bin/env bash
# Installs a built quadtwist into a temporary prefix, then configures, builds and runs the
# consumer project examples/cmake-consumer against it (find_package(quadtwist) and
# quadtwist::quadtwist), and runs the installed CLI. Run by CTest as install.cmake_consumer.
#   scripts/test-install.sh BUILD_DIR [extra CMake arguments for the consumer...]
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "$1" && pwd)"
shift
work="$(mktemp -d "${TMPDIR:-/tmp}/quadtwist-install.XXXXXX")"
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in lib/cmake/quadtwist/quadtwistConfig.cmake lib/cmake/quadtwist/quadtwistConfigVersion.cmake \
         include/quadtwist/embedded/law.hpp bin/quadtwist; do
  [[ -e "$work/prefix/$f" ]] || { echo "not installed: $f" >&2; exit 1; }
done
cmake -S "$src/examples/cmake-consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release "$@" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/quadtwist_consumer" paper-deadband
"$work/prefix/bin/quadtwist" --version
# The MPI module (docs/campaigns.md#mpi-many-processes-one-machine-or-a-cluster): installed in
# lib/quadtwist/ when built, and found from bin/ by a campaign under mpirun.
if [[ -e "$build/quadtwist-mpi.so" ]]; then
  module=$(find "$work/prefix" -path '*/quadtwist/quadtwist-mpi.so' | head -n 1)
  [[ -n "$module" ]] || { echo "not installed: lib*/quadtwist/quadtwist-mpi.so" >&2; exit 1; }
  if command -v mpirun > /dev/null; then
    mpirun --oversubscribe --allow-run-as-root -np 2 "$work/prefix/bin/quadtwist" campaign \
      "$src/campaigns/smoke.yaml" --set duration=1 --out "$work/mpi" --quiet --no-plots --no-html
    [[ -s "$work/mpi/flights.csv" ]] || { echo "the installed MPI campaign wrote no flights" >&2; exit 1; }
    echo "installed: $module, used by mpirun -np 2 quadtwist campaign"
  fi
fi
