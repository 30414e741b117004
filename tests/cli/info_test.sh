#!/usr/bin/env bash
# hbal info prints the robot's sizes and, with both feet as contacts, nv 38 and rank 26, and
# its support margins; with --push, the ankle-strategy bound on a push.
set -u
hbal=$1
repo=$2
out=$("$hbal" info "$repo/mjcf/humanoid.xml" --contacts left_foot,right_foot --pose upright) || {
  echo "hbal info failed"; exit 1; }
echo "$out"
fail=0
for line in "nv 38" "nq 39" "nu 32" "constraints 12" "rank 26"; do
  grep -qx "$line" <<<"$out" || { echo "missing line: $line"; fail=1; }
done
# upright, the com is over the middle of the soles (mjcf/README.md): equal margins ahead and
# behind, to 0.1 mm (the printed digits)
margins=$(grep '^support_margin ' <<<"$out") || { echo "missing support_margin"; fail=1; }
read -r _ _ ahead _ behind _ _ _ _ <<<"$margins"
awk -v a="$ahead" -v b="$behind" 'BEGIN { exit !(a > 0.05 && (a - b < 1e-4 && b - a < 1e-4)) }' ||
  { echo "support margins not symmetric: $margins"; fail=1; }
push=$("$hbal" info "$repo/mjcf/humanoid.xml" --contacts left_foot,right_foot --pose upright \
  --push chest) || { echo "hbal info --push failed"; exit 1; }
high=$("$hbal" info "$repo/mjcf/humanoid.xml" --contacts left_foot,right_foot --pose upright \
  --push chest --push-point 0,0,0.3) || { echo "hbal info --push-point failed"; exit 1; }
echo "$push" | tail -2
echo "$high" | tail -2
# a push higher up the same body has a longer lever about the toes: a smaller bound
low_force=$(awk '/^tip_bound/ { print $6 }' <<<"$push")
high_force=$(awk '/^tip_bound/ { print $6 }' <<<"$high")
awk -v l="$low_force" -v h="$high_force" 'BEGIN { exit !(l > 0 && h > 0 && h < l) }' ||
  { echo "tip bound not smaller higher up: $low_force vs $high_force"; fail=1; }
one=$("$hbal" info "$repo/mjcf/humanoid.xml" --contacts left_foot) || { echo "one foot failed"; exit 1; }
grep -qx "rank 32" <<<"$one" || { echo "one foot: missing line: rank 32"; fail=1; }
exit $fail
