#!/usr/bin/python3
"""rostest: `experiment replay` on a bag that demo.sh --bag recorded (lockstep,
short_crossing.yaml): the replay, with the settings the bag carries, reproduces every command the
planner sent, from the first period on, and so does the replay of a robot in a namespace with
its frames prefixed, read with --namespace, and of each robot of a two-robot demo; a bag whose
config is of the version before it named the robot replays as before; a bag without the
planner's inputs is refused in one line. And a recording (record.sh) of the planner that
replay_bag.test starts, driven by action clients (a goal cancelled, one preempted by another
client's, one from move_base_simple/goal), replays every command and every goal's result."""
import hashlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from io import BytesIO

import rosbag
import rosgraph
import rospkg
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Clock

from move_base_client import DRIVE_WALL, Client, target
from ros_test_helpers import GroundTruth, StatusWatcher, goal_pose, start_simulation, wait_for
from rrt_replanner.msg import PlannerConfig

REPO = rospkg.RosPack().get_path("rrt_replanner")
DEMO = os.path.join(REPO, "launch_free_scripts", "demo.sh")
RECORD = os.path.join(REPO, "launch_free_scripts", "record.sh")
WORLD = os.path.join(REPO, "worlds", "short_crossing.yaml")
TWO_ROBOTS = os.path.join(REPO, "worlds", "two_robots.yaml")
# The fields PlannerConfig gained after its first version, last in the message.
NEWER_FIELDS = ("robot", "planner_patience")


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
        cls.two_bag = os.path.join(cls.folder, "two_robots.bag")
        two = subprocess.run(["bash", DEMO, "--world", TWO_ROBOTS, "--seed", "2", "--time-limit",
                              "60", "--speed", "4", "--bag", cls.two_bag],
                             capture_output=True, text=True, timeout=300)
        cls.two_err = two.stderr[-2000:]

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

    def test_each_robot_of_a_two_robot_demo_replays_as_itself(self):
        for robot in ("husky_1", "husky_2"):
            run = replay([self.two_bag, "--namespace", robot, "--compare"])
            self.assertEqual(run.returncode, 0, run.stderr + self.two_err)
            summary = json.loads(run.stdout.splitlines()[-1])
            self.assertEqual(summary["robot"], robot)
            self.assertGreater(summary["cycles_compared"], 100)
            self.assertEqual(summary["mismatches"], 0)
            self.assertEqual(summary["replans"], summary["recorded_replans"])
            self.assertEqual(summary["state"], "reached")
        # Driven as the other robot, the replay is another run.
        run = replay([self.two_bag, "--namespace", "husky_2", "--robot", "husky_1", "--compare"])
        self.assertEqual(run.returncode, 1, run.stderr)
        run = replay([self.two_bag, "--namespace", "husky_2", "--robot", "husky_9"])
        self.assertEqual(run.returncode, 2)
        self.assertIn("no robot 'husky_9'", run.stderr)

    def test_a_config_of_the_older_version_replays_as_before(self):
        bag = os.path.join(self.folder, "older_config.bag")
        with rosbag.Bag(self.bag) as original, rosbag.Bag(bag, "w") as older:
            for topic, msg, t in original.read_messages():
                if topic == "/planner/config":
                    older.write(topic, older_config(msg), t, raw=True)
                else:
                    older.write(topic, msg, t)
        self.assertEqual(genmsg_md5(PlannerConfig._full_text), PlannerConfig._md5sum)
        with rosbag.Bag(bag) as b:
            _, (_, _, md5sum, _, _), _ = next(b.read_messages("/planner/config", raw=True))
        self.assertNotEqual(md5sum, PlannerConfig._md5sum)
        run = replay([bag, "--compare"])
        self.assertEqual(run.returncode, 0, run.stderr)
        current = replay([self.bag, "--compare"])
        summary, expected = (json.loads(r.stdout.splitlines()[-1]) for r in (run, current))
        del summary["bag"], expected["bag"]
        self.assertEqual(summary, expected)
        self.assertEqual(summary["settings_from"], "/planner/config")
        self.assertEqual(summary["mismatches"], 0)
        self.assertGreater(summary["cycles_compared"], 100)

    def test_action_goals_cancels_and_preemptions_replay_every_command(self):
        bag = os.path.join(self.folder, "action.bag")
        recorder = subprocess.Popen(["bash", RECORD, bag], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            # Lockstep waits for every subscriber of the commands, the recorder's too.
            self.assertTrue(wait_for(lambda: recording("/move_base/feedback"), 60.0),
                            "the recorder did not subscribe")
            results = drive_the_action(self)
        finally:
            os.killpg(recorder.pid, signal.SIGINT)
            recorder.wait(60)
        self.assertEqual(results, [GoalStatus.PREEMPTED, GoalStatus.PREEMPTED,
                                   GoalStatus.SUCCEEDED, GoalStatus.SUCCEEDED])
        run = replay([bag, "--compare"])
        self.assertEqual(run.returncode, 0, run.stderr + recorder.stderr.read()[-2000:])
        lines = [json.loads(line) for line in run.stdout.splitlines()]
        summary = lines[-1]
        self.assertGreater(summary["cycles_compared"], 100)
        self.assertEqual(summary["mismatches"], 0)
        self.assertEqual(summary["missing_cycles"], 0)
        self.assertEqual(summary["recorded_goal_ends"], 4)
        self.assertEqual(summary["goal_ends_not_reproduced"], 0)
        goals = [line for line in lines if line["type"] == "goal"]
        self.assertEqual([g["source"] for g in goals],
                         ["action", "action", "action", "move_base_simple/goal"])
        self.assertTrue(all(g["taken"] and g["id"] for g in goals), goals)
        ends = [line["status"] for line in lines if line["type"] == "goal_end"]
        self.assertEqual(ends, ["preempted", "preempted", "succeeded", "succeeded"])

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


def older_config(msg):
    """`msg` as PlannerConfig's first version, without NEWER_FIELDS (a string and a float64, last
    in the message): a raw message for rosbag's write."""
    class Older:
        _type = PlannerConfig._type
        _full_text = "\n".join(line for line in PlannerConfig._full_text.splitlines()
                               if field_of(line)[1:] not in [[name] for name in NEWER_FIELDS])
        _md5sum = genmsg_md5(_full_text)

    buffer = BytesIO()
    msg.serialize(buffer)
    data = buffer.getvalue()
    tail = 4 + len(msg.robot.encode()) + 8
    return (Older._type, data[:len(data) - tail], Older._md5sum, None, Older)


def field_of(line):
    """[type, name] of a definition's field line, [] for a comment or a blank line."""
    return line.split("#")[0].split()[:2]


def genmsg_md5(definition):
    """The MD5 sum genmsg gives a message of primitive fields with this definition."""
    fields = [" ".join(field_of(line)) for line in definition.splitlines() if field_of(line)]
    return hashlib.md5("\n".join(fields).encode()).hexdigest()


def recording(topic):
    """Whether a recorder (a node named record...) subscribes to `topic`."""
    _, subscribers, _ = rosgraph.Master("/replay_bag").getSystemState()
    nodes = next((nodes for name, nodes in subscribers if name == topic), [])
    return any(node.startswith("/record") for node in nodes)


def drive_the_action(test):
    """Goals for the planner replay_bag.test starts, as a fleet manager would send them: one
    cancelled, one preempted by another client's, that one reached, then one from
    move_base_simple/goal reached. Their terminal states."""
    truth = GroundTruth()
    watcher = StatusWatcher()
    shortcut = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1)
    start_simulation(watcher)
    first, second = Client(), Client()
    test.assertTrue(wait_for(lambda: truth.latest is not None, 30.0), "no ground truth")
    moving = lambda client: client.state() == GoalStatus.ACTIVE and truth.speed()[0] > 0.3
    first.send(target(4.5, 3.5))
    test.assertTrue(wait_for(lambda: moving(first), DRIVE_WALL), "the robot did not set off")
    first.client.cancel_goal()
    results = [first.wait_done(30.0)]
    test.assertTrue(wait_for(lambda: truth.speed()[0] < 0.05, 30.0), "the robot did not stop")
    first.send(target(-4.5, 3.5))
    test.assertTrue(wait_for(lambda: moving(first), DRIVE_WALL), "the robot did not set off")
    second.send(target(-4.5, -3.5))
    results += [first.wait_done(30.0), second.wait_done()]
    test.assertTrue(wait_for(lambda: shortcut.get_num_connections() > 0, 30.0))
    shortcut.publish(goal_pose(-4.5, -1.0))
    reached = watcher.wait(lambda s: s.state == "reached" and abs(s.goal.y + 1.0) < 1e-6,
                           DRIVE_WALL)
    results.append(GoalStatus.SUCCEEDED if reached else None)
    time.sleep(1.0)  # for the last result to reach the recorder
    return results


if __name__ == "__main__":
    rospy.init_node("replay_bag")
    rostest.rosrun("rrt_replanner", "replay_bag", ReplayBag, sys.argv)
