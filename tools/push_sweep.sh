#!/usr/bin/env bash
# the largest push each paper controller survives: reruns the four push scenarios with the force
# scaled (hbal run --set; same timing, point, weights and gains) and prints a markdown table.
# usage: [HBAL=path/to/hbal] tools/push_sweep.sh [FORCE ...]   (default 100 125 150 175 200 N)
set -euo pipefail
cd "$(dirname "$0")/.."
hbal=${HBAL:-build/hbal}
[ -n "${HBAL:-}" ] || tools/build.sh > /dev/null
forces=("$@")
[ ${#forces[@]} -eq 0 ] && forces=(100 125 150 175 200)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| scenario |'; for f in "${forces[@]}"; do printf ' %s N |' "$f"; done; printf '\n'
printf '| --- |'; for f in "${forces[@]}"; do printf ' --- |'; done; printf '\n'
for s in push_trunk_k2 push_trunk_k5 push_shoulder_k2 push_shoulder_k5; do
  printf '| %s |' "$s"
  for f in "${forces[@]}"; do
    out="$work/${s}_$f"
    "$hbal" run "scenarios/$s.yaml" --set "pushes.0.force=[$f, 0, 0]" --out "$out" --no-render \
      --no-plots > /dev/null 2>&1 || true
    python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
if s["fell"]:
    print(" falls %.2f s |" % s["fall_time"], end="")
else:
    print(" stands, tilt %.3f |" % s["foot_tilt_max"], end="")
PY
  done
  printf '\n'
done
