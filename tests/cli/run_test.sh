#!/usr/bin/env bash
# hbal run and hbal check: the output folder, the exit code that follows the expectations, and
# a broken scenario that leaves no output behind.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check.sh"

# a short push with pictures: 0.4 s, snapshots every 0.1 s, 30 fps video
cat > "$tmp/short.yaml" <<YAML
name: short
robot: $repo/mjcf/humanoid.xml
duration: 0.4
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2}
pushes:
  - {body: chest, force: [100, 0, 0], start: 0.1, end: 0.2}
expect: {upright: true}
render: {snapshot_every: 0.1, width: 320, height: 240, video: true, fps: 30}
YAML
"$hbal" run "$tmp/short.yaml" --out "$tmp/out" > "$tmp/run.log" 2>&1
code=$?
check "run exits 0 when every expectation passes" test $code -eq 0
out=$tmp/out
for f in summary.json trajectory.csv q.png forces.png joints.png filmstrip.png video.mp4; do
  check "run writes $f" test -s "$out/$f"
done
check "run prints the push's ankle-strategy bound" \
  grep -q "push at chest: 100 N, ankle-strategy bound" "$tmp/run.log"
check "run says no joint reached its range" \
  grep -q "joint limits reached while controlled: none" "$tmp/run.log"
check "no temporary files are left" test -z "$(find "$out" -name '.hbal-tmp.*' -o -name '*.tmp*')"
check "four snapshots at 0.0, 0.1, 0.2, 0.3 s" test "$(ls "$out/snapshots" | wc -l)" -eq 4
python3 - "$out/summary.json" "$out/trajectory.csv" <<'PY' || fail=1
import csv, json, sys
s = json.load(open(sys.argv[1]))
ok = True
for key in ["name", "passed", "fell", "duration", "expectations", "timing", "joint_limits",
            "torque_max", "pushes", "capture_point"]:
    if key not in s:
        print("FAIL summary.json lacks", key); ok = False
for key in ["control_us_median", "step_us_median", "realtime_factor"]:
    if not s["timing"].get(key, 0) > 0:
        print("FAIL timing", key, s["timing"].get(key)); ok = False
if s["passed"] is not True or s["expectations"][0]["name"] != "upright":
    print("FAIL summary verdict", s["passed"], s["expectations"]); ok = False
rows = list(csv.reader(open(sys.argv[2])))
header = rows[0]
for column in ["time", "q1", "q2", "base_x", "com_z", "xi_x", "xi_y", "fz_left_foot", "fz_right_foot",
               "theta_left_knee", "tau_left_knee"]:
    if column not in header:
        print("FAIL trajectory.csv lacks", column); ok = False
if len(rows) != 1 + 400:
    print("FAIL trajectory.csv has", len(rows) - 1, "rows, not 400"); ok = False
# the feet carry the weight at the start (60 kg: 588.6 N, within 2 %)
fz = float(rows[1][header.index("fz_left_foot")]) + float(rows[1][header.index("fz_right_foot")])
if abs(fz - 588.6) > 0.02 * 588.6:
    print("FAIL vertical force", fz); ok = False
# a 100 N push takes no joint to its range
if s["joint_limits"] != []:
    print("FAIL joint limits reached", s["joint_limits"]); ok = False
# a 100 N push keeps the capture point inside the support polygon
if s["capture_point"]["first_outside_time"] is not None or not s["capture_point"]["min_margin"] > 0:
    print("FAIL capture point", s["capture_point"]); ok = False
# the 100 N push against its ankle-strategy bound: about 200 N at the chest's com for 0.1 s
push = s["pushes"][0]
if push["horizontal_force"] != 100 or not 0 < push["fraction_of_bound"] < 1:
    print("FAIL push bound", push); ok = False
print("ok   summary.json and trajectory.csv" if ok else "FAIL summary.json or trajectory.csv")
sys.exit(0 if ok else 1)
PY
duration=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$out/video.mp4")
# 12 frames at 30 fps: 0.4 s to within one frame
check "video lasts the scenario's 0.4 s ($duration)" \
  python3 -c "import sys; sys.exit(abs(float('$duration') - 0.4) > 0.034)"

