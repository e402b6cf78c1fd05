# Shared by the launch-free scripts (source me from bash): a master on a free port, the nodes of
# the closed loop, rosbag, and a cleanup that stops every process the script started, and only
# those, in the order that leaves a readable bag. Each start_* function records its PID, and
# its log: a node that exits ends the script at once (rrt_wait) with the reason from its log.
#   source "$REPO/launch_free_scripts/ros_lib.sh"; rrt_script NAME
# It sources env.sh (set-up, ROS's and the workspace's environment) first.
# Names: the nodes, the robot_description and the topics the helpers wait for are in
# ROS_NAMESPACE (unset: the root), as ROS resolves relative names; RRT_FRAME_PREFIX (unset: none)
# goes before the robot's frames (sim.launch's frame_prefix).

# shellcheck source=env.sh
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/env.sh"

RRT_STARTED_PIDS=()        # started by this script, in start order
declare -A RRT_WATCHED=()  # PID -> log file, of those whose end ends the script
RRT_EXITED=""              # the log of the watched process that ended, once rrt_wait saw it
RRT_BAG_PID=""
RRT_LOG_DIR="${RRT_LOG_DIR:-$(mktemp -d /tmp/rrt_replanner.XXXXXX)}"
export ROS_LOG_DIR="$RRT_LOG_DIR/ros"

rrt_say() { echo "[${RRT_SCRIPT:-rrt_replanner}] $*" >&2; }

# Records PID, just started in the background, for the cleanup; with LOG, also as a process
# whose end ends the script (rrt_wait), LOG being where its reason is.
rrt_started() {
  RRT_STARTED_PIDS+=("$1")
  [ -z "${2:-}" ] || RRT_WATCHED[$1]="$2"
}

# The one-line reason in LOG: its first FATAL line (the nodes say why they stop with ROS_FATAL),
# else its first ERROR line (rosbag's), else its last line; without colours and ROS's
# "[FATAL] [time]: " prefix.
rrt_reason() {
  local line
  line="$({ grep -m 1 -F "[FATAL]" "$1" || grep -m 1 -F "[ERROR]" "$1" ||
    grep -v "^[[:space:]]*$" "$1" | tail -n 1; } 2>/dev/null)"
  line="$(printf '%s' "$line" |
    sed -E 's/\x1b\[[0-9;]*m//g; s/^\[ *(FATAL|ERROR)\] \[[0-9., ]+\]: //')"
  echo "${line:-no message in $1}"
}

# Waits until process PID ends (without PID: forever), or a watched process ends first. Returns
# PID's exit status; when a watched process ended, says which, with its reason, and returns 2.
# It looks five times a second, so a node that fails at start-up ends the script at once, not
# after the monitor's time-out. (Not `wait -n`: it misses a child that ended before it was called.)
rrt_wait() {
  local main="${1:-}" pid
  while :; do
    for pid in "${!RRT_WATCHED[@]}"; do
      kill -0 "$pid" 2>/dev/null && continue
      RRT_EXITED="${RRT_WATCHED[$pid]}"
      local name="${RRT_EXITED##*/}"
      rrt_say "${name%.*} exited: $(rrt_reason "$RRT_EXITED")"
      return 2
    done
    if [ -n "$main" ] && ! kill -0 "$main" 2>/dev/null; then
      wait "$main"  # its exit status
      return
    fi
    sleep 0.2
  done
}

# The start of every script: its name in messages, and traps that stop what it starts on any
# exit, Ctrl-C, SIGTERM or SIGHUP.
rrt_script() {
  RRT_SCRIPT="$1"
  trap 'rrt_cleanup' EXIT
  trap 'exit 130' INT TERM HUP
}

# For scripts that join a running simulator: the master at ROS_MASTER_URI (default
# http://localhost:11311) must answer.
rrt_require_master() {
  export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
  rrt_master_up || { rrt_say "no master at $ROS_MASTER_URI: start sim.sh first"; exit 1; }
}

# A TCP port nobody listens on (the kernel picks it).
rrt_free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

# Starts roscore on a free port and points this shell at it; waits until it answers.
rrt_start_master() {
  # Loopback for everything: a machine whose hostname does not resolve works too.
  export ROS_MASTER_URI="http://127.0.0.1:$(rrt_free_port)"
  export ROS_HOSTNAME=127.0.0.1
  rrt_use_or_start_master
}

# True when a master answers at ROS_MASTER_URI.
rrt_master_up() { rosparam list >/dev/null 2>&1; }

# For scripts that share a master with others: the one at ROS_MASTER_URI (default
# http://localhost:11311) if it answers, else a roscore started there.
rrt_use_or_start_master() {
  export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
  if rrt_master_up; then
    rrt_say "using the master at $ROS_MASTER_URI"
    return 0
  fi
  local port="${ROS_MASTER_URI##*:}"
  port="${port%%/*}"
  roscore -p "$port" >"$RRT_LOG_DIR/roscore.log" 2>&1 &
  rrt_started $! "$RRT_LOG_DIR/roscore.log"
  local i
  for i in $(seq 1 100); do
    rrt_master_up && { rrt_say "roscore at $ROS_MASTER_URI (logs: $RRT_LOG_DIR)"; return 0; }
    kill -0 "${RRT_STARTED_PIDS[-1]}" 2>/dev/null || break
    sleep 0.2
  done
  rrt_say "roscore did not start at $ROS_MASTER_URI (log: $RRT_LOG_DIR/roscore.log)"
  return 1
}

