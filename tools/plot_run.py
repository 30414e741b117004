#!/usr/bin/env python3
"""plots of one hbal run: reads DIR/trajectory.csv (and DIR/summary.json), writes DIR/q.png,
DIR/q_fidelity.png, DIR/forces.png, DIR/com.png, DIR/joints.png."""
import itertools
import json
import os
import re
import signal
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import plot_modes  # noqa: E402  (beside this script: its save)

# the columns the figures draw; the others (tau_, qhat, u, ...) are not read
PLOTTED = re.compile(r"time$|q\d+$|qred\d+$|fz_|com_[xyz]$|xi_[xy]$|base_z$|push_[xyz]$|theta_")
JOINTS = re.compile(r"push_[xyz]$|theta_")
# a run of more rows (20 s of 1 ms steps) is drawn from its first row and, per bucket of
# consecutive rows, each column's least and largest value in the order they came: at most
# 2 * BUCKETS + 1 points a line, far more than a figure's width in pixels, and every peak kept.
# read CHUNK rows at a time, a 300 s run takes tens of MB instead of GB (python floats in
# lists took 14 MB per simulated second)
MOST_ROWS = 20000
BUCKETS = MOST_ROWS // 2
CHUNK = 20000


def time_of(line):
    return float(line[:line.index(",")])


def envelope(rows):
    """rows (buckets x rows x columns) as two rows per bucket: each column's least and largest
    value, the earlier first; the time (column 0 of `rows`) the bucket's first and last."""
    low = np.where(np.isnan(rows), np.inf, rows)
    high = np.where(np.isnan(rows), -np.inf, rows)
    at_low, at_high = low.argmin(axis=1), high.argmax(axis=1)
    low, high = low.min(axis=1), high.max(axis=1)
    low[np.isinf(low) & (low > 0)] = np.nan  # a bucket of NaN only (a column not in use)
    high[np.isinf(high) & (high < 0)] = np.nan
    first = np.where(at_low <= at_high, low, high)
    second = np.where(at_low <= at_high, high, low)
    first[:, 0], second[:, 0] = rows[:, 0, 0], rows[:, -1, 0]
    return np.stack([first, second], axis=1).reshape(-1, rows.shape[2])