# an expectation that fails: exit 1, and check's table names it
sed -e 's/name: short/name: strict/' -e 's/expect: {upright: true}/expect: {q_max: 1e-9}/' \
  -e '/^render/d' "$tmp/short.yaml" > "$tmp/strict.yaml"
"$hbal" check "$tmp/strict.yaml" --out-root "$tmp/check" > "$tmp/check.log" 2>&1
code=$?
check "check exits 1 when an expectation fails" test $code -eq 1
check "check's table names the failed expectation" grep -q "strict: q_max" "$tmp/check.log"

# --set: the strict scenario passes with a looser bound, and summary.json says what was set
"$hbal" run "$tmp/strict.yaml" --set expect.q_max=1 --set duration=0.2 --no-render --no-plots \
  --out "$tmp/set" > "$tmp/set.log" 2>&1
code=$?
check "run --set exits 0 once the bound is loosened" test $code -eq 0
check "run --set ran the overridden 0.2 s" python3 -c "
import json, sys
s = json.load(open('$tmp/set/summary.json'))
sys.exit(not (s['duration'] == 0.2 and s['overrides'] == ['expect.q_max=1', 'duration=0.2']))"
err=$("$hbal" run "$tmp/strict.yaml" --set expect.qmax=1 --out "$tmp/set_bad" 2>&1 >/dev/null)
code=$?
check "a misspelt --set key exits 1 with one line naming it ($err)" \
  test $code -eq 1 -a "$(printf '%s\n' "$err" | grep -c .)" -eq 1 -a \
  -n "$(grep -F "unknown key 'qmax'" <<<"$err")"
check "a misspelt --set key leaves no output" test ! -e "$tmp/set_bad"

# hbal sweep: one run per value, in order, each in its own folder; exit 0 though one fails
"$hbal" sweep "$tmp/strict.yaml" 'expect.q_max={}' 1 1e-9 --set duration=0.15 \
  --out-root "$tmp/sweep" > "$tmp/sweep.log" 2>&1
code=$?
check "sweep exits 0 when every run ran" test $code -eq 0
check "sweep's first row is 1, passed" grep -Eq '^1 +passed' "$tmp/sweep.log"
check "sweep's second row is 1e-9, failed" grep -Eq '^1e-9 +FAILED' "$tmp/sweep.log"
check "sweep wrote a folder per value" test -s "$tmp/sweep/strict_sweep/1/summary.json" -a \
  -s "$tmp/sweep/strict_sweep/1e-9/summary.json"
# a yaml list as one value stays whole: one run with the force [100, 0, 0]
"$hbal" sweep "$tmp/strict.yaml" 'pushes.0.force={}' '[100,0,0]' --set duration=0.15 \
  --out-root "$tmp/sweep_list" > "$tmp/sweep_list.log" 2>&1
check "sweep keeps a list value whole" grep -Eq '^\[100,0,0\] +FAILED' "$tmp/sweep_list.log"
check "sweep ran the list value once" \
  python3 -c "import glob, sys; sys.exit(len(glob.glob('$tmp/sweep_list/strict_sweep/*/summary.json')) != 1)"
err=$("$hbal" sweep "$tmp/strict.yaml" 'expect.q_max={}' 1 --sett x --out-root "$tmp/sweep_bad" \
  2>&1 >/dev/null)
code=$?
check "sweep with a misspelt option exits 1 with one line naming it ($err)" \
  test $code -eq 1 -a -n "$(grep -F -- "--sett" <<<"$err")"
err=$("$hbal" sweep "$tmp/strict.yaml" 'expect.q_max=1' 1 2 --out-root "$tmp/sweep_bad" \
  2>&1 >/dev/null)
code=$?
check "sweep without {} exits 1 with one line ($err)" \
  test $code -eq 1 -a "$(printf '%s\n' "$err" | grep -c .)" -eq 1 -a -n "$(grep -F "{}" <<<"$err")"
check "sweep without {} runs nothing" test ! -e "$tmp/sweep_bad"

