#!/usr/bin/env bash
# Runs every test of rrt_replanner: sets up if needed, checks that every requirement is there
# (setup.sh --check), builds, runs all gtests and rostests (catkin_make run_tests), sums them
# with catkin_test_results, checks that the package also builds with colcon, and ends with one
# line "N passed, N failed" (test cases). Exits non-zero on any failure.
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
  read -r tests failures < <(/usr/bin/python3 - "$WS/build/test_results" <<'PY'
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
  tests=${tests:-0}; failures=${failures:-0}
  [ "$tests" -gt 0 ] || { echo "[test] no test results found" >&2; status=1; }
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
  run_tests run_tests
  # The package must also build with colcon (ROS 1 support from Debian): compile check only.
  echo "[test] colcon build (compile check)" >&2
  COLCON="$REPO/build/colcon"
  if ! (cd "$REPO" && colcon --log-base "$COLCON/log" build --base-paths "$REPO" \
    --build-base "$COLCON/build" --install-base "$COLCON/install" \
    --cmake-args -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
    >"$COLCON.log" 2>&1); then
    tail -n 40 "$COLCON.log" >&2
    echo "[test] colcon build failed (full log: $COLCON.log)" >&2
    status=1
    other_failed=1
  fi
fi

failed=$((failures + ${other_failed:-0}))
passed=$((tests - failures))
[ "$failed" -eq 0 ] || status=1
echo "$passed passed, $failed failed"
exit $status
