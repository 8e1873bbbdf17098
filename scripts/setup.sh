#!/usr/bin/env bash
# Installs every Debian package quadtwist needs (idempotent). Run as root or with sudo.
set -euo pipefail
pkgs=(build-essential cmake g++ libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
      libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox libtbb-dev python3
      librandom123-dev                                     # Philox streams (SPEC §14)
      libopenmpi-dev openmpi-bin                           # campaigns over MPI (SPEC §15)
      libnlopt-cxx-dev                                     # tuning (SPEC §16)
      python3-dev pybind11-dev python3-numpy python3-pytest  # Python module (SPEC §18)
      clang-15 libfuzzer-15-dev                            # fuzzing harnesses
      gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)  # embedded law (SPEC §19)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#pkgs[@]} packages already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
