#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (CTest over the GoogleTest binaries).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# The franka backend must also compile against libfranka 0.13.6 (Franka Research 3); skipped
# without its tarball.
bash scripts/check_libfranka_013.sh
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
