#!/usr/bin/python3
"""Maps over the tank's floor plan, one panel per layout (E7's occlusion map).

Usage: occlusion_map.py DATA.csv OUT.png TITLE COLORBAR_LABEL VMAX LAYOUT [LAYOUT ...]
DATA.csv has columns layout,x_m,y_m,value on a regular x-y grid; layout k is drawn in
panel k with the title LAYOUT k, colours from 0 to VMAX.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    data_path, png_path, title, colorbar_label = sys.argv[1:5]
    vmax = float(sys.argv[5])
    layouts = sys.argv[6:]
    cells = {k: {} for k in range(len(layouts))}
    with open(data_path, newline="") as f:
        for row in csv.DictReader(f):
            cells[int(row["layout"])][(float(row["x_m"]), float(row["y_m"]))] = float(row["value"])
    columns = 2 if len(layouts) > 1 else 1
    rows = (len(layouts) + columns - 1) // columns
    fig, grid_axes = plt.subplots(rows, columns, figsize=(5.2 * columns, 2.6 * rows), squeeze=False)
    axes = [grid_axes[k // columns][k % columns] for k in range(rows * columns)]
    for ax in axes[len(layouts):]:
        ax.set_visible(False)
    image = None
    for k, name in enumerate(layouts):
        xs = sorted({x for x, _ in cells[k]})
        ys = sorted({y for _, y in cells[k]})
        grid = [[cells[k].get((x, y), float("nan")) for x in xs] for y in ys]
        ax = axes[k]
        dx = (xs[1] - xs[0]) if len(xs) > 1 else 0.1
        dy = (ys[1] - ys[0]) if len(ys) > 1 else 0.1
        image = ax.imshow(grid, origin="lower", cmap="viridis", vmin=0.0, vmax=vmax, aspect="equal",
                          extent=(xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2))
        ax.set_title(name, fontsize=8)
        ax.set_ylabel("y [m]", fontsize=8)
        ax.set_xlabel("x [m]", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.subplots_adjust(hspace=0.6, wspace=0.25, right=0.85, top=0.9)
    fig.colorbar(image, cax=fig.add_axes([0.88, 0.15, 0.02, 0.7]), label=colorbar_label)
    fig.suptitle(title, fontsize=9)
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main()
