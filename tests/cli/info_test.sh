#!/usr/bin/env bash
# hbal info prints the robot's sizes and, with both feet as contacts, nv 38 and rank 26.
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
one=$("$hbal" info "$repo/mjcf/humanoid.xml" --contacts left_foot) || { echo "one foot failed"; exit 1; }
grep -qx "rank 32" <<<"$one" || { echo "one foot: missing line: rank 32"; fail=1; }
exit $fail
