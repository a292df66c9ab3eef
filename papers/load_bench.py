#!/usr/bin/python3
"""Measures loading large scenes and writes docs/load-bench.md: rrrt against
assimp + FCL (tests/bench/assimp_fcl_load.cpp, OMPL.app's way: assimp import,
BVHModel<OBBRSS> for robot and world, a collision query at start and goal),
paired runs in one session on generated OFF sphere scenes
(papers/sphere_scene.py) and on OMPL.app's alpha-1.5, then `rrrt bench`
sweeps with the scene cache off and on.

Each pair runs the baseline, then `rrrt check CFG --start --goal` with
--no-cache (cold: parse, build, two queries), with an empty cache folder
(the first run of a sweep: builds and writes the cache) and again (warm: maps
it). Wall time and peak memory (max RSS) come from /usr/bin/time; the table
gives medians over the pairs and each ratio of medians.

usage: /usr/bin/python3 papers/load_bench.py [--rrrt build/apps/rrrt]
         [--baseline build/tests/assimp_fcl_load] [--sizes 40000,360000,1960000] [--pairs 3]
         [--bench-triangles 1960000] [--bench-runs 10] [--out docs/load-bench.md] [--work DIR]
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from repro.runs import machine, revision  # noqa: E402
from sphere_scene import write_scene  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ALPHA = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp", "alpha-1.5.cfg")


def timed(cmd, expect_lines):
    """Runs `cmd` under /usr/bin/time (for the peak memory); returns (wall seconds, MiB, stdout).
    Checks its answers. The wall time is the monotonic clock's around the run: /usr/bin/time's
    own is in hundredths, too coarse for a start-up of a tenth of a second."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        began = time.monotonic()
        r = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", t.name] + cmd, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
        seconds = time.monotonic() - began
        if r.returncode != 0:
            sys.exit(f"load_bench: failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
        kb = t.read().split()[-1]
    for line in expect_lines:
        if line not in r.stdout:
            sys.exit(f"load_bench: {' '.join(cmd)} did not say '{line}':\n{r.stdout}")
    return float(seconds), int(kb) / 1024.0, r.stdout


def answers_of(baseline_stdout):
    """The baseline's "start: free" lines as rrrt check says them."""
    out = []
    for line in baseline_stdout.splitlines():
        which, state = line.split(": ")
        out.append(f"{which}: " + ("free" if state == "free" else "in collision"))
    return out


def pairs(args, cfg, work):
    """Paired runs on one problem: {side: [(s, MiB), ...]}."""
    sides = {"baseline": [], "cold": [], "first": [], "warm": []}
    for k in range(args.pairs):
        s, m, out = timed([args.baseline, cfg], [])
        sides["baseline"].append((s, m))
        expect = answers_of(out)
        cache = os.path.join(work, f"cache-{k}")
        shutil.rmtree(cache, ignore_errors=True)
        check = [args.rrrt, "check", cfg, "--start", "--goal"]
        sides["cold"].append(timed(check + ["--no-cache"], expect)[:2])
        sides["first"].append(timed(check + ["--cache-dir", cache], expect)[:2])
        sides["warm"].append(timed(check + ["--cache-dir", cache], expect)[:2])
        shutil.rmtree(cache, ignore_errors=True)
    return sides


def med(values, i):
    return statistics.median(v[i] for v in values)


def row(name, sides):
    b_t, b_m = med(sides["baseline"], 0), med(sides["baseline"], 1)
    cells = [name, f"{b_t:.3f} s", f"{b_m:.1f} MiB"]
    for side in ("cold", "first", "warm"):
        t, m = med(sides[side], 0), med(sides[side], 1)
        cells += [f"{t:.3f} s ({t / b_t:.2f}x)", f"{m:.1f} MiB ({m / b_m:.2f}x)"]
    cells.append(f"{med(sides['warm'], 0) / med(sides['cold'], 0):.2f}x")
    return "| " + " | ".join(cells) + " |"


def bench_sweeps(args, work):
    """`rrrt bench` over one large scene, cache off and on; returns (cfg, triangles, rows)."""
    cfg, n = write_scene(os.path.join(work, "bench-scene"), args.bench_triangles)
    rows = []
    cache = os.path.join(work, "bench-cache")
    shutil.rmtree(cache, ignore_errors=True)
    for label, option in (("cache off (every run loads and builds)", ["--no-cache"]),
                          ("cache on, empty (warmed once, the runs map it)", ["--cache-dir", cache]),
                          ("cache on, already warm", ["--cache-dir", cache])):
        out = os.path.join(work, f"bench-{len(rows)}")
        shutil.rmtree(out, ignore_errors=True)
        cmd = [args.rrrt, "bench", cfg, "--planners", "rrt", "--runs", str(args.bench_runs), "--time-limit",
               str(args.bench_time_limit), "--jobs", "1", "--no-plots", "--quiet", "--out", out] + option
        start = time.monotonic()
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        wall = time.monotonic() - start
        if r.returncode not in (0, 1):
            sys.exit(f"load_bench: bench failed ({r.returncode}):\n{r.stderr}")
        rows.append((label, wall))
    shutil.rmtree(cache, ignore_errors=True)
    return cfg, n, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rrrt", default=os.path.join(ROOT, "build", "apps", "rrrt"))
    ap.add_argument("--baseline", default=os.path.join(ROOT, "build", "tests", "assimp_fcl_load"))
    ap.add_argument("--sizes", default="40000,360000,1960000")
    ap.add_argument("--pairs", type=int, default=3)
    ap.add_argument("--bench-triangles", type=int, default=1960000)
    ap.add_argument("--bench-runs", type=int, default=10)
    ap.add_argument("--bench-time-limit", type=float, default=2.0)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "load-bench.md"))
    ap.add_argument("--work", default=None, help="scratch folder (default: a temporary one, removed)")
    args = ap.parse_args()
    for exe in (args.rrrt, args.baseline):
        if not os.access(exe, os.X_OK):
            sys.exit(f"load_bench: {exe} is not an executable (build the release preset first)")
    work = args.work or tempfile.mkdtemp(prefix="rrrt-load-bench-")
    rev, began = revision(), datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = []
    for size in [int(s) for s in args.sizes.split(",")]:
        cfg, n = write_scene(os.path.join(work, f"scene-{size}"), size)
        print(f"load_bench: {n} triangles", file=sys.stderr, flush=True)
        lines.append(row(f"spheres, {n:,} world triangles", pairs(args, cfg, work)))
        shutil.rmtree(os.path.dirname(cfg))
    if os.path.exists(ALPHA):
        lines.append(row("OMPL.app alpha-1.5 (COLLADA)", pairs(args, ALPHA, work)))
    print("load_bench: bench sweeps", file=sys.stderr, flush=True)
    _, bench_n, sweeps = bench_sweeps(args, work)
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    write_page(args, rev, began, lines, bench_n, sweeps)