def read(path, until=None, wanted=PLOTTED):
    """the columns of trajectory.csv that match `wanted`, by name, as numpy arrays, of the rows
    before time `until` (all when None): every row of a short run, a long one as envelope()
    gives it (MOST_ROWS); the pushes, (first, last) time of each run of rows where the push is
    not zero, from every row; and the rows per bucket (1: every row)."""
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = 0
        for line in f:
            if until is not None and time_of(line) >= until:
                break
            rows += 1
    names = ["time"] + [n for n in header if wanted.match(n) and n != "time"]
    use = [header.index(n) for n in names]
    push = [names.index(n) for n in ("push_x", "push_y", "push_z") if n in names]
    bucket = -(-rows // BUCKETS) if rows > MOST_ROWS else 1
    parts, pushes, start, last = [], [], None, None
    with open(path) as f:
        f.readline()
        left = rows
        while left > 0:
            lines = list(itertools.islice(f, min(left, bucket * max(1, CHUNK // bucket))))
            left -= len(lines)
            block = np.loadtxt(lines, delimiter=",", usecols=use, ndmin=2)
            if len(push) == 3:
                on = np.abs(block[:, push]).sum(axis=1) > 0
                for t, active in zip(block[:, 0], on):
                    if active and start is None:
                        start = t
                    if not active and start is not None:
                        pushes.append((start, last))
                        start = None
                    last = t
            if bucket == 1:
                parts.append(block)
                continue
            if not parts:
                parts.append(block[:1])
            whole = len(block) // bucket * bucket
            if whole:
                parts.append(envelope(block[:whole].reshape(-1, bucket, len(names))))
            if whole < len(block):
                parts.append(envelope(block[None, whole:]))
    if start is not None:
        pushes.append((start, last))
    table = np.concatenate(parts) if parts else np.zeros((0, len(names)))
    return {name: table[:, i] for i, name in enumerate(names)}, pushes, bucket


def columns(table, prefix):
    names = [c for c in table if c.startswith(prefix) and c[len(prefix):].isdigit()]
    return sorted(names, key=lambda c: int(c[len(prefix):]))


def save(fig, path):
    plot_modes.save(fig, path, dpi=110)


def shade_pushes(ax, pushes):
    for start, end in pushes:
        ax.axvspan(start, end, color="0.85", zorder=0)


def summary_of(out):
    path = os.path.join(out, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else {}


def mark_fall(ax, out):
    summary = summary_of(out)
    if summary.get("fell"):
        ax.axvline(summary["fall_time"], color="k", linestyle="--", linewidth=1)
        ax.text(summary["fall_time"], 0.02, " fell", transform=ax.get_xaxis_transform())


def main(out):
    path = os.path.join(out, "trajectory.csv")
    table, pushes, bucket = read(path)
    t = table["time"]

    # the paper's fig. 3 and 4: generalised coordinates of the simplified model
    fig, ax = plt.subplots(figsize=(7, 3.6))
    shade_pushes(ax, pushes)
    for name in columns(table, "q"):
        ax.plot(t, table[name], label=name)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("q = Uᵀ(θ ⊖ θ₀)")
    ax.set_title(os.path.basename(os.path.normpath(out)) + ": reduced coordinates")
    mark_fall(ax, out)
    ax.legend(ncol=5, fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out, "q.png"))

    # the paper's fig. 6-8: the full simulation (left) against the reduced model (right)
    full, reduced = columns(table, "q"), columns(table, "qred")
    if reduced:
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
        for ax, names, title in ((axes[0], full, "full (MuJoCo)"),
                                 (axes[1], reduced, "reduced model (eq. 3)")):
            shade_pushes(ax, pushes)
            for name in names:
                ax.plot(t, table[name], label="q" + name.lstrip("qred"))
            ax.set_title(title)
            ax.set_xlabel("time (s)")
            ax.grid(alpha=0.3)
        mark_fall(axes[0], out)
        axes[0].set_ylabel("q")
        axes[1].legend(ncol=5, fontsize=8)
        fig.tight_layout()
        save(fig, os.path.join(out, "q_fidelity.png"))

    fig, ax = plt.subplots(figsize=(7, 3.2))
    shade_pushes(ax, pushes)
    for name in [c for c in table if c.startswith("fz_")]:
        ax.plot(t, table[name], label=name[3:])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("vertical contact force (N)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out, "forces.png"))

    fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
    for axis, color in (("x", "C0"), ("y", "C1")):
        axes[0].plot(t, table["com_" + axis], color=color, label="com " + axis)
        if "xi_" + axis in table:  # the capture point c + dc/dt / omega
            axes[0].plot(t, table["xi_" + axis], color=color, linestyle="--", linewidth=1,
                         label="capture point " + axis)
    outside = (summary_of(out).get("capture_point") or {}).get("first_outside_time")
    if outside is not None:
        axes[0].axvline(outside, color="k", linestyle=":", linewidth=1)
        axes[0].text(outside, 0.92, " capture point\n outside", fontsize=7,
                     transform=axes[0].get_xaxis_transform(), va="top")
    axes[0].set_ylabel("m")
    axes[1].plot(t, table["base_z"], label="base z")
    axes[1].plot(t, table["com_z"], label="com z")
    for ax in axes:
        shade_pushes(ax, pushes)
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out, "com.png"))

    # while controlled: the joints that moved most from where they started, and where one
    # reached an end of its range (mujoco's limit then acts, which the qp does not plan for)
    hinges = [c for c in table if c.startswith("theta_")]
    if hinges:
        summary = summary_of(out)
        if summary.get("fell") and bucket > 1:
            # a long run's controlled part read again alone, its rows not merged with the fall's
            controlled, _, _ = read(path, until=summary["fall_time"], wanted=JOINTS)
            if len(controlled["time"]):
                table, t = controlled, controlled["time"]
        end = len(t)
        if summary.get("fell"):
            end = next((i for i, x in enumerate(t) if x >= summary["fall_time"]), len(t))
        end = max(end, 1)
        tc = t[:end]

        def moved(name):
            return max(abs(v - table[name][0]) for v in table[name][:end])
        shown = sorted(hinges, key=moved, reverse=True)[:8]
        limits = {e["joint"]: e["first_time"] for e in summary.get("joint_limits", [])}
        fig, ax = plt.subplots(figsize=(7, 4))
        # the pushes while controlled
        shade_pushes(ax, [(a, min(b, tc[-1])) for a, b in pushes if a <= tc[-1]])
        for name in shown:
            joint = name[len("theta_"):]
            start = table[name][0]
            line, = ax.plot(tc, [v - start for v in table[name][:end]], label=joint)
            if joint in limits:
                i = min(range(end), key=lambda j: abs(t[j] - limits[joint]))
                ax.plot(t[i], table[name][i] - start, "x", color=line.get_color(), markersize=9,
                        markeredgewidth=2)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("θ − θ(0) (rad)")
        ax.set_title(os.path.basename(os.path.normpath(out)) +
                     ": the joints that moved most while controlled (x: reached its range)",
                     fontsize=9)
        ax.legend(ncol=4, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.15))
        ax.grid(alpha=0.3)
        fig.tight_layout()
        save(fig, os.path.join(out, "joints.png"))


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, lambda number, frame: sys.exit(128 + number))
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    main(sys.argv[1])
