#!/usr/bin/env bash
# scripts/sweep_slurm.sh on a real Slurm: this test brings up a single-node
# cluster on this machine (munged, slurmctld and slurmd, everything in a
# temporary directory, on free ports), submits a sweep of 5 seeds in 3 shards as
# a job array of one CPU per task plus the merge job, waits for them, and checks
# that the merged sweep.json equals a local `tactus sweep` of the same seeds, run
# for run and in the aggregate (all but the wall times). When the merge writes
# shards_to_rerun, it then deletes one shard, resubmits it with
# `sweep_slurm.sh --resubmit` and checks the result again.
#   slurm_sweep_test.sh TACTUS REPO_ROOT
# Exits 77 (skipped) without Slurm and munge (scripts/bootstrap.sh --slurm) or
# without root. Set TACTUS_SLURM_KEEP=1 to keep the temporary directory.
set -euo pipefail
TACTUS=$(realpath "$1")
ROOT=$(cd "$2" && pwd)
SCENARIO=$ROOT/config/scenarios/acquire_ball_perturbed.yaml  # ~0.3 s wall per seed
SEEDS=1-4,9
SHARDS=3
WAIT_S=180  # per batch of jobs; well under the ctest TIMEOUT, so the trap runs
export PATH=$PATH:/usr/sbin:/sbin

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool not installed (scripts/bootstrap.sh --slurm installs Slurm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: needs root (slurmd runs the jobs as root)"
  exit 77
fi
# Nothing of an outer Slurm (should this run inside a job) leaks into ours.
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN)_' || true)

