#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, AddressSanitizer + UndefinedBehaviorSanitizer)
# in build-fuzz/ and runs each for SECONDS (default 60) from its committed seed corpus, one
# after the other. Exits non-zero on the first finding: a crash, a sanitizer report, an
# exception the target does not expect, an input slower than 10 s, or more than 2 GB of
# memory. The failing input is kept as build-fuzz/fuzz-run/TARGET/crash-* (or timeout-*,
# oom-*, leak-*); docs/fuzzing.md says how it becomes a corpus file and a regression test.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]    TARGET: scenario urdf dataset checkpoint_meta chat_reply
#   scripts/fuzz.sh 0 dataset                # replay the committed corpus once, no fuzzing
#   BUILD_JOBS=1 nice -n 19 scripts/fuzz.sh 600 urdf    # on a shared machine
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario urdf dataset checkpoint_meta chat_reply)

bash scripts/install_deps.sh
start=$(date +%s)
mkdir -p build-fuzz
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DTTS_FUZZ=ON -DTTS_BUILD_TESTS=OFF -DTTS_BUILD_BENCHMARKS=OFF \
  -DTTS_WITH_FRANKA=OFF > build-fuzz/cmake.log 2>&1 || { cat build-fuzz/cmake.log; exit 1; }
cmake --build build-fuzz -j"${BUILD_JOBS:-$(nproc)}" --target "${targets[@]/%/_fuzzer}"
echo "fuzz: built in $(($(date +%s) - start)) s"

for t in "${targets[@]}"; do
  run=build-fuzz/fuzz-run/$t
  mkdir -p "$run/corpus"  # kept: a rerun goes on from what earlier runs found
  rm -f "$run"/crash-* "$run"/timeout-* "$run"/oom-* "$run"/leak-* "$run"/slow-unit-*
  options=(-rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$run/")
  if [ "$seconds" = 0 ]; then options+=(-runs=0); else options+=(-max_total_time="$seconds"); fi
  [ -f "fuzz/$t.dict" ] && options+=(-dict="fuzz/$t.dict")
  # libhdf5 allocates a metadata image as large as a corrupt size field says (up to 4 GB) and
  # frees it when the read past the end of the file fails: never touched, so RSS is what
  # counts there, not the size of one malloc (which would otherwise be capped at 2 GB too).
  [ "$t" = dataset ] && options+=(-malloc_limit_mb=1048576)
  # New inputs go to the run's own corpus; the committed seeds (second folder) are only read.
  # allocator_may_return_null=1: a C malloc of an impossible size returns NULL as glibc's does
  # (libhdf5 checks and fails cleanly on sizes read from a corrupt file); C++ `new` still
  # reports it, and any allocation that succeeds counts against -rss_limit_mb.
  # fuzz/asan.supp, fuzz/lsan.supp: what libhdf5 1.10 itself does wrong (the files say what).
  if ! TMPDIR="$run" ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:suppressions="$PWD/fuzz/asan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$PWD/fuzz/lsan.supp" "build-fuzz/fuzz/${t}_fuzzer" \
    "${options[@]}" "$run/corpus" "fuzz/corpus/$t" > "$run/log" 2>&1; then
    tail -n 60 "$run/log"
    echo "fuzz: FINDING in $t (log: $run/log; input: $(ls "$run"/{crash,timeout,oom,leak}-* 2>/dev/null | head -1))" >&2
    exit 1
  fi
  echo "fuzz: $t: $(grep -E '^#[0-9]+.*(DONE|INITED|pulse|NEW|REDUCE)' "$run/log" | tail -1)"
done
echo "fuzz: ${#targets[@]} target(s), ${seconds} s each, no finding; $(($(date +%s) - start)) s in all"
