#!/usr/bin/python3
"""Plan a shared problem with a few seeds, certify every path again, and plot
the fraction solved over time (headless: matplotlib's Agg backend, a PNG).

    PYTHONPATH=build/apps/python /usr/bin/python3 examples/python_success_over_time.py \\
        ../shared/datasets/omplapp/Twistycool.cfg --planners rrrt,birrrt --seeds 4 --out twistycool-success.png

Runs only through the rrrt module (see README, "Python")."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rrrt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "datasets", "omplapp", "Twistycool.cfg"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("problem", nargs="?", default=DEFAULT, help="problem file (default: the shared Twistycool.cfg)")
    parser.add_argument("--planners", default="birrrt",
                        help="comma-separated: portfolio, rrt, ranged-rrt, rrrt, birrt, birrrt, ompl:NAME, "
                             "omplapp:NAME (default birrrt)")
    parser.add_argument("--seeds", type=int, default=4, help="seeds 1..N (default 4)")
    parser.add_argument("--time-limit", type=float, default=None, help="seconds per run (default: the cfg's, else 60)")
    parser.add_argument("--out", default="success-over-time.png", help="the PNG to write")
    args = parser.parse_args()

    problem = rrrt.load_problem(args.problem)
    limit = args.time_limit or problem.time_limit or 60.0
    grid = np.linspace(0, limit, 400)
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    every = []
    for planner in args.planners.split(","):
        times = []  # solve time of every solved run whose path certifies again
        for seed in range(1, args.seeds + 1):
            result = rrrt.plan(problem, planner=planner, seed=seed, time_limit=limit)
            stats = result.statistics
            line = f"{planner} seed {seed}: {result.status} in {stats['time']:.2f} s, {stats['tree_size']} nodes"
            if result.solved:
                check = rrrt.certify(problem, result.path)
                line += f", {len(result.path)} waypoints, certify(): {check['verdict']} " \
                        f"({check['clearance_queries']} clearance queries)"
                if check["certified"]:
                    times.append(stats["time"])
            print(line)
        solved = np.array([sum(t <= x for t in times) for x in grid]) / args.seeds
        ax.step(grid, solved, where="post", label=f"{planner} ({len(times)}/{args.seeds} solved)")
        median = f"{np.median(times):.2f} s" if times else "-"
        print(f"{planner} on {problem.name}: {len(times)} of {args.seeds} seeds solved and certified (median {median})")
        every += times
    ax.set_xlabel("time (s)")
    ax.set_ylabel("fraction of seeds solved and certified")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlim(0, limit)
    ax.set_title(f"{problem.name}: {args.seeds} seeds, {limit:g} s limit")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")
    return 0 if every else 1


if __name__ == "__main__":
    sys.exit(main())
