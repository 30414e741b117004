#!/usr/bin/env python3
"""the paper's fig. 10: reads the geometry hbal writes for a run's models and draws one column per
model, its first mode on the robot on top and a top view of the feet and the com below."""
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from plot_modes import draw, draw_mode, robot_view, run, save  # noqa: E402

MARGIN = 0.05  # m around what the panels show


def limits(values):
    return min(values) - MARGIN, max(values) + MARGIN


def main(geometry, png):
    panels = json.load(open(geometry))["panels"]
    # one floor square and one top-view window for all panels, so that motion between them shows
    points = [p for panel in panels for segment in panel["skeleton"] for p in segment]
    x0, x1 = limits([p[0] for p in points])
    y0, y1 = limits([p[1] for p in points])
    half = max(0.35, (x1 - x0) / 2, (y1 - y0) / 2)
    top = max(1.6, max(p[2] for p in points) + MARGIN)
    corners = [c for panel in panels for foot in panel["feet"] for c in foot["corners"]]
    corners += [panel["com"] for panel in panels]
    fx0, fx1 = limits([c[0] for c in corners])
    fy0, fy1 = limits([c[1] for c in corners])

    columns = len(panels)
    fig = plt.figure(figsize=(2.8 * columns, 6.8))
    grid = fig.add_gridspec(2, columns, height_ratios=(4.4, 2.0))
    for i, panel in enumerate(panels):
        ax = fig.add_subplot(grid[0, i], projection="3d")
        draw_mode(ax, panel["skeleton"], panel)
        for foot in panel["feet"]:
            outline = foot["corners"] + foot["corners"][:1]
            draw(ax, zip(outline, outline[1:]), "0.4", 1)
        # room below the floor: the zoomed view crops the bottom of its box
        robot_view(ax, (x0 + x1) / 2, (y0 + y1) / 2, half, top, bottom=-0.3)
        ax.set_title(panel["title"], fontsize=10)

        # top view: x forward to the right, y left upwards; grey feet are constrained
        ax = fig.add_subplot(grid[1, i])
        for foot in panel["feet"]:
            xy = [c[:2] for c in foot["corners"]]
            ax.add_patch(Polygon(xy, closed=True, facecolor="0.6" if foot["contact"] else "white",
                                 edgecolor="black", linewidth=1.2))
        ax.plot(panel["com"][0], panel["com"][1], "o", color="red", markersize=6)
        ax.set_xlim(fx0, fx1)
        ax.set_ylim(fy0, fy1)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x (m)", fontsize=8)
        if i == 0:
            ax.set_ylabel("y (m)", fontsize=8)
    fig.subplots_adjust(left=0.04, right=0.99, bottom=0.08, top=1.0, wspace=0.15, hspace=0.0)
    save(fig, png)


if __name__ == "__main__":
    run(main)