WORK=$(mktemp -d /tmp/tactus-slurm.XXXXXX)
PIDS=()  # munged, slurmctld, slurmd, in start order
log_tails() {
  for f in "$WORK"/munged.log "$WORK"/slurmctld.log "$WORK"/slurmd.log "$WORK"/sweep/slurm-*.txt; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 25 "$f"; }
  done
  return 0
}
fail() { echo "FAIL: $*"; log_tails; exit 1; }
cleanup() {
  local rc=$?
  set +e
  if [ ${#PIDS[@]} -ge 2 ]; then  # slurmctld up: cancel what runs, let slurmd end it
    scancel --quiet $(squeue -h -o %A 2>/dev/null) 2>/dev/null
    for _ in $(seq 20); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do kill -TERM "${PIDS[i]}" 2>/dev/null; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ -n "${TACTUS_SLURM_KEEP:-}" ]; then echo "kept $WORK"; else rm -rf "$WORK"; fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- munge: a key of our own and a daemon on a socket in $WORK.
mkdir -m 700 "$WORK/munge"
mungekey --create --keyfile="$WORK/munge/munge.key"
chmod 400 "$WORK/munge/munge.key"
SOCKET=$WORK/munge/munge.socket
munged --foreground --force --key-file="$WORK/munge/munge.key" --socket="$SOCKET" \
  --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/munged.log" \
  --seed-file="$WORK/munge/munged.seed" 2>>"$WORK/munged.log" &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$SOCKET" ] && break; sleep 0.1; done
[ -S "$SOCKET" ] || fail "munged did not create $SOCKET"

# --- slurm.conf: this host as controller and only node, ports the kernel says are free.
HOST=$(hostname -s)
CPUS=$(nproc)
MEM=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
[ -n "$MEM" ] || fail "no RealMemory in 'slurmd -C': $(slurmd -C)"
read -r PORT_CTLD PORT_D < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
mkdir -p "$WORK/state" "$WORK/spool"
export SLURM_CONF=$WORK/slurm.conf
cat > "$SLURM_CONF" <<EOF
ClusterName=tactus-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$PORT_CTLD
SlurmdPort=$PORT_D
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=tactus Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

# --- the daemons, in the foreground of their own processes; up when the node is idle.
slurmctld -D > "$WORK/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N "$HOST" > "$WORK/slurmd.out" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n "$HOST" -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  for pid in "${PIDS[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a daemon exited (pid $pid)"; done
  sleep 0.5
done
[ "$state" = "idle" ] || fail "node $HOST not idle after 60 s (state '$state')"
echo "slurm up: node $HOST, $CPUS CPU(s), ports $PORT_CTLD/$PORT_D, in $WORK"

# Waits until the jobs $@ are no longer pending or running; fails after WAIT_S.
wait_jobs() {
  local ids
  ids=$(IFS=,; echo "$*")
  for _ in $(seq $((WAIT_S * 2))); do
    [ -z "$(squeue -h -j "$ids" -t PD,R,CG,CF,S 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  squeue -j "$ids"
  fail "jobs $ids not done after $WAIT_S s"
}
# Fails unless every job (array task) of job $1 ended COMPLETED with exit code 0.
check_done() {
  local states
  states=$(scontrol show job "$1" -o |
           sed -n 's/.* JobState=\([A-Z_]*\) .* ExitCode=\([0-9:]*\) .*/\1 \2/p' | sort | uniq -c)
  [ -n "$states" ] || fail "scontrol knows no job $1"
  echo "$states" | grep -qv ' COMPLETED 0:0$' && fail "job $1 ($2) did not complete with exit 0: $states"
  return 0
}
# Submits with sweep_slurm.sh ($@), waits for the jobs it printed and checks each.
# The last merge id is left in MERGE_ID.
submit_and_wait() {
  local printed ids
  printed=$(TACTUS="$TACTUS" CPUS=1 PARTITION=tactus "$ROOT/scripts/sweep_slurm.sh" "$@") ||
    fail "sweep_slurm.sh $*: $printed"
  echo "$printed"
  ids=$(echo "$printed" | sed -n 's/^sweep_slurm: .*job \([0-9][0-9]*\).*/\1/p')
  MERGE_ID=$(echo "$printed" | sed -n 's/^sweep_slurm: merge job \([0-9][0-9]*\).*/\1/p')
  [ -n "$MERGE_ID" ] || fail "sweep_slurm.sh printed no merge job id"
  # shellcheck disable=SC2086
  wait_jobs $ids
  for id in $ids; do check_done "$id" "$(scontrol show job "$id" -o | grep -o 'JobName=[^ ]*' | head -1)"; done
}

# Exit 0 when the sweep files $1 and $2 agree: the header, every run's figures
# and the aggregate without anything named wall_time_s; else prints what differs.
compare() {
  python3 - "$1" "$2" <<'EOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
FIELDS = ["seed", "status", "outcome", "success", "rotation_about_axis_rad",
          "rotation_commanded_rad", "rotation_error_rad", "off_axis_rotation_rad",
          "dropped", "drop_cause", "sim_time_s"]
def no_wall(x):
    if isinstance(x, dict):
        return {k: no_wall(v) for k, v in x.items() if k != "wall_time_s"}
    if isinstance(x, list):
        return [no_wall(v) for v in x]
    return x
diffs = []
if a["sweep"] != b["sweep"]:
    diffs.append(f"sweep header: {a['sweep']} != {b['sweep']}")
if len(a["runs"]) != len(b["runs"]):
    diffs.append(f"{len(a['runs'])} runs != {len(b['runs'])}")
for ra, rb in zip(a["runs"], b["runs"]):
    for f in FIELDS:
        if ra.get(f, "absent") != rb.get(f, "absent"):
            diffs.append(f"seed {ra.get('seed')}: {f} {ra.get(f, 'absent')} != {rb.get(f, 'absent')}")
if no_wall(a["aggregate"]) != no_wall(b["aggregate"]):
    diffs.append(f"aggregate: {no_wall(a['aggregate'])} != {no_wall(b['aggregate'])}")
for d in diffs:
    print("  differs:", d)
sys.exit(1 if diffs else 0)
EOF
}

# --- the reference: the same sweep here, unsharded.
"$TACTUS" sweep "$SCENARIO" --seeds "$SEEDS" --jobs "$CPUS" --out "$WORK/local" --quiet > /dev/null ||
  fail "the local sweep exited $?"
# The comparison can fail: one figure changed in a copy must be reported.
python3 -c 'import json, sys
d = json.load(open(sys.argv[1])); d["runs"][1]["sim_time_s"] += 0.001
json.dump(d, open(sys.argv[2], "w"))' "$WORK/local/sweep.json" "$WORK/tampered.json"
if compare "$WORK/local/sweep.json" "$WORK/tampered.json" > /dev/null; then
  fail "the comparison does not see a changed sim_time_s"
fi

# --- the sweep on Slurm: the array of SHARDS tasks, then the merge.
OUT=$WORK/sweep
submit_and_wait "$SCENARIO" "$SEEDS" "$SHARDS" "$OUT"
[ -f "$OUT/sweep.json" ] || fail "the merge job $MERGE_ID wrote no $OUT/sweep.json"
grep -q "wrote $OUT/sweep.json" "$OUT/slurm-merge-$MERGE_ID.txt" || fail "merge output lacks 'wrote'"
compare "$OUT/sweep.json" "$WORK/local/sweep.json" || fail "the merged sweep.json differs from the local sweep"
echo "merged sweep.json of $SHARDS Slurm array tasks equals the local sweep of seeds $SEEDS"

# --- a lost shard, resubmitted: only with a sweep-merge that writes shards_to_rerun.
rerun_list() { python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1])).get("shards_to_rerun")))' "$1"; }
if [ "$(rerun_list "$OUT/sweep.json")" = "null" ]; then
  echo "resubmit not checked: this tactus sweep-merge writes no shards_to_rerun"
  echo "PASS: a sweep as a Slurm job array merges to the local result"
  exit 0
fi
[ "$(rerun_list "$OUT/sweep.json")" = "[]" ] || fail "shards_to_rerun not empty: $(rerun_list "$OUT/sweep.json")"
# Shard 2 of 3 holds the 2nd and 5th seed of the list (round robin): 2 and 9.
rm -rf "$OUT/shard-2-of-3.json" "$OUT/seed-2" "$OUT/seed-9" "$OUT/sweep.json"
rc=0
"$TACTUS" sweep-merge "$OUT" --out "$OUT" > /dev/null 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "sweep-merge without shard 2/3 exited $rc, not 1"
list=$(rerun_list "$OUT/sweep.json")
python3 -c 'import json, sys
(e,) = json.loads(sys.argv[1])
assert e["shard"] == "2/3" and e["reason"] == "missing" and e["seeds"] == [2, 9], e' "$list" ||
  fail "shards_to_rerun does not name the missing shard 2/3 with seeds 2 and 9: $list"
submit_and_wait --resubmit "$OUT"
[ "$(rerun_list "$OUT/sweep.json")" = "[]" ] || fail "after the resubmit, shards_to_rerun: $(rerun_list "$OUT/sweep.json")"
compare "$OUT/sweep.json" "$WORK/local/sweep.json" || fail "the resubmitted sweep.json differs from the local sweep"
echo "PASS: a sweep as a Slurm job array, and a lost shard resubmitted, merge to the local result"
