#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (CTest over the GoogleTest binaries).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
