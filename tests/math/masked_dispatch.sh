#!/usr/bin/env bash
# Same bits on every machine (docs/determinism.md): runs, a comparison and a campaign written
# twice, the second time with glibc's CPU dispatch masked (what a CPU without AVX, AVX2 or FMA
# runs of the C library), and every file compared byte for byte. With libm's transcendental
# functions on the simulation path the realistic run flies another flight under the mask.
#   tests/math/masked_dispatch.sh QUADTWIST_BIN SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
work=$(mktemp -d)
# The commands' progress goes to a log, shown if one of them fails.
trap 'rc=$?; [[ $rc -ne 0 && -f "$work/log" ]] && cat "$work/log" >&2; rm -rf "$work"' EXIT
# glibc 2.36's names (ld.so --list-diagnostics lists them); an older name would mask nothing.
mask='glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-AVX512F'
fly() {  # fly DIR: every command into $work/out (files name their folder), then moved to DIR
  local d=$work/out
  "$bin" run paper-deadband --controller stsmc --no-plots --out "$d/deadband-stsmc" > /dev/null 2>> "$work/log"
  "$bin" run paper-deadband --no-plots --out "$d/deadband" > /dev/null 2>> "$work/log"
  "$bin" run paper-realistic --controller stsmc --no-plots --out "$d/realistic-stsmc" > /dev/null 2>> "$work/log"
  "$bin" run paper-realistic --controller astsmc:dual_layer --no-plots \
    --out "$d/realistic-dual" > /dev/null 2>> "$work/log"
  "$bin" compare paper-wind --controllers astsmc,stsmc,pid --no-plots --out "$d/compare" > /dev/null 2>> "$work/log"
  "$bin" campaign "$src/campaigns/smoke.yaml" --set duration=6 --jobs 2 --quiet --no-plots \
    --out "$d/campaign" > /dev/null 2>> "$work/log"
  mv "$d" "$1"
}
fly "$work/plain"
GLIBC_TUNABLES=$mask fly "$work/masked"
files=0
while IFS= read -r f; do
  rel=${f#"$work/plain/"}
  cmp "$f" "$work/masked/$rel" || { echo "masked_dispatch: $rel differs under $mask" >&2; exit 1; }
  files=$((files + 1))
done < <(find "$work/plain" -type f | sort)
[[ $files -gt 10 ]] || { echo "masked_dispatch: only $files files written" >&2; exit 1; }
echo "masked_dispatch: $files files identical with and without GLIBC_TUNABLES=$mask"
