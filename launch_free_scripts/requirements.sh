# The table of what the package needs (requirements.list beside this file), read by setup.sh:
# the Debian packages to install, and a check of every requirement that changes nothing.
# Source me from bash; the functions need no ROS environment beyond what setup.sh sources.

RRT_REQUIREMENTS="$(dirname "$(realpath "${BASH_SOURCE[0]}")")/requirements.list"

# The table's lines without comments: KIND REQUIREMENT PACKAGE.
rrt_requirement_lines() {
  grep -vE '^[[:space:]]*(#|$)' "$RRT_REQUIREMENTS"
}

# Every Debian package the table names, once each.
rrt_requirement_packages() {
  local kind name package
  rrt_requirement_lines | while read -r kind name package; do echo "$package"; done | sort -u
}

# The requirements of one KIND.
rrt_requirements_of_kind() {
  local kind name package
  rrt_requirement_lines | while read -r kind name package; do
    [ "$kind" = "$1" ] && echo "$name"
  done
  return 0
}

# Where find_package, the compiler and rosrun look: /usr, /usr/local and CMAKE_PREFIX_PATH
# (/opt/ros/noetic once its setup.bash is sourced).
rrt_requirement_prefixes() {
  local prefixes=(/usr /usr/local) prefix
  local -A seen=()
  local IFS=:
  # shellcheck disable=SC2206
  prefixes+=(${CMAKE_PREFIX_PATH:-})
  for prefix in "${prefixes[@]}"; do
    [ -n "$prefix" ] && [ -z "${seen[$prefix]:-}" ] && echo "$prefix"
    seen[$prefix]=1
  done
}

# True when one of PATH... exists (the caller expands globs with nullglob set; a word without a
# wildcard stays as it is, matching or not).
rrt_any() {
  local path
  for path; do
    [ -e "$path" ] && return 0
  done
  return 1
}

# True when find_package(NAME) would find a config file: CMake's search paths below each prefix,
# <prefix>/(lib/<arch>|lib*|share)/(cmake/<name>*|<name>*|<name>*/cmake), directories compared
# without case, as CMake does.
rrt_has_cmake_config() (
  shopt -s nullglob nocaseglob
  local n="$1" lower="${1,,}" prefix root
  for prefix in "${RRT_PREFIXES[@]}"; do
    for root in "$prefix"/{lib/*-linux-*,lib*,share}; do
      rrt_any "$root"/{cmake/"$n"*,"$n"*,"$n"*/cmake}/{"$n"Config,"$lower"-config}.cmake && return 0
    done
  done
  return 1
)

# True when HEADER is below <prefix>/include, directly or one folder down (eigen3/, ompl-1.5/).
rrt_has_header() (
  shopt -s nullglob
  local prefix
  for prefix in "${RRT_PREFIXES[@]}"; do
    rrt_any "$prefix"/include/{,*/}"$1" && return 0
  done
  return 1
)

# True when rosrun would find PKG/EXECUTABLE: in <prefix>/lib/PKG or below <prefix>/share/PKG.
rrt_has_node() (
  shopt -s nullglob
  local package="${1%%/*}" executable="${1#*/}" prefix candidate
  for prefix in "${RRT_PREFIXES[@]}"; do
    for candidate in "$prefix"/{lib,share}/"$package"/{,*/}"$executable"; do
      [ -f "$candidate" ] && [ -x "$candidate" ] && return 0
    done
  done
  return 1
)

# True when the message definition PKG/TYPE is in <prefix>/share/PKG/msg.
rrt_has_msg() (
  local prefix
  for prefix in "${RRT_PREFIXES[@]}"; do
    [ -f "$prefix/share/${1%%/*}/msg/${1#*/}.msg" ] && return 0
  done
  return 1
)

rrt_has_file() (
  shopt -s nullglob
  # shellcheck disable=SC2206
  local matches=($1)
  rrt_any "${matches[@]}"
)

# The Python modules among MODULE... that /usr/bin/python3 cannot import, one a line (all of
# them when there is no /usr/bin/python3). One interpreter for all: a few seconds at most.
rrt_unimportable_modules() {
  if [ ! -x /usr/bin/python3 ]; then
    printf '%s\n' "$@"
    return
  fi
  /usr/bin/python3 - "$@" <<'PY' 2>/dev/null
import importlib, sys
for name in sys.argv[1:]:
    try:
        module = importlib.import_module(name)
    except Exception:  # ImportError, or a module that is broken: missing all the same
        print(name)
        continue
    # A folder without __init__.py imports as an empty namespace package: not the module.
    if getattr(module, "__file__", None) is None:
        print(name)
PY
}

# Checks every line of the table; prints "missing: KIND NAME (PACKAGE)" for each that fails and
# returns 1, or prints "all N requirements present" and returns 0. Changes nothing.
rrt_check_requirements() {
  local RRT_PREFIXES
  mapfile -t RRT_PREFIXES < <(rrt_requirement_prefixes)
  local -A unimportable=()
  local module
  while read -r module; do
    [ -n "$module" ] && unimportable[$module]=1
  done < <(mapfile -t modules < <(rrt_requirements_of_kind python)
    rrt_unimportable_modules "${modules[@]}")

  local kind name package found label total=0 missing=0
  while read -r kind name package; do
    total=$((total + 1))
    case "$kind" in
      python) label="python module"; [ -z "${unimportable[$name]:-}" ] ;;
      exec) label="executable"; PATH="/usr/bin:$PATH" command -v "$name" >/dev/null ;;
      cmake) label="CMake package"; rrt_has_cmake_config "$name" ;;
      pkgconfig) label="pkg-config module"; pkg-config --exists "$name" 2>/dev/null ;;
      header) label="header"; rrt_has_header "$name" ;;
      node) label="ROS node"; rrt_has_node "$name" ;;
      msg) label="message definition"; rrt_has_msg "$name" ;;
      file) label="file"; rrt_has_file "$name" ;;
      *) echo "$RRT_REQUIREMENTS: unknown kind '$kind' (for $name)" >&2; return 2 ;;
    esac && found=1 || found=0
    if [ "$found" -eq 0 ]; then
      echo "missing: $label $name ($package)"
      missing=$((missing + 1))
    fi
  done < <(rrt_requirement_lines)

  if [ "$missing" -gt 0 ]; then
    echo "$missing of $total requirements missing"
    [ -f /opt/ros/noetic/setup.bash ] &&
      echo "(Debian 12 package names; on Ubuntu 20.04 see doc/design.md, Set-up)"
    return 1
  fi
  echo "all $total requirements present"
}
