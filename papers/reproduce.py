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
clock). Unsolved runs count at the time limit. With the defaults most of the
time goes to alpha 1.0; --full uses the paper's scale (days).

The work is done by the package repro/ beside this script: its settings
(constants), the runs, the tables and the report.

usage: python3 papers/reproduce.py [--rrrt build/apps/rrrt] [--out papers/reproduction] [options]
"""
import argparse
import json
import os
import shutil
import sys
import time
from datetime import datetime, timezone

# Nothing written beside the sources (repro/__pycache__): the script leaves only its outputs behind.
sys.dont_write_bytecode = True

from repro.constants import DEFAULT_OMPLAPP, HERE, OMPLAPP_ALPHAS, ROOT, SWEEPS  # noqa: E402
from repro.report import write_report  # noqa: E402
from repro.runs import copy_outputs, machine, read_bench, revision, run_all, say, shown, table_i_benches  # noqa: E402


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
