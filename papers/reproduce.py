#!/usr/bin/python3
"""Reproduces the tables and Figure 6 of Zhang & Manocha, "An Efficient
Retraction-based RRT Planner" (ICRA 2008) with rrrt, and writes a Markdown
report that puts our numbers beside the paper's.

  Table I    the four benchmarks (notch 0.95, torus, flange, alpha), RRRT vs
             basic RRT, plus bidirectional RRRT, OMPL's planners on our exact
             checker and the OMPL.app baseline (omplapp:NAME), measured in the
             same run. The alpha puzzle is OMPL.app's alpha 1.0 (the paper's
             Yamrom puzzle) and alpha 1.5 (easier) where the OMPL.app data is
             found (--omplapp DIR), and our generated alpha in every case.
  Table III  RRRT's time breakdown (retraction / linking, collision / contact)
  Table IV   notch with the robot scaled 0.80 ... 0.95, RRRT vs basic RRT
  Sweeps     torus and flange over their passage clearance, the same way
  Figure 6   the RRRT and basic-RRT trees on notch 0.95

Every run is an isolated `rrrt plan` child of `rrrt bench` with a seed; the
same options give the same trees (OMPL's planners excepted: they stop on the
clock). Unsolved runs count at the time limit. Defaults took 57 minutes on
2 cores (--jobs 2), 41 of them on alpha 1.0; --full uses the paper's scale (days).

usage: python3 papers/reproduce.py [--rrrt build/apps/rrrt] [--out papers/reproduction] [options]
"""
import argparse
import csv
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from datetime import datetime, timezone

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCALES = ["0.80", "0.85", "0.90", "0.91", "0.92", "0.93", "0.94", "0.95"]
# The clearance sweeps (scene units), widest first like Table IV's scales; the
# generators' defaults (0.025, the notch's per-side clearance) are among them.
CLEARANCES = ["0.2", "0.1", "0.05", "0.025", "0.01"]
SWEEPS = ["torus", "flange"]
GENERATED = ["notch", "torus", "flange", "alpha"]
# OMPL.app's alpha puzzles: 1.0 is the paper's (Yamrom's) puzzle, 1.5 its easier version.
OMPLAPP_ALPHAS = ["alpha-1.0", "alpha-1.5"]
DEFAULT_OMPLAPP = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp")
# Table I's alpha 1.0 column: these planners get --alpha-time-limit (the paper's
# RRRT needed 4,130 s there), the others the table's own limit.
ALPHA_LONG = "alpha-1.0"
LONG_PLANNERS = ["rrrt", "rrt", "birrrt"]

# The paper's numbers (2.8 GHz PC, 2008), from its Tables I, III and IV.
PAPER_TABLE_I = {  # problem: (RRRT s, RRRT nodes, RRT s, RRT nodes); ">" = not solved
    "notch": ("25.4", "1,401", "> 1,232.2", "> 105,987"),
    "torus": ("44.9", "1,471", "4,920.9", "43,512"),
    "flange": ("25.0", "119", "680.1", "9,5xx (garbled in the text)"),
    "alpha": ("4,130.5", "103,121", "> 40,747.1", "> 282,197"),
}
PAPER_TABLE_III = {  # t_all, t_retr, #retr, t_link, #link, t_cd, #cd, t_contact
    "notch": (25.4, 11.0, 625, 14.2, 1587, 18.5, 91958, 0.9),
    "torus": (44.9, 22.1, 1203, 18.9, 2920, 32.1, 133580, 2.0),
    "flange": (25.0, 16.1, 232, 6.6, 303, 19.3, 20794, 2.9),
    "alpha": (4130.5, 2655.8, 61650, 1343.1, 164242, 3273.0, 14453046, 479.2),
}
PAPER_TABLE_IV_RRT = ["11.6", "31.2", "120.8", "143.4", "184.7", "292.7", "306.3", "> 1,232.2"]
PAPER_TABLE_IV_RRRT = ["6.6", "7.0", "9.4", "14.0", "8.1", "26.1", "23.6", "25.4"]


