#!/usr/bin/env bash
# rviz with the package's config (rviz/rrt_replanner.rviz) on a running demo, on a virtual
# screen (Xvfb, software GL): waits SECONDS of wall time, saves the screen to OUT.png, checks that
# rviz is still running and logged no error, and stops everything. Exit status 0 when rviz loaded
# cleanly; its log is printed otherwise. The README's screenshot is made with it.
#   launch_free_scripts/rviz_screenshot.sh OUT.png [--world FILE] [--algorithm A] [--wait SECONDS]
set -euo pipefail
REPO="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/.." && pwd)"
case "${1:-}" in
  ""|-h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
esac
OUT="$(realpath -m "$1")"
shift
WORLD="$REPO/worlds/report.yaml"
ALGORITHM=drrt
WAIT=20
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --algorithm) ALGORITHM="$2"; shift 2 ;;
    --wait) WAIT="$2"; shift 2 ;;
    *) echo "rviz_screenshot.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
# shellcheck source=ros_lib.sh
source "$REPO/launch_free_scripts/ros_lib.sh"
rrt_script rviz_screenshot

# A free display number: no X socket and no lock file for it.
DISPLAY_NUMBER=90
while [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ] || [ -e "/tmp/.X$DISPLAY_NUMBER-lock" ]; do
  DISPLAY_NUMBER=$((DISPLAY_NUMBER + 1))
done
Xvfb ":$DISPLAY_NUMBER" -screen 0 1200x900x24 -nolisten tcp >"$RRT_LOG_DIR/xvfb.log" 2>&1 &
rrt_started $! "$RRT_LOG_DIR/xvfb.log"
export DISPLAY=":$DISPLAY_NUMBER" LIBGL_ALWAYS_SOFTWARE=1
for _ in $(seq 1 50); do [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ] && break; sleep 0.1; done

# The demo at real time; its logs (rviz's among them) in a folder of ours.
DEMO_LOGS="$RRT_LOG_DIR/demo"
mkdir -p "$DEMO_LOGS"
RRT_LOG_DIR="$DEMO_LOGS" bash "$REPO/launch_free_scripts/demo.sh" --world "$WORLD" \
  --algorithm "$ALGORITHM" --rviz --time-limit 600 >"$DEMO_LOGS/demo.out" 2>"$DEMO_LOGS/demo.err" &
rrt_started $! "$DEMO_LOGS/demo.err"
# A demo or Xvfb that ends before the screenshot ends this script at once, with its reason.
sleep "$WAIT" &
rrt_started $!
rrt_wait $!
import -window root "$OUT"
rrt_say "screenshot: $OUT"

status=0
RVIZ_LOG="$DEMO_LOGS/rviz.log"
if ! pgrep -f "rviz -d $REPO/rviz/rrt_replanner.rviz" >/dev/null; then
  rrt_say "rviz is not running"
  status=1
fi
if [ ! -f "$RVIZ_LOG" ] || grep -E "\[ERROR\]|\[FATAL\]" "$RVIZ_LOG" >&2; then
  rrt_say "rviz logged errors (or left no log): $RVIZ_LOG"
  status=1
fi
[ "$status" -eq 0 ] || { tail -n 30 "$RVIZ_LOG" "$DEMO_LOGS/demo.err" >&2 || true; }
exit "$status"  # cleanup stops the demo, which stops what it started
