#!/usr/bin/python3
"""Plots of a camstick sweep (called by experiments/sweep/sweep_report.cpp).

Usage: plot_sweep.py PLOT_DIR SWEEP_NAME
Reads PLOT_DIR/effects.csv (metric, unit, axis, numeric, logarithmic, value, mean, low,
high: the metric's mean and 95 % interval at each axis value) and, when present,
PLOT_DIR/heat.csv (metric, x_axis, y_axis, x, y, mean), and writes PLOT_DIR/METRIC.png
(one panel per axis, error bars) and PLOT_DIR/heat_METRIC.png (a heat map over two axes).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Fixed metadata so that the same numbers give the same bytes.
METADATA = {"Software": None}


def number(text):
    return float(text) if text not in ("nan", "") else math.nan


def main():
    plot_dir, name = sys.argv[1], sys.argv[2]
    with open(os.path.join(plot_dir, "effects.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    metrics = list(dict.fromkeys(r["metric"] for r in rows))
    for metric in metrics:
        mine = [r for r in rows if r["metric"] == metric]
        axes = list(dict.fromkeys(r["axis"] for r in mine))
        unit = mine[0]["unit"]
        fig, panels = plt.subplots(1, len(axes), figsize=(4.2 * len(axes), 3.4), squeeze=False)
        for panel, axis in zip(panels[0], axes):
            pts = [r for r in mine if r["axis"] == axis]
            numeric = pts[0]["numeric"] == "1"
            x = [float(r["value"]) for r in pts] if numeric else list(range(len(pts)))
            y = [number(r["mean"]) for r in pts]
            low = [number(r["low"]) for r in pts]
            high = [number(r["high"]) for r in pts]
            err = [[0 if math.isnan(l) else m - l for m, l in zip(y, low)],
                   [0 if math.isnan(h) else h - m for m, h in zip(y, high)]]
            panel.errorbar(x, y, yerr=err, fmt="o-" if len(set(x)) == len(x) and len(x) < 30 else "o",
                           capsize=3, markersize=4)
            if not numeric:
                panel.set_xticks(x)
                panel.set_xticklabels([r["value"] for r in pts], rotation=20)
            elif pts[0]["logarithmic"] == "1":
                panel.set_xscale("log")
            panel.set_xlabel(axis)
            panel.set_ylabel(metric + ("" if unit == "1" else f" [{unit}]"))
            panel.grid(alpha=0.3)
        fig.suptitle(f"{name}: {metric} (mean, 95 % interval over seeds)")
        fig.tight_layout()
        fig.savefig(os.path.join(plot_dir, f"{metric}.png"), dpi=90, metadata=METADATA)
        plt.close(fig)

    heat_path = os.path.join(plot_dir, "heat.csv")
    if not os.path.exists(heat_path):
        return
    with open(heat_path, newline="") as f:
        heat = list(csv.DictReader(f))
    for metric in metrics:
        mine = [r for r in heat if r["metric"] == metric]
        if not mine:
            continue
        xs = list(dict.fromkeys(r["x"] for r in mine))
        ys = list(dict.fromkeys(r["y"] for r in mine))
        grid = [[math.nan] * len(xs) for _ in ys]
        for r in mine:
            grid[ys.index(r["y"])][xs.index(r["x"])] = number(r["mean"])
        fig, ax = plt.subplots(figsize=(5.5, 4.2))
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        for j, row in enumerate(grid):
            for i, v in enumerate(row):
                if not math.isnan(v):
                    ax.text(i, j, f"{v:.3g}", ha="center", va="center", color="w", fontsize=8)
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels(xs, rotation=20)
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels(ys)
        ax.set_xlabel(mine[0]["x_axis"])
        ax.set_ylabel(mine[0]["y_axis"])
        fig.colorbar(image, ax=ax, label=metric)
        ax.set_title(f"{name}: {metric} (mean over seeds and other axes)")
        fig.tight_layout()
        fig.savefig(os.path.join(plot_dir, f"heat_{metric}.png"), dpi=90, metadata=METADATA)
        plt.close(fig)


if __name__ == "__main__":
    main()
