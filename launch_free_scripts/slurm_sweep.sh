#!/usr/bin/env bash
# A grid of episodes (experiment sweep or table2) on a Slurm cluster: a job array of N tasks,
# task K running the shard K/N of the grid (`--shard K/N`, its records into OUT/shard_K.jsonl),
# and a job that starts when every task has succeeded and merges the records into the rows
# (`experiment merge`, into OUT/rows.jsonl): the rows the same command prints on one machine.
# Logs: OUT/logs/. Prints the two job ids on stderr; with --wait, waits for the rows, prints
# them on stdout and exits non-zero when a task or the merge failed.
#   launch_free_scripts/slurm_sweep.sh --tasks N --out DIR [--wait] [--experiment PATH]
#       [--time MINUTES] [--cpus-per-task C] [--partition P] -- sweep|table2 ARGS...
# ARGS are the verb's own (paths relative to this folder, where the tasks run); each task may
# use --jobs C itself. The nodes must see OUT and the experiment executable (a shared folder).
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
EXPERIMENT="${RRT_REPLANNER_WS:-$REPO/build/ws}/devel/lib/rrt_replanner/experiment"
TASKS=""
OUT=""
WAIT=0
TIME=60
CPUS=1
PARTITION=()
usage() { echo "slurm_sweep.sh: $1 (try --help)" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks | --out | --experiment | --time | --cpus-per-task | --partition)
      [ $# -ge 2 ] || usage "option '$1' needs a value" ;;
  esac
  case "$1" in
    --tasks) TASKS="${2:-}"; shift 2 ;;
    --out) OUT="${2:-}"; shift 2 ;;
    --wait) WAIT=1; shift ;;
    --experiment) EXPERIMENT="${2:-}"; shift 2 ;;
    --time) TIME="${2:-}"; shift 2 ;;
    --cpus-per-task) CPUS="${2:-}"; shift 2 ;;
    --partition) PARTITION=(--partition "${2:-}"); shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    --) shift; break ;;
    *) usage "unknown option '$1'" ;;
  esac
done
[[ "$TASKS" =~ ^[1-9][0-9]*$ ]] || usage "--tasks expects a whole number >= 1, got '$TASKS'"
[ -n "$OUT" ] || usage "--out DIR is required"
[ $# -ge 1 ] && { [ "$1" = sweep ] || [ "$1" = table2 ]; } ||
  usage "expected '-- sweep ARGS' or '-- table2 ARGS' after the options"
[ -x "$EXPERIMENT" ] || usage "no experiment executable at '$EXPERIMENT' (--experiment PATH)"
for arg in "$@"; do
  case "$arg" in --shard|--records) usage "the script sets $arg itself" ;; esac
done
command -v sbatch >/dev/null || usage "no sbatch on PATH (Debian: slurm-client)"
mkdir -p "$OUT/logs"
OUT="$(realpath "$OUT")"

# One shell word per argument, so that the tasks see them as given.
quoted="$(printf '%q ' "$EXPERIMENT" "$@")"
array_id="$(sbatch --parsable --job-name=rrt_sweep --array="0-$((TASKS - 1))" \
  "${PARTITION[@]}" --chdir="$PWD" --time="$TIME" --cpus-per-task="$CPUS" \
  --output="$OUT/logs/shard_%a.log" \
  --wrap="$quoted --shard \$SLURM_ARRAY_TASK_ID/$TASKS > $(printf '%q' "$OUT")/shard_\$SLURM_ARRAY_TASK_ID.jsonl")"
array_id="${array_id%%;*}"
merge=(sbatch --parsable --job-name=rrt_sweep_merge "${PARTITION[@]}" --chdir="$PWD"
  --time="$TIME" --dependency="afterok:$array_id" --kill-on-invalid-dep=yes
  --output="$OUT/logs/merge.log")
[ "$WAIT" -eq 1 ] && merge+=(--wait)
merge_cmd="$(printf '%q ' "$EXPERIMENT" merge) $(printf '%q' "$OUT")/shard_*.jsonl > $(printf '%q' "$OUT")/rows.jsonl"
echo "slurm_sweep.sh: array job $array_id ($TASKS tasks), merge job after it; results in $OUT" >&2
if [ "$WAIT" -eq 0 ]; then
  merge_id="$("${merge[@]}" --wrap="$merge_cmd")"
  echo "slurm_sweep.sh: merge job ${merge_id%%;*}" >&2
  exit 0
fi
if ! "${merge[@]}" --wrap="$merge_cmd" >/dev/null; then
  echo "slurm_sweep.sh: the sweep failed (logs: $OUT/logs/)" >&2
  exit 1
fi
cat "$OUT/rows.jsonl"
