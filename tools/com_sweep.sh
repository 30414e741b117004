#!/usr/bin/env bash
# how far left each paper controller moves the com: reruns com_left_k2 and com_left_k5 with the
# target's com shift changed (hbal run --set; same ik, weights, gains and duration) and prints a
# markdown table: falls, or the final com error, the right foot's smallest vertical force after
# 0.5 s and the fidelity (overall normalised rms of q_full - q_reduced). usage:
#   [HBAL=path/to/hbal] tools/com_sweep.sh [SHIFT ...]   (default 0.03 0.05 0.07 0.09 0.11 m)
set -euo pipefail
cd "$(dirname "$0")/.."
hbal=${HBAL:-build/hbal}
[ -n "${HBAL:-}" ] || tools/build.sh > /dev/null
shifts=("$@")
[ ${#shifts[@]} -eq 0 ] && shifts=(0.03 0.05 0.07 0.09 0.11)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| scenario |'; for y in "${shifts[@]}"; do printf ' %s m |' "$y"; done; printf '\n'
printf '| --- |'; for y in "${shifts[@]}"; do printf ' --- |'; done; printf '\n'
for s in com_left_k2 com_left_k5; do
  printf '| %s |' "$s"
  for y in "${shifts[@]}"; do
    out="$work/${s}_$y"
    "$hbal" run "scenarios/$s.yaml" \
      --set "controllers.0.nominal_pose={from: upright, com_shift: [0, $y, 0]}" --out "$out" \
      --no-render --no-plots > /dev/null 2>&1 || true
    python3 - "$out" <<'PY'
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
if s["fell"]:
    print(" falls %.2f s |" % s["fall_time"], end="")
else:
    rows = csv.DictReader(open(sys.argv[1] + "/trajectory.csv"))
    fz = min(float(r["fz_right_foot"]) for r in rows if float(r["time"]) >= 0.5)
    print(" com error %.1f mm, right foot ≥ %.0f N, fidelity %.2f |"
          % (1e3 * s["final_com_error"], fz, s["fidelity"]["overall"]), end="")
PY
  done
  printf '\n'
done
