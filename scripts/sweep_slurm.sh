#!/bin/bash
# A tactus seed sweep as a Slurm job array: one array task per shard, then a
# merge job once every task has ended (docs/scenarios.md, "On a Slurm cluster").
#
#   scripts/sweep_slurm.sh SCENARIO SEEDS SHARDS OUT_DIR [extra sweep options]
#   scripts/sweep_slurm.sh config/scenarios/rotate_ball_z_goal.yaml 1001-1100 10 /scratch/sweeps/goal
#   scripts/sweep_slurm.sh --resubmit OUT_DIR
#
# OUT_DIR, SCENARIO and the tactus binary must be on a filesystem every node sees.
# --resubmit reads OUT_DIR/sweep.json, which the merge writes, and submits again
# every shard its "shards_to_rerun" names (missing or with a seed that did not
# run), with the command recorded there, then a new merge job.
#
# Environment:
#   TACTUS        the tactus binary (default: tactus on each node's PATH)
#   CPUS          cores per array task, and so --jobs of its sweep (default 1)
#   PARTITION     sbatch --partition (default: the cluster's default partition)
#   SBATCH_EXTRA  more sbatch options for every job, split at spaces,
#                 e.g. "--time=02:00:00 --account=mylab"
# It prints the job ids. (sbatch --parsable prints "id;cluster" on a federation:
# only the id is kept.)
# CPUS defaults to 1 because a task waits until one node has CPUS free cores:
# with 1 it fits on any node (one seed is one single-threaded child), and the
# parallelism comes from the shards, which the scheduler spreads over the
# cluster. A larger CPUS never starts on a partition whose nodes have fewer
# cores. On resubmit a job gets as many cores as the --jobs of its recorded
# command, or CPUS (when set), which then replaces that --jobs.
set -euo pipefail

usage() {
  echo "usage: $0 SCENARIO SEEDS SHARDS OUT_DIR [sweep options...]" >&2
  echo "       $0 --resubmit OUT_DIR" >&2
  exit 2
}

tactus=${TACTUS:-tactus}
# A path (not a bare name looked up on PATH) is made absolute: jobs start in the
# submit directory, but the merge and any resubmission should not depend on it.
[[ "$tactus" == */* ]] && tactus=$(realpath "$tactus")
# Options of every sbatch call: the partition and the extras.
common=()
[[ -n "${PARTITION:-}" ]] && common+=(--partition="$PARTITION")
read -ra extra <<< "${SBATCH_EXTRA:-}"
common+=("${extra[@]}")

# The merge job: after every job in $1 (colon-separated) ended, whatever its exit
# code (afterany), so a failed task still leaves its shard file to merge and a
# missing shard is named in sweep.json.
submit_merge() {
  local after=$1 out=$2 cmd
  printf -v cmd '%q ' "$tactus" sweep-merge "$out" --out "$out"
  sbatch --parsable "${common[@]}" --job-name=tactus-sweep-merge --dependency=afterany:"$after" \
    --output="$out/slurm-merge-%j.txt" --wrap="$cmd" | cut -d';' -f1
}

if [[ "${1:-}" == "--resubmit" ]]; then
  [[ $# -eq 2 ]] || usage
  out=$(realpath "$2")
  [[ -f "$out/sweep.json" ]] ||
    { echo "$0: no $out/sweep.json: has the merge job run? (see $out/slurm-merge-*.txt)" >&2; exit 1; }
  # One line per shard to rerun: shard, cores, then the sbatch --wrap command.
  # The recorded command is an argv as a POSIX shell line; its --jobs becomes
  # CPUS when that is set, and its binary TACTUS when that is set.
  plan=$(CPUS="${CPUS:-}" TACTUS="${TACTUS:+$tactus}" python3 - "$out/sweep.json" <<'EOF'
import json, os, shlex, sys
doc = json.load(open(sys.argv[1]))
if "shards_to_rerun" not in doc:
    sys.exit(f"{sys.argv[1]} has no shards_to_rerun: written by a tactus sweep-merge "
             "older than --resubmit needs")
for entry in doc["shards_to_rerun"]:
    argv = shlex.split(entry["command"])
    if not argv or "sweep" not in argv or "--shard" not in argv:
        sys.exit(f"shard {entry['shard']}: not a tactus sweep command: {entry['command']}")
    if os.environ["TACTUS"]:
        argv[0] = os.environ["TACTUS"]
    jobs = None
    for i, a in enumerate(argv):
        if a in ("--jobs", "-j") and i + 1 < len(argv):
            jobs = i + 1
    cpus = os.environ["CPUS"] or (argv[jobs] if jobs else "1")
    if jobs:
        argv[jobs] = cpus
    else:
        argv += ["--jobs", cpus]
    print(entry["shard"].replace("/", "of"), cpus, shlex.join(argv))
EOF
  )
  if [[ -z "$plan" ]]; then
    echo "sweep_slurm: $out/sweep.json names no shard to rerun"
    exit 0
  fi
  ids=()
  while read -r shard cpus cmd; do
    id=$(sbatch --parsable "${common[@]}" --job-name=tactus-sweep-"$shard" --cpus-per-task="$cpus" \
      --output="$out/slurm-rerun-$shard-%j.txt" --wrap="$cmd" | cut -d';' -f1)
    echo "sweep_slurm: shard ${shard/of//} job $id: $cmd"
    ids+=("$id")
  done <<< "$plan"
  merge_id=$(IFS=:; submit_merge "${ids[*]}" "$out")
  echo "sweep_slurm: merge job $merge_id (after ${#ids[@]} job(s)) -> $out/sweep.json"
  exit 0
fi

[[ $# -ge 4 ]] || usage
scenario=$(realpath "$1"); seeds=$2; shards=$3; out=$4; shift 4
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: SHARDS must be a positive integer, not '$shards'" >&2; exit 2; }
cpus=${CPUS:-1}
mkdir -p "$out"
out=$(realpath "$out")

# The array: task i runs shard i/n with as many children as it has cores. The
# words are quoted for the sh of --wrap; the two variables are the task's own.
printf -v cmd '%q ' "$tactus" sweep "$scenario" --seeds "$seeds" --out "$out" "$@"
cmd+="--shard \${SLURM_ARRAY_TASK_ID}/$shards --jobs \${SLURM_CPUS_PER_TASK}"
array_id=$(sbatch --parsable "${common[@]}" --job-name=tactus-sweep --array=1-"$shards" \
  --cpus-per-task="$cpus" --output="$out/slurm-%A_%a.txt" --wrap="$cmd" | cut -d';' -f1)
echo "sweep_slurm: array job $array_id: $shards shard(s) of seeds $seeds, $cpus CPU(s) each"

merge_id=$(submit_merge "$array_id" "$out")
echo "sweep_slurm: merge job $merge_id (after the array) -> $out/sweep.json"
