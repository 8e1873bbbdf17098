#!/usr/bin/env bash
# The profile-guided release build (docs/performance.md#pgo), bit for bit the outputs of a plain
# one and 3–6 % faster: the CLI built instrumented (build/pgo-train), flown on the training
# set (scripts/pgo-train.sh), its counts (build/pgo-profile) used by `cmake --preset release`.
# Then build as usual: `cmake --build --preset release [--target quadtwist_cli]`.
set -euo pipefail
cd "$(dirname "$0")/.."
profile=$PWD/build/pgo-profile
rm -rf "$profile"
cmake --preset pgo-train -DQUADTWIST_PGO_DIR="$profile" >/dev/null
cmake --build --preset pgo-train --target quadtwist_cli
echo "pgo: flying the training set (scripts/pgo-train.sh) with the instrumented CLI"
start=$SECONDS
bash scripts/pgo-train.sh build/pgo-train/quadtwist build/pgo-train/out
date -u +%FT%TZ >"$profile/stamp"
echo "pgo: $(find "$profile" -name '*.gcda' | wc -l) profiles in $((SECONDS - start)) s, in $profile"
cmake --preset release -DQUADTWIST_PGO=use -DQUADTWIST_PGO_DIR="$profile"