# The robots of WORLD, one "NAME|NAMESPACE|URDF" line each, in the file's order: those of its
# `robots:` list, or its single `robot:` (named robot, in no namespace of its own); URDF resolved
# against the package's urdf/ folder.
rrt_world_robots() {
  /usr/bin/python3 - "$1" "$REPO/urdf" <<'PY'
import os, sys, yaml
world = yaml.safe_load(open(sys.argv[1]))
robots = world.get("robots") or [dict(world["robot"], name="robot", namespace="")]
for robot in robots:
    urdf = robot["urdf"]
    urdf = urdf if os.path.isabs(urdf) else os.path.join(sys.argv[2], urdf)
    print("%s|%s|%s" % (robot["name"], robot["namespace"], urdf))
PY
}

# The world's (first) robot's URDF file.
rrt_robot_urdf() {
  local line
  line="$(rrt_world_robots "$1" | head -n 1)" || return 1
  [ -n "$line" ] && echo "${line##*|}"
}

# NS within ROS_NAMESPACE, as ROS resolves a relative name (NS empty: ROS_NAMESPACE itself).
rrt_within() {
  local base="${ROS_NAMESPACE:-}"
  base="${base%/}"
  if [ -z "$1" ]; then echo "$base"; else echo "${base:+$base/}$1"; fi
}

# robot_state_publisher for the robot NAME in namespace NS (within ROS_NAMESPACE) with URDF, its
# links prefixed with PREFIX; waits until it subscribes to its joint states.
rrt_start_state_publisher() {
  local name="$1" ns="$2" urdf="$3" prefix="$4" log
  log="$RRT_LOG_DIR/robot_state_publisher${ns:+_$name}.log"
  if [ -z "$prefix" ]; then
    rosparam set --textfile "$urdf" "${ns:+$ns/}robot_description"
  else
    rosparam set "${ns:+$ns/}robot_description" \
      "$("$REPO/launch_free_scripts/prefix_urdf.py" "$urdf" "$prefix")"
  fi
  ROS_NAMESPACE="$(rrt_within "$ns")" rosrun robot_state_publisher robot_state_publisher \
    >"$log" 2>&1 &
  rrt_started $! "$log"
  rrt_wait_for_subscriber "${ns:+$ns/}joint_states" 30 ||
    { rrt_say "robot_state_publisher of $name did not come up"; return 1; }
}

# sim_node and a robot_state_publisher per robot for WORLD; extra arguments are sim_node's private
# parameters (_real_time_factor:=10 ...). A robot of a world of several has its nodes in its
# namespace and its frames prefixed with it (sim_node's own prefix after that).
rrt_start_sim() {
  local world="$1"
  shift
  local robots name ns urdf prefix="${RRT_FRAME_PREFIX:-}"
  robots="$(rrt_world_robots "$world")" || { rrt_say "cannot read the robots of $world"; return 1; }
  rosparam set /use_sim_time true
  # The robot_state_publishers first, and up before the simulation's clock starts: each sends its
  # robot's fixed transforms on a one-shot timer of ROS time, which fires at the first clock only
  # if it was set before there was one (else it waits for the clock to move, and a lockstep run's
  # first period to time out).
  while IFS='|' read -r name ns urdf; do
    rrt_start_state_publisher "$name" "$ns" "$urdf" "${ns:+$ns/}$prefix" || return 1
  done <<<"$robots"
  rosrun rrt_replanner sim_node __name:=sim _world:="$world" _frame_prefix:="$prefix" "$@" \
    >"$RRT_LOG_DIR/sim_node.log" 2>&1 &
  rrt_started $! "$RRT_LOG_DIR/sim_node.log"
}

# Waits up to $2 s until some node subscribes to topic $1 (relative: in ROS_NAMESPACE); true if
# one did.
rrt_wait_for_subscriber() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, time
import rosgraph
import rosgraph.names
topic = rosgraph.names.script_resolve_name("rrt_wait", sys.argv[1])
deadline = time.monotonic() + float(sys.argv[2])
while time.monotonic() < deadline:
    try:
        _, subscribers, _ = rosgraph.Master("/rrt_wait").getSystemState()
        if any(name == topic and nodes for name, nodes in subscribers):
            sys.exit(0)
    except Exception:  # the master is not answering yet
        pass
    time.sleep(0.05)
sys.exit(1)
PY
}

