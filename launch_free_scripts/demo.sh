#!/usr/bin/env bash
# The README's main command: the closed loop over ROS. Sets up the package if needed, starts a
# roscore on a free port, sim_node (the ODE Husky simulator) with robot_state_publisher, and
# planner_node, and drives the Husky from the world's start to its goal among the moving Huskies.
# Progress goes to stderr; at the end one JSON line (like `experiment episode`'s) goes to stdout,
# every process started here is stopped, and the exit status is 0 at the goal with no collision
# (2 at once when a node exits, its reason on stderr). Ctrl-C stops all and leaves a readable bag.
#   launch_free_scripts/demo.sh [--world FILE]
#       [--algorithm drrt|rrtx|modified_rrt_star|modified_bit_star|rrt_star|rrt]
#       [--iterations N] [--seed S] [--time-limit SIM_S] [--speed FACTOR] [--no-lockstep]
#       [--rviz] [--bag FILE] [--namespace NS] [--frame-prefix PREFIX]
# --speed: most sim time per wall second (headless 0: as fast as it goes; 1 with --rviz).
# The simulation waits for the planner's command every 0.05 s of sim time (lockstep), so planning
# takes no sim time, as in `experiment episode --latency zero`; --no-lockstep lets the world move
# on while the planner thinks (then the speed multiplies the planner's latency).
# --namespace, --frame-prefix: the robot's nodes and topics in NS (NS/odom, NS/planner/status...),
# its frames PREFIXodom, PREFIXbase_link... (demo.launch's ns and frame_prefix).
# A world of several robots (worlds/two_robots.yaml) gets one planner_node and one
# robot_state_publisher per robot, each in the robot's namespace (within NS), its frames prefixed
# with it; the monitor follows them all and prints one JSON line per robot, and the exit status is
# 0 when every robot reached its goal with no collision.
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WORLD="$REPO/worlds/report.yaml"
ALGORITHM=drrt
ITERATIONS=1000
SEED=0
TIME_LIMIT=300
SPEED=""
RVIZ=0
BAG=""
LOCKSTEP=true
NAMESPACE=""
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --algorithm) ALGORITHM="$2"; shift 2 ;;
    --iterations) ITERATIONS="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --time-limit) TIME_LIMIT="$2"; shift 2 ;;
    --speed) SPEED="$2"; shift 2 ;;
    --rviz) RVIZ=1; shift ;;
    --no-lockstep) LOCKSTEP=false; shift ;;
    --bag) BAG="$(realpath -m "$2")"; shift 2 ;;
    --namespace) NAMESPACE="$2"; shift 2 ;;
    --frame-prefix) export RRT_FRAME_PREFIX="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -f "$WORLD" ] || { echo "demo.sh: no world file '$WORLD'" >&2; exit 2; }
[ -n "$SPEED" ] || { [ "$RVIZ" -eq 1 ] && SPEED=1 || SPEED=0; }

# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script demo
trap 'rrt_say "interrupted: stopping"; exit 130' INT TERM HUP

rrt_say "world $WORLD, algorithm $ALGORITHM, $ITERATIONS iterations, seed $SEED, speed ${SPEED}x, lockstep $LOCKSTEP"
rrt_start_master
# The robot's nodes in its namespace (the master's own rosout stays in the root).
[ -z "$NAMESPACE" ] || export ROS_NAMESPACE="$NAMESPACE"
# The simulation starts paused; the monitor starts it once the planner is up.
rrt_start_sim "$WORLD" _real_time_factor:="$SPEED" _seed:="$SEED" _paused:=true \
  _lockstep:="$LOCKSTEP"
rrt_start_planner "$WORLD" _algorithm:="$ALGORITHM" _iterations:="$ITERATIONS" _seed:="$SEED" \
  _use_world_goal:=true _lockstep:="$LOCKSTEP"
if [ -n "$BAG" ]; then
  rrt_start_bag "$BAG" "$WORLD"
  rrt_say "recording to $BAG"
fi
if [ "$RVIZ" -eq 1 ]; then
  rosrun rviz rviz -d "$REPO/rviz/rrt_replanner.rviz" >"$RRT_LOG_DIR/rviz.log" 2>&1 &
  RRT_STARTED_PIDS+=($!)
fi
# In the background, so that a signal reaches the traps at once (bash runs them only after a
# foreground command ends).
mapfile -t MONITOR_ROBOTS < <(rrt_monitor_robots "$WORLD")
"$REPO/launch_free_scripts/monitor.py" --time-limit "$TIME_LIMIT" ${BAG:+--bag} \
  "${MONITOR_ROBOTS[@]}" &
MONITOR=$!
RRT_STARTED_PIDS+=($MONITOR)
status=0
# A node that exits ends the demo at once, with its reason (status 2).
rrt_wait "$MONITOR" || status=$?
if [ "$status" -eq 2 ] && [ -z "$RRT_EXITED" ]; then
  rrt_say "the nodes did not come up; their logs:"
  tail -n 5 "$RRT_LOG_DIR"/*.log >&2 || true
fi
exit "$status"
