#!/usr/bin/python3
"""rostest: launch/husky.launch drives a robot that speaks husky_base's topics
(husky_remap.test). The planner waits for the map, takes it from `map`, listens and talks only
on the Husky's names, and reaches an action goal behind the world's block with no contact."""
import sys
import unittest

import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from nav_msgs.msg import OccupancyGrid

from move_base_client import Client, target
from rrt_replanner.msg import Collision
from ros_test_helpers import StatusWatcher, rasterised_map, start_simulation

GOAL = (4.5, -1.0)  # short_crossing.yaml's goal, behind block_1
HUSKY_IN = {"/odometry/filtered", "/front/scan", "/map"}
HUSKY_OUT = {"/husky_velocity_controller/cmd_vel"}
PLAIN = {"/odom", "/scan", "/cmd_vel"}


def planner_topics():
    """(subscribed, published) topic names of /planner, from the master."""
    publishers, subscribers, _ = rosgraph.Master("/husky_remap").getSystemState()
    subscribed = {topic for topic, nodes in subscribers if "/planner" in nodes}
    published = {topic for topic, nodes in publishers if "/planner" in nodes}
    return subscribed, published


class HuskyRemap(unittest.TestCase):
    def test_the_husky_names_a_map_and_an_action_goal(self):
        watcher = StatusWatcher()
        first = watcher.wait(lambda s: True, 60.0)
        self.assertIsNotNone(first, "planner_node published no status")
        self.assertEqual(first.state, "waiting_for_map")

        subscribed, published = planner_topics()
        self.assertTrue(HUSKY_IN <= subscribed, "planner subscribes %s" % sorted(subscribed))
        self.assertTrue(HUSKY_OUT <= published, "planner publishes %s" % sorted(published))
        self.assertFalse(PLAIN & (subscribed | published), "un-remapped names in use")

        maps = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        maps.publish(rasterised_map(rospy.get_param("~world")))
        self.assertIsNotNone(watcher.wait(lambda s: s.state != "waiting_for_map", 30.0),
                             "planner_node did not take the map")

        collisions = []
        rospy.Subscriber("collisions", Collision, collisions.append, queue_size=100)
        client = Client()
        start_simulation(watcher)
        client.send(target(*GOAL))
        self.assertEqual(client.wait_done(), GoalStatus.SUCCEEDED, client.text())
        self.assertEqual(collisions, [])


if __name__ == "__main__":
    rospy.init_node("husky_remap_test")
    rostest.rosrun("rrt_replanner", "husky_remap", HuskyRemap, sys.argv)
