#!/usr/bin/env bash
# Recording: rosbag record of the closed loop's topics (/clock /tf /tf_static, world/markers in
# ROS_NAMESPACE, default the root, and the robot's there too: odom ground_truth/odom scan cmd_vel
# plan planner/status planner/obstacles collisions planner/config move_base_simple/goal
# move_base/{goal,cancel,status,result,feedback} lockstep/period lockstep/cmd_vel; with --world,
# those of every robot of the world, each in its namespace) from the master at ROS_MASTER_URI into
# FILE, until Ctrl-C closes the bag. `experiment replay FILE` (with --namespace NS for a robot's
# namespace) runs the planner again on it; a lockstep run replays from its start when the
# recording started before the simulation was unpaused (demo.sh --bag waits for it).
#   launch_free_scripts/record.sh FILE.bag [--world WORLD.yaml]
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
case "${1:-}" in
  ""|-h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
esac
BAG="$(realpath -m "$1")"
WORLD=""
case "${2:-}" in
  "") ;;
  --world) [ -f "${3:-}" ] || { echo "record.sh: --world needs a world file" >&2; exit 2; }
    WORLD="$(realpath "$3")" ;;
  *) echo "record.sh: unknown option '$2' (try --help)" >&2; exit 2 ;;
esac
# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script record
rrt_require_master
rrt_start_bag "$BAG" "$WORLD"
rrt_say "recording to $BAG; Ctrl-C closes it"
rrt_wait  # until Ctrl-C, or until a node exits: then its reason, and status 2
