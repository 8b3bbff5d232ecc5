#!/usr/bin/env bash
# Installs the Debian 12 packages manikin builds and tests with (run as root).
# The bindings (bindings/): Mono's C# compiler and runtime with NUnit, JDK 17 with JNA and JUnit 5,
# and Debian's Rust (cargo/rustc 1.63; the crates use the standard library only).
# libopenblas0-serial: Debian's alternatives then give ARPACK and CHOLMOD OpenBLAS instead of the
# reference BLAS (build/bench/spectrum_bench --benchmark_filter=MdsSingleShift: MDS k = 100 in
# 0.87 s against 1.47 s, k = 500 in 24.8 s against 63.7 s; serial, so it adds no threads).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git ca-certificates
  libeigen3-dev libsuitesparse-dev libarpack2-dev libnanoflann-dev libpng-dev zlib1g-dev
  libopenblas0-serial
  libcli11-dev nlohmann-json3-dev libxxhash-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcmocka-dev abigail-tools
  clang
  mono-mcs mono-devel nunit-console libnunit-cil-dev
  openjdk-17-jdk-headless libjna-java junit5
  cargo rustc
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
