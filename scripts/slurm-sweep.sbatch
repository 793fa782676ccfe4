#!/usr/bin/env bash
# railslip sweep on a Slurm cluster: a job array of shards, then a merge job.
#
# Run it (not sbatch it) from a login node; it submits itself twice:
#
#   scripts/slurm-sweep.sbatch --shards N --out DIR [--railslip BIN] [--wait] \
#       [--sbatch-arg ARG]... -- SWEEP-ARGS...
#
#   SWEEP-ARGS   what `railslip sweep` takes besides --out and the shard options, e.g.
#                --base paper-240m --param mu_s=0.5,0.4,0.3 --param speed_kmh=45,50,55
#   --shards N   array tasks (shards); case k runs in shard k mod N
#   --out DIR    DIR/shard-I/ (I = 0..N-1) holds each shard's cases.csv and manifest.json,
#                DIR/merged/ the merged ones, DIR/logs/ the jobs' stdout and stderr
#   --railslip   the railslip binary (default: target/release/railslip of this checkout,
#                else `railslip` on PATH); every node must see it at the same path
#   --wait       block until the merge job ends; exit with its status
#   --sbatch-arg passed to both sbatch calls, e.g. --sbatch-arg=--partition=long
#                --sbatch-arg=--time=02:00:00 --sbatch-arg=--cpus-per-task=8
#
# 1. `sbatch --array=0-(N-1)` of this file in shard mode: task I runs
#    `railslip sweep SWEEP-ARGS --shard-index I --shard-count N --out DIR/shard-I`.
#    The shard count is passed explicitly: SLURM_ARRAY_TASK_COUNT is wrong when a subset
#    of the array is resubmitted (`--array=3` has a count of 1).
# 2. `sbatch --dependency=afterok:ARRAY --kill-on-invalid-dep=yes` of this file in merge
#    mode: `railslip sweep merge DIR/shard-0 … DIR/shard-(N-1) --out DIR/merged`. It runs
#    only when every task succeeded, and is cancelled if one failed.
#
# Resubmitting with the same DIR resumes: each shard skips the cases already in its
# cases.csv. Prints `array_job=ID` and `merge_job=ID` on stdout.
#SBATCH --job-name=railslip-sweep
set -euo pipefail

die() {
    echo "slurm-sweep: $*" >&2
    exit 2
}

shards="" out="" railslip="" step="submit" wait=0
sbatch_args=() sweep_args=()
while [ $# -gt 0 ]; do
    case "$1" in
        --shards) shards="${2:?--shards needs a value}"; shift 2 ;;
        --out) out="${2:?--out needs a value}"; shift 2 ;;
        --railslip) railslip="${2:?--railslip needs a value}"; shift 2 ;;
        --step) step="${2:?--step needs a value}"; shift 2 ;;
        --wait) wait=1; shift ;;
        --sbatch-arg=*) sbatch_args+=("${1#--sbatch-arg=}"); shift ;;
        --sbatch-arg) sbatch_args+=("${2:?--sbatch-arg needs a value}"); shift 2 ;;
        --) shift; sweep_args=("$@"); break ;;
        *) die "unknown option $1 (sweep options go after --)" ;;
    esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "--shards must be a positive integer, got '$shards'"
[ -n "$out" ] || die "--out DIR is required"

run_shard() {
    local index="${SLURM_ARRAY_TASK_ID:?shard mode runs inside a Slurm array task}"
    echo "railslip sweep shard $index of $shards on $(hostname) -> $out/shard-$index"
    exec "$railslip" sweep "${sweep_args[@]}" \
        --shard-index "$index" --shard-count "$shards" --out "$out/shard-$index"
}

run_merge() {
    local dirs=() i
    for ((i = 0; i < shards; i++)); do
        dirs+=("$out/shard-$i")
    done
    echo "railslip sweep merge of $shards shards -> $out/merged"
    exec "$railslip" sweep merge "${dirs[@]}" --out "$out/merged"
}

default_railslip() {
    local here
    here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
    if [ -x "$here/target/release/railslip" ]; then
        echo "$here/target/release/railslip"
    else
        command -v railslip || die "no railslip binary: build it (cargo build --release -p railslip) or pass --railslip"
    fi
}

submit() {
    [ ${#sweep_args[@]} -gt 0 ] || die "no sweep arguments after -- (e.g. -- --base paper-240m --param mu_s=0.3,0.2)"
    [ -n "$railslip" ] || railslip="$(default_railslip)"
    # NOTE: absolute paths, because Slurm runs a spooled copy of this script in the
    # submission directory of each job, maybe on another node.
    railslip="$(realpath "$railslip")"
    [ -x "$railslip" ] || die "$railslip is not executable"
    mkdir -p "$out/logs"
    out="$(realpath "$out")"
    local self common array merge
    self="$(realpath "${BASH_SOURCE[0]}")"
    common=(--shards "$shards" --out "$out" --railslip "$railslip")
    array=$(sbatch --parsable "${sbatch_args[@]}" --array="0-$((shards - 1))" \
        --output="$out/logs/shard-%a.out" \
        "$self" "${common[@]}" --step shard -- "${sweep_args[@]}")
    array="${array%%;*}"
    echo "array_job=$array"
    merge=$(sbatch --parsable "${sbatch_args[@]}" --job-name=railslip-sweep-merge \
        --dependency="afterok:$array" --kill-on-invalid-dep=yes \
        --output="$out/logs/merge.out" \
        "$self" "${common[@]}" --step merge)
    merge="${merge%%;*}"
    echo "merge_job=$merge"
    [ "$wait" = 1 ] || return 0
    wait_for "$merge"
}

# Waits until job $1 has left the queue; succeeds if it completed with exit code 0.
wait_for() {
    local job="$1" state
    while squeue -h -j "$job" 2>/dev/null | grep -q .; do
        sleep 2
    done
    state=$(scontrol show job "$job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1)
    echo "merge job $job: ${state:-JobState=unknown (purged)}"
    [ "$state" = "JobState=COMPLETED" ]
}

case "$step" in
    submit) submit ;;
    shard) run_shard ;;
    merge) run_merge ;;
    *) die "unknown --step $step" ;;
esac
