#!/usr/bin/python3
"""Plots of an `rrrt bench` results.csv: time distributions per planner and
success over time, one panel per problem. Baseline planners (omplapp:NAME)
are solved as OMPL says (dashed); a dotted line of the same colour counts
only their paths that also certified, and their box labels give how many
solved paths collide. Usage: plot_bench.py RESULTS.csv OUTDIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_runs(path):
    with open(path) as f:
        header = f.readline()
        limit = 0.0
        if header.startswith("#") and "time limit" in header:
            limit = float(header.split("time limit")[1].split()[0])
        rows = list(csv.DictReader(f))
    return rows, limit


def is_baseline(planner):
    return planner.startswith("omplapp:")


def collided(runs):
    return sum(1 for r in runs if r["solved"] == "1" and r.get("path_check", "").startswith("collides"))


def panels(count):
    """A figure of `count` panels, at most five a row, and its axes in order
    (the unused ones of the last row hidden)."""
    columns = min(count, 5)
    rows = (count + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(4 * columns, 3.6 * rows), squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax in flat[count:]:
        ax.set_visible(False)
    return fig, flat[:count]


def main():
    rows, limit = read_runs(sys.argv[1])
    out = sys.argv[2]
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    fig, axes = panels(len(problems))
    for ax, problem in zip(axes, problems):
        data, labels = [], []
        for planner in planners:
            times = [float(r["time"]) if r["solved"] == "1" else max(float(r["time"]), limit)
                     for r in rows if r["problem"] == problem and r["planner"] == planner]
            if times:
                data.append(times)
                mine = [r for r in rows if r["problem"] == problem and r["planner"] == planner]
                labels.append(planner + ("\n(%d collide)" % collided(mine) if is_baseline(planner) else ""))
        ax.boxplot(data, labels=labels, showfliers=True)
        if limit > 0:
            ax.axhline(limit, color="grey", linestyle=":", linewidth=1)
        ax.set_yscale("log")
        ax.set_title(problem)
        ax.set_ylabel("time (s), unsolved at the limit")
        plt.setp(ax.get_xticklabels(), rotation=40, ha="right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "times.png"), dpi=110)

    fig, axes = panels(len(problems))
    for ax, problem in zip(axes, problems):
        for k, planner in enumerate(planners):
            runs = [r for r in rows if r["problem"] == problem and r["planner"] == planner]
            if not runs:
                continue
            def curve(solved):
                xs, ys = [0.0], [0.0]
                for i, t in enumerate(solved):
                    xs += [t, t]
                    ys += [i / len(runs), (i + 1) / len(runs)]
                xs.append(limit if limit > 0 else (solved[-1] if solved else 1.0))
                ys.append(len(solved) / len(runs))
                return xs, ys

            color = colors[k % len(colors)]
            solved = sorted(float(r["time"]) for r in runs if r["solved"] == "1")
            if not is_baseline(planner):
                ax.plot(*curve(solved), label=planner, color=color)
                continue
            ax.plot(*curve(solved), label=planner + " (OMPL)", color=color, linestyle="--")
            certified = sorted(float(r["time"]) for r in runs if r["solved"] == "1" and r.get("certified") == "1")
            ax.plot(*curve(certified), label=planner + " certified", color=color, linestyle=":")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("fraction solved")
        ax.set_title(problem)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "success.png"), dpi=110)


if __name__ == "__main__":
    main()
