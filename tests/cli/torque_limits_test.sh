#!/usr/bin/env bash
# the model's torque limits (issue 33 item 4): the paper's shoulder push on the paper-class
# robot whose motors are force-limited to half the peak torques the unlimited run uses
# (tools/torque_budget.py). every |τ_i| of trajectory.csv stays within its limit, summary.json and
# the console report the bounds held; and limits 5 % above the peaks are never reached, so that
# run is the unlimited one to the byte (a robot whose limits do not bind is unchanged).
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check.sh"
scenario=$repo/scenarios/paper/push_shoulder_k5.yaml
"$hbal" run "$scenario" --no-render --no-plots --out "$tmp/free" > "$tmp/free.log" 2>&1
check "the unlimited run recovers" test $? -eq 0
for fraction in 0.5 1.05; do
  python3 "$repo/tools/torque_budget.py" "$tmp/free/trajectory.csv" "$repo/mjcf/humanoid_paper.xml" \
    "$tmp/limited_$fraction.xml" "$fraction" > /dev/null || { echo "FAIL torque_budget.py"; exit 1; }
  "$hbal" run "$scenario" --no-render --no-plots --out "$tmp/run_$fraction" \
    --set "robot=$tmp/limited_$fraction.xml" > "$tmp/run_$fraction.log" 2>&1
  code=$?
  check "limits at $fraction of the peaks: a judged run (exit $code)" test $code -le 1
  grep -h "fell at\|passed\|FAILED\|torque bounds" "$tmp/run_$fraction.log" | head -3
done
# |τ_i| ≤ L_i on every row, to 1e-8 relative: the controller's τ is clamped to the bounds, and
# trajectory.csv writes it to 9 significant digits (5e-9 relative at most)
python3 - "$tmp/free/trajectory.csv" "$tmp/run_0.5/trajectory.csv" "$tmp/run_0.5/summary.json" <<'PY' || fail=1
import csv, json, sys
def columns(path):
    rows = list(csv.reader(open(path)))
    head = rows[0]
    return {h[4:]: [abs(float(r[i])) for r in rows[1:]] for i, h in enumerate(head) if h.startswith("tau_")}
free, limited = columns(sys.argv[1]), columns(sys.argv[2])
worst = max(max(limited[n]) / (0.5 * max(free[n])) for n in free)
print(("ok  " if worst <= 1 + 1e-8 else "FAIL") + " largest |tau_i| / limit_i over the run: %.12f" % worst)
s = json.load(open(sys.argv[3]))
a = s["actuators"]
held = len(a["bounds_active"])
ok = a["bounded"] == len(free) and held > 0 and all(e["seconds"] > 0 for e in a["bounds_active"])
print(("ok  " if ok else "FAIL") + " summary.json: %d actuators bounded, %d bounds held (%s ...)" %
      (a["bounded"], held, ", ".join("%s %s %.3f s" % (e["actuator"], e["bound"], e["seconds"])
                                      for e in a["bounds_active"][:3])))
sys.exit(0 if worst <= 1 + 1e-8 and ok else 1)
PY
check "the console names the bounds held" grep -q "torque bounds of 32 actuators, held at one: [a-z]" "$tmp/run_0.5.log"
check "limits never reached change nothing: the same trajectory.csv" \
  cmp -s "$tmp/free/trajectory.csv" "$tmp/run_1.05/trajectory.csv"
check "and it reports none held" grep -q "torque bounds of 32 actuators, held at one: none" \
  "$tmp/run_1.05.log"
exit $fail
