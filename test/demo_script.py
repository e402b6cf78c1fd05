#!/usr/bin/python3
"""rostest: the README's main command, launch_free_scripts/demo.sh, on a short world, headless.
It prints one JSON summary, exits 0 at the goal, and leaves no process behind; a node that fails
at start-up ends it at once with status 2 and the node's reason; a Ctrl-C (SIGINT to its process
group, as a terminal sends it) mid-run leaves no process and a readable bag."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospkg
import rostest

REPO = rospkg.RosPack().get_path("rrt_replanner")
DEMO = os.path.join(REPO, "launch_free_scripts", "demo.sh")
WORLD = os.path.join(REPO, "worlds", "short_crossing.yaml")


def session_processes(sid):
    """PIDs of the processes still in session `sid`."""
    out = subprocess.run(["ps", "-eo", "pid=,sid="], capture_output=True, text=True).stdout
    return [int(p) for p, s in (line.split() for line in out.splitlines()) if int(s) == sid]


class DemoScript(unittest.TestCase):
    def run_demo(self, args):
        # A session of its own: every process the demo starts is in it, unless it escapes.
        return subprocess.Popen(["bash", DEMO, "--world", WORLD] + args, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)

    def assert_nothing_left(self, proc):
        deadline = time.monotonic() + 10.0
        while session_processes(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.2)
        self.assertEqual(session_processes(proc.pid), [], "processes left behind")

    def test_reaches_the_goal_and_cleans_up(self):
        proc = self.run_demo(["--seed", "1"])
        out, err = proc.communicate(timeout=240)
        summary = json.loads(out.strip().splitlines()[-1])
        self.assertTrue(summary["reached_goal"], err[-2000:])
        # The exit status is the summary's verdict. Whether the planner avoids every contact is
        # the closed-loop tests' business (planner_closed_loop_*.test, report.yaml).
        success = summary["reached_goal"] and summary["collisions"] == 0
        self.assertEqual(proc.returncode, 0 if success else 1, err[-2000:])
        self.assertEqual(summary["algorithm"], "drrt")
        self.assertGreater(summary["sim_time_s"], 5.0)
        # The safety margins, from sim_node's ground-truth clearance, as an episode reports them.
        self.assertGreaterEqual(summary["min_clearance_m"], 0.0)
        self.assertNotEqual(summary["min_clearance_obstacle"], "")
        self.assertGreaterEqual(summary["time_within_0.3m_s"], 0.0)
        self.assertLessEqual(summary["time_within_0.3m_s"], summary["sim_time_s"])
        self.assertIn("[progress]", err)
        self.assert_nothing_left(proc)

    def test_a_node_failing_at_start_up_ends_the_demo_at_once(self):
        begin = time.monotonic()
        proc = self.run_demo(["--algorithm", "foo"])
        _, err = proc.communicate(timeout=60)
        elapsed = time.monotonic() - begin
        self.assertEqual(proc.returncode, 2, err[-2000:])
        self.assertIn("planner_node exited: planner_node: unknown replanning algorithm 'foo'", err)
        # roscore's start-up and the cleanup take a few seconds, several times that on a loaded
        # machine; what must not happen is waiting for the monitor's 60 s time-out.
        self.assertLess(elapsed, 40.0, err[-2000:])
        self.assert_nothing_left(proc)

    def test_ctrl_c_leaves_no_process_and_a_readable_bag(self):
        bag = os.path.join(tempfile.mkdtemp(), "demo.bag")
        proc = self.run_demo(["--bag", bag, "--speed", "2"])
        deadline = time.monotonic() + 90.0
        while not os.path.exists(bag + ".active") and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(3.0)  # a few seconds of recording
        os.killpg(proc.pid, signal.SIGINT)
        proc.communicate(timeout=60)
        self.assert_nothing_left(proc)
        with rosbag.Bag(bag) as b:  # raises if the bag was not closed
            topics = b.get_type_and_topic_info().topics
        self.assertIn("/planner/status", topics)
        self.assertIn("/scan", topics)


if __name__ == "__main__":
    rostest.rosrun("rrt_replanner", "demo_script", DemoScript, sys.argv)
