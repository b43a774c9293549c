#!/usr/bin/env bash
# Builds and runs every benchmark on one core (taskset, LP_NUM_THREADS=1) and prints the
# figures; docs/benchmarks.md records them with the machine they ran on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export LP_NUM_THREADS=1
for b in build/benchmarks/*_bench; do
  echo "== $(basename "$b")"
  taskset -c 0 "$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@"
done
