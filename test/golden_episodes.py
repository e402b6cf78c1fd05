#!/usr/bin/python3
"""Unit test (no master): the zero-latency episodes of test/golden_episodes.jsonl come out as
recorded. Zero latency makes an episode a pure function of its world, algorithm and seed, so any
change to the simulator, the perception, the planners or the supervisor that alters what the robot
does shows here as a changed episode. A change that alters episodes on purpose regenerates the
file in the same commit and says which episodes changed and why:

  test/golden_episodes.py --experiment build/ws/devel/lib/rrt_replanner/experiment --update

Compared per episode: reached_goal, collisions and replans exactly; sim_time_s, path_length and
min_clearance_m to 1e-6 (the JSON carries ten significant digits)."""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import unittest

import rosunit

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
GOLDEN = os.path.join(REPO, "test", "golden_episodes.jsonl")
WORLDS = ("report.yaml", "report_diagonal.yaml", "traffic.yaml", "short_crossing.yaml")
ALGORITHMS = ("drrt", "modified_rrt_star")
SEEDS = range(20)
EXACT = ("reached_goal", "collisions", "replans")
CLOSE = ("sim_time_s", "path_length", "min_clearance_m")
TOLERANCE = 1e-6
EXPERIMENT = None  # set from the command line


def run_episode(world, algorithm, seed):
    """The episode's summary as recorded in the golden file."""
    command = [EXPERIMENT, "episode", "--world", os.path.join(REPO, "worlds", world),
               "--algorithm", algorithm, "--seed", str(seed), "--latency", "zero"]
    output = subprocess.run(command, check=True, stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, universal_newlines=True).stdout
    summary = json.loads(output.strip().splitlines()[-1])
    row = {"world": world, "algorithm": algorithm, "seed": seed}
    row.update({key: summary[key] for key in EXACT + CLOSE})
    return row


def run_all(cases):
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        return list(pool.map(lambda case: run_episode(*case), cases))


def differences(golden, actual):
    """One line per field of actual that does not match golden."""
    lines = []
    for key in EXACT:
        if golden[key] != actual[key]:
            lines.append("%s: %r, recorded %r" % (key, actual[key], golden[key]))
    for key in CLOSE:
        if golden[key] is None or actual[key] is None:
            if golden[key] != actual[key]:
                lines.append("%s: %r, recorded %r" % (key, actual[key], golden[key]))
        elif abs(golden[key] - actual[key]) > TOLERANCE * max(1.0, abs(golden[key])):
            lines.append("%s: %.10g, recorded %.10g" % (key, actual[key], golden[key]))
    return lines


def golden_rows():
    with open(GOLDEN) as f:
        return [json.loads(line) for line in f if line.strip()]


class GoldenEpisodes(unittest.TestCase):
    def test_every_world_and_algorithm_is_recorded(self):
        recorded = {(row["world"], row["algorithm"], row["seed"]) for row in golden_rows()}
        wanted = {(w, a, s) for w in WORLDS for a in ALGORITHMS for s in SEEDS}
        self.assertEqual(sorted(wanted - recorded), [])

    def test_episodes_match_the_recording(self):
        rows = golden_rows()
        actual = run_all([(row["world"], row["algorithm"], row["seed"]) for row in rows])
        changed = []
        for golden, now in zip(rows, actual):
            for line in differences(golden, now):
                changed.append("%s %s seed %d: %s" % (golden["world"], golden["algorithm"],
                                                     golden["seed"], line))
        self.assertEqual(changed, [], "\n" + "\n".join(changed))


def main():
    global EXPERIMENT
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--experiment", required=True, help="the experiment executable")
    parser.add_argument("--update", action="store_true", help="rewrite the golden file")
    args, rest = parser.parse_known_args()
    EXPERIMENT = args.experiment
    if args.update:
        cases = [(w, a, s) for w in WORLDS for a in ALGORITHMS for s in SEEDS]
        with open(GOLDEN, "w") as f:
            for row in run_all(cases):
                f.write(json.dumps(row) + "\n")
        return
    sys.argv = [sys.argv[0]] + rest
    rosunit.unitrun("rrt_replanner", "golden_episodes", GoldenEpisodes)


if __name__ == "__main__":
    main()
