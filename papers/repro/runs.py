"""The runs of the reproduction: scenes from `rrrt datasets generate`, the
benchmark grids through `rrrt bench` (here or on Slurm), Figure 6's two
trees, and reading the grids' results back."""
import csv
import json
import os
import platform
import shutil
import subprocess
import sys
import time

from repro.constants import (ALPHA_LONG, CLEARANCES, GENERATED, LONG_PLANNERS, ROOT, SCALES, SWEEPS,
                             table_i_columns)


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
