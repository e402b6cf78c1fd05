#!/usr/bin/env bash
# Runs every test of rrt_replanner: sets up if needed, checks that every requirement is there
# (setup.sh --check), lints the package (catkin_lint -W2) and the C++ style (clang-format), builds,
# runs all gtests and rostests (catkin_make run_tests), sums them with catkin_test_results,
# installs the package with catkin_make install and with colcon and runs the demo from each
# install space alone (test/install_space_demo.py), and ends with one line "N passed, N failed"
# (test cases; each check of this script's own is one). Exits non-zero on any failure.
#   launch_free_scripts/test.sh [--sanitize]
# --sanitize: instead, builds the package in build/ws_sanitize with AddressSanitizer and
# UndefinedBehaviorSanitizer (RelWithDebInfo) and runs the gtests and the closed-loop rostest
# planner_closed_loop_drrt.test there; any sanitizer report is a failure. Not part of the default
# run: the instrumented build takes several minutes more.
set -uo pipefail

REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
SANITIZE=0
case "${1:-}" in
  "") ;;
  --sanitize) SANITIZE=1 ;;
  -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
  *) echo "test.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
esac

SETUP_ARGS=()
if [ "$SANITIZE" -eq 1 ]; then
  export RRT_REPLANNER_WS="$REPO/build/ws_sanitize"
  SANITIZERS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  SETUP_ARGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$SANITIZERS"
    "-DCMAKE_EXE_LINKER_FLAGS=$SANITIZERS" "-DCMAKE_SHARED_LINKER_FLAGS=$SANITIZERS")
fi
WS="${RRT_REPLANNER_WS:-$REPO/build/ws}"

bash "$REPO/launch_free_scripts/setup.sh" "${SETUP_ARGS[@]}" || { echo "0 passed, 1 failed"; exit 1; }
# Everything the tests use must be there before they run: a missing package is named here, not
# guessed from a test's ImportError minutes later.
if ! bash "$REPO/launch_free_scripts/setup.sh" --check >&2; then
  echo "[test] stopped before the tests: install the packages named above, then run again" >&2
  echo "0 passed, 1 failed"
  exit 1
fi
export PATH="/usr/bin:$PATH"
[ -f /opt/ros/noetic/setup.bash ] && { set +u; source /opt/ros/noetic/setup.bash; set -u; }
set +u; source "$WS/devel/setup.bash"; set -u

status=0
tests=0
failures=0

# Builds and runs the catkin test TARGETs, then counts their test cases into tests and failures.
run_tests() {
  cd "$WS" || return
  rm -rf "$WS/build/test_results"
  echo "[test] catkin_make $*" >&2
  # The run_tests targets only build test targets; setup.sh above built everything else.
  catkin_make "$@" -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$(nproc)" >"$WS/test.log" 2>&1 || {
    tail -n 60 "$WS/test.log" >&2
    echo "[test] catkin_make $* failed (full log: $WS/test.log)" >&2
    status=1
  }
  grep -E ": Failure$|^\[  FAILED  \]" "$WS/test.log" >&2 || true

  # catkin_test_results decides pass or fail; the counts come from the test cases themselves
  # (catkin_test_results counts gtest's suites and their cases both, doubling the figure).
  catkin_test_results "$WS/build/test_results" >"$WS/test_results.txt" 2>&1 || {
    grep -vE "^Skipping" "$WS/test_results.txt" | tail -n 20 >&2
    status=1
  }
  local cases failed
  read -r cases failed < <(/usr/bin/python3 - "$WS/build/test_results" <<'PY'
import glob, sys, xml.etree.ElementTree as ET
cases = failed = 0
for path in glob.glob(sys.argv[1] + "/**/*.xml", recursive=True):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        failed += 1  # a broken result file is a failure, not a pass
        continue
    for case in root.iter("testcase"):
        cases += 1
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
print(cases, failed)
PY
  )
  cases=${cases:-0}; failed=${failed:-0}
  [ "$cases" -gt 0 ] || { echo "[test] no test results found" >&2; status=1; }
  tests=$((tests + cases)); failures=$((failures + failed))
}

