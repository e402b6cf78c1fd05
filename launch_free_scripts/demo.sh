#!/usr/bin/env bash
# The README's main command. Until the planner node exists (issue 6) it sets up the package and
# shows the cores at work on the report's world (worlds/report.yaml, two moving Huskies): swept
# checks through `experiment check`, then whole closed-loop episodes (ODE simulator, laser
# perception, Dynamic RRT and Modified RRT* replanning, path following) through `experiment
# episode`. Each line on stdout is one JSON answer; what it is goes to stderr.
#   launch_free_scripts/demo.sh [--world FILE]
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WORLD="$REPO/worlds/report.yaml"
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done

# shellcheck source=env.sh
source "$REPO/launch_free_scripts/env.sh"

say() { echo "[demo] $*" >&2; }
say "world: $WORLD"
say "the straight line from the report's start to its goal (blocked by block_1):"
rosrun rrt_replanner experiment check --world "$WORLD" --from -12,12,0 --to 12,12,0
say "waiting 10 s at (0, 3) on husky_obs_1's path (it drives into the robot):"
rosrun rrt_replanner experiment check --world "$WORLD" --from 0,3,0 --to 0,3,0 --t0 0 --t1 10
say "a free 1 m edge near the start:"
rosrun rrt_replanner experiment check --world "$WORLD" --from -12,12,0 --to -11,12,0
say "a batch of 10000 random 1 m edges (summary line only):"
CASES="$REPO/build/demo_cases.json"
/usr/bin/python3 - "$CASES" <<'PY'
import json, math, random, sys
rng = random.Random(1)
cases = []
for _ in range(10000):
    x, y, yaw, d = rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi, math.pi)
    cases.append({"from": [x, y, yaw], "to": [x + math.cos(d), y + math.sin(d), d], "t0": rng.uniform(0, 60)})
json.dump({"cases": cases}, open(sys.argv[1], "w"))
PY
rosrun rrt_replanner experiment check --world "$WORLD" --cases "$CASES" | tail -n 1
say "closed-loop episodes: the simulated Husky drives to the goal among the two others,"
say "replanning with Dynamic RRT (repairs its goal-rooted tree), then with Modified RRT*"
rosrun rrt_replanner experiment episode --world "$WORLD" --seed 0 --latency zero --algorithm drrt
rosrun rrt_replanner experiment episode --world "$WORLD" --seed 0 --latency zero \
  --algorithm modified_rrt_star
