#!/usr/bin/env python3
"""plots of one hbal run: reads DIR/trajectory.csv (and DIR/summary.json), writes DIR/q.png,
DIR/q_fidelity.png, DIR/forces.png, DIR/com.png, DIR/joints.png."""
import csv
import json
import os
import signal
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import plot_modes  # noqa: E402  (beside this script: its save)


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}


def columns(table, prefix):
    names = [c for c in table if c.startswith(prefix) and c[len(prefix):].isdigit()]
    return sorted(names, key=lambda c: int(c[len(prefix):]))


def save(fig, path):
    plot_modes.save(fig, path, dpi=110)


def shade_pushes(ax, t, table):
    if "push_x" not in table:
        return
    on = [abs(x) + abs(y) + abs(z) > 0
          for x, y, z in zip(table["push_x"], table["push_y"], table["push_z"])]
    start = None
    for i, active in enumerate(on + [False]):
        if active and start is None:
            start = t[i]
        if not active and start is not None:
            ax.axvspan(start, t[i - 1], color="0.85", zorder=0)
            start = None


def summary_of(out):
    path = os.path.join(out, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else {}


def mark_fall(ax, out):
    summary = summary_of(out)
    if summary.get("fell"):
        ax.axvline(summary["fall_time"], color="k", linestyle="--", linewidth=1)
        ax.text(summary["fall_time"], 0.02, " fell", transform=ax.get_xaxis_transform())


def main(out):
    table = read(os.path.join(out, "trajectory.csv"))
    t = table["time"]

    # the paper's fig. 3 and 4: generalised coordinates of the simplified model
    fig, ax = plt.subplots(figsize=(7, 3.6))
    shade_pushes(ax, t, table)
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
            shade_pushes(ax, t, table)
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
    shade_pushes(ax, t, table)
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
        shade_pushes(ax, t, table)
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
        shade_pushes(ax, tc, table)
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
