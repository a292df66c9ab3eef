#!/usr/bin/python3
"""Runs the default planner on OMPL.app's alpha 1.0 puzzle, one seed at a time
(each run has the machine's cores), then OMPL.app's RRTConnect on the same
problem for a fixed time, and writes docs/alpha-1.0.md: the revision, date,
machine and command, a row per seed (planning and wall time, the winning
member, nodes, waypoints, certification, queries per second) and OMPL's state
checks per second in the same session.

usage: /usr/bin/python3 papers/alpha_puzzle.py [--rrrt build/apps/rrrt] [--seeds 10]
         [--time-limit 240] [--ompl-seconds 15] [--out docs/alpha-1.0.md] [--quiet]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from repro.pages import write_atomically  # noqa: E402
from repro.runs import machine, revision  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ALPHA = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp", "alpha-1.0.cfg")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rrrt", default=os.path.join(ROOT, "build", "apps", "rrrt"), help="the rrrt program")
    p.add_argument("--problem", default=ALPHA, help="the alpha 1.0 problem file")
    p.add_argument("--seeds", type=int, default=10, help="seeds 1..N of the default planner")
    p.add_argument("--time-limit", type=float, default=240.0, help="seconds per run of the default planner")
    p.add_argument("--ompl-seconds", type=float, default=15.0, help="seconds of OMPL.app's RRTConnect")
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "alpha-1.0.md"), help="the page to write")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    args = p.parse_args(argv)
    if args.seeds < 1 or args.time_limit <= 0 or args.ompl_seconds <= 0:
        p.error("--seeds must be at least 1, --time-limit and --ompl-seconds positive")
    if not os.access(args.rrrt, os.X_OK):
        p.error(f"--rrrt {args.rrrt}: not an executable program")
    if not os.path.exists(args.problem):
        p.error(f"--problem {args.problem}: no such file (the shared OMPL.app data beside the checkout)")
    return args


def plan(args, planner, seed, limit):
    """One `rrrt plan` run: its statistics (JSON) and wall seconds."""
    with tempfile.TemporaryDirectory(prefix="rrrt-alpha-") as work:
        stats = os.path.join(work, "stats.json")  # rrrt writes it through a rename: read it by name
        cmd = [args.rrrt, "plan", args.problem, "--planner", planner, "--seed", str(seed), "--time-limit",
               f"{limit:g}", "--quiet", "--stats-json", stats]
        began = time.monotonic()
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        wall = time.monotonic() - began
        if r.returncode not in (0, 1):  # 1: not solved in time
            sys.exit(f"alpha_puzzle: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
        with open(stats) as f:
            return json.load(f), wall


def say(args, text):
    if not args.quiet:
        print(f"[{time.strftime('%H:%M:%S')}] {text}", file=sys.stderr, flush=True)


def per_second(count, seconds):
    return f"{count / seconds:,.0f}" if seconds > 0 else "-"


def write_page(args, rev, began, runs, ompl):
    solved = [r for r in runs if r["stats"]["solved"] and r["stats"]["certified"]]
    times = [r["stats"]["time"] if r in solved else args.time_limit for r in runs]
    shown = os.path.relpath(args.out, ROOT) if args.out.startswith(ROOT + os.sep) else args.out
    cmd = f"/usr/bin/python3 papers/alpha_puzzle.py --seeds {args.seeds} --time-limit {args.time_limit:g} " \
          f"--ompl-seconds {args.ompl_seconds:g}"
    lines = [
        "# The alpha 1.0 puzzle: measured", "",
        "Written by `papers/alpha_puzzle.py` (do not edit by hand); the planners are described in",
        "[planners.md](planners.md), the results grid of every problem is [results.md](results.md).", "",
        f"- command: `{cmd}`",
        f"- rrrt revision {rev}, {began}; machine: {machine()}",
        f"- problem: OMPL.app's `alpha-1.0.cfg`; `rrrt plan alpha-1.0.cfg --seed S --time-limit "
        f"{args.time_limit:g}`, one run at a time", "",
        f"**{len(solved)} of {len(runs)} seeds solved with certified paths; median planning time "
        f"{statistics.median(times):.1f} s, longest {max(times):.1f} s** (an unsolved run counts at the limit).", "",
        "| seed | solved | planning time | wall time | winner | nodes | waypoints | collision queries/s |"
        " contact queries/s |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in runs:
        s = r["stats"]
        ok = "yes, certified" if r in solved else ("not certified" if s["solved"] else "no")
        winner = s.get("message", "").split(":", 1)[0] or "-"
        lines.append(f"| {r['seed']} | {ok} | {s['time']:.1f} s | {r['wall']:.1f} s | {winner} | {s['tree_size']:,} | "
                     f"{s['path_waypoints']} | {per_second(s['collision_queries'], s['time'])} | "
                     f"{per_second(s['contact_queries'], s['time'])} |")
    o = ompl["stats"]
    lines += [
        "",
        "Queries per second are the winning member's (one thread): its collision queries (states and",
        "the discrete motion checks' steps) and contact queries over the run's planning time.", "",
        f"OMPL.app's RRTConnect on the same problem, same session (`rrrt plan alpha-1.0.cfg --planner "
        f"omplapp:RRTConnect --time-limit {args.ompl_seconds:g}`: FCL, OMPL's discrete motion check): "
        f"{o['collision_queries']:,} state checks in {o['time']:.1f} s, "
        f"**{per_second(o['collision_queries'], o['time'])} a second**, "
        f"{'solved' if o['solved'] else 'not solved'}.", ""]
    write_atomically(args.out, "\n".join(lines))
    print(f"alpha_puzzle: wrote {shown}", file=sys.stderr)


def main(argv):
    args = parse_args(argv)
    rev, began = revision(), datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    runs = []
    for seed in range(1, args.seeds + 1):
        stats, wall = plan(args, "portfolio", seed, args.time_limit)
        runs.append({"seed": seed, "stats": stats, "wall": wall})
        say(args, f"seed {seed}: {'solved' if stats['solved'] else 'not solved'} in {stats['time']:.1f} s")
    stats, wall = plan(args, "omplapp:RRTConnect", 1, args.ompl_seconds)
    write_page(args, rev, began, runs, {"stats": stats, "wall": wall})


if __name__ == "__main__":
    main(sys.argv[1:])
