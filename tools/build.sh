#!/usr/bin/env bash
# configures and builds into build/ (Release); used by demo.sh, test.sh and bench.sh. prints a
# line every 10 % of the build; the whole output is in BUILD/build.log.
#   tools/build.sh [BUILD_DIR]    BUILD_DIR: default build/
# HBAL_MUJOCO_ROOT=PREFIX builds against the mujoco 3.x installed under PREFIX (e.g. by
# tools/build-mujoco3.sh) instead of debian's 2.2.2: give it its own BUILD_DIR
# (docs/reference.md#mujoco-3).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mkdir -p "$build"
log=$build/build.log
if [ ! -f "$build/hbal" ]; then
  echo "build: the first build takes about 10 minutes on 2 cores (later ones seconds)"
fi
root=()
if [ -n "${HBAL_MUJOCO_ROOT:-}" ]; then
  root=(-DHBAL_MUJOCO_ROOT="$(realpath "$HBAL_MUJOCO_ROOT")")
  echo "build: against the mujoco in $HBAL_MUJOCO_ROOT"
elif grep -qs '^HBAL_MUJOCO_ROOT:PATH=.' "$build/CMakeCache.txt"; then
  root=(-DHBAL_MUJOCO_ROOT=)  # configured for another mujoco before: debian's again
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${root[@]}" > "$log" 2>&1 ||
  { cat "$log"; exit 1; }
# cmake's "[ NN%]" lines, one per 10 % step
progress() {
  local step=-1 line percent
  while IFS= read -r line; do
    printf '%s\n' "$line" >> "$log"
    if [[ $line =~ ^\[\ *([0-9]+)%\] ]]; then
      percent=${BASH_REMATCH[1]}
      if [ $((percent / 10)) -gt "$step" ]; then
        step=$((percent / 10))
        echo "build: ${percent}%"
      fi
    fi
  done
}
# pipefail: a failed build fails the pipeline
if ! cmake --build "$build" -j "$(nproc)" 2>&1 | progress; then tail -n 60 "$log"; exit 1; fi
echo "build: ok (log in $log)"
