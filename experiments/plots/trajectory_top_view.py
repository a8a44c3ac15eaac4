#!/usr/bin/python3
"""Top view of a camera trajectory with the per-image error (the paper's Fig. 10a).

Usage: trajectory_top_view.py DATA.csv OUT.png TITLE
DATA.csv: t_s,x_true,y_true,z_true,x_est,y_est,z_est,error_mm (one row per image).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    data_path, png_path, title = sys.argv[1], sys.argv[2], sys.argv[3]
    rows = list(csv.DictReader(open(data_path, newline="")))
    x = [float(r["x_true"]) for r in rows]
    y = [float(r["y_true"]) for r in rows]
    e = [float(r["error_mm"]) for r in rows]
    fig, ax = plt.subplots(figsize=(8.0, 4.2))
    # The tank (2.2 m x 1 m) as in the scenarios: centred on the world origin.
    ax.plot([-1.1, 1.1, 1.1, -1.1, -1.1], [-0.5, -0.5, 0.5, 0.5, -0.5], color="0.4", linewidth=1.0, label="tank")
    points = ax.scatter(x, y, c=e, s=4, cmap="viridis", label="camera per image (truth)")
    fig.colorbar(points, ax=ax, label="pose error of the delivered ground truth [mm]")
    ax.set_aspect("equal")
    ax.set_xlabel("x_W [m]")
    ax.set_ylabel("y_W [m]")
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main()
