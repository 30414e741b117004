#!/usr/bin/env python3
"""A copy of an MJCF robot whose motors are force-limited to a fraction of the peak torques of a run.

    tools/torque_budget.py TRAJECTORY.csv ROBOT.xml OUT.xml FRACTION

For every <motor name="N" .../> of ROBOT.xml that trajectory.csv has a column tau_N for, OUT.xml
gets forcelimited="true" forcerange="-L L" with L = FRACTION * max |tau_N| over the run: how a
robot with smaller motors does on the same scenario (docs/results.md, "Torque limits"). The text
is edited in place (MuJoCo's files may hold what a strict XML parser refuses, such as "--" in a
comment); a motor the run has no column for is an error, and so is a motor already limited.
"""
import csv
import re
import sys


def peak_torques(path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        columns = {i: name[4:] for i, name in enumerate(header) if name.startswith("tau_")}
        peak = {name: 0.0 for name in columns.values()}
        for row in rows:
            for i, name in columns.items():
                peak[name] = max(peak[name], abs(float(row[i])))
    return peak


def main(argv):
    if len(argv) != 5:
        sys.exit("usage: torque_budget.py TRAJECTORY.csv ROBOT.xml OUT.xml FRACTION")
    trajectory, robot, out, fraction = argv[1], argv[2], argv[3], float(argv[4])
    if not fraction > 0:
        sys.exit("torque_budget.py: FRACTION must be positive, not %s" % argv[4])
    peak = peak_torques(trajectory)
    text = open(robot).read()

    def limited(match):
        name, rest = match.group(1), match.group(2)
        if name not in peak:
            sys.exit("torque_budget.py: %s has no column tau_%s" % (trajectory, name))
        if "forcerange" in rest or "forcelimited" in rest:
            sys.exit("torque_budget.py: motor %s of %s is limited already" % (name, robot))
        limit = fraction * peak[name]
        return '<motor name="%s"%s forcelimited="true" forcerange="%.17g %.17g"/>' % (
            name, rest, -limit, limit)

    text, count = re.subn(r'<motor name="([^"]+)"([^/>]*)/>', limited, text)
    if count == 0:
        sys.exit("torque_budget.py: %s has no <motor name=...> element" % robot)
    with open(out, "w") as f:
        f.write(text)
    print("wrote %s: %d motors limited to %g of their peak torques" % (out, count, fraction))


if __name__ == "__main__":
    main(sys.argv)
