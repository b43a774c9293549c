#!/usr/bin/env bash
# CI check: the franka backend also compiles against libfranka 0.13.6 (the Franka Research 3's,
# research interface 7). Builds 0.13.6 into a side prefix (default /opt/libfranka-0.13.6; kept,
# so a rerun skips the build), configures this project against it in build-libfranka-0.13 and
# compiles the backend's target only. Without the tarball it says so and exits 0.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix="${TTS_LIBFRANKA_013_PREFIX:-/opt/libfranka-0.13.6}"
TTS_LIBFRANKA_VERSION=0.13.6 TTS_LIBFRANKA_PREFIX="$prefix" bash scripts/install_libfranka.sh
if [ ! -f "$prefix/lib/cmake/Franka/FrankaConfig.cmake" ]; then
  echo "check_libfranka_013: no libfranka 0.13.6 in $prefix; check skipped"
  exit 0
fi
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
mkdir -p build-libfranka-0.13
cmake -S . -B build-libfranka-0.13 -DCMAKE_BUILD_TYPE=Release -DTTS_BUILD_TESTS=OFF -DTTS_BUILD_BENCHMARKS=OFF \
  -DFranka_DIR="$prefix/lib/cmake/Franka" "${launcher[@]}" > build-libfranka-0.13/configure.log 2>&1 ||
  { cat build-libfranka-0.13/configure.log; exit 1; }
grep "libfranka" build-libfranka-0.13/configure.log
cmake --build build-libfranka-0.13 -j"$(nproc)" --target tts_franka_backend
echo "check_libfranka_013: the franka backend compiles against libfranka 0.13.6"
