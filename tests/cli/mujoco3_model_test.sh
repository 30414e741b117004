#!/usr/bin/env bash
# the mujoco the binary runs on, and a model that needs mujoco 3 (tests/robots/position_servos.xml:
# position servos with dampratio). hbal info prints the library's version, VERSION (the header's,
# from cmake: the rpath found the library built against). under 2.2.2 the model is one line of
# error naming the file and the line of dampratio, exit 1; under 3.x it loads: 13 position
# servos (one a joint), the stand pose's constrained rank nv - 12 = 7 as the motor-driven
# capsule_feet.xml's (the actuators do not enter Φ).
#   mujoco3_model_test.sh HBAL REPO VERSION
set -u
hbal=$1
repo=$2
version=$3
model=$repo/tests/robots/position_servos.xml
fail=0
plain=$("$hbal" info "$repo/tests/robots/capsule_feet.xml") || { echo "info failed"; exit 1; }
grep -qx "mujoco $version" <<<"$plain" || {
  echo "expected the line 'mujoco $version' in:"; echo "$plain"; fail=1; }
if [ "${version%%.*}" -lt 3 ]; then
  line=$(grep -n 'dampratio=' "$model" | head -n 1 | cut -d: -f1)
  expected="hbal: error: $model:$line: <position>'s attribute 'dampratio' needs MuJoCo 3"
  expected+=" (this build uses MuJoCo $version; see docs/reference.md#mujoco-3)"
  err=$("$hbal" info "$model" 2>&1 >/dev/null)
  code=$?
  [ "$code" -eq 1 ] || { echo "exit $code, expected 1"; fail=1; }
  [ "$err" = "$expected" ] || {
    echo "stderr:"; echo "$err"; echo "expected:"; echo "$expected"; fail=1; }
else
  out=$("$hbal" info "$model" --pose stand --contacts left_foot,right_foot) || {
    echo "info on $model failed under mujoco $version"; exit 1; }
  echo "$out"
  for expected in "mujoco $version" "nu 13" "rank 7"; do
    grep -qx "$expected" <<<"$out" || { echo "missing line: $expected"; fail=1; }
  done
fi
[ $fail -eq 0 ] && echo "mujoco $version: ok"
exit $fail
