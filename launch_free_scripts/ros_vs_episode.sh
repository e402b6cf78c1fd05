#!/usr/bin/env bash
# Benchmark: the ROS closed loop (demo.sh: sim_node in lockstep with planner_node, headless, as
# fast as it goes) against `experiment episode --latency zero` on the same seeds, one after the
# other. One JSON line per (algorithm, seed) with both summaries, then one summary line per
# algorithm: reached and collision counts, medians of the sim time to goal, their ratio, and the
# ROS loop's real-time factor (median, min, max).
#   launch_free_scripts/ros_vs_episode.sh [--world FILE] [--seeds K] [--algorithms a,b]
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WORLD="$REPO/worlds/report.yaml"
SEEDS=10
ALGORITHMS=drrt,modified_rrt_star
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --seeds) SEEDS="$2"; shift 2 ;;
    --algorithms) ALGORITHMS="$2"; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "ros_vs_episode.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
# shellcheck source=env.sh
source "$REPO/launch_free_scripts/env.sh"
RUNS="$(mktemp)"
DEMO_ERR="$(mktemp)"
trap 'rm -f "$RUNS" "$DEMO_ERR"' EXIT
for algorithm in ${ALGORITHMS//,/ }; do
  for seed in $(seq 0 $((SEEDS - 1))); do
    echo "[ros_vs_episode] $algorithm seed $seed" >&2
    status=0
    ros=$(bash "$REPO/launch_free_scripts/demo.sh" --world "$WORLD" --algorithm "$algorithm" \
      --seed "$seed" 2>"$DEMO_ERR" | tail -n 1) || status=$?
    # 2: the demo could not run (a node exited at start-up, a bad option): so would the rest.
    if [ "$status" -eq 2 ]; then
      echo "[ros_vs_episode] $(tail -n 1 "$DEMO_ERR")" >&2
      exit 2
    fi
    episode=$(rosrun rrt_replanner experiment episode --world "$WORLD" --algorithm "$algorithm" \
      --seed "$seed" --latency zero 2>/dev/null)
    echo "{\"algorithm\": \"$algorithm\", \"seed\": $seed, \"ros\": ${ros:-null}, \"episode\": $episode}" |
      tee -a "$RUNS"
  done
done
/usr/bin/python3 - "$RUNS" <<'PY'
import json, statistics, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
for algorithm in dict.fromkeys(r["algorithm"] for r in rows):
    mine = [r for r in rows if r["algorithm"] == algorithm and r["ros"]]
    ros = [r["ros"]["sim_time_s"] for r in mine if r["ros"]["reached_goal"]]
    episode = [r["episode"]["sim_time_s"] for r in mine if r["episode"]["reached_goal"]]
    rtf = [r["ros"]["real_time_factor"] for r in mine]
    med = lambda v: statistics.median(v) if v else None
    print(json.dumps({
        "algorithm": algorithm, "runs": len(mine),
        "ros_reached": len(ros), "ros_collision_episodes": sum(r["ros"]["collisions"] > 0 for r in mine),
        "episode_reached": len(episode),
        "episode_collision_episodes": sum(r["episode"]["collisions"] > 0 for r in mine),
        "ros_time_median": med(ros), "episode_time_median": med(episode),
        "ratio_of_medians": med(ros) / med(episode) if ros and episode else None,
        "ros_real_time_factor": {"median": med(rtf), "min": min(rtf, default=None),
                                 "max": max(rtf, default=None)}}))
PY
