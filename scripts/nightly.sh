#!/usr/bin/env bash
# The nightly benchmark: builds, runs sweeps/nightly.yaml (or $SWEEP) on local workers into
# out/nightly/<UTC date> (rerun the same night: it resumes), then compares it with the last
# accepted night (out/nightly/accepted, a symlink; the first night becomes it). Exit code of
# tts sweep compare: 0 nothing flagged, 3 a regression, 4 tonight incomplete (docs/sweeps.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target tts
sweep="${SWEEP:-sweeps/nightly.yaml}"
root="${NIGHTLY_DIR:-out/nightly}"
night="${NIGHT:-$(date -u +%Y-%m-%d)}"
mkdir -p "$root"
./build/harness/cli/tts sweep run "$sweep" --out "$root/$night" --jobs "${JOBS:-$(nproc)}"
if [ ! -e "$root/accepted" ]; then
  ln -sfn "$night" "$root/accepted"
  echo "first night: $root/$night is now the accepted baseline ($root/accepted)"
  exit 0
fi
status=0
./build/harness/cli/tts sweep compare "$root/$night" "$root/accepted" || status=$?
echo "report: $root/$night/sweep.md; comparison: $root/$night/compare.md (exit $status)"
exit "$status"
