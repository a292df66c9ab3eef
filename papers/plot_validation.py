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


def clearance_bins(free):
    """Decade bins of log10(clearance) covering the free poses (at least one)."""
    logs = [math.log10(max(float(r["exact_clearance"]), 1e-300)) for r in free]
    lo = math.floor(min(logs)) if logs else -3
    hi = math.ceil(max(logs)) if logs else 0
    return list(range(lo, max(hi, lo + 1) + 1)), logs


def plot(rows, backends, out):
    free = [r for r in rows if r["exact"] == "free"]
    colliding = [r for r in rows if r["exact"] == "collide"]
    edges, logs = clearance_bins(free)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [3, 1]})
    centres = [0.5 * (a + b) for a, b in zip(edges, edges[1:])]
    for b in backends:
        shares = []
        for a, z in zip(edges, edges[1:]):
            inside = [r for r, x in zip(free, logs) if a <= x < z or (z == edges[-1] and x == z)]
            wrong = sum(1 for r in inside if r[b] == "collide")
            shares.append(100.0 * wrong / len(inside) if inside else float("nan"))
        left.plot(centres, shares, marker="o", label=b)
    counts = []
    for a, z in zip(edges, edges[1:]):
        counts.append(sum(1 for x in logs if a <= x < z or (z == edges[-1] and x == z)))
    left.set_xticks(centres)
    left.set_xticklabels([f"1e{a}..1e{z}\n({n})" for a, z, n in zip(edges, edges[1:], counts)], fontsize=7, rotation=30)
    left.set_xlabel("exact clearance of free poses (poses in the bin)")
    left.set_ylabel("called colliding (false +), %")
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
