#!/usr/bin/env bash
# Runs every test of rrt_replanner: sets up if needed, checks that every requirement is there
# (setup.sh --check), builds, runs all gtests and rostests (catkin_make run_tests), sums them
# with catkin_test_results, checks that the package also builds with colcon, and ends with one
# line "N passed, N failed" (test cases). Exits non-zero on any failure.
set -uo pipefail

REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
WS="${RRT_REPLANNER_WS:-$REPO/build/ws}"

bash "$REPO/launch_free_scripts/setup.sh" || { echo "0 passed, 1 failed"; exit 1; }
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
cd "$WS"
rm -rf "$WS/build/test_results"
echo "[test] catkin_make run_tests" >&2
# catkin_make run_tests only builds test targets; setup.sh above built everything else.
catkin_make run_tests -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$(nproc)" >"$WS/test.log" 2>&1 || {
  tail -n 60 "$WS/test.log" >&2
  echo "[test] catkin_make run_tests failed (full log: $WS/test.log)" >&2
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

# The package must also build with colcon (ROS 1 support from Debian): compile check only.
echo "[test] colcon build (compile check)" >&2
COLCON="$REPO/build/colcon"
if ! (cd "$REPO" && colcon --log-base "$COLCON/log" build --base-paths "$REPO" \
  --build-base "$COLCON/build" --install-base "$COLCON/install" \
  --cmake-args -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$COLCON.log" 2>&1); then
  tail -n 40 "$COLCON.log" >&2
  echo "[test] colcon build failed (full log: $COLCON.log)" >&2
  status=1
  colcon_failed=1
fi

failed=$((failures + ${colcon_failed:-0}))
passed=$((tests - failures))
[ "$failed" -eq 0 ] || status=1
echo "$passed passed, $failed failed"
exit $status
