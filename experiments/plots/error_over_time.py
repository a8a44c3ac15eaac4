#!/usr/bin/python3
"""Errors over time, several curves in one panel, with an optional shaded time window.

Usage: error_over_time.py DATA.csv OUT.png TITLE YLABEL WINDOW_FROM WINDOW_TO LABEL [LABEL ...]
DATA.csv has columns series,t_s,value; series k is drawn with LABEL k. The window
[WINDOW_FROM, WINDOW_TO) (s) is shaded and labelled "occlusion"; "nan nan" draws none.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    data_path, png_path, title, ylabel = sys.argv[1:5]
    window = (float(sys.argv[5]), float(sys.argv[6]))
    labels = sys.argv[7:]
    series = {k: ([], []) for k in range(len(labels))}
    with open(data_path, newline="") as f:
        for row in csv.DictReader(f):
            t, v = series[int(row["series"])]
            t.append(float(row["t_s"]))
            v.append(float(row["value"]))
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    if not any(math.isnan(w) for w in window):
        ax.axvspan(window[0], window[1], color="0.85", zorder=0, label="occlusion")
    for k, label in enumerate(labels):
        t, v = series[k]
        ax.plot(t, v, linewidth=0.6, label=label, zorder=2)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_yscale("log")
    ax.grid(True, linewidth=0.3, which="both")
    ax.legend(loc="upper right", fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main()
