#!/usr/bin/env bash
# Soak test of the ROS nodes (long: not part of CI). Two phases, each on its own roscore, each
# ending with one JSON line on stdout (see soak_driver.py):
#   sim:     sim_node alone as fast as it goes (real_time_factor 0, no lockstep) for --sim-hours
#            of sim time, under random /cmd_vel commands, /sim/reset and /sim/pause calls;
#   planner: planner_node on --world through --goals goals in a row without a restart (free
#            random goals in the arena, some inside blocks), sim_node in lockstep as fast as it
#            goes.
# Both sample the nodes' resident memory and check that /clock never goes backwards. Exit status
# 0 when the clock stayed monotonic, no node died and no goal was left neither reached nor failed.
#   launch_free_scripts/soak.sh [--phase sim|planner|both] [--sim-hours H] [--goals N]
#       [--goal-limit SIM_S] [--world FILE] [--seed S] [--algorithm A]
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
PHASE=both
SIM_HOURS=2
GOALS=50
GOAL_LIMIT=300
WORLD="$REPO/worlds/traffic.yaml"
SEED=0
ALGORITHM=drrt
while [ $# -gt 0 ]; do
  case "$1" in
    --phase) PHASE="$2"; shift 2 ;;
    --sim-hours) SIM_HOURS="$2"; shift 2 ;;
    --goals) GOALS="$2"; shift 2 ;;
    --goal-limit) GOAL_LIMIT="$2"; shift 2 ;;
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --algorithm) ALGORITHM="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "soak.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$PHASE" in sim|planner|both) ;; *) echo "soak.sh: bad --phase '$PHASE'" >&2; exit 2 ;; esac
[ -f "$WORLD" ] || { echo "soak.sh: no world file '$WORLD'" >&2; exit 2; }

# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script soak
DRIVER="$REPO/launch_free_scripts/soak_driver.py"

# The PID rrt_start_sim gave sim_node (rosrun execs the node): the one before
# robot_state_publisher's.
sim_pid() { echo "${RRT_STARTED_PIDS[-2]}"; }

# Runs the driver in the background, so that a signal reaches the traps at once.
run_driver() {
  "$DRIVER" "$@" &
  local driver=$!
  RRT_STARTED_PIDS+=("$driver")
  local status=0
  wait "$driver" || status=$?
  return "$status"
}

status=0
if [ "$PHASE" != planner ]; then
  rrt_say "sim phase: $SIM_HOURS sim hours on $WORLD, seed $SEED (logs: $RRT_LOG_DIR)"
  rrt_start_master
  rrt_start_sim "$WORLD" _real_time_factor:=0 _seed:="$SEED"
  run_driver sim --pid sim_node="$(sim_pid)" --seed "$SEED" \
    --sim-seconds "$(/usr/bin/python3 -c "print(3600 * $SIM_HOURS)")" || status=1
  rrt_cleanup
  rrt_script soak  # the cleanup set signals aside; the next phase needs its traps again
fi
if [ "$PHASE" != sim ]; then
  rrt_say "planner phase: $GOALS goals on $WORLD with $ALGORITHM, seed $SEED (logs: $RRT_LOG_DIR)"
  rrt_start_master
  rrt_start_sim "$WORLD" _real_time_factor:=0 _seed:="$SEED" _paused:=true _lockstep:=true
  SIM_PID="$(sim_pid)"
  rrt_start_planner "$WORLD" _algorithm:="$ALGORITHM" _seed:="$SEED" _lockstep:=true
  PLANNER_PID="${RRT_STARTED_PIDS[-1]}"
  run_driver planner --pid planner_node="$PLANNER_PID" --pid sim_node="$SIM_PID" \
    --world "$WORLD" --goals "$GOALS" --goal-limit "$GOAL_LIMIT" --seed "$SEED" \
    --sample-every 10 || status=1
  rrt_cleanup
fi
exit "$status"
