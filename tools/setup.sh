#!/usr/bin/env bash
# Installs the Debian packages grasp needs, only those that are missing, then
# configures build/ (Release) once. Shared by ./run and ./test.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ make cmake pkg-config libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev
          libboost-program-options-dev nlohmann-json3-dev libsimdjson-dev libgtest-dev libbenchmark-dev
          python3-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
          libqhull-dev clang libfplll-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "grasp: installing missing Debian packages: ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$(nproc)"
