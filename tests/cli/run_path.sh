#!/usr/bin/env bash
# The CLI's run path has no empty entry: the loader reads an empty entry as the current folder,
# so a library file there would be loaded in place of the installed one.
#   tests/cli/run_path.sh BINARY
set -euo pipefail
bin="$1"
path=$(readelf -d "$bin" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]$/\2/p')
if [[ -z "$path" ]]; then
  echo "run_path: $bin has no run path"
  exit 0
fi
IFS=: read -r -a entries <<< "$path:"
for e in "${entries[@]}"; do
  if [[ -z "$e" || "$e" != /* ]]; then
    echo "run_path: $bin has the run path '$path', with an empty or relative entry" >&2
    exit 1
  fi
done
echo "run_path: $bin has the run path '$path'"
