#!/usr/bin/python3
"""Deviation over time with a 1-sigma band, one panel per series (the paper's figures).

Usage: deviation_over_time.py DATA.csv OUT.png TITLE LABEL [LABEL ...]
DATA.csv has columns series,t_s,value; series k is drawn in panel k with LABEL k.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    data_path, png_path, title, labels = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    series = {k: ([], []) for k in range(len(labels))}
    with open(data_path, newline="") as f:
        for row in csv.DictReader(f):
            t, v = series[int(row["series"])]
            t.append(float(row["t_s"]))
            v.append(float(row["value"]))
    fig, axes = plt.subplots(len(labels), 1, figsize=(7.0, 2.2 * len(labels)), sharex=True, squeeze=False)
    for k, label in enumerate(labels):
        ax = axes[k][0]
        t, v = series[k]
        n = len(v)
        mean = sum(v) / n if n else 0.0
        std = (sum((x - mean) ** 2 for x in v) / (n - 1)) ** 0.5 if n > 1 else 0.0
        # Dense series hide a band drawn behind them: the band goes on top, translucent,
        # with its edges dashed.
        ax.plot(t, v, linewidth=0.3, color="tab:blue", zorder=1)
        ax.axhspan(mean - std, mean + std, color="0.5", alpha=0.45, zorder=2, label=f"1-sigma ({std:.3g})")
        for edge in (mean - std, mean + std):
            ax.axhline(edge, color="0.2", linewidth=0.6, linestyle="--", zorder=3)
        ax.axhline(mean, color="k", linewidth=0.6, zorder=3)
        ax.set_ylabel(label)
        ax.legend(loc="upper right", fontsize=7)
        ax.grid(True, linewidth=0.3)
    axes[-1][0].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main()
