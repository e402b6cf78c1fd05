#!/usr/bin/python3
"""rostest: sim_node (lockstep, faster than real time) and planner_node drive the Husky to the
world's goal with no message on collisions (planner_closed_loop_*.test), in the namespace the test
runs in (planner_namespace.test: a robot's)."""
import sys
import time
import unittest

import rospy
import rostest

from rrt_replanner.msg import Collision
from ros_test_helpers import StatusWatcher, start_simulation


class ClosedLoop(unittest.TestCase):
    def test_reaches_the_goal_without_collision(self):
        collisions = []
        rospy.Subscriber("collisions", Collision, collisions.append, queue_size=100)
        watcher = StatusWatcher()
        start = start_simulation(watcher)
        wall_begin = time.monotonic()
        status = watcher.wait(lambda s: s.state in ("reached", "failed"),
                              rospy.get_param("~wall_limit", 150.0))
        last = watcher.latest
        self.assertIsNotNone(status, "neither reached nor failed; last state %s (%s)"
                             % (last.state, last.reason))
        self.assertEqual(status.state, "reached", status.reason)
        time.sleep(0.2)  # contact events of the last moments
        self.assertEqual([c.obstacle for c in collisions], [])
        # The report's world always makes it replan; each replan says what it came to.
        self.assertGreater(status.replans, 0)
        self.assertIn(status.last_replan_outcome, ("reused", "searched", "failed"))
        sim_time = status.header.stamp.to_sec() - start
        rospy.loginfo("%s reached the goal in %.1f s of sim time, %.1f s of wall time, %d replans",
                      status.algorithm, sim_time, time.monotonic() - wall_begin, status.replans)


if __name__ == "__main__":
    rospy.init_node("planner_closed_loop_test")
    rostest.rosrun("rrt_replanner", "planner_closed_loop", ClosedLoop, sys.argv)
