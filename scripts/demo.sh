#!/usr/bin/env bash
# Sets up, builds and runs the main job: renders the default scene from both cameras and
# runs the arm through picking up a cube, printing what happened and where the images are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target tts
./build/harness/cli/tts demo --out out/demo "$@"
