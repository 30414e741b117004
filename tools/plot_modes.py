#!/usr/bin/env python3
"""the paper's fig. 2: reads the geometry hbal modes --render writes and draws one panel per mode."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def draw(ax, segments, color, width):
    for (a, b) in segments:
        ax.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=color, linewidth=width)


def main(geometry, png):
    figure = json.load(open(geometry))
    panels = figure["panels"]
    columns = min(4, len(panels))
    rows = (len(panels) + columns - 1) // columns
    fig = plt.figure(figsize=(2.8 * columns, 4.4 * rows))
    for i, panel in enumerate(panels):
        ax = fig.add_subplot(rows, columns, i + 1, projection="3d")
        draw(ax, figure["skeleton"], "black", 2)
        draw(ax, panel.get("red", []), "red", 2.5)
        draw(ax, panel.get("green", []), "green", 2.5)
        ax.set_title(panel["title"], fontsize=9)
        # a view from the front left, equal scales, no axes
        ax.view_init(elev=15, azim=-55)
        ax.set_xlim(-0.35, 0.35)
        ax.set_ylim(-0.35, 0.35)
        ax.set_zlim(0.0, 1.6)
        ax.set_box_aspect((0.7, 0.7, 1.6), zoom=1.4)
        ax.set_axis_off()
    fig.subplots_adjust(left=0, right=1, bottom=0, top=0.95, wspace=0, hspace=0.05)
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, png)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_modes.py GEOMETRY.json OUT.png")
    main(sys.argv[1], sys.argv[2])