# planner_node for WORLD; extra arguments are its private parameters (_algorithm:=drrt ...). In a
# world of several robots, one planner_node per robot, each in its robot's namespace.
rrt_start_planner() {
  local world="$1"
  shift
  local robots name ns urdf log
  robots="$(rrt_world_robots "$world")" || { rrt_say "cannot read the robots of $world"; return 1; }
  rosparam set /use_sim_time true
  while IFS='|' read -r name ns urdf; do
    log="$RRT_LOG_DIR/planner_node${ns:+_$name}.log"
    ROS_NAMESPACE="$(rrt_within "$ns")" rosrun rrt_replanner planner_node __name:=planner \
      _world:="$world" _frame_prefix:="${RRT_FRAME_PREFIX:-}" ${ns:+_robot:="$name"} "$@" \
      >"$log" 2>&1 &
    rrt_started $! "$log"
  done <<<"$robots"
}

# monitor.py's --robot NAME=NAMESPACE for each robot of WORLD's `robots:` list (nothing for a
# world of one robot), one word a line.
rrt_monitor_robots() {
  local name ns urdf
  rrt_world_robots "$1" | while IFS='|' read -r name ns urdf; do
    [ -z "$ns" ] || printf '%s\n' --robot "$name=$ns"
  done
}

# The closed loop's topics, into FILE: what plot_bag.py draws, and everything planner_node takes
# in (its settings, goals from move_base_simple/goal and the move_base action, lockstep periods),
# with what it answered (its commands, the action's status, feedback and results), so that
# `experiment replay FILE` can run the planner again on the recording. sim_node's world topics are
# in ROS_NAMESPACE, each robot's in its namespace within it (`experiment replay --namespace`), the
# clock and tf global.
RRT_BAG_GLOBAL_TOPICS=(/clock /tf /tf_static)
RRT_BAG_WORLD_TOPICS=(world/markers)
RRT_BAG_ROBOT_TOPICS=(odom ground_truth/odom scan cmd_vel plan planner/status planner/obstacles
  collisions planner/config move_base_simple/goal move_base/goal move_base/cancel
  move_base/status move_base/result move_base/feedback lockstep/period lockstep/cmd_vel)
# The absolute prefix of the names in NS within ROS_NAMESPACE: "/", "/husky_1/".
rrt_name_prefix() {
  local path
  path="$(rrt_within "$1")"
  path="/${path#"${path%%[!/]*}"}"
  echo "${path%/}/"
}

# Records into FILE ($1) the topics above of every robot of WORLD ($2; none: the one robot in
# ROS_NAMESPACE itself) until stopped.
rrt_start_bag() {
  # Resolved here: rosbag record subscribes in its namespace but names a topic in the bag as it
  # was given, and a bag's names must be absolute (/odom, /husky_a/odom) for its readers.
  local prefix topic name ns urdf namespaces=("") topics=("${RRT_BAG_GLOBAL_TOPICS[@]}")
  if [ -n "${2:-}" ]; then
    namespaces=()
    while IFS='|' read -r name ns urdf; do namespaces+=("$ns"); done < <(rrt_world_robots "$2")
  fi
  prefix="$(rrt_name_prefix "")"
  for topic in "${RRT_BAG_WORLD_TOPICS[@]}"; do topics+=("$prefix$topic"); done
  for ns in "${namespaces[@]}"; do
    prefix="$(rrt_name_prefix "$ns")"
    for topic in "${RRT_BAG_ROBOT_TOPICS[@]}"; do topics+=("$prefix$topic"); done
  done
  # rosrun execs the recorder itself (the rosbag wrapper would not pass a SIGINT on to it).
  rosrun rosbag record -O "$1" "${topics[@]}" >"$RRT_LOG_DIR/rosbag.log" 2>&1 &
  RRT_BAG_PID=$!
  rrt_started $! "$RRT_LOG_DIR/rosbag.log"
}

# Waits up to $2 s for process $1 to end; true if it did.
rrt_wait_for_exit() {
  local i
  for i in $(seq 1 $(($2 * 10))); do
    kill -0 "$1" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}

# Stops process $1: SIGINT (ROS nodes and rosbag shut down cleanly on it), then SIGTERM (a bash
# script started in the background ignores SIGINT), then SIGKILL.
rrt_stop() {
  kill -INT "$1" 2>/dev/null || return 0
  rrt_wait_for_exit "$1" 5 && return 0
  kill -TERM "$1" 2>/dev/null
  rrt_wait_for_exit "$1" 20 && return 0  # a script stops its own processes first
  kill -KILL "$1" 2>/dev/null
}

# Stops what this script started: the bag first (so that it closes cleanly), then the rest newest
# first, the master last. Safe to call twice.
rrt_cleanup() {
  local i
  # A second Ctrl-C (or the TERM of a parent script's cleanup) must not cut this one short.
  trap '' INT TERM HUP
  if [ -n "$RRT_BAG_PID" ]; then
    rrt_stop "$RRT_BAG_PID"
    RRT_BAG_PID=""
  fi
  for ((i = ${#RRT_STARTED_PIDS[@]} - 1; i >= 0; i--)); do
    rrt_stop "${RRT_STARTED_PIDS[$i]}"
  done
  RRT_STARTED_PIDS=()
  RRT_WATCHED=()
  wait 2>/dev/null
}
