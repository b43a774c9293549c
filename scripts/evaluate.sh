#!/usr/bin/env bash
# Sets up, builds and runs the main job: the privileged expert on all seven Table I settings
# (20 episodes each, or $EPISODES; one worker per core), then prints the table. Rerunning
# resumes where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target tts
out=out/eval
./build/harness/cli/tts eval \
  --scenario dsb_seen dsb_perturbed ss_seen ss_unseen dpp_seen dpp_unseen dpp_perturbed \
  --controller expert --episodes "${EPISODES:-20}" --jobs "$(nproc)" --out "$out"
./build/harness/cli/tts report "$out"
echo "table: $out/table1.md, $out/table1.csv; per-episode results and traces under $out/expert/"
