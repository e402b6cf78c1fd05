#!/usr/bin/env bash
# Benchmark and trust check: the ROS closed loop (demo.sh: sim_node in lockstep with planner_node,
# headless, as fast as it goes) against `experiment episode --latency zero` on the same worlds,
# algorithms and seeds. In lockstep the two are the same run: the script counts the seeds whose
# times to the goal agree within 0.05 s and names the others. One JSON line per run with both
# summaries, then one summary line per world and algorithm: reached and contact counts of both
# loops, agreeing seeds, medians of the sim time to goal, the ROS loop's real-time factor.
#   launch_free_scripts/ros_vs_episode.sh [--worlds a.yaml,b.yaml] [--seeds FIRST-LAST]
#       [--algorithms a,b] [--beside] [--out FILE]
# --beside: a second demo runs beside the measurement all the time (traffic.yaml, seeds from
# 1000 on), so that the ROS loop is measured on a busy machine.
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WORLDS="$REPO/worlds/report.yaml,$REPO/worlds/traffic.yaml"
SEEDS=0-49
ALGORITHMS=drrt,modified_rrt_star
BESIDE=0
OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --worlds) WORLDS="$2"; shift 2 ;;
    --seeds) SEEDS="$2"; shift 2 ;;
    --algorithms) ALGORITHMS="$2"; shift 2 ;;
    --beside) BESIDE=1; shift ;;
    --out) OUT="$(realpath -m "$2")"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "ros_vs_episode.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[[ "$SEEDS" =~ ^[0-9]+-[0-9]+$ ]] || { echo "ros_vs_episode.sh: --seeds wants FIRST-LAST, not '$SEEDS'" >&2; exit 2; }
# shellcheck source=env.sh
source "$REPO/launch_free_scripts/env.sh"
RUNS="${OUT:-$(mktemp)}"
DEMO_ERR="$(mktemp)"
: >"$RUNS"
BESIDE_PID=""
stop_beside() { [ -z "$BESIDE_PID" ] || { kill -TERM "$BESIDE_PID" 2>/dev/null; wait "$BESIDE_PID" 2>/dev/null; }; }
trap 'stop_beside; rm -f "$DEMO_ERR"; [ -n "$OUT" ] || rm -f "$RUNS"' EXIT
if [ "$BESIDE" -eq 1 ]; then
  # In its own process group, so that stopping it stops its demo too.
  setsid bash -c 'seed=1000; while :; do bash "$0" --world "$1" --seed $seed >/dev/null 2>&1; seed=$((seed + 1)); done' \
    "$REPO/launch_free_scripts/demo.sh" "$REPO/worlds/traffic.yaml" &
  BESIDE_PID=$!
  stop_beside() { kill -TERM -- "-$BESIDE_PID" 2>/dev/null; wait "$BESIDE_PID" 2>/dev/null || true; }
fi
for world in ${WORLDS//,/ }; do
  world="$(realpath "$world")"
  for algorithm in ${ALGORITHMS//,/ }; do
    for seed in $(seq "${SEEDS%-*}" "${SEEDS#*-}"); do
      echo "[ros_vs_episode] $(basename "$world") $algorithm seed $seed" >&2
      status=0
      ros=$(bash "$REPO/launch_free_scripts/demo.sh" --world "$world" --algorithm "$algorithm" \
        --seed "$seed" 2>"$DEMO_ERR" | tail -n 1) || status=$?
      # 2: the demo could not run (a node exited at start-up, a bad option): so would the rest.
      if [ "$status" -eq 2 ]; then
        echo "[ros_vs_episode] $(tail -n 1 "$DEMO_ERR")" >&2
        exit 2
      fi
      episode=$(rosrun rrt_replanner experiment episode --world "$world" --algorithm "$algorithm" \
        --seed "$seed" --latency zero 2>/dev/null) || true
      echo "{\"world\": \"$(basename "$world" .yaml)\", \"algorithm\": \"$algorithm\", \"seed\": $seed, \"ros\": ${ros:-null}, \"episode\": ${episode:-null}}" |
        tee -a "$RUNS"
    done
  done
done
stop_beside
/usr/bin/python3 "$REPO/launch_free_scripts/ros_vs_episode_summary.py" "$RUNS"
