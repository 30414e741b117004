#!/usr/bin/env bash
# installs dependencies, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
build/hbal info mjcf/humanoid.xml --contacts left_foot,right_foot