# hbal limit: bisection between a force survived and one not, to the tolerance; every value
# survived lies below every value that fails. survived is expect.recovered: 1.5 s, so that a
# survived push has settled over the last 0.5 s
"$hbal" limit "$tmp/strict.yaml" 'pushes.0.force=[{}, 0, 0]' 100 400 --tolerance 20 \
  --set duration=1.5 --out-root "$tmp/limit" > "$tmp/limit.log" 2>&1
code=$?
check "limit exits 0 once bracketed" test $code -eq 0
python3 - "$tmp/limit.log" <<'PY' || fail=1
import re, sys
lines = open(sys.argv[1]).read().splitlines()
rows = [l.split() for l in lines[1:] if re.match(r"^[0-9.]+ +(survives|fails)", l)]
survived = [float(r[0]) for r in rows if r[1] == "survives"]
failed = [float(r[0]) for r in rows if r[1] == "fails"]
last = re.match(r"largest survived (\S+), fails at (\S+)", lines[-1])
ok = bool(last) and survived and failed and max(survived) < min(failed)
ok = ok and float(last.group(1)) == max(survived) and float(last.group(2)) == min(failed)
ok = ok and min(failed) - max(survived) <= 20 and len(rows) >= 4
print("ok   limit brackets the largest force survived" if ok else "FAIL limit: " + repr(lines))
sys.exit(0 if ok else 1)
PY
err=$("$hbal" limit "$tmp/strict.yaml" 'pushes.0.force=[{}, 0, 0]' 400 500 --set duration=1.5 \
  --out-root "$tmp/limit_low" 2>&1 >/dev/null)
check "limit whose LOW fails exits 1 with one line ($err)" \
  test $? -eq 1 -a -n "$(grep -F "does not survive LOW = 400" <<<"$err")"
err=$("$hbal" limit "$tmp/strict.yaml" 'pushes.0.force=[{}, 0, 0]' 10 50 --set duration=1.5 \
  --out-root "$tmp/limit_high" 2>&1 >/dev/null)
check "limit whose HIGH survives exits 1 with one line ($err)" \
  test $? -eq 1 -a -n "$(grep -F "survives HIGH = 50" <<<"$err")"

# a broken scenario: one line, exit 1, no output folder
printf 'name: broken\nrobot: %s/mjcf/humanoid.xml\nduration: -1\ncontrollers: []\n' "$repo" \
  > "$tmp/broken.yaml"
err=$("$hbal" run "$tmp/broken.yaml" --out "$tmp/broken_out" 2>&1 >/dev/null)
code=$?
check "broken scenario exits 1" test $code -eq 1
check "broken scenario gives one line naming file and line ($err)" \
  test "$(printf '%s\n' "$err" | grep -c .)" -eq 1 -a -n "$(grep -F "broken.yaml:3:" <<<"$err")"
check "broken scenario leaves no output" test ! -e "$tmp/broken_out"

# issue 34, item 12: a push of 1e308 N ended in "tip bound: the centre of mass is on the support
# polygon's edge", naming no file or key (its squared norm overflowed). it is a run now: its
# ankle bound the shoulder push's, the robot diverging at once, a fall; nothing on stderr
sed 's/force: \[100, 0, 0\]/force: [1e308, 0, 0]/' "$tmp/short.yaml" > "$tmp/huge.yaml"
"$hbal" run "$tmp/huge.yaml" --no-render --no-plots --out "$tmp/huge" > "$tmp/huge.log" \
  2> "$tmp/huge.err"
code=$?
check "a push of 1e308 N: exit 1, its expectation failed, no error ($(cat "$tmp/huge.err"))" \
  test $code -eq 1 -a ! -s "$tmp/huge.err"
python3 - "$tmp/huge/summary.json" <<'SUMMARY'
import json, sys
s = json.load(open(sys.argv[1]))
push = s["pushes"][0]
ok = s["fell"] and push["horizontal_force"] == 1e308
# the bound of a rigid robot pivoting on its soles' edge: a few hundred newtons, finite
ok = ok and 10 < push["ankle_bound_force"] < 1000
print(("ok   " if ok else "FAIL ") + "a push of 1e308 N: a fall and a finite bound: " + repr(push))
sys.exit(0 if ok else 1)
SUMMARY
[ $? -eq 0 ] || fail=1
exit $fail
