#!/usr/bin/env bash
# The AVX2 lane kernel exports nothing but its factory (docs/performance.md#lanes): every other
# function it compiles has internal linkage, so no code built for AVX2 can stand in for the
# library's own at link time (which could stop a CPU without AVX2).
#   tests/batch/kernel_symbols.sh BUILD_DIR
set -euo pipefail
obj=$(find "$1" -path '*quadtwist.dir*' -name 'kernel_avx2.cpp.o' | head -n 1)
[[ -n "$obj" ]] || { echo "kernel_symbols: no kernel_avx2.cpp.o under $1" >&2; exit 1; }
# Defined symbols with external or weak linkage (upper-case types, and u/V/W).
exported=$(nm -C "$obj" | awk '$2 ~ /^[A-Zuvw]$/ && $2 != "U" && $2 != "w" {print $0}' |
  grep -v -e 'quadtwist::batch::make_avx2(' -e 'DW.ref.__gxx_personality_v0' || true)
if [[ -n "$exported" ]]; then
  echo "kernel_symbols: $obj exports more than make_avx2:" >&2
  echo "$exported" >&2
  exit 1
fi
echo "kernel_symbols: $obj exports make_avx2 only"
