#!/usr/bin/env bash
# The nightly sanitizer job: builds the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (clang, -DTTS_SANITIZE=ON) in build-sanitize/ and runs them with CTest. Too slow for CI on 2
# cores (docs/fuzzing.md has the measured build time). Extra arguments go to ctest, e.g.
# `-R urdf`. BUILD_JOBS sets the build's parallelism (default: every core).
#
#   bash scripts/sanitize.sh
#   BUILD_JOBS=1 nice -n 19 bash scripts/sanitize.sh -R checkpoint    # on a shared machine
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
start=$(date +%s)
mkdir -p build-sanitize
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DTTS_SANITIZE=ON -DTTS_BUILD_BENCHMARKS=OFF \
  > build-sanitize/cmake.log 2>&1 || { cat build-sanitize/cmake.log; exit 1; }
cmake --build build-sanitize -j"${BUILD_JOBS:-$(nproc)}"
echo "sanitize: built in $(($(date +%s) - start)) s"
cd build-sanitize
# A report aborts the test that made it (-fno-sanitize-recover); leaks are reported at exit.
# fuzz/asan.supp, fuzz/lsan.supp: what libhdf5 1.10 itself does wrong on corrupt files.
ASAN_OPTIONS=detect_leaks=1:suppressions="$PWD/../fuzz/asan.supp" UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/../fuzz/lsan.supp" \
  ctest --output-on-failure -j"$(nproc)" "$@"
