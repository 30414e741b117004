#!/usr/bin/env bash
# robots as they ship (issue 33): tests/robots/servo_humanoid.xml (position servos with force
# limits, a sole out of level, no floor, keyframe, camera or foot names) and
# tests/robots/five_joint_legs.xml (no ankle roll). hbal finds their feet, says how, refuses
# servos for torque control in one line unless made motors, and renders without a camera of
# theirs; a camera the scenario names that the model lacks is an error at its file and line.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check.sh"
robots=$repo/tests/robots

# feet found from the tree, and how; the actuators counted by kind
"$hbal" info "$robots/servo_humanoid.xml" > "$tmp/info.txt" 2>&1
check "info of a model without foot names exits 0" test $? -eq 0
check "and names the feet it found and how" grep -qx \
  "contacts_found l_ankle_roll_link, r_ankle_roll_link: the lowest body with collision geoms of each leg (within 3 cm of the robot's lowest point)" \
  "$tmp/info.txt"
check "its actuators by kind" grep -qx \
  "actuators 0 motors, 17 position servos, 0 velocity servos, 0 other; force-limited 17" \
  "$tmp/info.txt"
"$hbal" info "$robots/servo_humanoid.xml" --pose stand > "$tmp/stand.txt" 2>&1
check "a stand pose on the found feet, its soles levelled first" grep -qx \
  "tau0_floor_can_hold yes" "$tmp/stand.txt"
"$hbal" info "$robots/five_joint_legs.xml" --pose stand > "$tmp/five.txt" 2>&1
check "legs of five joints: the independent constraint count" grep -qx \
  "constraints 12, independent 11" "$tmp/five.txt"

# a model with no two feet: info still describes it; a pose on its feet is one line
cat > "$tmp/one_leg.xml" <<'XML'
<mujoco><worldbody><geom type="plane" size="5 5 0.1"/>
  <body name="hopper" pos="0 0 0.6"><freejoint/><geom type="capsule" size="0.05" fromto="0 0 0 0 0 0.3"/>
    <body name="leg"><joint name="knee" axis="0 1 0"/><geom type="capsule" size="0.04" fromto="0 0 0 0 0 -0.5"/></body>
  </body></worldbody><actuator><motor joint="knee"/></actuator></mujoco>
XML
"$hbal" info "$tmp/one_leg.xml" > "$tmp/one.txt" 2>&1
check "a one-legged model is still described (exit 0)" test $? -eq 0
check "with why no feet were found and how to name them" grep -q \
  "^contacts none found (.*cannot tell the feet: 1 bodies reach within 3 cm of the robot's lowest point (leg); name the contact bodies with --contacts" \
  "$tmp/one.txt"
"$hbal" info "$tmp/one_leg.xml" --pose stand > /dev/null 2> "$tmp/one_stand.txt"
code=$?
check "a stand pose on no feet: exit 1" test $code -eq 1
check "in one line hbal: error: ... --contacts" \
  bash -c "[ \$(wc -l < '$tmp/one_stand.txt') -eq 1 ] && grep -q '^hbal: error: .*--contacts A,B' '$tmp/one_stand.txt'"

# servos and torque control: one line unless made motors
"$hbal" run "$robots/stand_servo_humanoid.yaml" --set actuators=model --no-render --no-plots \
  --out "$tmp/servos" > /dev/null 2> "$tmp/servos.txt"
code=$?
check "torque control of servos refused: exit 1" test $code -eq 1
check "in one line naming the servo and actuators: torque" bash -c \
  "grep -c . '$tmp/servos.txt' | grep -qx 1 && grep -q \"^hbal: error: .*actuator 'waist_pitch' is a position servo.*actuators: torque\" '$tmp/servos.txt'"

# rendered without a camera of its own: the side view it gets shows it
"$hbal" run "$robots/push_servo_humanoid.yaml" --set duration=0.3 --set render.snapshot_every=0.1 \
  --no-plots --out "$tmp/pictures" > "$tmp/pictures.txt" 2>&1
code=$?
check "a model without cameras renders (exit $code)" test $code -le 1
check "its snapshots written" test -s "$tmp/pictures/snapshots/t_00.20.png"
# a camera the scenario names that the model lacks: its file and line
sed 's/render: {snapshot_every: 1.0,/render: {camera: top, snapshot_every: 1.0,/' \
  "$robots/push_servo_humanoid.yaml" > "$robots/.camera_test_$$.yaml"
"$hbal" run "$robots/.camera_test_$$.yaml" --set duration=0.3 --out "$tmp/camera" \
  > /dev/null 2> "$tmp/camera.txt"
code=$?
rm -f "$robots/.camera_test_$$.yaml"
line=$(grep -n "^render:" "$robots/push_servo_humanoid.yaml" | cut -d: -f1)
check "an unknown camera: exit 1" test $code -eq 1
check "at the scenario's file and line $line, in one line" grep -qx \
  "hbal: error: .*\.camera_test_$$.yaml:$line: render: unknown camera 'top'; cameras: free" \
  "$tmp/camera.txt"
exit $fail
