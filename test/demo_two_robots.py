#!/usr/bin/python3
"""rostest: launch_free_scripts/demo.sh on worlds/two_robots.yaml, headless and in lockstep: one
planner_node per robot, each in its namespace and sensing the other only by its laser, reach
both goals with no contact; the monitor prints one JSON line per robot; and the run agrees with
`experiment episode --latency zero` on the same seed, robot by robot (the offline twin)."""
import json
import os
import subprocess
import unittest

import rospkg
import rostest

REPO = rospkg.RosPack().get_path("rrt_replanner")
DEMO = os.path.join(REPO, "launch_free_scripts", "demo.sh")
WORLD = os.path.join(REPO, "worlds", "two_robots.yaml")
SEED = "0"


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


class DemoTwoRobots(unittest.TestCase):
    def test_both_reach_their_goals_as_the_episode_does(self):
        demo = subprocess.run(["bash", DEMO, "--world", WORLD, "--algorithm", "drrt", "--seed",
                               SEED], capture_output=True, text=True, timeout=300)
        robots = json_lines(demo.stdout)
        self.assertEqual([r["robot"] for r in robots], ["husky_1", "husky_2"], demo.stderr[-2000:])
        self.assertEqual([r["namespace"] for r in robots], ["husky_1", "husky_2"])
        for robot in robots:
            self.assertTrue(robot["reached_goal"], robot)
            self.assertEqual(robot["collisions"], 0, robot)
        self.assertEqual(demo.returncode, 0, demo.stderr[-2000:])

        episode = subprocess.run(["rosrun", "rrt_replanner", "experiment", "episode", "--world",
                                  WORLD, "--algorithm", "drrt", "--seed", SEED, "--latency",
                                  "zero"], capture_output=True, text=True, timeout=300, check=True)
        for ros, offline in zip(robots, json_lines(episode.stdout)):
            self.assertEqual(ros["robot"], offline["robot"])
            self.assertEqual(ros["reached_goal"], offline["reached_goal"], ros["robot"])
            self.assertEqual(ros["replans"], offline["replans"], ros["robot"])
            self.assertAlmostEqual(ros["sim_time_s"], offline["sim_time_s"], places=6)
            self.assertAlmostEqual(ros["min_clearance_m"], offline["min_clearance_m"], places=6)


if __name__ == "__main__":
    rostest.rosrun("rrt_replanner", "demo_two_robots", DemoTwoRobots)
