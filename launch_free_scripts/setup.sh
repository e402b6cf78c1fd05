#!/usr/bin/env bash
# Sets up rrt_replanner on a fresh machine, and is safe to run again (it only does what is
# missing, then rebuilds incrementally):
#   1. installs the Debian 12 packages that requirements.list names (as root, or through sudo);
#   2. makes a catkin workspace in build/ws (ignored by git) whose src/rrt_replanner links to this
#      repository's files, and a CATKIN_IGNORE/COLCON_IGNORE in build/ so that neither tool
#      crawls the workspace from the repository;
#   3. builds it, Release, with the system python (a pyenv python3 lacks catkin_pkg).
# On Ubuntu 20.04 with ROS Noetic it sources /opt/ros/noetic/setup.bash and installs nothing
# (doc/design.md, "Set-up", lists the packages to install there).
#   launch_free_scripts/setup.sh [--check | -DNAME=VALUE ...]
# --check: changes nothing; prints each requirement of requirements.list that is missing, with
# its Debian package, and exits 1, or prints "all N requirements present" and exits 0.
# -DNAME=VALUE: CMake settings after the defaults (test.sh --sanitize builds its own workspace,
# RRT_REPLANNER_WS, with the sanitizers' flags).
set -euo pipefail

REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WS="${RRT_REPLANNER_WS:-$REPO/build/ws}"

# shellcheck source=requirements.sh
source "$REPO/launch_free_scripts/requirements.sh"

CHECK=0
CMAKE_ARGS=()
for arg in "$@"; do
  case "$arg" in
    --check) CHECK=1 ;;
    -D*=*) CMAKE_ARGS+=("$arg") ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

log() { echo "[setup] $*" >&2; }

# Installs the packages of requirements.list that dpkg does not list as installed, without their
# Recommends: the table names every package used, so the set is the same on every machine.
install_packages() {
  local packages missing=()
  mapfile -t packages < <(rrt_requirement_packages)
  local -A installed=()
  local name status
  while read -r name status; do
    [ "$status" = ii ] && installed[${name%%:*}]=1
  done < <(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${packages[@]}" 2>/dev/null)
  for name in "${packages[@]}"; do
    [ -n "${installed[$name]:-}" ] || missing+=("$name")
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
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >&2
}

NOETIC=0
if [ -f /opt/ros/noetic/setup.bash ]; then
  NOETIC=1
  # shellcheck disable=SC1091
  set +u; source /opt/ros/noetic/setup.bash; set -u
fi
if [ "$CHECK" -eq 1 ]; then
  status=0
  rrt_check_requirements || status=$?
  exit "$status"
fi
if [ "$NOETIC" -eq 0 ] && command -v dpkg-query >/dev/null; then
  install_packages
fi

# The system python, never a pyenv shim: catkin's CMake runs python scripts that import catkin_pkg,
# and rosbag_storage's (through pluginlib and ament_cmake_core) ones that import ament_package.
# Both interpreters are named below, so that a cache made by a catkin_make run from another shell
# is set right again.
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

log "building $WS (${CMAKE_ARGS[*]:-Release})"
cd "$WS"
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DPython3_EXECUTABLE=/usr/bin/python3 "${CMAKE_ARGS[@]}" \
  -j"$(nproc)" >"$WS/build.log" 2>&1 || {
  tail -n 60 "$WS/build.log" >&2
  echo "setup.sh: catkin_make failed (full log: $WS/build.log)" >&2
  exit 1
}
log "built; now: source $REPO/launch_free_scripts/env.sh"