# One check of this script's own, NAME, by a command: one test case, and on a failure the end of
# its log and a false status.
run_check() {
  local name="$1" log="$WS/checks/$1.log"
  shift
  mkdir -p "$WS/checks"
  echo "[test] $name" >&2
  tests=$((tests + 1))
  if ! "$@" >"$log" 2>&1; then
    tail -n 40 "$log" >&2
    echo "[test] $name failed (full log: $log)" >&2
    failures=$((failures + 1))
    status=1
    return 1
  fi
}

# The command in the environment of a new login: the system's ROS, no workspace. Built with the
# devel space sourced, an install space would overlay it, and so lead back to the sources.
in_clean_environment() {
  env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 bash -c \
    '[ ! -f /opt/ros/noetic/setup.bash ] || source /opt/ros/noetic/setup.bash; exec "$@"' bash "$@"
}

# catkin_lint -W2, every notice an error (--strict), offline (no download of ROS's package index).
# It sees the checkout through a link named after the package, as catkin sees it in setup.sh's
# workspace: the checkout's own folder is named as it was cloned.
lint_package() (
  dir="$(mktemp -d)"
  trap 'rm -rf "$dir"' EXIT
  ln -s "$REPO" "$dir/rrt_replanner"
  catkin_lint -W2 --strict --offline "$dir/rrt_replanner"
)

# The C++ sources in the style of the committed .clang-format.
check_format() (
  cd "$REPO" && find src include test -name '*.cpp' -o -name '*.h' | sort |
    xargs -r clang-format --dry-run -Werror
)

# catkin_make install into the workspace's install/, afresh (no file left from an older source).
install_with_catkin_make() {
  rm -rf "$WS/install"
  in_clean_environment catkin_make -C "$WS" --force-cmake install \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -j"$(nproc)"
}

# colcon build (ROS 1 support from Debian) into build/colcon/install, afresh.
COLCON="$REPO/build/colcon"
install_with_colcon() {
  rm -rf "$COLCON/install"
  (cd "$REPO" && in_clean_environment colcon --log-base "$COLCON/log" build \
    --base-paths "$REPO" --build-base "$COLCON/build" --install-base "$COLCON/install" \
    --cmake-args -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3)
}

# The demo from the install space whose setup file is $1, with nothing of the checkout.
demo_from_install_space() {
  /usr/bin/python3 "$REPO/test/install_space_demo.py" "$1" --checkout "$REPO"
}

if [ "$SANITIZE" -eq 1 ]; then
  # Reports go to files (one per process), so that one from a node under rostest, whose test may
  # still pass, is seen too. -fno-sanitize-recover makes every UBSan finding fatal.
  REPORTS="$WS/sanitizer_reports"
  rm -rf "$REPORTS" && mkdir -p "$REPORTS"
  export ASAN_OPTIONS="log_path=$REPORTS/asan:detect_leaks=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$REPO/test/sanitizer_leaks.supp:print_suppressions=0"
  export UBSAN_OPTIONS="log_path=$REPORTS/ubsan:print_stacktrace=1"
  run_tests run_tests_rrt_replanner_gtest \
    run_tests_rrt_replanner_rostest_test_planner_closed_loop_drrt.test
  reports=("$REPORTS"/*)
  if [ -e "${reports[0]}" ]; then
    echo "[test] ${#reports[@]} sanitizer reports in $REPORTS:" >&2
    head -n 40 "${reports[@]}" >&2
    status=1
    other_failed=${#reports[@]}
  fi
else
  run_check catkin_lint lint_package
  run_check clang_format check_format
  run_tests run_tests
  run_check catkin_make_install install_with_catkin_make &&
    run_check demo_from_catkin_make_install demo_from_install_space "$WS/install/setup.bash"
  run_check colcon_build install_with_colcon &&
    run_check demo_from_colcon_install demo_from_install_space "$COLCON/install/setup.sh"
fi

failed=$((failures + ${other_failed:-0}))
passed=$((tests - failures))
[ "$failed" -eq 0 ] || status=1
echo "$passed passed, $failed failed"
exit $status
