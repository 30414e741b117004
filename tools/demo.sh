#!/usr/bin/env bash
# installs dependencies, builds, and runs the main job: the paper's shoulder push on the k = 5
# controller, with snapshots, filmstrip, video and plots in renders/push_shoulder_k5/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
build/hbal info mjcf/humanoid.xml --contacts left_foot,right_foot
build/hbal run scenarios/push_shoulder_k5.yaml
