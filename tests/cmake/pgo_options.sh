#!/usr/bin/env bash
# QUADTWIST_PGO (cmake/pgo.cmake) refuses, in one line naming the option, a value it does not
# know and a profile-guided build without a profile (docs/performance.md#pgo).
#   tests/cmake/pgo_options.sh SOURCE_DIR
set -uo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect NAME PATTERN cmake-args...
  local name=$1 pattern=$2
  shift 2
  if cmake -S "$src" -B "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1; then
    echo "FAIL $name: configure succeeded"; fail=1
  elif ! tr -s ' \n' ' ' <"$tmp/$name.log" | grep -q -- "$pattern"; then
    echo "FAIL $name: no '$pattern' in:"; cat "$tmp/$name.log"; fail=1
  else
    echo "ok   $name"
  fi
}
expect bad_value "QUADTWIST_PGO=fast: not one of OFF, generate, use" -DQUADTWIST_PGO=fast
mkdir -p "$tmp/empty"
expect no_profile "QUADTWIST_PGO=use: no profile (\*.gcda) in $tmp/empty; make one with \`bash scripts/pgo.sh\`" \
  -DQUADTWIST_PGO=use -DQUADTWIST_PGO_DIR="$tmp/empty"
# Counts without the stamp scripts/pgo.sh writes last: an interrupted training is no profile.
touch "$tmp/empty/x.gcda"
expect no_stamp "QUADTWIST_PGO=use: no profile" -DQUADTWIST_PGO=use -DQUADTWIST_PGO_DIR="$tmp/empty"
# A finished profile of something else (no counts of the sample loop's object).
date >"$tmp/empty/stamp"
expect other_layout "has no CMakeFiles#quadtwist.dir#src#sim#simulator.cpp.gcda, so it is not a profile of this project" \
  -DQUADTWIST_PGO=use -DQUADTWIST_PGO_DIR="$tmp/empty"
exit $fail
