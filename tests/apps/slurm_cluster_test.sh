#!/usr/bin/env bash
# `rrrt bench --engine slurm` on a real single-node Slurm cluster (issue #16),
# no mock: this script starts munged, slurmctld and slurmd itself (as root,
# configuration, state and spool under a temporary folder, private ports)
# and stops them by their process ids when it ends, pass or fail. It checks:
#   - no sbatch on the PATH, no controller, a partition sbatch refuses: exit
#     2, a message saying which, and no results folder left behind;
#   - a 2 problems x 2 planners x 3 seeds grid under --max-iterations through
#     one job array (--wait): the same rows as a local run of the grid,
#     apart from timings, memory and hosts;
#   - each task asks Slurm for the run's wall time and memory limit;
#   - a task cancelled mid-run (scancel of one array element) is collected
#     as "cancelled", and --resume runs that cell alone, leaving the others.
# usage: slurm_cluster_test.sh RRRT SOURCE_DIR SCENES_DIR
# Exit 77 (ctest: skipped) without root or the Slurm packages, except under
# CI=true, where that is a failure.
set -euo pipefail
rrrt="$1"
src="$2"
scenes="$3"
t0=$(date +%s)

skip() {
  if [ "${CI:-}" = true ]; then echo "slurm_cluster_test: FAIL under CI: $*"; exit 1; fi
  echo "slurm_cluster_test: SKIP: $*"; exit 77
}
[ "$(id -u)" = 0 ] || skip "needs root (munged and slurmd run as root here)"
for p in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo python3; do
  command -v "$p" >/dev/null || skip "no $p (Debian packages slurm-wlm and munge, see .ci/install-deps.sh)"
done