def write_page(args, rev, began, lines, bench_n, sweeps):
    cmd = "/usr/bin/python3 papers/load_bench.py " + " ".join(
        f"--{k.replace('_', '-')} {v}" for k, v in (("sizes", args.sizes), ("pairs", args.pairs),
                                                     ("bench_triangles", args.bench_triangles),
                                                     ("bench_runs", args.bench_runs)))
    text = [
        "# Loading large scenes: measured",
        "",
        "Written by `papers/load_bench.py` (do not edit by hand); what is measured and why is in",
        "[large-scenes.md](large-scenes.md).",
        "",
        f"- command: `{cmd}`",
        f"- rrrt revision {rev}, {began}; machine: {machine()}",
        f"- paired runs: {args.pairs} per row, medians; ratios against assimp + FCL of the same pairs",
        "",
        "`rrrt check CFG --start --goal`: load, build, two collision queries, against",
        "`tests/bench/assimp_fcl_load CFG` (assimp import, FCL `BVHModel<OBBRSS>` for robot and world,",
        "`fcl::collide` at start and goal). *cold*: `--no-cache`; *first*: an empty cache folder (builds and",
        "writes it); *warm*: the same folder again (maps it). Last column: warm time over cold time.",
        "",
        "| scene | assimp + FCL | its peak | rrrt cold | peak | rrrt first | peak | rrrt warm | peak | warm / cold |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ] + lines + [
        "",
        f"`rrrt bench` on the sphere scene of {bench_n:,} world triangles, planner rrt, {args.bench_runs} runs of "
        f"{args.bench_time_limit:g} s, one at a time (`--jobs 1`), sweep wall time:",
        "",
        "| scene cache | sweep wall time |",
        "| --- | --- |",
    ] + [f"| {label} | {wall:.1f} s |" for label, wall in sweeps] + [""]
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(text))
    os.replace(tmp, args.out)
    print(f"load_bench: wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
