#!/usr/bin/python3
"""the figure of an hbal study: plot_study.py RESULTS.json FIGURE.png

the study file's `figure` chooses it: a line plot over one axis (x), a heat map over two (x, y)
or a polar envelope over a direction axis (angle, degrees); `series` draws one curve per value
of another axis (a heat map per value, side by side, for a heat map); `value` is the plotted column (a recorded path, or "limit" for a bisection),
times `scale`; `mark` a reference (a line, or a circle on the polar plot)."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def series_of(rows, figure):
    """{series value: rows}, in the order they first appear"""
    groups = {}
    for row in rows:
        key = row.get(figure["series"]) if figure["series"] else ""
        groups.setdefault(key, []).append(row)
    return groups


def value_of(row, figure):
    v = row.get(figure["value"])
    if isinstance(v, bool):
        v = float(v)
    return None if v is None else float(v) * figure["scale"]


def line(ax, rows, figure):
    for name, group in series_of(rows, figure).items():
        pts = sorted((number(r[figure["x"]]), value_of(r, figure)) for r in group
                     if number(r[figure["x"]]) is not None)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-",
                label=f"{figure['series']} {name}" if figure["series"] else None)
    if figure["mark"] is not None:
        ax.axhline(figure["mark"], color="k", ls="--", lw=1, label=f"{figure['mark']:g}")
    ax.set_xlabel(figure["x"])
    ax.set_ylabel(figure["label"] or figure["value"])
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def levels(rows, key):
    """an axis's values in order: numbers sorted, names as they first appear"""
    seen = []
    for r in rows:
        if r[key] not in seen:
            seen.append(r[key])
    if all(number(v) is not None for v in seen):
        seen.sort(key=number)
    return seen


def heatmap(ax, rows, figure):
    xs, ys = levels(rows, figure["x"]), levels(rows, figure["y"])
    grid = [[math.nan] * len(xs) for _ in ys]
    for r in rows:
        v = value_of(r, figure)
        grid[ys.index(r[figure["y"]])][xs.index(r[figure["x"]])] = math.nan if v is None else v
    image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis",
                      extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
    long = max(len(str(x)) for x in xs) > 8
    ax.set_xticks(range(len(xs)), [str(x) for x in xs], rotation=70 if long else 0,
                  fontsize=6 if long else None)
    ax.set_yticks(range(len(ys)), [str(y) for y in ys], fontsize=8)
    ax.set_xlabel(figure["x"])
    ax.set_ylabel(figure["y"])
    plt.colorbar(image, ax=ax, label=figure["label"] or figure["value"])


def polar(ax, rows, figure):
    for name, group in series_of(rows, figure).items():
        pts = sorted((number(r[figure["angle"]]), value_of(r, figure)) for r in group)
        pts = [p for p in pts if p[0] is not None and p[1] is not None]
        if not pts:
            continue
        pts.append(pts[0])  # closed
        ax.plot([math.radians(p[0]) for p in pts], [p[1] for p in pts], "o-",
                label=f"{figure['series']} {name}" if figure["series"] else None)
    if figure["mark"] is not None:
        theta = [i * 2 * math.pi / 180 for i in range(181)]
        ax.plot(theta, [figure["mark"]] * len(theta), "k--", lw=1, label=f"{figure['mark']:g}")
    ax.set_title(figure["label"] or figure["value"], fontsize=9)
    ax.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.9, 0.9))


def main():
    results_path, figure_path = sys.argv[1], sys.argv[2]
    with open(results_path) as f:
        results = json.load(f)
    figure = results["figure"]
    rows = [r for r in results["rows"] if r.get("error") is None and "folder" in r]
    if figure["type"] == "heatmap" and figure["series"]:
        # a heat map per value of the series axis, side by side
        groups = series_of(rows, figure)
        fig = plt.figure(figsize=(4.5 * len(groups) + 1, 5.5))
        for i, (name, group) in enumerate(groups.items()):
            ax = fig.add_subplot(1, len(groups), i + 1)
            heatmap(ax, group, figure)
            ax.set_title(f"{figure['series']} {name}", fontsize=9)
    else:
        fig = plt.figure(figsize=(7.5, 5.5))
        ax = fig.add_subplot(projection="polar" if figure["type"] == "polar" else None)
        {"line": line, "heatmap": heatmap, "polar": polar}[figure["type"]](ax, rows, figure)
    fig.suptitle(figure["title"] or f"study {results['study']}", fontsize=10)
    fig.tight_layout()
    temporary = figure_path + ".tmp.png"
    fig.savefig(temporary, dpi=110)
    os.replace(temporary, figure_path)


if __name__ == "__main__":
    main()