def table_i_columns(omplapp_dir):
    """Table I's columns: (problem name in the bench rows, heading, the paper's column or None, cfg or None).
    The cfg of a generated scene is filled in by run_all."""
    cols = [("notch", "notch 0.95", "notch", None), ("torus", "torus", "torus", None),
            ("flange", "flange", "flange", None)]
    if omplapp_dir:
        cols.append(("alpha-1.0", "alpha 1.0 (OMPL.app)", "alpha", os.path.join(omplapp_dir, "alpha-1.0.cfg")))
        cols.append(("alpha-1.5", "alpha 1.5 (OMPL.app, easier)", None, os.path.join(omplapp_dir, "alpha-1.5.cfg")))
    cols.append(("alpha", "alpha (ours, generated)", "alpha", None))
    return cols


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rrrt", default=None, help="the rrrt program (default build/apps/rrrt)")
    p.add_argument("--out", default=None, help="report folder, replaced (default papers/reproduction)")
    p.add_argument("--work", default=None, help="raw bench output and scenes (default build/reproduction-work)")
    p.add_argument("--omplapp", default=None, metavar="DIR",
                   help="OMPL.app's problems (alpha-1.0.cfg, alpha-1.5.cfg and meshes) for Table I's alpha rows "
                        "(default ../shared/datasets/omplapp beside the project, used when it is there; "
                        "'' for none: only our generated alpha)")
    p.add_argument("--runs", type=int, default=3, help="seeds per problem and planner, Table I (default 3)")
    p.add_argument("--time-limit", type=float, default=30, help="seconds per run, Table I (default 30)")
    p.add_argument("--alpha-time-limit", type=float, default=900,
                   help="seconds per run of RRRT, basic RRT and bidirectional RRRT on OMPL.app's alpha 1.0, Table I "
                        "(default 900; the paper's RRRT took 4,130 s on its 2008 PC)")
    p.add_argument("--scale-runs", type=int, default=3,
                   help="seeds per setting and planner, Table IV and the clearance sweeps (default 3)")
    p.add_argument("--scale-time-limit", type=float, default=20,
                   help="seconds per run, Table IV and the clearance sweeps (default 20)")
    p.add_argument("--ompl", default="RRTConnect", help="OMPL planners on our exact checker for Table I "
                   "(default RRTConnect; e.g. RRTConnect,KPIECE1; '' for none)")
    p.add_argument("--baseline", default="RRT,RRTConnect",
                   help="OMPL.app baseline planners (omplapp:NAME) for Table I (default RRT,RRTConnect; '' for none)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel runs (default: cores)")
    p.add_argument("--engine", choices=("local", "slurm"), default="local",
                   help="where the benchmark runs go: this machine (default) or a Slurm cluster, one job array "
                        "per table (--work must be on a file system the nodes share; Figure 6 runs here)")
    p.add_argument("--partition", default="", help="Slurm partition (--engine slurm)")
    p.add_argument("--sbatch-arg", action="append", default=[], metavar="ARG",
                   help="extra sbatch option, e.g. --sbatch-arg=--account=A (repeatable; --engine slurm)")
    p.add_argument("--seed", type=int, default=1, help="first seed (default 1)")
    p.add_argument("--full", action="store_true",
                   help="the paper's scale: 10 runs of up to 1500 s (Table I; alpha 1.0 up to 5000 s) and 10 of "
                        "up to 1500 s (sweeps)")
    p.add_argument("--quiet", action="store_true", help="no stage lines")
    p.add_argument("--report-only", action="store_true",
                   help="no runs: write the report again from the raw output of an earlier run in --work")
    a = p.parse_args()
    if a.full:
        a.runs, a.time_limit, a.alpha_time_limit, a.scale_runs, a.scale_time_limit = 10, 1500, 5000, 10, 1500
    if a.runs < 1 or a.scale_runs < 1 or a.jobs < 1:
        p.error("--runs, --scale-runs and --jobs must be at least 1")
    if not (a.time_limit > 0 and a.alpha_time_limit > 0 and a.scale_time_limit > 0):
        p.error("time limits must be positive")
    if a.engine == "local" and (a.partition or a.sbatch_arg):
        p.error("--partition and --sbatch-arg need --engine slurm")
    # Paths as the report shows them: as given on the command line, or
    # relative to the project for the defaults (never this machine's folders).
    a.shown = {}
    for key, default in (("rrrt", os.path.join(ROOT, "build", "apps", "rrrt")),
                         ("out", os.path.join(HERE, "reproduction")),
                         ("work", os.path.join(ROOT, "build", "reproduction-work"))):
        given = getattr(a, key)
        setattr(a, key, os.path.abspath(given) if given else default)
        a.shown[getattr(a, key)] = given if given else os.path.relpath(default, ROOT)
    if a.omplapp is None:  # the default: used when present
        a.omplapp = DEFAULT_OMPLAPP if os.path.isfile(os.path.join(DEFAULT_OMPLAPP, "alpha-1.0.cfg")) else ""
        if a.omplapp:
            a.shown[a.omplapp] = os.path.relpath(a.omplapp, ROOT)
    elif a.omplapp:
        given = a.omplapp
        a.omplapp = os.path.abspath(given)
        a.shown[a.omplapp] = given
        missing = [n for n in OMPLAPP_ALPHAS if not os.path.isfile(os.path.join(a.omplapp, n + ".cfg"))]
        if missing and not a.report_only:
            p.error(f"--omplapp {given}: no {', '.join(n + '.cfg' for n in missing)} there")
    if not a.report_only and not os.access(a.rrrt, os.X_OK):
        p.error(f"{a.shown[a.rrrt]}: not an executable rrrt program (build first: bash .ci/build.sh)")
    return a