tmp="$(mktemp -d /tmp/rrrt-slurm-test.XXXXXX)"
pids=()
cleanup() {
  local status=$?
  # Our controller runs only our jobs: cancel them so no task outlives the daemons.
  if [ ${#pids[@]} -ge 3 ]; then
    squeue -h -o %A 2>/dev/null | sort -u | xargs -r scancel 2>/dev/null || true
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ "$status" != 0 ]; then
    echo "slurm_cluster_test: FAILED (status $status); daemon logs:"
    tail -n 30 "$tmp"/*.log 2>/dev/null || true
  fi
  rm -rf "$tmp"
  echo "slurm_cluster_test: $(( $(date +%s) - t0 )) s"
  exit "$status"
}
trap cleanup EXIT
fail() { echo "slurm_cluster_test: FAIL: $*"; exit 1; }

# --- the cluster's configuration ---------------------------------------------
host="$(hostname -s)"
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
memory_mb=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
cat > "$tmp/slurm.conf" <<EOF
ClusterName=rrrttest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=512
SchedulerType=sched/backfill
# Start batch jobs at once: the default 3 s delay spaced this test's 2-CPU
# waves of short tasks (12 empty tasks: 16.7 s, 5.9 s without it).
SchedulerParameters=batch_sched_delay=0
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
KillWait=2
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=rrrt Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
# Only our cluster: no settings inherited from a real one (as inside a Slurm job).
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SQUEUE|SACCT|SCONTROL|SINFO)_' || true)
export SLURM_CONF="$tmp/slurm.conf"

good="$src/tests/bad_inputs/good/good.cfg"
notch="$scenes/notch/notch.cfg"
[ -f "$notch" ] || fail "$notch is missing (the build generates it)"
csv_rows() { tail -n +2 "$1"; }  # without the header comment

# --- faults: nothing submitted, nothing left behind ------------------------
expect_refusal() {  # NAME EXPECTED-TEXT, then the command
  local name="$1" text="$2"; shift 2
  local status=0
  "$@" > "$tmp/$name.out" 2>&1 || status=$?
  [ "$status" = 2 ] || { cat "$tmp/$name.out"; fail "$name: exit $status, expected 2"; }
  grep -q -- "$text" "$tmp/$name.out" || { cat "$tmp/$name.out"; fail "$name: no '$text' in the message"; }
  [ ! -e "$tmp/$name" ] || fail "$name: the results folder was created"
  echo "ok: $name: $(tail -n 1 "$tmp/$name.out")"
}
expect_refusal no-sbatch "no 'sbatch' on the PATH" \
  env PATH=/nonexistent "$rrrt" bench "$good" --runs 1 --engine slurm --quiet --out "$tmp/no-sbatch"
expect_refusal no-controller "controller does not answer" \
  "$rrrt" bench "$good" --runs 1 --engine slurm --quiet --out "$tmp/no-controller"

# --- start the daemons -------------------------------------------------------
munged --foreground --force --socket="$tmp/munge/munge.sock" --key-file="$tmp/munge/munge.key" \
  --log-file="$tmp/munged.log" --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  > "$tmp/munged.stderr.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/munge.sock" ] && break; sleep 0.1; done
slurmctld -D -f "$SLURM_CONF" > "$tmp/slurmctld.stderr.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/slurmd.stderr.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 150); do
  state="$(sinfo -h -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || fail "a daemon exited (pid $p); see the logs"; done
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not become idle (sinfo: '$state')"
echo "ok: cluster up in $(( $(date +%s) - t0 )) s (node $host, $(nproc) CPUs, ports $ctld_port/$slurmd_port)"

expect_refusal bad-partition "sbatch refuses" \
  "$rrrt" bench "$good" --runs 1 --engine slurm --partition nosuch --quiet --out "$tmp/bad-partition"
# 1,002 cells: index 1001 is beyond Slurm's default MaxArraySize (1001).
expect_refusal too-many-cells "MaxArraySize" \
  "$rrrt" bench "$good" --planners rrt --runs 1002 --engine slurm --quiet --out "$tmp/too-many-cells"

# --- the grid on Slurm and locally: the same rows -----------------------------
grid=("$good" "$notch" --planners rrt,rrrt --runs 3 --time-limit 60 --plan-args "--max-iterations 300"
      --no-plots --quiet)
t=$(date +%s)
"$rrrt" bench "${grid[@]}" --engine slurm --partition rrrt --wait --out "$tmp/slurm" > "$tmp/slurm.out" 2>&1 ||
  { cat "$tmp/slurm.out"; fail "the Slurm grid failed"; }
echo "ok: slurm grid in $(( $(date +%s) - t )) s: $(grep submitted "$tmp/slurm.out")"
t=$(date +%s)
"$rrrt" bench "${grid[@]}" --jobs 2 --out "$tmp/local" > "$tmp/local.out" 2>&1 ||
  { cat "$tmp/local.out"; fail "the local grid failed"; }
echo "ok: local grid in $(( $(date +%s) - t )) s"
[ "$(ls "$tmp"/slurm/slurm/*_*.out | wc -l)" = 12 ] || fail "expected 12 task outputs in slurm/"
for f in results.json summary.txt ompl/corpus.log ompl/notch.log; do
  [ -s "$tmp/slurm/$f" ] || fail "slurm: $f is missing"
done
head -n 1 "$tmp/slurm/results.csv" | grep -q "engine slurm (job [0-9]*)" || fail "slurm: no engine in the CSV header"
python3 - "$tmp/local/results.csv" "$tmp/slurm/results.csv" <<'EOF'
import csv, sys
measured = {"time", "wall_time", "retraction_share", "max_rss_kb", "host"}  # timings, memory, hosts
def rows(path):
    with open(path) as f:
        f.readline()
        table = list(csv.DictReader(f))
    assert all(r["host"] for r in table), f"{path}: a row without its host"
    return [{k: v for k, v in r.items() if k not in measured} for r in table]
local, slurm = rows(sys.argv[1]), rows(sys.argv[2])
assert len(local) == 12, f"{len(local)} local rows, expected 2 problems x 2 planners x 3 seeds"
assert local == slurm, "rows differ:\n" + "\n".join(f"local {a}\nslurm {b}" for a, b in zip(local, slurm) if a != b)
assert all(r["status"] not in ("crashed", "killed", "error", "missing", "cancelled") for r in local), local
print(f"ok: {len(local)} rows identical apart from {', '.join(sorted(measured))}; statuses",
      sorted({r['status'] for r in local}))
EOF

# --- a task cancelled mid-run, then --resume ----------------------------------
# Basic RRT does not solve notch 0.95 (README), so each run lasts its 4 s;
# its tree stays far below the memory limit, which only sets Slurm's request.
"$rrrt" bench "$notch" --planners rrt --runs 3 --time-limit 4 --plan-args "--memory-limit 1000" --engine slurm \
  --partition rrrt --no-plots --quiet --out "$tmp/cancel" > "$tmp/cancel.out" 2>&1 ||
  { cat "$tmp/cancel.out"; fail "the cancel grid failed"; }
job="$(sed -n 's/^submitted 3 runs as Slurm job array \([0-9]*\).*/\1/p' "$tmp/cancel.out")"
[ -n "$job" ] || { cat "$tmp/cancel.out"; fail "no job id in the output"; }
# Cancel task 1 once its `rrrt plan` child has started (its log exists).
for _ in $(seq 100); do
  [ "$(squeue -h -j "${job}_1" -o %T 2>/dev/null)" = RUNNING ] && [ -e "$tmp/cancel/runs/notch-rrt-2.log" ] && break
  sleep 0.1
done
[ "$(squeue -h -j "${job}_1" -o %T)" = RUNNING ] || fail "task ${job}_1 did not start"
# The run's limits as Slurm's: wall time = backstop (1.5 x 4 + 60 s) + 60 s, in
# whole minutes; memory = the planner's 1000 MB + 512.
request="$(scontrol -o show job "${job}_1")"
for want in TimeLimit=00:03:00 MinMemoryNode=1512M NumCPUs=1; do
  [[ "$request" == *"$want"* ]] || { echo "$request"; fail "task ${job}_1 lacks $want"; }
done
echo "ok: task ${job}_1 asks for TimeLimit=00:03:00 MinMemoryNode=1512M NumCPUs=1"
expect_refusal resume-while-running "in Slurm: wait for the array" \
  "$rrrt" bench --resume "$tmp/cancel" --engine slurm --quiet
sleep 0.5
scancel "${job}_1"
status=0
"$rrrt" bench collect "$tmp/cancel" --wait --no-plots --quiet > "$tmp/collect.out" 2>&1 || status=$?
[ "$status" = 1 ] || { cat "$tmp/collect.out"; fail "collect with a cancelled task: exit $status, expected 1"; }
grep -q "1 of 3 runs have no result (1 cancelled)" "$tmp/collect.out" || { cat "$tmp/collect.out"; fail "collect"; }
grep -q "^notch,rrt,2,cancelled,0," "$tmp/cancel/results.csv" || { cat "$tmp/cancel/results.csv"; fail "no cancelled row"; }
[ "$(grep -c ',cancelled,' "$tmp/cancel/results.csv")" = 1 ] || fail "more than one cancelled row"
echo "ok: the cancelled task is recorded: $(grep ',cancelled,' "$tmp/cancel/results.csv" | cut -d, -f1-5,15)"
before="$(md5sum "$tmp"/cancel/runs/notch-rrt-{1,3}.row)"
"$rrrt" bench --resume "$tmp/cancel" --engine slurm --partition rrrt --wait --no-plots --quiet \
  > "$tmp/resume.out" 2>&1 || { cat "$tmp/resume.out"; fail "resume failed"; }
grep -q "1 of 3 runs have no result" "$tmp/resume.out" || { cat "$tmp/resume.out"; fail "resume: not 1 run"; }
grep -q "submitted 1 runs as Slurm job array" "$tmp/resume.out" || { cat "$tmp/resume.out"; fail "resume: not 1 task"; }
[ "$before" = "$(md5sum "$tmp"/cancel/runs/notch-rrt-{1,3}.row)" ] || fail "resume ran finished cells again"
! grep -q ',cancelled,' "$tmp/cancel/results.csv" || fail "still a cancelled row after --resume"
[ "$(csv_rows "$tmp/cancel/results.csv" | wc -l)" = 4 ] || fail "expected a header and 3 rows"
grep -q "^notch,rrt,2," "$tmp/cancel/results.csv" || fail "the resumed cell has no row"
echo "ok: --resume ran the cancelled cell alone: $(grep '^notch,rrt,2,' "$tmp/cancel/results.csv" | cut -d, -f1-5)"
echo "slurm_cluster_test: PASS"
