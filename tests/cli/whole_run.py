#!/usr/bin/env python3
"""whole_run.py FOLDER CODE ERR FRAMES ROWS: one line per problem of a rendered run into FOLDER
that exited CODE with stderr in the file ERR (safe_runs_test.sh, a full disk): a run that ended
(exit 0, or 1 with its summary's passed false) with every file and no line on stderr, or exit 1
with one line `hbal: error: ...`; and whatever the folder holds is whole (a png to its IEND,
json that parses, trajectory.csv of ROWS rows, a video that decodes to FRAMES frames), no
temporary left. no line: no problem."""
import glob
import json
import os
import subprocess
import sys


def problems(folder, code, err, frames, rows):
    found = []
    names = {os.path.relpath(p, folder)
             for p in glob.glob(os.path.join(glob.escape(folder), "**"), recursive=True)
             + glob.glob(os.path.join(glob.escape(folder), "**", ".*"), recursive=True)}
    summary = os.path.join(folder, "summary.json")
    ended = code == 0 or (code == 1 and not err and os.path.exists(summary) and
                          json.load(open(summary)).get("passed") is False)
    if ended:
        if err:
            found.append("exit 0 with %s" % err)
        for f in ("summary.json", "trajectory.csv", "video.mp4", "filmstrip.png", "q.png",
                  "forces.png", "com.png", "joints.png", "snapshots/t_00.00.png"):
            if f not in names:
                found.append("exit %d without %s" % (code, f))
    elif code != 1 or len(err) != 1 or not err[0].startswith("hbal: error: "):
        found.append("exit %d with %s" % (code, err))
    for name in sorted(names):
        path = os.path.join(folder, name)
        if os.path.isdir(path):
            continue
        if ".hbal-tmp." in name or ".tmp." in name:
            found.append("a temporary left: " + name)
        elif name.endswith(".png"):
            data = open(path, "rb").read()
            if not data.startswith(b"\x89PNG\r\n\x1a\n") or not data.endswith(b"IEND\xaeB`\x82"):
                found.append(name + " is no whole png")
        elif name.endswith(".json"):
            try:
                json.load(open(path))
            except ValueError:
                found.append(name + " is no json")
        elif name == "trajectory.csv":
            lines = open(path).read().split("\n")
            if len(lines) != rows + 2 or lines[-1] != "":
                found.append("trajectory.csv has %d lines" % (len(lines) - 1))
        elif name == "video.mp4":
            decoded = subprocess.run(
                ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                 "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", path],
                capture_output=True, text=True).stdout.strip()
            if decoded != str(frames):
                found.append("video.mp4 decodes to %r frames" % decoded)
    return found


if __name__ == "__main__":
    folder, code, err, frames, rows = sys.argv[1:]
    lines = open(err).read().splitlines()
    for line in problems(folder, int(code), lines, int(frames), int(rows)):
        print(line)
