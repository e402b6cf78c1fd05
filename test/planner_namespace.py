#!/usr/bin/python3
"""rostest: sim_node and planner_node in a robot's namespace with a frame prefix
(planner_namespace.test): the robot reaches its goal with no contact; its topics are in the
namespace and none in the root; odometry, scans and tf carry the prefixed frames (REP 105:
map -> PREFIXodom -> PREFIXbase_link -> PREFIXlaser); the planner's own topics are private."""
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from rrt_replanner.msg import Collision
from ros_test_helpers import StatusWatcher, start_simulation

ROBOT_TOPICS = ["odom", "scan", "cmd_vel", "plan", "joint_states", "ground_truth/odom",
                "ground_truth/clearance", "collisions", "lockstep/period", "lockstep/cmd_vel",
                "planner/status", "planner/tree", "planner/config"]


class TfEdges:
    """Every parent -> child edge seen on /tf and /tf_static."""

    def __init__(self):
        self.edges = set()
        self._lock = threading.Lock()
        for topic in ("/tf", "/tf_static"):
            rospy.Subscriber(topic, TFMessage, self._on_tf, queue_size=100)

    def _on_tf(self, msg):
        with self._lock:
            self.edges.update((t.header.frame_id, t.child_frame_id) for t in msg.transforms)

    def seen(self):
        with self._lock:
            return set(self.edges)


class Namespace(unittest.TestCase):
    def test_the_robot_runs_in_its_namespace_with_its_frames(self):
        prefix = rospy.get_param("~frame_prefix")
        namespace = rospy.get_namespace()  # /husky_a/
        collisions = []
        rospy.Subscriber("collisions", Collision, collisions.append, queue_size=100)
        tf = TfEdges()
        watcher = StatusWatcher()
        start_simulation(watcher)
        odom = rospy.wait_for_message("odom", Odometry, timeout=30.0)
        scan = rospy.wait_for_message("scan", LaserScan, timeout=30.0)
        status = watcher.wait(lambda s: s.state in ("reached", "failed"),
                              rospy.get_param("~wall_limit", 150.0))
        self.assertIsNotNone(status, "neither reached nor failed; last state %s (%s)"
                             % (watcher.latest.state, watcher.latest.reason))
        self.assertEqual(status.state, "reached", status.reason)
        time.sleep(0.2)  # contact events of the last moments
        self.assertEqual([c.obstacle for c in collisions], [])

        self.assertEqual((odom.header.frame_id, odom.child_frame_id),
                         (prefix + "odom", prefix + "base_link"))
        self.assertEqual(scan.header.frame_id, prefix + "laser")
        self.assertEqual(status.header.frame_id, "map", "the global frame is never prefixed")
        edges = tf.seen()
        for edge in [("map", prefix + "odom"), (prefix + "odom", prefix + "base_link"),
                     (prefix + "base_link", prefix + "laser")]:
            self.assertIn(edge, edges)
        unprefixed = [e for e in edges if not e[1].startswith(prefix)]
        self.assertEqual(unprefixed, [], "every robot frame carries the prefix")

        published = {name for name, _ in rosgraph.Master("/test").getPublishedTopics("")}
        for topic in ROBOT_TOPICS:
            self.assertIn(namespace + topic, published)
            self.assertNotIn("/" + topic, published, "left in the root namespace")
        self.assertIn("/clock", published)


if __name__ == "__main__":
    rospy.init_node("planner_namespace_test")
    rostest.rosrun("rrt_replanner", "planner_namespace", Namespace, sys.argv)
