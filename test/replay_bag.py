#!/usr/bin/python3
"""rostest: `experiment replay` on a bag that demo.sh --bag recorded (lockstep,
short_crossing.yaml): the replay, with the settings the bag carries, reproduces every command the
planner sent, from the first period on, and so does the replay of a robot in a namespace with
its frames prefixed, read with --namespace; a bag without the planner's inputs is refused in one
line."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospkg
import rospy
import rostest
from rosgraph_msgs.msg import Clock

from rrt_replanner.msg import PlannerConfig

REPO = rospkg.RosPack().get_path("rrt_replanner")
DEMO = os.path.join(REPO, "launch_free_scripts", "demo.sh")
WORLD = os.path.join(REPO, "worlds", "short_crossing.yaml")


def replay(args):
    return subprocess.run(["rosrun", "rrt_replanner", "experiment", "replay"] + args,
                          capture_output=True, text=True, timeout=120)


class ReplayBag(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp()
        cls.bag = os.path.join(cls.folder, "demo.bag")
        # A short run: the goal is reached in about 15 s of sim time; the limit bounds a bad one.
        # The recorder is outside the lockstep loop, and its subscriptions queue 100 messages
        # each: at most 4 times real time (lockstep makes the run the same at any speed), a busy
        # machine does not make it drop any.
        demo = subprocess.run(["bash", DEMO, "--world", WORLD, "--seed", "1", "--time-limit", "30",
                               "--speed", "4", "--bag", cls.bag],
                              capture_output=True, text=True, timeout=240)
        cls.demo_err = demo.stderr[-2000:]
        cls.demo_summary = json.loads(demo.stdout.strip().splitlines()[-1])
        cls.robot_bag = os.path.join(cls.folder, "husky_a.bag")
        robot = subprocess.run(["bash", DEMO, "--world", WORLD, "--time-limit", "30", "--speed",
                                "4", "--namespace", "husky_a", "--frame-prefix", "husky_a/",
                                "--bag", cls.robot_bag], capture_output=True, text=True,
                               timeout=240)
        cls.robot_err = robot.stderr[-2000:]

    def test_the_replay_reproduces_every_recorded_command(self):
        run = replay([self.bag, "--compare"])
        self.assertEqual(run.returncode, 0, run.stderr + self.demo_err)
        lines = [json.loads(line) for line in run.stdout.splitlines()]
        summary = lines[-1]
        self.assertEqual(summary["type"], "summary")
        self.assertEqual(summary["settings_from"], "/planner/config")
        self.assertEqual((summary["algorithm"], summary["seed"], summary["lockstep"]),
                         ("drrt", 1, True))
        self.assertGreater(summary["cycles_compared"], 100)
        self.assertEqual(summary["mismatches"], 0)
        self.assertEqual(summary["missing_cycles"], 0)
        self.assertEqual(summary["max_abs_diff_linear"], 0.0)
        self.assertEqual(summary["max_abs_diff_angular"], 0.0)
        # Every command the recorder got, from the first period's on.
        self.assertEqual(summary["cycles_compared"] + summary["recorded_after_last_cycle"],
                         summary["recorded_commands"])
        cycles = [line for line in lines if line["type"] == "cycle"]
        self.assertEqual(cycles[0]["t"], 0.0)
        self.assertIsNotNone(cycles[0]["recorded_linear"])
        self.assertEqual(len(cycles), summary["cycles"])
        # The run as the planner reported it.
        self.assertEqual(summary["replans"], self.demo_summary["replans"])
        self.assertEqual(summary["replans"], summary["recorded_replans"])
        self.assertEqual(summary["state"], self.demo_summary["state"])
        replans = [line for line in lines if line["type"] == "replan"]
        self.assertEqual(len(replans), summary["replans"])
        self.assertTrue(all(line["reason"] for line in replans), replans)

    def test_a_robot_in_a_namespace_replays_with_its_namespace(self):
        with rosbag.Bag(self.robot_bag) as b:
            topics = b.get_type_and_topic_info().topics
        self.assertIn("/husky_a/planner/config", topics)
        self.assertNotIn("/odom", topics)
        run = replay([self.robot_bag, "--namespace", "husky_a", "--compare"])
        self.assertEqual(run.returncode, 0, run.stderr + self.robot_err)
        summary = json.loads(run.stdout.splitlines()[-1])
        self.assertGreater(summary["cycles_compared"], 100)
        self.assertEqual(summary["mismatches"], 0)
        self.assertEqual(summary["state"], "reached")
        # Read in the root namespace, the bag has none of the planner's topics.
        run = replay([self.robot_bag, "--compare"])
        self.assertEqual(run.returncode, 2)
        self.assertIn("--namespace", run.stderr)

    def test_flags_override_the_recorded_settings(self):
        run = replay([self.bag, "--seed", "7", "--iterations", "200"])
        self.assertEqual(run.returncode, 0, run.stderr)
        summary = json.loads(run.stdout.splitlines()[-1])
        self.assertEqual((summary["seed"], summary["iterations"]), (7, 200))
        self.assertGreater(summary["cycles_compared"], 100)

    def test_a_bag_without_the_planners_inputs_is_refused(self):
        bag = os.path.join(self.folder, "clock_only.bag")
        with rosbag.Bag(bag, "w") as b:
            b.write("/planner/config", PlannerConfig(world=WORLD, algorithm="drrt", iterations=1000,
                                                     step_length=1.0, search_radius=5.0,
                                                     goal_tolerance=0.5, margin=0.1, horizon=8.0,
                                                     max_linear=1.0, max_angular=1.5,
                                                     control_rate=20.0, lockstep=True),
                    rospy.Time(1))
            b.write("/clock", Clock(clock=rospy.Time(1)), rospy.Time(1))
        run = replay([bag, "--compare"])
        self.assertEqual(run.returncode, 2, run.stderr)
        self.assertEqual(run.stdout, "")
        self.assertEqual(len(run.stderr.splitlines()), 1, run.stderr)
        self.assertIn("has no messages on /tf_static, /tf, /odom, /scan, /lockstep/period",
                      run.stderr)


if __name__ == "__main__":
    rostest.rosrun("rrt_replanner", "replay_bag", ReplayBag, sys.argv)
