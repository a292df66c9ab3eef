#!/usr/bin/python3
"""Runs the result grid (problems x planners x seeds, the default planner and
OMPL.app's planners in the same `rrrt bench` run) and writes docs/results.md:
the revision, date, machine and command, a table per problem with the ratio
of the default planner's median time to the best baseline's, and the plots.
It also fills the headline table of README.md between its markers.

Problems: every .cfg of the OMPL.app data folder (alpha-1.0 only with
--with-alpha-1.0: its baselines need hours) and the generated benchmark
scenes of the build (notch, torus, flange, alpha). The best baseline of a
problem is the one that solved most runs, then the one with the lowest
median; unsolved runs count at the time limit, so a median of unsolved runs
is a lower bound (shown with >=).

usage: /usr/bin/python3 papers/results.py [--rrrt build/apps/rrrt] [--out docs/results.md]
         [--readme README.md] [--runs 5] [--time-limit 30] [--jobs 1] [--problems A,B] [--quiet]
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import time
from datetime import datetime, timezone

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from repro.pages import find_problems, write_atomically  # noqa: E402
from repro.runs import machine, read_bench, revision  # noqa: E402
from repro.tables import group, median_time, median_unsolved  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_OMPLAPP = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp")
DEFAULT_PLANNER = "portfolio"
BASELINES = ["RRTConnect", "RRT", "KPIECE1", "RRTConnect@2", "RRT@2"]
README_BEGIN = "<!-- results:begin (written by papers/results.py) -->"
README_END = "<!-- results:end -->"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rrrt", default=os.path.join(ROOT, "build", "apps", "rrrt"), help="the rrrt program")
    p.add_argument("--scenes", help="generated scenes folder (default: scenes/ of the program's build)")
    p.add_argument("--omplapp", default=DEFAULT_OMPLAPP, help="OMPL.app problems folder")
    p.add_argument("--problems", help="comma-separated problem names (default: all)")
    p.add_argument("--with-alpha-1.0", dest="alpha10", action="store_true", help="include OMPL.app's alpha 1.0")
    p.add_argument("--baselines", default=",".join(BASELINES), help="OMPL.app planners (omplapp:NAME)")
    p.add_argument("--runs", type=int, default=5, help="seeds per problem and planner")
    p.add_argument("--time-limit", type=float, default=30.0, help="seconds per run")
    p.add_argument("--jobs", type=int, default=1, help="parallel runs (1: each run has the machine's cores)")
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "results.md"), help="the page to write")
    p.add_argument("--readme", default=os.path.join(ROOT, "README.md"), help="README whose headline table to fill ('' : none)")
    p.add_argument("--work", default=os.path.join(ROOT, "out", "results-bench"), help="where the bench output goes")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    p.add_argument("--report-only", action="store_true",
                   help="write the page again from the grid already in --work (no runs)")
    args = p.parse_args(argv)
    if args.runs < 1 or args.time_limit <= 0 or args.jobs < 1:
        p.error("--runs and --jobs must be at least 1 and --time-limit positive")
    if not os.access(args.rrrt, os.X_OK):
        p.error(f"--rrrt {args.rrrt}: not an executable program")
    return args


def run_bench(args, problems, work):
    planners = [DEFAULT_PLANNER] + ["omplapp:" + b for b in args.baselines.split(",") if b]
    shutil.rmtree(work, ignore_errors=True)
    cmd = [args.rrrt, "bench", *problems.values(), "--planners", ",".join(planners), "--runs", str(args.runs),
           "--time-limit", f"{args.time_limit:g}", "--jobs", str(args.jobs), "--out", work]
    if args.quiet:
        cmd.append("--quiet")
    start = time.monotonic()
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
        sys.exit("results.py: rrrt bench failed: " + shlex.join(cmd))
    return planners, time.monotonic() - start


def read_setup(work):
    with open(os.path.join(work, "results.json")) as f:
        return json.load(f)["setup"]


def cell(rows, limit):
    """Solved count and median time (unsolved runs at the limit) of one problem and planner."""
    solved = sum(r["solved"] == "1" for r in rows)
    collide = sum(r["solved"] == "1" and r.get("path_check", "").startswith("collides") for r in rows)
    return {"solved": solved, "runs": len(rows), "median": median_time(rows, limit),
            "lower_bound": median_unsolved(rows), "collide": collide}


def summarize(rows, planners, problems, limit):
    table = []
    for name in problems:
        by = {p: cell(group(rows, name, p), limit) for p in planners}
        ours = by[DEFAULT_PLANNER]
        baselines = [p for p in planners if p != DEFAULT_PLANNER]
        best = min(baselines, key=lambda p: (-by[p]["solved"], by[p]["median"]))
        table.append({"problem": name, "ours": ours, "best": best, "theirs": by[best], "cells": by})
    return table


def seconds(c):
    return (">= " if c["lower_bound"] else "") + f"{c['median']:.3g} s"


def ratio(row):
    ours, theirs = row["ours"], row["theirs"]
    if ours["lower_bound"]:
        return "n/a (not solved)"
    text = f"{ours['median'] / theirs['median']:.2f}x"
    return ("<= " + text) if theirs["lower_bound"] else text


def headline(table):
    lines = ["| problem | default planner | best OMPL.app planner | ratio |", "| --- | --- | --- | --- |"]
    for row in table:
        o, t = row["ours"], row["theirs"]
        anchor = "#" + row["problem"].lower().replace(" ", "-").replace(".", "")
        lines.append(f"| [{row['problem']}](docs/results.md{anchor}) | {o['solved']}/{o['runs']}, {seconds(o)} | "
                     f"{row['best']} {t['solved']}/{t['runs']}, {seconds(t)} | {ratio(row)} |")
    return lines


def page(table, planners, setup, grid):
    out = ["# Results", "",
           "Written by `papers/results.py`; do not edit by hand. Run it again to measure anew.", "",
           f"- revision: `{setup.get('revision', '?')}` (the rrrt that ran the grid, as built; the checkout was "
           f"`{grid['checkout']}` when the grid started)",
           f"- date: {setup.get('date', datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC'))}",
           f"- machine: {machine()}",
           f"- command: `{grid['command']}`",
           f"- grid: {len(table)} problems x {len(planners)} planners x {grid['runs']} seeds, "
           f"{grid['time_limit']:g} s a run, {grid['jobs']} run(s) at a time; wall time {grid['wall']:.0f} s", "",
           "Times are planning seconds (the median over the seeds; an unsolved run counts at the time limit, so a "
           "median marked >= is a lower bound). The default planner is `portfolio`; its paths are certified. "
           "OMPL.app's planners (`omplapp:NAME`, FCL and OMPL's discrete motion check, `@2`: two threads) count "
           "as solved when OMPL says so; *collide* counts their solved paths that collide when certified. The ratio "
           "is the default planner's median over the best baseline's (most runs solved, then the lowest median), "
           "measured in the same run.", "", "## Summary", ""]
    out += [line.replace("docs/results.md#", "#") for line in headline(table)]
    for row in table:
        out += ["", f"## {row['problem']}", "", "| planner | solved | median | collide |", "| --- | --- | --- | --- |"]
        for p, c in row["cells"].items():
            mark = " (best baseline)" if p == row["best"] else ""
            collide = "-" if p == DEFAULT_PLANNER else f"{c['collide']}/{c['solved']}"
            out.append(f"| `{p}`{mark} | {c['solved']}/{c['runs']} | {seconds(c)} | {collide} |")
    out += ["", "## Plots", "", "Time per run and problem:", "", "![times](results/times.png)", "",
            "Runs solved over time:", "", "![success](results/success.png)", ""]
    return "\n".join(out)


def fill_readme(path, table):
    with open(path) as f:
        text = f.read()
    begin, end = text.find(README_BEGIN), text.find(README_END)
    if begin < 0 or end < begin:
        sys.exit(f"results.py: {path} has no '{README_BEGIN}' ... '{README_END}' markers")
    body = "\n".join(headline(table))
    write_atomically(path, text[: begin + len(README_BEGIN)] + "\n" + body + "\n" + text[end:])


def run_grid(args, problems):
    """Runs the grid and records how (grid.json in the work folder), so that
    --report-only can write the page again from it."""
    grid = {"checkout": revision(), "command": shlex.join(["/usr/bin/python3", "papers/results.py", *args.argv]),
            "runs": args.runs, "time_limit": args.time_limit, "jobs": args.jobs}
    grid["planners"], grid["wall"] = run_bench(args, problems, args.work)
    with open(os.path.join(args.work, "grid.json"), "w") as f:
        json.dump(grid, f, indent=1)
    return grid


def main(argv):
    args = parse_args(argv)
    args.argv = argv
    problems = find_problems(args, "results.py", skip=() if args.alpha10 else ("alpha-1.0",))
    out_dir = os.path.dirname(os.path.abspath(args.out))
    work = args.work
    if args.report_only:
        with open(os.path.join(work, "grid.json")) as f:
            grid = json.load(f)
    else:
        grid = run_grid(args, problems)
    planners, wall = grid["planners"], grid["wall"]
    rows, setup = read_bench(work), read_setup(work)
    names = list(dict.fromkeys(r["problem"] for r in rows))
    problems = {name: problems.get(name, "") for name in names}
    table = summarize(rows, planners, problems, grid["time_limit"])
    plots = os.path.join(out_dir, "results")
    os.makedirs(plots, exist_ok=True)
    for name in ("times.png", "success.png"):
        if os.path.exists(os.path.join(work, name)):
            shutil.copyfile(os.path.join(work, name), os.path.join(plots, name))
    write_atomically(args.out, page(table, planners, setup, grid))
    if args.readme:
        fill_readme(args.readme, table)
    print(f"results.py: wrote {args.out} ({len(table)} problems, {wall:.0f} s)")


if __name__ == "__main__":
    main(sys.argv[1:])
