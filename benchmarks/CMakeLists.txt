# Google Benchmark programs; scripts/bench.sh runs them all and docs/benchmarks.md keeps the figures.
