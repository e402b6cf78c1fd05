#!/usr/bin/python3
"""rostest: goals on /move_base_simple/goal (planner_goals.test, short_crossing.yaml). A goal sent
mid-run replaces the old one; a goal in a block or outside the arena fails with a reason and a
stopped robot; a goal with NaN is ignored; the planner keeps running and takes the next goal."""
import math
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped

from ros_test_helpers import GroundTruth, StatusWatcher, goal_pose, start_simulation


class Goals(unittest.TestCase):
    def setUp(self):
        self.truth = GroundTruth()
        self.goals = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=10)
        self.watcher = StatusWatcher()
        start_simulation(self.watcher)
        deadline = time.monotonic() + 30.0
        while self.goals.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)

    def send(self, x, y):
        self.goals.publish(goal_pose(x, y))

    def wait_state(self, state, goal=None, wall=60.0):
        def holds(s):
            at_goal = goal is None or (abs(s.goal.x - goal[0]) < 1e-6 and
                                       abs(s.goal.y - goal[1]) < 1e-6)
            return s.state == state and at_goal
        return self.watcher.wait(holds, wall)

    def test_goals(self):
        first, second = (-4.5, 3.5), (4.5, -1.0)
        self.send(*first)
        self.assertTrue(self.wait_state("following", first), "the first goal was not taken")
        t0 = rospy.get_time()
        while rospy.get_time() < t0 + 1.0:  # a second of driving towards it
            time.sleep(0.01)
        self.send(*second)  # mid-run: replaces the first
        self.assertTrue(self.wait_state("reached", second, wall=120.0),
                        "the mid-run goal was not reached: %s" % self.watcher.latest.state)
        x, y = self.truth.position()
        self.assertLess(math.hypot(x - second[0], y - second[1]), 0.6)

        for bad in [(-1.5, -1.0), (20.0, 0.0)]:  # in block_1; outside the arena
            self.send(*bad)
            self.assertTrue(self.wait_state("failed", bad), "goal %s did not fail" % (bad,))
            self.assertNotEqual(self.watcher.latest.reason, "")
            t0 = rospy.get_time()
            while rospy.get_time() < t0 + 1.0:
                time.sleep(0.01)
            linear, angular = self.truth.speed()
            self.assertLess(linear, 0.05, "the robot did not stop")
            self.assertLess(angular, 0.05, "the robot did not stop")

        self.send(float("nan"), 0.0)  # ignored: still failed for the last goal
        time.sleep(0.5)
        self.assertEqual(self.watcher.latest.state, "failed")
        self.assertEqual(self.watcher.latest.goal.x, 20.0)

        third = (-4.5, -3.5)
        self.send(*third)
        self.assertTrue(self.wait_state("reached", third, wall=120.0),
                        "the planner did not take a goal after failing: %s (%s)"
                        % (self.watcher.latest.state, self.watcher.latest.reason))


if __name__ == "__main__":
    rospy.init_node("planner_goals_test")
    rostest.rosrun("rrt_replanner", "planner_goals", Goals, sys.argv)
