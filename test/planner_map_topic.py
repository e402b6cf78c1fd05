#!/usr/bin/python3
"""rostest: planner_node takes its static map from the `map` topic (planner_map_topic.test). It
waits for the map without planning; the test rasterises the simulated world with `experiment
map` and publishes it, latched, as map_server does; the robot then reaches a goal behind the
world's block with no message on collisions, its plan keeping clear of the block."""
import sys
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path

from rrt_replanner.msg import Collision
from ros_test_helpers import StatusWatcher, rasterised_map, start_simulation

BLOCK = (-2.0, -1.0, -2.0, 0.0)  # block_1 of short_crossing.yaml: min x, max x, min y, max y
GOAL = (4.5, -1.0)


class MapTopic(unittest.TestCase):
    def test_waits_for_the_map_then_plans_around_it(self):
        watcher = StatusWatcher()
        first = watcher.wait(lambda s: True, 60.0)
        self.assertIsNotNone(first, "planner_node published no status")
        self.assertEqual(first.state, "waiting_for_map")

        maps = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        maps.publish(rasterised_map(rospy.get_param("~world")))
        self.assertIsNotNone(watcher.wait(lambda s: s.state != "waiting_for_map", 30.0),
                             "planner_node did not take the map")

        collisions, plans = [], []
        rospy.Subscriber("collisions", Collision, collisions.append, queue_size=100)
        rospy.Subscriber("plan", Path, plans.append, queue_size=100)
        goals = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        start_simulation(watcher)
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.pose.position.x, goal.pose.position.y = GOAL
        goal.pose.orientation.w = 1.0
        goals.publish(goal)
        reached = watcher.wait(lambda s: s.state == "reached", 180.0)
        self.assertIsNotNone(reached, "not reached: %s" % watcher.latest.state)
        self.assertEqual(collisions, [])
        self.assertTrue(plans, "no plan on /plan")
        for plan in plans:
            for pose in plan.poses:
                p = pose.pose.position
                inside = BLOCK[0] <= p.x <= BLOCK[1] and BLOCK[2] <= p.y <= BLOCK[3]
                self.assertFalse(inside, "a plan through the block at (%.2f, %.2f)" % (p.x, p.y))


if __name__ == "__main__":
    rospy.init_node("planner_map_topic_test")
    rostest.rosrun("rrt_replanner", "planner_map_topic", MapTopic, sys.argv)
