#!/usr/bin/python3
"""Runs `rrrt validate --backends fcl,bullet` on every shared problem and the
generated benchmark scenes, and on the degenerate suite, and writes
docs/validation-results.md: what each approximate library got wrong against the
exact backend, its time per query measured in the same run, and the plot
of false answers against the poses' exact clearance.

Problems: every .cfg of the OMPL.app data folder and the generated scenes
of the build (notch, torus, flange, alpha). Every table is parsed from the
program's own output in this run; nothing is typed in.

usage: /usr/bin/python3 papers/validation.py [--rrrt build/apps/rrrt] [--out docs/validation-results.md]
         [--samples 1000] [--seed 1] [--problems A,B] [--backends fcl,bullet]
"""
import argparse
import csv
import os
import re
import shlex
import subprocess
import sys
import time
from datetime import datetime, timezone

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from repro.constants import DEFAULT_OMPLAPP  # noqa: E402
from repro.pages import find_problems, write_atomically  # noqa: E402
from repro.runs import machine, revision  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ROW = re.compile(r"^(\S+)\s+(uniform|near-contact|all)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\S+)\s+(\d+)\s+(\d+)\s+"
                 r"(no query|\S+)(?:\s+([0-9.]+) us\s+([0-9.]+))?\s*$")
EXACT_ROW = re.compile(r"^cgal\s+all\s+(\d+)\s+reference\s+([0-9.]+) us\s+1\.00\s*$")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rrrt", default=os.path.join(ROOT, "build", "apps", "rrrt"), help="the rrrt program")
    p.add_argument("--scenes", help="generated scenes folder (default: scenes/ of the program's build)")
    p.add_argument("--omplapp", default=DEFAULT_OMPLAPP, help="OMPL.app problems folder")
    p.add_argument("--problems", help="comma-separated problem names (default: all)")
    p.add_argument("--backends", default="fcl,bullet", help="approximate backends (rrrt validate --backends)")
    p.add_argument("--samples", type=int, default=1000, help="uniform poses per problem, and as many near-contact")
    p.add_argument("--seed", type=int, default=1, help="rrrt validate --seed")
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "validation-results.md"), help="the page to write")
    p.add_argument("--work", default=os.path.join(ROOT, "out", "validation"), help="where the CSV files go")
    args = p.parse_args(argv)
    if args.samples < 1:
        p.error("--samples must be at least 1")
    if not os.access(args.rrrt, os.X_OK):
        p.error(f"--rrrt {args.rrrt}: not an executable program")
    return args


