#!/usr/bin/env bash
# Sets up, builds and collects the default demonstration data of all three task families:
# per family 30 expert robot demos on the seen setting and 50 human-hand videos on the
# family's human setting (every order, object and frog pile), into $OUT (default data/):
# {dsb,ss,dpp}_{robot,human}.h5, and the robot demos again with DART noise into dart/ (what the
# Action Policy trains on), and the balancing robot demos and human videos once more as scale
# trials (`--scale-trial 1`: every weight in first, the scale left tipped, the unneeded ones
# taken out) into trial/, what ltp_trial.yaml and verifier_trial.yaml train on
# (docs/relation_predictor.md, "The left pan higher"); then prints `tts dataset info` of each.
# Rerunning resumes.
# ROBOT_EPISODES / HUMAN_EPISODES change the counts, JOBS the worker processes (default: one
# per core).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target tts
tts=./build/harness/cli/tts
out="${OUT:-data}"
jobs="${JOBS:-$(nproc)}"
mkdir -p "$out"
start=$(date +%s)
for family in dsb ss dpp; do
  $tts collect --scenario "${family}_seen" --embodiment robot --episodes "${ROBOT_EPISODES:-30}" \
    --jobs "$jobs" --out "$out/${family}_robot.h5"
  $tts collect --scenario "${family}_human" --embodiment human --episodes "${HUMAN_EPISODES:-50}" \
    --jobs "$jobs" --out "$out/${family}_human.h5"
  # The same 30 robot demos' scenes with DART noise (1 cm): what the Action Policy trains on
  # (docs/policy.md); the clean ones train everything else.
  mkdir -p "$out/dart"
  $tts collect --scenario "${family}_seen" --embodiment robot --episodes "${ROBOT_EPISODES:-30}" \
    --action-noise 0.01 --jobs "$jobs" --out "$out/dart/${family}_robot.h5"
done
mkdir -p "$out/trial"
$tts collect --scenario dsb_seen --embodiment robot --episodes "${ROBOT_EPISODES:-30}" --scale-trial 1 \
  --jobs "$jobs" --out "$out/trial/dsb_robot.h5"
$tts collect --scenario dsb_human --embodiment human --episodes "${HUMAN_EPISODES:-50}" --scale-trial 1 \
  --jobs "$jobs" --out "$out/trial/dsb_human.h5"
for f in "$out"/{dsb,ss,dpp}_{robot,human}.h5 "$out"/dart/{dsb,ss,dpp}_robot.h5 "$out"/trial/dsb_{robot,human}.h5; do
  $tts dataset info "$f"
done
echo "collected in $(( $(date +%s) - start )) s; total size: $(du -ch "$out"/*.h5 "$out"/dart/*.h5 "$out"/trial/*.h5 | tail -1 | cut -f1)"
