#!/usr/bin/env bash
# hbal info and derive on the small test robots whose feet are not boxes (tests/robots/): two
# capsules per foot (soles of 4 points) and a hexagonal mesh per foot (6 points). the floor holds
# τ₀ (no warning, every corner force pushing, the eq. (8) residual at round-off), the rank is
# nv − 12 = 7 and the first two modes lean the com along x and y.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for feet in capsule mesh; do
  robot="$repo/tests/robots/${feet}_feet.xml"
  info=$("$hbal" info "$robot" --pose stand --contacts left_foot,right_foot) || {
    echo "$feet: info failed"; exit 1; }
  python3 - "$feet" <<PY || { echo "$info"; exit 1; }
import sys
values = {}
for line in """$info""".splitlines():
    parts = line.split()
    if len(parts) >= 2:
        values[parts[0]] = parts[1:]
feet = sys.argv[1]
assert values["rank"][0] == "7", values.get("rank")
# eq. (8) holds to round-off; every corner force pushes (the robot's 48 kg on 8 or 12 points)
assert float(values["tau0_residual"][0]) < 1e-8, values["tau0_residual"]
assert float(values["tau0_min_corner_fz"][0]) > 1.0, values["tau0_min_corner_fz"]
print(feet, "info ok")
PY
  out=$("$hbal" derive "$robot" --pose stand --contacts left_foot,right_foot --order 2 \
    -o "$tmp/$feet.json") || { echo "$feet: derive failed"; exit 1; }
  echo "$out"
  if grep -q "warning" <<<"$out"; then echo "$feet: derive warns"; exit 1; fi
  modes=$("$hbal" modes "$tmp/$feet.json") || { echo "$feet: modes failed"; exit 1; }
  echo "$modes"
  grep -E '^mode 1:.*along \([+-](0\.9[0-9]{2}|1\.000) ' <<<"$modes" >/dev/null || {
    echo "$feet: mode 1 not along x"; exit 1; }
  grep -E '^mode 2:.*along \([+-]0\.[0-9]{3} [+-](0\.9[0-9]{2}|1\.000) ' <<<"$modes" >/dev/null || {
    echo "$feet: mode 2 not along y"; exit 1; }
done
echo "test robots ok"