def shown(args, path):
    """`path` as the report names it: under a folder the command line gave (or a default), by that name."""
    path = os.path.abspath(path)
    for full, name in sorted(args.shown.items(), key=lambda kv: -len(kv[0])):
        if path == full or path.startswith(full + os.sep):
            return os.path.join(name, os.path.relpath(path, full)) if path != full else name
    return os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else os.path.basename(path)


def command_text(args, cmd):
    """A command line for the report: paths shown as given or project-relative."""
    out = []
    for word in cmd:
        out.append(shown(args, word) if os.path.isabs(word) else word)
    return " ".join(out)


def say(args, text):
    if not args.quiet:
        print(f"[{time.strftime('%H:%M:%S')}] {text}", file=sys.stderr, flush=True)


def run(cmd, ok=(0,)):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode not in ok:
        sys.exit(f"reproduce: command failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return r.stdout


def generate(args, name, folder, option=None, value=None):
    """Writes scene `name` into `folder`; with option/value (e.g. --clearance 0.01) the cfg's problem is named
    NAME-VALUE (bench names rows by it). Returns the cfg and the command as the report shows it."""
    cmd = [args.rrrt, "datasets", "generate", name] + ([option, value] if option else []) + ["--out", folder, "--quiet"]
    run(cmd)
    cfg = os.path.join(folder, name + ".cfg")
    if option:
        named = os.path.join(folder, f"{name}-{value}.cfg")
        with open(cfg) as f:
            text = f.read().replace(f"name = {name}\n", f"name = {name}-{value}\n", 1)
        with open(named, "w") as f:
            f.write(text)
        cfg = named
    return cfg, command_text(args, cmd[:-1])


def bench(args, cfgs, planners, runs, limit, out):
    """Runs the grid here, or submits it to Slurm (finish_bench collects it). Returns the command as shown."""
    cmd = [args.rrrt, "bench", *cfgs, "--planners", ",".join(planners), "--runs", str(runs), "--seed",
           str(args.seed), "--time-limit", f"{limit:g}", "--out", out, "--quiet"]
    if args.engine == "slurm":
        # Not --wait: both tables' arrays queue at once.
        cmd += ["--engine", "slurm"] + (["--partition", args.partition] if args.partition else [])
        for a in args.sbatch_arg:
            cmd += ["--sbatch-arg", a]
    else:
        cmd += ["--jobs", str(args.jobs)]
    run(cmd)
    return command_text(args, [w for w in cmd if w != "--quiet"])


def finish_bench(args, out):
    """Follows a submitted grid to its end and collects it (Slurm only)."""
    if args.engine != "slurm":
        return
    say(args, f"waiting for the Slurm job array of {shown(args, out)}")
    r = subprocess.run([args.rrrt, "bench", "collect", out, "--wait", "--quiet"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if r.returncode == 1:  # some cells without a result (cancelled, node failure): in the CSV as such
        print(f"reproduce: warning: {shown(args, out)}: {r.stdout.strip().splitlines()[-2]}", file=sys.stderr)
    elif r.returncode != 0:
        sys.exit(f"reproduce: rrrt bench collect {shown(args, out)} failed ({r.returncode})\n{r.stderr}")


def group(rows, problem, planner):
    return [r for r in rows if r["problem"] == problem and r["planner"] == planner]


def run_time(r, limit):
    """A run's time, or its bench's time limit (read_bench) when unsolved; `limit` for rows without one."""
    return float(r["time"]) if r["solved"] == "1" else float(r.get("limit", limit))


def cell(runs, limit):
    """'solved/n, median s (min-max), median nodes' with unsolved runs at the limit."""
    if not runs:
        return "-", "-"
    times = [run_time(r, limit) for r in runs]
    solved = sum(r["solved"] == "1" for r in runs)
    med = statistics.median(times)
    nodes = statistics.median(int(r["nodes"]) for r in runs)
    prefix = "> " if solved * 2 <= len(runs) else ""  # the median is an unsolved run
    return f"{solved}/{len(runs)}, {prefix}{med:.1f} s", f"{nodes:,.0f}"


def median_time(runs, limit):
    return statistics.median(run_time(r, limit) for r in runs)


def median_unsolved(runs):
    return sum(r["solved"] == "1" for r in runs) * 2 <= len(runs)


def speedup(ours, baseline, limit):
    """baseline's median time over ours, unsolved runs at the limit: '>= ' when only the baseline's median is
    an unsolved run (a lower bound), '<= ' when only ours is (an upper bound), no number when both are."""
    if not ours or not baseline:
        return "-"
    a, b = median_time(ours, limit), median_time(baseline, limit)
    if median_unsolved(baseline) and not median_unsolved(ours) and b < a:
        return f"unsolved in {b:g} s"  # a shorter limit than our time (alpha 1.0): no bound worth the name
    if median_unsolved(ours):
        return "none (neither solved)" if median_unsolved(baseline) else "&le; " + ratio(a, b)
    return ("&ge; " if median_unsolved(baseline) else "") + ratio(a, b)


def ratio(a, b):
    if not a > 0:
        return "-"
    return f"{b / a:.1f}x" if b / a >= 0.95 else f"{b / a:.2g}x"


def paper_ratio(paper):
    """The paper's basic RRT / RRRT from its Table I column."""
    t_rrrt = float(PAPER_TABLE_I[paper][0].replace(",", ""))
    t_rrt = float(PAPER_TABLE_I[paper][2].replace(",", "").replace("> ", ""))
    return ("&ge; " if PAPER_TABLE_I[paper][2].startswith(">") else "") + ratio(t_rrrt, t_rrt)


def table_i(rows, planners, limit, cols):
    lines = ["| | " + " | ".join(c[1] for c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for pl in planners:
        cells = [cell(group(rows, c[0], pl), limit) for c in cols]
        lines.append(f"| {pl}: solved, median time | " + " | ".join(c[0] for c in cells) + " |")
        lines.append(f"| {pl}: median nodes | " + " | ".join(c[1] for c in cells) + " |")
    lines.append("| paper RRRT: time, nodes | " + " | ".join(
        f"{PAPER_TABLE_I[c[2]][0]} s, {PAPER_TABLE_I[c[2]][1]}" if c[2] else "-" for c in cols) + " |")
    lines.append("| paper basic RRT: time, nodes | " + " | ".join(
        f"{PAPER_TABLE_I[c[2]][2]} s, {PAPER_TABLE_I[c[2]][3]}" if c[2] else "-" for c in cols) + " |")
    speed = [speedup(group(rows, c[0], "rrrt"), group(rows, c[0], "rrt"), limit) for c in cols]
    lines.append("| **basic RRT / RRRT median time (ours)** | " + " | ".join(f"**{x}**" for x in speed) + " |")
    lines.append("| basic RRT / RRRT (paper) | " + " | ".join(paper_ratio(c[2]) if c[2] else "-" for c in cols) + " |")
    for pl in planners:
        if pl.startswith("omplapp:"):
            speed = [speedup(group(rows, c[0], "rrrt"), group(rows, c[0], pl), limit) for c in cols]
            lines.append(f"| {pl} (OMPL.app baseline) / RRRT median time | " + " | ".join(speed) + " |")
    return "\n".join(lines)


def table_iii(rows, cols):
    """RRRT's breakdown, means over its solved runs; the paper's beside."""
    def mean(runs, key):
        return statistics.mean(float(r["stats"].get(key, 0)) for r in runs) if runs else 0.0

    header = "| | " + " | ".join(f"{c[1]}: ours | paper" for c in cols) + " |"
    lines = [header, "|---" * (2 * len(cols) + 1) + "|"]
    solved = {c[0]: [r for r in group(rows, c[0], "rrrt") if r["solved"] == "1" and r["stats"]] for c in cols}
    spec = [("t_all (s)", lambda s: mean(s, "time"), lambda p: p[0], "{:.2f}")]
    # label, our time and count keys, the paper's time and count positions, per-call format
    for name, t_key, n_key, t_at, n_at, fmt in (
            ("retraction", "retraction_time", "retraction_count", 1, 2, "{:.3f}"),
            ("linking", "linking_time", "linking_count", 3, 4, "{:.3f}"),
            ("cd", "collision_time", "collision_queries", 5, 6, "{:.4f}")):
        spec += [
            (f"t_{name} (s)", lambda s, k=t_key: mean(s, k), lambda p, a=t_at: p[a], "{:.2f}"),
            (f"# {name}", lambda s, k=n_key: mean(s, k), lambda p, a=n_at: p[a], "{:,.0f}"),
            (f"t per {name} (ms)", lambda s, k=t_key, n=n_key: 1e3 * mean(s, k) / max(1, mean(s, n)),
             lambda p, a=t_at, b=n_at: 1e3 * p[a] / p[b], fmt),
            (f"t_{name} / t_all", lambda s, k=t_key: mean(s, k) / max(1e-12, mean(s, "time")),
             lambda p, a=t_at: p[a] / p[0], "{:.1%}"),
        ]
    spec += [
        ("t_contact (s)", lambda s: mean(s, "contact_time"), lambda p: p[7], "{:.2f}"),
        ("# contact", lambda s: mean(s, "contact_queries"), None, "{:,.0f}"),
        ("t_certify (s, ours only)", lambda s: mean(s, "certification_time"), None, "{:.2f}"),
        ("t_nearest (s, ours only)", lambda s: mean(s, "nearest_time"), None, "{:.2f}"),
    ]
    for label, ours, paper, fmt in spec:
        cells = []
        for c in cols:
            cells.append(fmt.format(ours(solved[c[0]])) if solved[c[0]] else "-")
            cells.append(fmt.format(paper(PAPER_TABLE_III[c[2]])) if paper and c[2] else "-")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines.append("| RRRT runs averaged (solved) | " +
                 " | ".join(f"{len(solved[c[0]])} | {'not stated' if c[2] else '-'}" for c in cols) + " |")
    return "\n".join(lines)


def sweep_table(rows, limit, name, label, values, paper_rrt=None, paper_rrrt=None):
    """Table IV's layout for one scene over one parameter: problems NAME-VALUE, basic RRT and RRRT."""
    lines = [f"| {label} | " + " | ".join(values) + " |", "|---" * (len(values) + 1) + "|"]
    for pl, who in (("rrt", "basic RRT"), ("rrrt", "RRRT")):
        cells = [cell(group(rows, f"{name}-{v}", pl), limit) for v in values]
        lines.append(f"| {who}: solved, median time | " + " | ".join(c[0] for c in cells) + " |")
        lines.append(f"| {who}: median nodes | " + " | ".join(c[1] for c in cells) + " |")
    if paper_rrt:
        lines.append("| paper basic RRT (s) | " + " | ".join(paper_rrt) + " |")
        lines.append("| paper RRRT (s) | " + " | ".join(paper_rrrt) + " |")
    speed = [speedup(group(rows, f"{name}-{v}", "rrrt"), group(rows, f"{name}-{v}", "rrt"), limit) for v in values]
    lines.append("| **basic RRT / RRRT (ours)** | " + " | ".join(f"**{x}**" for x in speed) + " |")
    return "\n".join(lines)


def machine():
    cpu = platform.processor() or "unknown cpu"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            mem = f"{int(f.readline().split()[1]) / 2**20:.0f} GiB"
    except (OSError, ValueError, IndexError):
        pass
    return f"{cpu}, {os.cpu_count()} cores, {mem}, {platform.system()} {platform.release()}"


def revision():
    try:
        return subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True).stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def figure_6(args, notch_cfg, out):
    """RRRT's tree and path, and basic RRT's tree after the same budget (the paper's Fig. 6),
    drawn into `out`; returns each run's summary line."""
    common = ["--fit", "scene", "--translucent", "--size", "800x600", "--quiet"]
    text = {}
    for pl in ("rrrt", "rrt"):
        png = os.path.join(out, f"fig6-notch-{pl}.png")
        stdout = run([args.rrrt, "plan", notch_cfg, "--planner", pl, "--seed", str(args.seed), "--time-limit",
                      str(args.time_limit), "--render", png, *common], ok=(0, 1))  # 1: not solved
        text[pl] = stdout.strip().splitlines()[0] if stdout.strip() else ""
    return text


SWEEP_TEXT = {
    "torus": ("torus clearance (scene units; tube radius 1)",
              "The L-shaped plate's gap to tube B and to A's inner rim in the annulus it must cross, turned so "
              "its narrowest width runs along the annulus (`rrrt datasets list`). The clearance narrows the "
              "passage across, not along: the annulus is a whole ring round B's tube (the plate may cross at any "
              "angle round it), and it is tight only near z = 0, where the round rims are nearest, so the "
              "passage is short in the direction of motion at every clearance."),
    "flange": ("flange clearance (scene units; bore radius 1)",
               "The radial gap between the elbow's long leg and the bore it slides out of (2.6 deep at the "
               "start; the tilt it allows is about 2 x clearance / 2.6 rad)."),
}


def write_report(args, out, t1, t4, sweeps, meta):
    """report.md from the runs' rows and the run's metadata (command, date, revision, machine, figure lines)."""
    fig, planners, cmd, cols = meta["figure_6"], meta["planners"], meta["command"].strip(), meta["columns"]
    commands = meta.get("commands", {})
    runs_where = (f"{args.jobs} runs in parallel" if getattr(args, "engine", "local") == "local" else
                  "benchmark runs on a Slurm cluster (each run's node in the CSVs' host column)")
    others = [pl for pl in planners if pl.startswith("ompl:") or pl.startswith("omplapp:")]
    headline = []
    for c in cols:
        ours = group(t1, c[0], "rrrt")
        paper = f" (paper {paper_ratio(c[2])})" if c[2] else ""
        line = (f"- **{c[1]}**: basic RRT / RRRT median time "
                f"**{speedup(ours, group(t1, c[0], 'rrt'), args.time_limit)}**{paper}")
        if others:
            best = min(others, key=lambda pl: median_time(group(t1, c[0], pl), args.time_limit))
            line += f"; best OMPL planner ({best}) / RRRT {speedup(ours, group(t1, c[0], best), args.time_limit)}"
        if "birrrt" in planners:
            line += (f"; bidirectional RRRT: {cell(group(t1, c[0], 'birrrt'), args.time_limit)[0]}, "
                     f"RRRT: {cell(ours, args.time_limit)[0]}")
        headline.append(line)

    def block(lines):
        return "\n".join("    " + l for l in lines)

    alpha_note = ("The paper's alpha puzzle is Yamrom's alpha 1.0, which OMPL.app ships (`alpha-1.0.cfg`, 1,008 "
                  "distinct triangles per part against the paper's 1,044); its columns here run on "
                  f"`{meta['omplapp']}`, alpha 1.5 being its easier version. Our generated alpha stays "
                  "as a self-contained column." if meta.get("omplapp") else
                  "No OMPL.app data was given (`--omplapp DIR`), so the alpha column is our generated alpha only; "
                  "the paper's puzzle is OMPL.app's `alpha-1.0.cfg`.")
    alpha_grid = any(r["grid"] == "table1-alpha-1.0" for r in t1)
    alpha_limit_note = (f", but at most {args.alpha_time_limit:g} s for {', '.join(LONG_PLANNERS)} on alpha 1.0 (the "
                        "paper's RRRT took 4,130 s there)" if alpha_grid else "")
    t1_csvs = sorted({r["grid"] for r in t1} | {"table1"})
    alpha_plots = ("\n![alpha 1.0, success over time](table1-alpha-1.0-success.png)" if alpha_grid else "")
    sweep_parts = []
    for name in SWEEPS:
        label, text = SWEEP_TEXT[name]
        sweep_parts.append(f"""## Sweep: {name} over its clearance (like Table IV)

{text} The paper reports one {name} scene; its clearance is not stated. The default, 0.025, is the notch's
per-side clearance at the paper's scale 0.95, the one clearance the paper does state.

{sweep_table(sweeps[name], args.scale_time_limit, name, label, CLEARANCES)}

![{name} clearances, success over time](sweep-{name}-success.png)

Commands (one scene per clearance, then one bench over all):

{block(commands.get("sweep-" + name, []))}
""")
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(f"""# Reproduction of Zhang & Manocha, ICRA 2008, with rrrt

Generated by `{cmd}` on {meta["started"]} (revision {meta["revision"]}), in {meta["elapsed"] / 60:.1f} minutes{
    f"; this text written again from its raw output by `--report-only` at revision {meta['report_revision']}"
    if meta.get("report_revision") else ""}.
Machine: {meta["machine"]}; {runs_where}.

Runs: Table I {args.runs} seeds per problem and planner (seeds {args.seed}..{args.seed + args.runs - 1}), at most
{args.time_limit:g} s each{alpha_limit_note}; Table IV and the clearance sweeps {args.scale_runs} seeds, at most
{args.scale_time_limit:g} s each. A median with "> " is an unsolved run's time limit (unsolved runs count at the
limit), so a ratio with "&ge;" is a lower bound (the other planner did not solve its median run in the limit),
"&le;" an upper bound (RRRT did not), and "none" means neither did. Every
solved path of rrrt's planners is certified exactly (clearance windows on the exact CGAL backend) before it counts;
the paper's planner used a discrete check. Scenes are ours (`rrrt datasets`), built to the paper's descriptions:
the same shapes and, where the paper states it, the same clearance, not its meshes. The paper ran on a 2.8 GHz PC
of 2008 and reports one number per cell; read its columns for the ratio, not the seconds. `ompl:NAME` planners run
on our exact checker with OMPL's discrete motion check; `omplapp:NAME` is the OMPL.app baseline (FCL, OMPL's
discrete motion check, the cfg's planner options, no certification in its time); both stop on OMPL's own clock.

{alpha_note}

## Headline

{chr(10).join(headline)}

## Table I: RRRT against basic RRT (and others measured in the same run)

{table_i(t1, planners, args.time_limit, cols)}

Success over time and the time distributions (from `rrrt bench`):

![success over time](table1-success.png)
![times](table1-times.png){alpha_plots}

Commands:

{block(commands.get("table1", []))}

## Table III: RRRT's time breakdown (means over solved RRRT runs)

Retraction and linking split the planning time; collision (`cd`) and contact queries are counted inside both.
Certification (clearance queries on the returned path) is ours only: the paper did not certify.

{table_iii(t1, cols)}

## Table IV: notch, robot scale 0.80 to 0.95

{sweep_table(t4, args.scale_time_limit, "notch", "robot scale", SCALES, PAPER_TABLE_IV_RRT, PAPER_TABLE_IV_RRRT)}

![notch scales, success over time](table4-success.png)

Commands:

{block(commands.get("table4", []))}

{chr(10).join(sweep_parts)}
## Figure 6: the trees on notch 0.95 (seed {args.seed})

RRRT (left): {fig.get('rrrt', '')}. Basic RRT (right), same budget: {fig.get('rrt', '')}.

<img src="fig6-notch-rrrt.png" width="49%"> <img src="fig6-notch-rrt.png" width="49%">

Raw per-run CSVs: {", ".join(f"`{g}.csv`" for g in t1_csvs)}, `table4.csv`, {", ".join(f"`sweep-{n}.csv`" for n in SWEEPS)} (one row per run:
status, time, nodes, queries, memory).
""")


def copy_outputs(bench_dir, out, prefix):
    shutil.copy(os.path.join(bench_dir, "results.csv"), os.path.join(out, f"{prefix}.csv"))
    for name in ("success.png", "times.png"):
        src = os.path.join(bench_dir, name)
        if os.path.exists(src):
            shutil.copy(src, os.path.join(out, f"{prefix}-{name}"))


def read_bench(out, limit=None):
    """The bench's rows, each with its run's JSON stats, its grid (the folder's name) and (when given) the bench's
    time limit."""
    with open(os.path.join(out, "results.csv")) as f:
        f.readline()  # the header comment
        rows = list(csv.DictReader(f))
    for r in rows:
        r["grid"] = os.path.basename(out)
        if limit is not None:
            r["limit"] = limit
        path = os.path.join(out, "runs", f"{r['problem']}-{r['planner']}-{r['seed']}.json")
        r["stats"] = json.load(open(path)) if os.path.exists(path) else {}
    return rows


def table_i_benches(args, cols, planners):
    """Table I's bench grids as (folder name, problems, planners, time limit): every column with every planner
    at --time-limit, except OMPL.app's alpha 1.0, where RRRT, basic RRT and bidirectional RRRT get
    --alpha-time-limit (its own grid) and the others --time-limit. `cols` holds (problem, ..., cfg or problem)."""
    long = [pl for pl in planners if pl in LONG_PLANNERS]
    rest = [pl for pl in planners if pl not in LONG_PLANNERS]
    alpha = [c[-1] for c in cols if c[0] == ALPHA_LONG]
    others = [c[-1] for c in cols if c[0] != ALPHA_LONG]
    grids = [("table1", others, planners, args.time_limit)]
    if alpha and long:
        grids.append(("table1-alpha-1.0", alpha, long, args.alpha_time_limit))
    if alpha and rest:
        grids.append(("table1-alpha-1.0-others", alpha, rest, args.time_limit))
    return grids


def run_all(args):
    """Generates the scenes, runs Table I, Table IV, the clearance sweeps and Figure 6 into args.work.
    Returns the planners, the Figure 6 lines, Table I's columns and the commands run (as shown)."""
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    scenes = os.path.join(args.work, "scenes")
    commands = {}
    generated = {}
    for b in GENERATED:
        generated[b], shown_cmd = generate(args, b, os.path.join(scenes, b))
        commands.setdefault("table1", []).append(shown_cmd)
    cols = [(key, label, paper, cfg or generated[key]) for key, label, paper, cfg in table_i_columns(args.omplapp)]
    planners = (["rrrt", "rrt", "birrrt"] + [f"ompl:{p}" for p in args.ompl.split(",") if p] +
                [f"omplapp:{p}" for p in args.baseline.split(",") if p])
    t1_grids = table_i_benches(args, cols, planners)
    for name, cfgs, pls, limit in t1_grids:
        say(args, f"Table I: {len(cfgs)} problems x {len(pls)} planners x {args.runs} runs, <= {limit:g} s each")
        commands["table1"].append(bench(args, cfgs, pls, args.runs, limit, os.path.join(args.work, name)))
    say(args, f"Table IV: {len(SCALES)} scales x 2 planners x {args.scale_runs} runs, <= {args.scale_time_limit:g} s each")
    grids = {"table4": ("notch", "--scale", SCALES)}
    grids.update({f"sweep-{n}": (n, "--clearance", CLEARANCES) for n in SWEEPS})
    for table, (name, option, values) in grids.items():
        if table != "table4":
            say(args, f"sweep: {name}, {len(values)} clearances x 2 planners x {args.scale_runs} runs, "
                      f"<= {args.scale_time_limit:g} s each")
        cfgs = []
        for v in values:
            cfg, shown_cmd = generate(args, name, os.path.join(scenes, f"{name}-{v}"), option, v)
            cfgs.append(cfg)
            commands.setdefault(table, []).append(shown_cmd)
        commands[table].append(f"# the cfg's problem renamed {name}-VALUE (one row name per setting), then")
        commands[table].append(bench(args, cfgs, ["rrt", "rrrt"], args.scale_runs, args.scale_time_limit,
                                     os.path.join(args.work, table)))
    for table in list(grids) + [g[0] for g in t1_grids]:
        finish_bench(args, os.path.join(args.work, table))
    say(args, "Figure 6: RRRT and basic RRT trees on notch 0.95")
    os.makedirs(os.path.join(args.work, "fig6"))
    fig = figure_6(args, generated["notch"], os.path.join(args.work, "fig6"))
    return planners, fig, [c[:3] for c in cols], commands


def main():
    args = parse_args()
    meta_path = os.path.join(args.work, "meta.json")
    if args.report_only:
        # The settings of the run that made the raw output, not today's flags.
        meta = json.load(open(meta_path))
        for key, value in meta["settings"].items():
            setattr(args, key, value)
        meta["report_revision"] = revision()
    else:
        t0 = time.time()
        started = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        planners, fig, cols, commands = run_all(args)
        meta = {"command": " ".join(["python3 papers/reproduce.py"] + sys.argv[1:]), "started": started,
                "revision": revision(), "machine": machine(),
                "elapsed": time.time() - t0, "planners": planners, "figure_6": fig, "columns": cols,
                "commands": commands,
                "settings": {k: getattr(args, k) for k in ("runs", "time_limit", "alpha_time_limit", "scale_runs",
                                                           "scale_time_limit", "jobs", "seed", "engine")},
                "omplapp": shown(args, args.omplapp) if args.omplapp else ""}
        with open(meta_path, "w") as f:
            json.dump(meta, f, indent=2)
    t1_grids = table_i_benches(args, meta["columns"], meta["planners"])
    # (An earlier run's raw output may predate the alpha 1.0 grids: its table1 then holds that column.)
    t1_grids = [g for g in t1_grids if g[0] == "table1" or os.path.isdir(os.path.join(args.work, g[0]))]
    t1 = [r for name, _, _, limit in t1_grids for r in read_bench(os.path.join(args.work, name), limit)]
    t4 = read_bench(os.path.join(args.work, "table4"))
    sweeps = {n: read_bench(os.path.join(args.work, f"sweep-{n}")) for n in SWEEPS}
    tmp_out = args.out.rstrip("/") + ".tmp"
    shutil.rmtree(tmp_out, ignore_errors=True)
    os.makedirs(tmp_out)
    for pl in ("rrrt", "rrt"):
        shutil.copy(os.path.join(args.work, "fig6", f"fig6-notch-{pl}.png"), tmp_out)
    for table in [g[0] for g in t1_grids] + ["table4"] + [f"sweep-{n}" for n in SWEEPS]:
        copy_outputs(os.path.join(args.work, table), tmp_out, table)
    shutil.copy(meta_path, tmp_out)
    write_report(args, tmp_out, t1, t4, sweeps, meta)
    # Replace the report folder only once everything is written.
    shutil.rmtree(args.out, ignore_errors=True)
    os.replace(tmp_out, args.out)
    say(args, f"wrote {shown(args, os.path.join(args.out, 'report.md'))}")


if __name__ == "__main__":
    main()
