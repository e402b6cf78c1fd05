#!/usr/bin/env bash
# Just the simulator: sim_node and robot_state_publisher on the master at ROS_MASTER_URI (a
# roscore is started there when none answers, default http://localhost:11311), until Ctrl-C.
# Then run planner.sh, record.sh or rviz in other terminals.
#   launch_free_scripts/sim.sh [--world FILE] [--seed S] [--speed FACTOR] [--paused]
# --speed: sim time per wall second (1; 0 = as fast as possible).
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WORLD="$REPO/worlds/report.yaml"
SEED=0
SPEED=1
PAUSED=false
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --speed) SPEED="$2"; shift 2 ;;
    --paused) PAUSED=true; shift ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "sim.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -f "$WORLD" ] || { echo "sim.sh: no world file '$WORLD'" >&2; exit 2; }
# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script sim
rrt_use_or_start_master
rrt_start_sim "$WORLD" _real_time_factor:="$SPEED" _seed:="$SEED" _paused:="$PAUSED"
rrt_say "sim_node on $WORLD at ${SPEED}x (logs: $RRT_LOG_DIR); Ctrl-C stops it"
rrt_wait  # until Ctrl-C, or until a node exits: then its reason, and status 2
