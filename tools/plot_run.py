#!/usr/bin/env python3
"""plots of one hbal run: reads DIR/trajectory.csv, writes DIR/q.png, DIR/forces.png, DIR/com.png."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}


def columns(table, prefix):
    names = [c for c in table if c.startswith(prefix) and c[len(prefix):].isdigit()]
    return sorted(names, key=lambda c: int(c[len(prefix):]))


def save(fig, path):
    # write to a temporary name, then rename: never a half-written figure
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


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


def mark_fall(ax, out):
    path = os.path.join(out, "summary.json")
    if not os.path.exists(path):
        return
    summary = json.load(open(path))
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
    axes[0].plot(t, table["com_x"], label="com x")
    axes[0].plot(t, table["com_y"], label="com y")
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


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    main(sys.argv[1])
