#!/usr/bin/env bash
# Behaviour check for refactors: runs a fixed, small set of commands with BINARY into
# OUTDIR; with a third argument BASELINE_DIR, diffs everything but figures against it.
#   scripts/dev/compare-outputs.sh /work/baseline/quadtwist /tmp/out-before
#   scripts/dev/compare-outputs.sh build/release/quadtwist /tmp/out-after /tmp/out-before
set -uo pipefail
bin=$(realpath "$1"); dest=$(realpath -m "$2"); base=${3:+$(realpath "$3")}
cd "$(dirname "$0")/../.."
# Always write into the same folder (paths appear in .gp scripts and comparison.csv), then move.
out=/tmp/quadtwist-compare-outputs
rm -rf "$out" "$dest"; mkdir -p "$out"
log="$out/console.txt"
step() { echo "== $*" >>"$log"; "$@" >>"$log" 2>&1; echo "rc=$?" >>"$log"; }
step "$bin" run paper-deadband --set duration=3 --out "$out/run-deadband"
step "$bin" run paper-realistic --set duration=3 --out "$out/run-realistic"
step "$bin" compare paper-deadband --set duration=2 --out "$out/compare" -j 2
step "$bin" campaign campaigns/smoke.yaml --set duration=4 --out "$out/campaign" -j 2 -q
step "$bin" tune tunings/deadband-realistic.yaml --set duration=3 --budget 4 --out "$out/tune" -j 2 -q
step "$bin" reproduce --flights 4 --tune-budget 2 --set duration=4 --out "$out/reproduce" -j 2
# Wall-clock times are the only thing allowed to differ: mask them (and the binary's path).
sed -i "s#$bin#BIN#g" "$log"
find "$out" -type f ! -name '*.png' ! -name '*.svg' -print0 |
  xargs -0 sed -i -E 's/"seconds": [0-9.e+-]+/"seconds": T/g; s/[0-9]+\.[0-9]+ s([.)])/T s\1/g; s/[0-9.]+ s wall/T s wall/g'
# Progress lines come in completion order: drop their counters, compare the output sorted;
# a campaign's rate lines (flights/s, ETA) depend on the machine's speed: drop them.
sed -i -E 's#^( *)\[[0-9]+/([0-9]+)\]#\1[_/\2]#; /flights\/s, ETA/d' "$log"
sort "$log" -o "$log"
mv "$out" "$dest"
if [[ -n "$base" ]]; then
  diff -r -x '*.png' -x '*.svg' "$base" "$dest" >"$dest.diff.txt"
  if [[ -s "$dest.diff.txt" ]]; then echo "DIFFERENT: $(wc -l <"$dest.diff.txt") lines in $dest.diff.txt"; exit 1; fi
  echo "IDENTICAL: every file but PNG/SVG (wall-clock times masked), and the console output (sorted)"
fi
