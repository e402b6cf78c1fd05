#!/usr/bin/python3
"""rostest: planner_node's ~planner_patience (move_base_patience.test: walled_goal.yaml, patience
2 s). A goal behind a door too narrow for the robot with its margin, which no search reaches and
none proves unreachable, aborts once its searches have failed for the patience, with the reason;
the robot stands still and the planner's status says failed. A goal it can reach still succeeds."""
import sys
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from move_base_client import DRIVE_WALL, Client, target
from ros_test_helpers import GroundTruth, StatusWatcher, start_simulation, wait_for

PATIENCE = 2.0  # s: the test's ~planner_patience


class Patience(unittest.TestCase):
    def test_a_goal_no_search_reaches_aborts_after_the_patience(self):
        truth = GroundTruth()
        watcher = StatusWatcher()
        start_simulation(watcher)
        client = Client()
        self.assertTrue(wait_for(lambda: truth.latest is not None, 30.0), "no ground truth")

        client.send(target(4.2, 0.0))  # in the room
        self.assertEqual(client.wait_done(DRIVE_WALL), GoalStatus.ABORTED, client.text())
        # Timed by the server's clock, from its first feedback on the goal (the cycle it took the
        # goal up) to its result: the test's own clock runs behind a simulation many times
        # faster than real time by however long this process waits for the CPU.
        self.assertTrue(client.wait_feedback_complete(), "no feedback or result for the goal")
        waited = client.result_stamp() - client.feedback[0].header.stamp.to_sec()
        self.assertGreater(waited, PATIENCE - 0.1, "aborted before the patience ran out")
        self.assertLess(waited, PATIENCE + 2.0, "aborted long after the patience ran out")
        self.assertIn("planner_patience", client.text())
        self.assertIn("no_solution_yet", client.text())
        status = watcher.wait(lambda s: s.state == "failed", 10.0)
        self.assertIsNotNone(status, "planner/status is %s, not failed" % watcher.latest.state)
        self.assertTrue(wait_for(lambda: truth.speed()[0] < 0.05 and truth.speed()[1] < 0.05,
                                 10.0), "the robot did not stand still")

        client.send(target(-2.0, 0.0))  # in the open
        self.assertEqual(client.wait_done(DRIVE_WALL), GoalStatus.SUCCEEDED, client.text())


if __name__ == "__main__":
    rospy.init_node("move_base_patience_test")
    rostest.rosrun("rrt_replanner", "move_base_patience", Patience, sys.argv)