def run(cmd, ok=(0,)):
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode not in ok:
        sys.exit(f"validation.py: {shlex.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    return proc.stdout


def validate_problem(args, name, cfg):
    """One problem's table, parsed from rrrt validate's output: {backend: {set: row}} and the exact time."""
    stem = re.sub(r"[^A-Za-z0-9.-]", "_", name)
    cmd = [args.rrrt, "validate", cfg, "--backends", args.backends, "--samples", str(args.samples), "--seed",
           str(args.seed), "--quiet", "--csv", os.path.join(args.work, stem + ".csv"), "--plot",
           os.path.join(args.work, stem + ".png")]
    out = run(cmd)
    table, exact_us = {}, None
    for line in out.splitlines():
        m = ROW.match(line)
        if m:
            b, s = m.group(1), m.group(2)
            table.setdefault(b, {})[s] = {
                "count": int(m.group(3)), "hits": int(m.group(4)), "agree": int(m.group(5)), "rate": m.group(6),
                "fp": int(m.group(7)), "fn": int(m.group(8)), "dist_err": m.group(9),
                "us": float(m.group(10)) if m.group(10) else None}
        e = EXACT_ROW.match(line)
        if e:
            exact_us = float(e.group(2))
    if not table or exact_us is None:
        sys.exit(f"validation.py: no table in the output of {shlex.join(cmd)}:\n{out}")
    return {"table": table, "exact_us": exact_us, "poses": os.path.join(args.work, stem + ".poses.csv"),
            "header": out.splitlines()[0]}


def suite(args):
    csv_path = os.path.join(args.work, "suite.csv")
    out = run([args.rrrt, "validate", "--suite", "degenerate", "--backends", args.backends, "--quiet", "--csv",
               csv_path])
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    summary = next(line for line in out.splitlines() if " cases: cgal agrees" in line)
    return rows, summary, out.splitlines()[0]


def combined_plot(args, results, figure):
    """Every problem's poses in one CSV, and the plot drawn from it."""
    combined = os.path.join(args.work, "all.poses.csv")
    with open(combined, "w") as out:
        for k, r in enumerate(results.values()):
            with open(r["poses"]) as f:
                header = f.readline()
                if k == 0:
                    out.write(header)
                out.write(f.read())
    run(["/usr/bin/python3", os.path.join(HERE, "plot_validation.py"), combined, figure])


def problem_table(results, backends):
    lines = ["| problem | backend | uniform: agree / false + / false - | near-contact: agree / false + / false - | "
             "max distance error | collision query | vs cgal |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, r in results.items():
        lines.append(f"| {name} | cgal (exact) | reference | reference | 0 | {r['exact_us']:.1f} us | 1.00 |")
        for b in backends:
            t = r["table"][b]
            u, n, a = t["uniform"], t["near-contact"], t["all"]
            lines.append(f"| | {b} | {u['agree']}/{u['count']} / {u['fp']} / {u['fn']} | "
                         f"{n['agree']}/{n['count']} / {n['fp']} / {n['fn']} | {a['dist_err']} | "
                         f"{a['us']:.1f} us | {a['us'] / r['exact_us']:.2f} |")
    return lines


def totals(results, backends):
    lines = ["| backend | uniform poses wrong | near-contact poses wrong | false + | false - |",
             "| --- | --- | --- | --- | --- |"]
    for b in backends:
        uw = sum(r["table"][b]["uniform"]["fp"] + r["table"][b]["uniform"]["fn"] for r in results.values())
        un = sum(r["table"][b]["uniform"]["count"] for r in results.values())
        nw = sum(r["table"][b]["near-contact"]["fp"] + r["table"][b]["near-contact"]["fn"] for r in results.values())
        nn = sum(r["table"][b]["near-contact"]["count"] for r in results.values())
        fp = sum(r["table"][b]["all"]["fp"] for r in results.values())
        fn = sum(r["table"][b]["all"]["fn"] for r in results.values())
        lines.append(f"| {b} | {uw} of {un} | {nw} of {nn} | {fp} | {fn} |")
    return lines


def suite_table(rows, backends):
    lines = ["| case | category | truth | exact distance | " + " | ".join(backends) + " |",
             "| --- | --- | --- | --- | " + " | ".join("---" for _ in backends) + " |"]
    for r in rows:
        wrong = [b for b in backends if r[b] != r["truth"]]
        if not wrong:
            continue
        distance = float(r["truth_squared_distance"]) ** 0.5
        cells = [(f"**{r[b]}**" if b in wrong else r[b]) for b in backends]
        lines.append(f"| `{r['case']}` | {r['category']} | {r['truth']} | {distance:.3g} | " + " | ".join(cells) + " |")
    return lines


def libraries(args):
    """The collision libraries' versions as `rrrt --version` tells them."""
    lines = run([args.rrrt, "--version"]).splitlines()[1:]
    return ", ".join(line.strip() for line in lines if line.split()[0] in ("CGAL", "FCL", "Bullet"))


def page(args, results, suite_rows, suite_summary, backends, wall):
    command = shlex.join(["/usr/bin/python3", "papers/validation.py", *args.argv])
    probs = ", ".join(results)
    out = ["# Validation of the approximate backends", "",
           "Written by `papers/validation.py`; do not edit by hand. Run it again to measure anew. What the",
           "backends are and how they are compared: [validation.md](validation.md).", "",
           f"- revision: `{revision()}`",
           f"- date: {datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}",
           f"- machine: {machine()}",
           f"- libraries: {libraries(args)}",
           f"- command: `{command}` ({wall:.0f} s)",
           f"- each problem: `rrrt validate PROBLEM.cfg --backends {args.backends} --samples {args.samples} "
           f"--seed {args.seed}` ({args.samples} uniform and {args.samples} near-contact poses); the suite: "
           f"`rrrt validate --suite degenerate --backends {args.backends}`",
           f"- problems: {probs}", "",
           "## Totals over the problems", ""]
    out += totals(results, backends)
    out += ["", "## Per problem", "",
            "Agree / false + (the backend says collision, the exact answer is free) / false - (the backend says "
            "free at a colliding pose). Max distance error: the largest |distance - exact distance| over the "
            "poses (Bullet has no distance query for triangle soups). Time per collision query over the same "
            "poses in the same run, and its ratio to the exact backend's.", ""]
    out += problem_table(results, backends)
    out += ["", "## False answers against the exact clearance", "",
            "Every problem's poses together: left, free poses by the decade of their exact clearance and the "
            "share each backend calls colliding; right, the share of colliding poses each backend calls free.", "",
            "![false answers against clearance](validation/false-answers.png)", "",
            "## The degenerate suite", "", suite_summary + ". The cases some approximate backend gets wrong "
            "(its wrong answer in bold):", ""]
    out += suite_table(suite_rows, backends)
    out += [""]
    return "\n".join(out)


def main(argv):
    args = parse_args(argv)
    args.argv = argv
    backends = args.backends.split(",")
    problems = find_problems(args, "validation.py")
    os.makedirs(args.work, exist_ok=True)
    start = time.monotonic()
    results = {name: validate_problem(args, name, cfg) for name, cfg in problems.items()}
    suite_rows, suite_summary, _ = suite(args)
    figures = os.path.join(os.path.dirname(os.path.abspath(args.out)), "validation")
    os.makedirs(figures, exist_ok=True)
    combined_plot(args, results, os.path.join(figures, "false-answers.png"))
    wall = time.monotonic() - start
    write_atomically(args.out, page(args, results, suite_rows, suite_summary, backends, wall))
    print(f"validation.py: wrote {args.out} ({len(results)} problems, {wall:.0f} s)")


if __name__ == "__main__":
    main(sys.argv[1:])
