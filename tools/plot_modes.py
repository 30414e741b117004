#!/usr/bin/env python3
"""the paper's fig. 2: reads the geometry hbal modes --render writes and draws one panel per mode."""
import json
import os
import signal
import stat
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def draw(ax, segments, color, width):
    for (a, b) in segments:
        ax.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=color, linewidth=width)


def draw_mode(ax, skeleton, panel):
    """the skeleton in black, the mode's joint-axis lines red, the base's linear part green."""
    draw(ax, skeleton, "black", 2)
    draw(ax, panel.get("red", []), "red", 2.5)
    draw(ax, panel.get("green", []), "green", 2.5)


def robot_view(ax, x=0.0, y=0.0, half=0.35, top=1.6, zoom=1.4, bottom=0.0):
    """a view from the front left, equal scales, no axes; (x, y) the centre of the floor square."""
    ax.view_init(elev=15, azim=-55)
    ax.set_xlim(x - half, x + half)
    ax.set_ylim(y - half, y + half)
    ax.set_zlim(bottom, top)
    ax.set_box_aspect((2 * half, 2 * half, top - bottom), zoom=zoom)
    ax.set_axis_off()


def save(fig, png, dpi=100):
    """writes to a temporary name of this process's own and renames it: no half-written png;
    the temporary removed on any error, or on SIGTERM (hbal stopped by a signal). every
    script's figures go through here (plot_models.py, plot_run.py). the temporary has hbal's
    form, .hbal-tmp.PID.N.NAME (src/model/util/output_file.h), so that a next run removes it
    if this process was killed; png must be a regular file or a new name (never a device, a
    FIFO or a link replaced)."""
    folder, name = os.path.split(png)
    if os.path.lexists(png) and not stat.S_ISREG(os.lstat(png).st_mode):
        plt.close(fig)
        sys.exit("%s: is not a regular file: hbal replaces only a regular file" % png)
    tmp = os.path.join(folder, ".hbal-tmp.%d.0.%s" % (os.getpid(), name))
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.replace(tmp, png)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    finally:
        plt.close(fig)


def main(geometry, png):
    figure = json.load(open(geometry))
    panels = figure["panels"]
    columns = min(4, len(panels))
    rows = (len(panels) + columns - 1) // columns
    fig = plt.figure(figsize=(2.8 * columns, 4.4 * rows))
    for i, panel in enumerate(panels):
        ax = fig.add_subplot(rows, columns, i + 1, projection="3d")
        draw_mode(ax, figure["skeleton"], panel)
        ax.set_title(panel["title"], fontsize=9)
        robot_view(ax)
    fig.subplots_adjust(left=0, right=1, bottom=0, top=0.95, wspace=0, hspace=0.05)
    save(fig, png)


def run(main):
    """the command line of the figure scripts: GEOMETRY.json OUT.png; SIGTERM exits through
    save's cleanup."""
    signal.signal(signal.SIGTERM, lambda number, frame: sys.exit(128 + number))
    if len(sys.argv) != 3:
        sys.exit("usage: %s GEOMETRY.json OUT.png" % os.path.basename(sys.argv[0]))
    main(sys.argv[1], sys.argv[2])


if __name__ == "__main__":
    run(main)
