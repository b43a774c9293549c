#!/usr/bin/env bash
# Trains the whole TTS stack from the default datasets, in order (issue 13 item 3): the LTP, the
# learned verifier, the temporal graphs from the human videos, the Track Predictor, then the
# Action Policy on the robot demos (its subgoal labels from this LTP, its track prior from this
# Track Predictor). Every step resumes where it stopped: rerun after a kill.
#   bash scripts/train_tts.sh            # all into out/tts_stack/
# DATA (default data/, where scripts/collect.sh writes) and OUT change the folders. Then run the
# result with:
#   tts eval --controller tts --set checkpoint=OUT/ltp/ltp.pt --set track_checkpoint=OUT/track/track.pt \
#     --set policy_checkpoint=OUT/policy/policy.pt --set graphs.dsb=OUT/graphs/dsb_human_perceived.json ...
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target tts
tts=./build/harness/cli/tts
data="$(realpath "${DATA:-data}")"
out="${OUT:-out/tts_stack}"
mkdir -p "$out"
start=$(date +%s)
step() { echo "== $1 ($(( $(date +%s) - start )) s)"; }

step "relation predictor (LTP)"
$tts train ltp --config controllers/configs/ltp.yaml --out "$out/ltp" --data-dir "$data"
step "learned verifier"
$tts train verifier --config controllers/configs/verifier.yaml --out "$out/verifier" --data-dir "$data"
step "temporal graphs from the human videos"
if [ ! -f "$out/graphs/dpp_human_perceived.json" ]; then
  $tts graph build --checkpoint "$out/ltp/ltp.pt" \
    --data "$data/dsb_human.h5" "$data/ss_human.h5" "$data/dpp_human.h5" --out "$out/graphs"
fi
step "track predictor"
$tts train track --config controllers/configs/track.yaml --out "$out/track" --data-dir "$data"
step "action policy"
# The default policy's config (anchored waypoints; POLICY_CONFIG for another, e.g. the chunk
# variant controllers/configs/policy.yaml), with this run's LTP (subgoal labels) and Track
# Predictor (track prior).
sed -e "s#ltp_checkpoint: .*#ltp_checkpoint: $(realpath "$out")/ltp/ltp.pt#" \
    -e "s#track_checkpoint: .*#track_checkpoint: $(realpath "$out")/track/track.pt#" \
    "${POLICY_CONFIG:-controllers/configs/policy_anchored.yaml}" > "$out/policy.yaml"
$tts train policy --config "$out/policy.yaml" --out "$out/policy" --data-dir "$data"
step "done"
