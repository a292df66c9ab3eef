#!/usr/bin/env bash
# ctest: the OMPL example runs rrrt's RrrtAsOmplPlanner and OMPL's RRTConnect
# through ompl::tools::Benchmark on an easy scene (notch, robot scale 0.80);
# the log it writes must load into a database with OMPL's
# ompl_benchmark_statistics, and the database must hold RRRT's runs, its
# settings and its statistics columns, with every solved run certified.
# usage: ompl_benchmark_test.sh EXAMPLE RRRT STATISTICS_SCRIPT WORKDIR
set -euo pipefail
example=$1 rrrt=$2 statistics=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$rrrt" datasets generate notch --scale 0.8 --out "$work/notch" --quiet
"$example" "$work/notch/notch.cfg" --time 3 --runs 2 --seed 7 --log "$work/benchmark.log"
test -s "$work/benchmark.log" || { echo "FAIL: no log written"; exit 1; }
# The script exits 0 even on some parse errors (it prints a traceback), so
# both are checked.
python3 "$statistics" "$work/benchmark.log" -d "$work/benchmark.db" > "$work/statistics.out" 2>&1 || {
  cat "$work/statistics.out"; echo "FAIL: ompl_benchmark_statistics failed"; exit 1; }
cat "$work/statistics.out"
if grep -q Traceback "$work/statistics.out"; then echo "FAIL: ompl_benchmark_statistics raised"; exit 1; fi
python3 - "$work/benchmark.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
def runs(planner, extra=""):
    return db.execute("SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                      "WHERE plannerConfigs.name = ? " + extra, (planner,)).fetchone()[0]
for planner in ("geometric_RRRT", "geometric_RRTConnect"):
    n = runs(planner)
    print(planner, "runs:", n, "solved:", runs(planner, "AND runs.solved = 1"))
    assert n == 2, f"{planner}: {n} runs in the database, expected 2"
columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
for c in ("rrrt_seed", "rrrt_certified", "rrrt_retraction_time", "rrrt_contact_queries", "graph_states"):
    assert c in columns, f"column {c} missing from runs: {sorted(columns)}"
settings = db.execute("SELECT settings FROM plannerConfigs WHERE name = 'geometric_RRRT'").fetchone()[0]
for p in ("goal_bias", "seed"):
    assert p in settings, f"parameter {p} not in RRRT's settings: {settings}"
# Benchmark's "solved" agrees with the status (6: exact solution; no
# property of ours overwrites its columns); RRRT returns only certified
# paths; each run drew its own seed; progress was sampled during the runs.
assert runs("geometric_RRRT", "AND (runs.status = 6) != (runs.solved = 1)") == 0, "solved and status disagree"
assert runs("geometric_RRRT", "AND runs.solved = 1 AND runs.rrrt_certified != 1") == 0, "a solved RRRT run is not certified"
seeds = [r[0] for r in db.execute("SELECT rrrt_seed FROM runs WHERE rrrt_seed IS NOT NULL")]
assert len(seeds) == 2 and len(set(seeds)) == 2, f"RRRT runs' seeds: {seeds}"
progress = db.execute("SELECT COUNT(*), MAX(rrrt_iterations) FROM progress").fetchone()
print("progress rows:", progress[0], "max iterations:", progress[1])
assert progress[0] > 0 and progress[1] > 0, "no progress recorded"
print("database ok:", sorted(c for c in columns if c.startswith("rrrt_")))
PY
