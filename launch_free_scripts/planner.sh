#!/usr/bin/env bash
# Just the planner: planner_node against a running simulator (the master at ROS_MASTER_URI,
# default http://localhost:11311), until Ctrl-C. Without --world-goal it waits for goals on the
# move_base action or move_base_simple/goal (rviz's "2D Nav Goal").
#   launch_free_scripts/planner.sh [--world FILE] [--algorithm A] [--iterations N] [--seed S]
#       [--world-goal] [NAME:=VALUE ...]   (more of planner_node's private parameters, e.g.
#       _margin:=0.2)
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WORLD="$REPO/worlds/report.yaml"
ARGS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --algorithm) ARGS+=("_algorithm:=$2"); shift 2 ;;
    --iterations) ARGS+=("_iterations:=$2"); shift 2 ;;
    --seed) ARGS+=("_seed:=$2"); shift 2 ;;
    --world-goal) ARGS+=("_use_world_goal:=true"); shift ;;
    _*:=*) ARGS+=("$1"); shift ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "planner.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -f "$WORLD" ] || { echo "planner.sh: no world file '$WORLD'" >&2; exit 2; }
# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script planner
rrt_require_master
rrt_start_planner "$WORLD" "${ARGS[@]}"
rrt_say "planner_node on $WORLD (log: $RRT_LOG_DIR/planner_node.log); Ctrl-C stops it"
rrt_wait  # until Ctrl-C, or until a node exits: then its reason, and status 2
