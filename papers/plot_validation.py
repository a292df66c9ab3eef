#!/usr/bin/python3
"""Plot of an `rrrt validate --plot` poses CSV: each approximate backend's
false answers against the pose's exact clearance. Left: free poses binned by
their exact distance to the obstacles (log scale), the share each backend
calls colliding (false +). Right: colliding poses, the share each backend
calls free (false -). Usage: plot_validation.py POSES.csv OUT.png"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_poses(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        backends = reader.fieldnames[4:]
    return rows, backends


FLOOR = -17  # clearances below 1e-17 (a few ulps and less) share the first bin


def decade(row):
    c = float(row["exact_clearance"])
    return max(FLOOR, math.floor(math.log10(c))) if c > 0 else FLOOR


def plot(rows, backends, out):
    free = [r for r in rows if r["exact"] == "free"]
    colliding = [r for r in rows if r["exact"] == "collide"]
    bins = sorted({decade(r) for r in free})
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [3, 1]})
    x = list(range(len(bins)))
    for b in backends:
        shares = []
        for d in bins:
            inside = [r for r in free if decade(r) == d]
            shares.append(100.0 * sum(1 for r in inside if r[b] == "collide") / len(inside))
        left.plot(x, shares, marker="o", label=b)
    labels = []
    for d in bins:
        n = sum(1 for r in free if decade(r) == d)
        labels.append(f"{'<' if d == FLOOR else ''}1e{d + 1 if d == FLOOR else d}\n({n})")
    left.set_xticks(x)
    left.set_xticklabels(labels, fontsize=7)
    left.set_xlabel("exact clearance of free poses, decade from (poses in the bin)")
    left.set_ylabel("called colliding (false +), %")
    left.set_ylim(-3, 103)
    left.legend()
    left.grid(alpha=0.3)
    shares = [100.0 * sum(1 for r in colliding if r[b] == "free") / len(colliding) if colliding else 0 for b in backends]
    right.bar(backends, shares, color=[f"C{i}" for i in range(len(backends))])
    right.set_title(f"{len(colliding)} colliding poses", fontsize=9)
    right.set_ylabel("called free (false -), %")
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows, backends = read_poses(sys.argv[1])
    plot(rows, backends, sys.argv[2])


if __name__ == "__main__":
    main()
