#!/usr/bin/env python3
"""the markdown table of docs/results.md's "MuJoCo 2.2 and 3.5 side by side": every scenario's
verdict (hbal check: every expectation passed) and fall time in two builds' scenario runs (ctest
writes BUILD/scenario_runs/NAME/summary.json), the expectations that failed in either.

  tools/dev/outcomes_table.py build/scenario_runs build-mujoco3/scenario_runs
"""
import json
import os
import sys


def load(folder):
    runs = {}
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, "summary.json")
        if os.path.exists(path):
            runs[name] = json.load(open(path))
    return runs


def verdict(summary):
    if summary is None:
        return "not run"
    text = "pass" if summary["passed"] else "FAIL"
    failed = [e["name"] for e in summary["expectations"] if not e["passed"]]
    if failed:
        text += " (" + ", ".join(failed) + ")"
    return text


def fall(summary):
    if summary is None or not summary["fell"]:
        return "-"
    return "%.3f s" % summary["fall_time"]


def main():
    a, b = load(sys.argv[1]), load(sys.argv[2])
    version = lambda runs: next(iter(runs.values())).get("mujoco_version", "?") if runs else "?"
    va, vb = version(a), version(b)
    print("| scenario | %s | fall %s | %s | fall %s | same |" % (va, va, vb, vb))
    print("| --- | --- | --- | --- | --- | --- |")
    for name in sorted(set(a) | set(b)):
        sa, sb = a.get(name), b.get(name)
        same = (sa is not None and sb is not None and sa["passed"] == sb["passed"] and
                sa["fell"] == sb["fell"])
        print("| %s | %s | %s | %s | %s | %s |" % (name, verdict(sa), fall(sa), verdict(sb),
                                                   fall(sb), "yes" if same else "**no**"))


if __name__ == "__main__":
    main()
