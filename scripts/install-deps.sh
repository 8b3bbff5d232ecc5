#!/usr/bin/env bash
# Installs the Debian 12 packages manikin builds and tests with (run as root).
# libopenblas0-serial: Debian's alternatives then give ARPACK and CHOLMOD OpenBLAS instead of the
# reference BLAS (build/bench/spectrum_bench --benchmark_filter=MdsSingleShift: MDS k = 100 in
# 0.87 s against 1.47 s, k = 500 in 24.8 s against 63.7 s; serial, so it adds no threads).
# tetgen: the TetGen program (AGPL) that `manikin tetra` runs as a separate process, never links.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git ca-certificates
  libeigen3-dev libsuitesparse-dev libarpack2-dev libnanoflann-dev libpng-dev zlib1g-dev
  libopenblas0-serial
  libcli11-dev nlohmann-json3-dev libxxhash-dev
  tetgen
  libgtest-dev libgmock-dev libbenchmark-dev libcmocka-dev abigail-tools
  clang
)
export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "dependencies present"
