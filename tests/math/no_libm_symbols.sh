#!/usr/bin/env bash
# No object of the library references a libm transcendental function (docs/determinism.md): the
# simulation path's math goes through include/quadtwist/math/ (SLEEF), whose bits do not depend
# on the CPU or the libc; so does everything else the library writes (figures' axis ticks).
#   tests/math/no_libm_symbols.sh BUILD_DIR
set -euo pipefail
dir=$(find "$1" -type d -path '*CMakeFiles/quadtwist.dir' | head -n 1)
[[ -n "$dir" ]] || { echo "no_libm_symbols: no CMakeFiles/quadtwist.dir under $1" >&2; exit 1; }
fns='sin|cos|tan|sincos|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|exp|exp2|exp10|expm1|log|log2|log10|log1p|pow|cbrt|hypot|erf|erfc|lgamma|tgamma'
# Each function, its float and long double forms, and glibc's internal finite/versioned names.
pattern="^(__)?($fns)(f|l)?(_finite)?(@.*)?$"
objects=0
bad=0
while IFS= read -r obj; do
  objects=$((objects + 1))
  syms=$(nm -u "$obj" | awk '{print $NF}' | grep -E "$pattern" || true)
  [[ -z "$syms" ]] && continue
  for s in $syms; do
    echo "no_libm_symbols: ${obj#"$1"/} calls libm's $s (use include/quadtwist/math/math.hpp)" >&2
    bad=$((bad + 1))
  done
done < <(find "$dir" -name '*.o' | sort)
[[ $objects -gt 20 ]] || { echo "no_libm_symbols: only $objects objects under $dir" >&2; exit 1; }
if [[ $bad -gt 0 ]]; then exit 1; fi
echo "no_libm_symbols: $objects objects, no libm transcendental function"
