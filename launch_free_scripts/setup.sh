#!/usr/bin/env bash
# Sets up rrt_replanner on a fresh machine, and is safe to run again (it only does what is
# missing, then rebuilds incrementally):
#   1. installs the Debian 12 packages it needs (as root, or through sudo);
#   2. makes a catkin workspace in build/ws (ignored by git) whose src/rrt_replanner links to this
#      repository's files, and a CATKIN_IGNORE/COLCON_IGNORE in build/ so that neither tool
#      crawls the workspace from the repository;
#   3. builds it, Release, with the system python (a pyenv python3 lacks catkin_pkg).
# On Ubuntu 20.04 with ROS Noetic it sources /opt/ros/noetic/setup.bash and installs nothing
# (the README lists the packages to install there).
set -euo pipefail

REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WS="${RRT_REPLANNER_WS:-$REPO/build/ws}"

DEBIAN_PACKAGES=(
  ros-base-dev catkin libroscpp-dev libtf2-ros-dev libtf2-geometry-msgs-dev libmessage-filters-dev python3-rostest
  librostest-dev python3-roslaunch ros-core rosbash libnav-msgs-dev libgeometry-msgs-dev
  libsensor-msgs-dev libvisualization-msgs-dev librosbag-dev python3-rosbag
  ros-message-generation ros-robot-state-publisher libstd-srvs-dev libros-rosgraph-msgs-dev
  libtf2-dev libstd-msgs-dev
  libode-dev libfcl-dev liburdfdom-dev liburdf-dev libtinyxml-dev libeigen3-dev libyaml-cpp-dev libgtest-dev
  libompl-dev libcairo2-dev pkg-config
  colcon python3-colcon-ros python3-colcon-cmake
  rviz xvfb imagemagick python3-matplotlib python3-rospy python3-yaml
  cmake g++ make
)

log() { echo "[setup] $*" >&2; }

install_packages() {
  local missing=()
  for package in "${DEBIAN_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null; then
      echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2
      exit 1
    fi
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2
}

if [ -f /opt/ros/noetic/setup.bash ]; then
  # shellcheck disable=SC1091
  set +u; source /opt/ros/noetic/setup.bash; set -u
elif command -v dpkg-query >/dev/null; then
  install_packages
fi

# The system python, never a pyenv shim: catkin's CMake runs python scripts that import catkin_pkg.
export PATH="/usr/bin:$PATH"

mkdir -p "$WS/src" "$REPO/build"
touch "$REPO/build/CATKIN_IGNORE" "$REPO/build/COLCON_IGNORE"
# The package in the workspace is a folder of links to the repository's top-level entries, all
# but build/ and .git: linking the repository itself would put the workspace inside its own
# package, a loop that rosrun's `find -L` walks into.
PKG="$WS/src/rrt_replanner"
[ -L "$PKG" ] && rm -f "$PKG"
mkdir -p "$PKG"
find "$PKG" -maxdepth 1 -type l -exec rm -f {} +
for entry in "$REPO"/* "$REPO"/.clang-format; do
  name="$(basename "$entry")"
  [ "$name" = build ] && continue
  ln -s "$entry" "$PKG/$name"
done

log "building $WS (Release)"
cd "$WS"
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -j"$(nproc)" >"$WS/build.log" 2>&1 || {
  tail -n 60 "$WS/build.log" >&2
  echo "setup.sh: catkin_make failed (full log: $WS/build.log)" >&2
  exit 1
}
log "built; now: source $REPO/launch_free_scripts/env.sh"
