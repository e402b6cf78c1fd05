# Source me (bash): `source launch_free_scripts/env.sh`. Afterwards rosrun, rostest and
# `rosrun rrt_replanner experiment --help` work from any folder. Runs setup.sh first if the
# workspace has not been built yet.
_rrt_replanner_repo="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
_rrt_replanner_ws="${RRT_REPLANNER_WS:-$_rrt_replanner_repo/build/ws}"
if [ ! -f "$_rrt_replanner_ws/devel/setup.bash" ]; then
  bash "$_rrt_replanner_repo/launch_free_scripts/setup.sh" || return 1
fi
export PATH="/usr/bin:$PATH"
# ROS's setup files read unset variables: relax `set -u` while sourcing them, if the caller set it.
case $- in *u*) _rrt_replanner_nounset=1; set +u ;; *) _rrt_replanner_nounset= ;; esac
if [ -f /opt/ros/noetic/setup.bash ] && [ -z "${ROS_DISTRO:-}" ]; then
  source /opt/ros/noetic/setup.bash
fi
source "$_rrt_replanner_ws/devel/setup.bash"
[ -n "$_rrt_replanner_nounset" ] && set -u
unset _rrt_replanner_repo _rrt_replanner_ws _rrt_replanner_nounset
