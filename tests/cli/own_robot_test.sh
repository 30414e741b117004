#!/usr/bin/env bash
# a robot nobody here wrote (MuJoCo's humanoid from libmujoco-samples: capsule feet, no
# keyframe, its own body names) through hbal info and derive, as docs/own_robot.md walks it;
# and a floorless mesh-footed robot in a read-only folder whose name holds quotes.
set -u
hbal=$1
repo=$2
humanoid=/usr/share/mujoco/model/humanoid/humanoid.xml
[ -f "$humanoid" ] || { echo "missing $humanoid (tools/install-deps.sh installs libmujoco-samples)"; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/hbal own robot \"q\" 'a'.XXXXXX")
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
fail=0
has() {  # has OUTPUT LINE: the exact line is in the output
  grep -qxF -- "$2" <<<"$1" || { echo "missing line: $2"; fail=1; }
}

# 1. without contacts: sizes, the roles the rules find (torso is its free joint's body)
out=$("$hbal" info "$humanoid") || { echo "info failed"; exit 1; }
for line in "nv 27" "nu 21" "floor the model's" "base torso" "torso torso"; do has "$out" "$line"; done

# 2. the default pose floats above the floor: all it can print, then one error naming the fix
out=$("$hbal" info "$humanoid" --contacts left_foot,right_foot 2> "$work/err")
code=$?
err=$(cat "$work/err")
[ $code -eq 1 ] || { echo "floating pose: exit $code, not 1"; fail=1; }
has "$out" "knees left_knee(-1) right_knee(-1)"
has "$out" "pose default"
[ "$(wc -l < "$work/err")" -eq 1 ] || { echo "not one error line: $err"; fail=1; }
grep -q "^hbal: error: .*left_foot' is 0.215 m above the floor.*--pose stand" <<<"$err" ||
  { echo "unexpected error: $err"; fail=1; }

# 3. the stand pose: both feet hold τ₀, rank 15 (27 dof less 12 constraints), saved and read back
out=$("$hbal" info "$humanoid" --contacts left_foot,right_foot --pose stand \
  --save-pose "$work/stand.json") || { echo "info --pose stand failed"; exit 1; }
for line in "pose stand" "constraints 12, independent 12" "rank 15" "tau0_floor_can_hold yes"; do
  has "$out" "$line"
done
again=$("$hbal" info "$humanoid" --contacts left_foot,right_foot --qpos-file "$work/stand.json") ||
  { echo "info --qpos-file of the saved pose failed"; exit 1; }
# the same pose: the same margins, to the printed digits
[ "$(grep ^support_margin <<<"$out")" = "$(grep ^support_margin <<<"$again")" ] ||
  { echo "the saved pose differs"; fail=1; }

# 4. derive k = 5 there: mode 1 moves the com along x, mode 2 along y (paper Fig. 2's pattern)
"$hbal" derive "$humanoid" --contacts left_foot,right_foot --pose stand --order 5 \
  -o "$work/model.json" > "$work/derive.log" || { cat "$work/derive.log"; echo "derive failed"; exit 1; }
python3 - "$work/model.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
x, y = d["com_directions"][0], d["com_directions"][1]
ok = d["rank"] == 15 and d["k"] == 5
# a mode "along x": its com direction's x part at least 10 times its y and z parts
ok = ok and abs(x[0]) > 10 * max(abs(x[1]), abs(x[2])) and abs(y[1]) > 10 * max(abs(y[0]), abs(y[2]))
print("com directions of modes 1, 2:", x, y)
sys.exit(0 if ok else 1)
PY

# 5. a floorless robot with mesh feet in a read-only folder named with quotes and spaces
folder="$work/robot \"b\" & 'c'"
mkdir -p "$folder/meshes"
cp "$repo/tests/robots/hex_foot.obj" "$folder/meshes/foot.obj"
cat > "$folder/robot.xml" <<'XML'
<mujoco model="floorless">
  <compiler meshdir="meshes"/>
  <asset><mesh name="foot" file="foot.obj"/></asset>
  <worldbody>
    <body name="hull" pos="0 0 1"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="5"/>
      <body name="shoe" pos="0 0 -0.3"><joint name="ankle" axis="0 1 0"/>
        <geom type="mesh" mesh="foot" mass="1"/></body></body>
  </worldbody>
</mujoco>
XML
chmod -R a-w "$folder"
out=$("$hbal" info "$folder/robot.xml") || { echo "info of the floorless robot failed"; exit 1; }
has "$out" "floor added (the model has none; --floor none to refuse)"
[ "$(ls "$folder")" = "$(printf 'meshes\nrobot.xml')" ] || { echo "files written in the robot's folder"; fail=1; }
out=$("$hbal" info "$folder/robot.xml" --floor none) || { echo "info --floor none failed"; exit 1; }
has "$out" "floor none"

# 6. an unsupported equality constraint: everything else printed, then one error naming it
sed 's|</worldbody>|</worldbody><equality><weld name="glue" body1="pelvis" body2="torso"/></equality>|' \
  "$repo/tests/robots/capsule_feet.xml" > "$work/welded.xml"
out=$("$hbal" info "$work/welded.xml" 2> "$work/err")
[ $? -eq 1 ] || { echo "weld: not exit 1"; fail=1; }
grep -q "^equality_constraints 1 active" <<<"$out" || { echo "weld: sizes not printed first"; fail=1; }
grep -q "^hbal: error: .*equality constraint 'glue' is a weld constraint" "$work/err" ||
  { echo "weld: unexpected error: $(cat "$work/err")"; fail=1; }
exit $fail
