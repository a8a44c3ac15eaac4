"""Latency figure of a camstick hil run: histogram and timeline of input publish ->
fused pose received. Usage: plot_latency.py LATENCY_CSV OUT_PNG TITLE"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    path, out, title = sys.argv[1], sys.argv[2], sys.argv[3]
    t, latency = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["publish_wall_s"]))
            latency.append(float(row["latency_ms"]))
    if not t:
        raise SystemExit("no latencies in " + path)
    t0 = t[0]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.hist(latency, bins=200, log=True)
    a.set_xlabel("latency (ms)")
    a.set_ylabel("fused poses")
    a.set_title("histogram")
    b.plot([x - t0 for x in t], latency, ".", markersize=1)
    b.set_xlabel("wall time since start (s)")
    b.set_ylabel("latency (ms)")
    b.set_yscale("log")
    b.set_title("timeline")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
