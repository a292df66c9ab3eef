#!/usr/bin/python3
"""A batch collision query from Python against the same queries in C++, in
one run: rrrt.random_poses(problem, 2000, seed=1) through
Backend.collide(poses) (numpy in, numpy out, the GIL released), timed in
thread CPU time, alternating with the Google Benchmark case
BM_CollisionBatch/PROBLEM (tests/bench/collision_bench.cpp: the same poses, a
plain C++ loop of CollisionBackend::in_collision, thread CPU time).

    PYTHONPATH=build/apps/python /usr/bin/python3 tests/bench/python_batch_ratio.py [--rounds 5] [PROBLEM...]

PROBLEM: notch (build/scenes/notch/notch.cfg), or a shared OMPL.app problem
(alpha-1.5, cubicles). Prints per round and the ratio of the medians
(Python / C++). Not a test: speed is measured, never asserted."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import rrrt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POSES, SEED = 2000, 1


def cfg_of(name, build):
    if name == "notch":
        return os.path.join(build, "scenes", "notch", "notch.cfg")
    return os.path.join(ROOT, "..", "shared", "datasets", "omplapp", name + ".cfg")


def python_us(backend, poses, min_seconds):
    """Microseconds per query of whole batch calls, thread CPU time."""
    calls, spent = 0, 0.0
    while spent < min_seconds:
        t0 = time.thread_time()
        hits = backend.collide(poses)
        spent += time.thread_time() - t0
        calls += 1
    return 1e6 * spent / (calls * len(poses)), int(hits.sum())


def cpp_us(bench, name, min_seconds):
    out = subprocess.run([bench, f"--benchmark_filter=^BM_CollisionBatch/{name}$", "--benchmark_format=json",
                          f"--benchmark_min_time={min_seconds}"], stdout=subprocess.PIPE, check=True, text=True).stdout
    row = json.loads(out)["benchmarks"][0]
    if row.get("error_occurred"):
        raise SystemExit(f"{name}: {row.get('error_message')}")
    return row["us"], int(row["hits"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("problems", nargs="*", default=["notch", "alpha-1.5"])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=1.0, help="minimum timed seconds per measurement")
    args = parser.parse_args()
    bench = os.path.join(args.build, "tests", "rrrt_microbench")
    for name in args.problems:
        cfg = cfg_of(name, args.build)
        if not os.path.exists(cfg):
            print(f"{name}: skipped ({cfg} not found)")
            continue
        problem = rrrt.load_problem(cfg)
        backend = problem.backend("cgal")
        poses = rrrt.random_poses(problem, POSES, seed=SEED)
        backend.collide(poses)  # warm-up
        py, cpp = [], []
        for k in range(args.rounds):
            p_us, p_hits = python_us(backend, poses, args.seconds)
            c_us, c_hits = cpp_us(bench, name, args.seconds)
            if p_hits != c_hits:
                raise SystemExit(f"{name}: Python found {p_hits} collisions, C++ {c_hits}: not the same poses")
            py.append(p_us)
            cpp.append(c_us)
            print(f"{name} round {k + 1}: python {p_us:.3f} us/query, C++ {c_us:.3f} us/query, ratio {p_us / c_us:.3f}"
                  f" ({p_hits} of {POSES} poses in collision)")
        ratio = statistics.median(py) / statistics.median(cpp)
        print(f"{name}: median python {statistics.median(py):.3f} us, C++ {statistics.median(cpp):.3f} us per query; "
              f"python / C++ = {ratio:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
