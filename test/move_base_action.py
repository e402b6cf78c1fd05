#!/usr/bin/python3
"""rostest: planner_node's move_base action driven by actionlib's SimpleActionClient
(move_base_action.test: short_crossing.yaml, sim_node and planner_node in lockstep). A goal in the
robot's own frame is reached, its feedback approaching it; a goal cancelled mid-way stops the
robot within a second; bad goals abort with a reason that names the problem; a new goal, from
another client or from move_base_simple/goal, preempts the current one and is reached."""
import math
import sys
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped

from move_base_client import DRIVE_WALL, Client, target
from ros_test_helpers import GroundTruth, StatusWatcher, goal_pose, start_simulation, wait_for

TOLERANCE = 0.5     # m: planner_node's goal_tolerance
STOPPED = 0.05      # m/s and rad/s


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class MoveBaseActionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = GroundTruth()
        cls.simple_goal = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1)
        cls.watcher = StatusWatcher()
        start_simulation(cls.watcher)
        cls.first = Client()
        cls.second = Client()
        if not wait_for(lambda: cls.truth.latest is not None and
                        cls.simple_goal.get_num_connections() > 0, 30.0):
            raise AssertionError("no ground truth from sim_node, or no goal subscriber")

    def position(self):
        return self.truth.position()

    def moving(self):
        return self.truth.speed()[0] > 0.3

    def stopped(self):
        linear, angular = self.truth.speed()
        return linear < STOPPED and angular < STOPPED

    def time_to_rest(self, stamp):
        """Seconds of sim time from `stamp` until the ground truth shows the robot at rest."""
        self.assertTrue(wait_for(
            lambda: self.truth.first_stopped_after(stamp, STOPPED) is not None, 30.0),
            "the robot did not stop")
        return self.truth.first_stopped_after(stamp, STOPPED) - stamp

    def assert_status(self, state, goal=None):
        def holds(s):  # a goal from tf: as close as its transform's rounding
            return s.state == state and (goal is None or math.hypot(s.goal.x - goal[0],
                                                                   s.goal.y - goal[1]) < 0.01)
        self.assertIsNotNone(self.watcher.wait(holds, 10.0),
                             "planner/status is %s, not %s" % (self.watcher.latest.state, state))

    def drive_until_moving(self, client, goal):
        client.send(target(*goal))
        self.assertTrue(wait_for(lambda: client.state() == GoalStatus.ACTIVE and self.moving(),
                                 DRIVE_WALL), "the robot did not set off for %s" % (goal,))

    def test_1_reaches_a_goal_given_in_the_robot_frame(self):
        # 9 m straight ahead of base_link: past block_1 and across the other Husky's loop.
        x, y = self.position()
        q = self.truth.latest.pose.pose.orientation
        yaw = yaw_of(q)
        goal = (x + 9.0 * math.cos(yaw), y + 9.0 * math.sin(yaw))
        self.first.send(target(9.0, 0.0, "base_link"))
        self.assertEqual(self.first.wait_done(), GoalStatus.SUCCEEDED, self.first.text())
        self.assertLess(math.hypot(self.position()[0] - goal[0], self.position()[1] - goal[1]),
                        TOLERANCE + 0.1)
        self.assert_status("reached", goal)
        # Feedback: the robot's pose in the map frame, from its start up to the goal.
        self.assertTrue(self.first.wait_feedback_complete(), "the last feedback did not come")
        feedback = self.first.feedback
        self.assertGreater(len(feedback), 50)
        self.assertTrue(all(f.header.frame_id == "map" for f in feedback))
        distances = [math.hypot(f.pose.position.x - goal[0], f.pose.position.y - goal[1])
                     for f in feedback]
        self.assertGreater(distances[0], 8.0)
        self.assertLess(distances[-1], TOLERANCE + 0.2)
        last = feedback[-1].pose.position  # where the robot stopped, as the simulator has it
        self.assertLess(math.hypot(last.x - self.position()[0], last.y - self.position()[1]), 0.1)
        stamps = [f.header.stamp.to_sec() for f in feedback]
        self.assertEqual(stamps, sorted(stamps))
        # One every control cycle (20 Hz), each a step on from the last: the feedback follows the
        # robot from 9 m away to the goal (its detours and waits for the other Husky included).
        self.assertGreater(len(feedback), 0.9 * 20.0 * (stamps[-1] - stamps[0]))
        for a, b in zip(feedback, feedback[1:]):
            step = math.hypot(b.pose.position.x - a.pose.position.x,
                              b.pose.position.y - a.pose.position.y)
            self.assertLess(step, 0.25, "the feedback jumped at %.2f s" % b.header.stamp.to_sec())
        half = len(distances) // 2
        self.assertLess(sum(distances[half:]) / (len(distances) - half),
                        sum(distances[:half]) / half, "no closer in the second half")

    def test_2_cancel_stops_the_robot_within_a_second(self):
        # Timed by the simulation's clock: from the server's preempted result (stamped when the
        # cancel reached planner_node) to the first ground truth at rest. The simulation runs
        # many times faster than real time, so the test's own clock, read after polling, would
        # add however long this process waited for the CPU.
        self.drive_until_moving(self.first, (-4.5, 3.5))
        self.first.client.cancel_goal()
        self.assertEqual(self.first.wait_done(10.0), GoalStatus.PREEMPTED, self.first.text())
        self.assertTrue(wait_for(lambda: self.first.result_stamp() is not None, 10.0),
                        "no result for the cancelled goal")
        stopping = self.time_to_rest(self.first.result_stamp())
        rospy.loginfo("stopped %.2f s of sim time after the cancel", stopping)
        self.assertLess(stopping, 1.0, "stopped later than 1 s after the cancel")
        self.assertTrue(wait_for(self.stopped, 30.0), "the robot did not stay stopped")
        self.assert_status("idle")
        self.assertFalse(self.watcher.latest.has_goal)
        # And it stays stopped: a second of sim time later it has not moved.
        x, y = self.position()
        resumed = rospy.get_time()
        self.assertTrue(wait_for(lambda: rospy.get_time() > resumed + 1.0, 30.0))
        self.assertLess(math.hypot(self.position()[0] - x, self.position()[1] - y), 0.02)

    def test_3_bad_goals_abort_with_the_reason(self):
        for goal, reason in [(target(-1.5, -1.0), "goal_in_collision"),  # in block_1
                             (target(20.0, 0.0), "out_of_bounds"),
                             (target(float("nan"), 0.0), "non-finite"),
                             (target(1.0, 1.0, "nowhere"), "'nowhere'")]:
            self.first.send(goal)
            self.assertEqual(self.first.wait_done(30.0), GoalStatus.ABORTED, reason)
            self.assertIn(reason, self.first.text())
        # Nothing drives the robot once they are refused. It may be moving as they come in: a
        # goal taken up before it is refused lets the robot step out of a Husky's way first.
        self.assertTrue(wait_for(lambda: self.first.result_stamp() is not None, 10.0))
        self.assertLess(self.time_to_rest(self.first.result_stamp()), 1.0)

    def test_4_new_goals_preempt_the_current_one(self):
        # From another client: the first goal is preempted, the second reached.
        self.drive_until_moving(self.first, (4.5, 3.5))
        second = (-4.5, -3.5)
        self.second.send(target(*second))
        self.assertEqual(self.first.wait_done(10.0), GoalStatus.PREEMPTED, self.first.text())
        self.assertEqual(self.second.wait_done(), GoalStatus.SUCCEEDED, self.second.text())
        self.assert_status("reached", second)
        # From move_base_simple/goal: the same.
        self.drive_until_moving(self.first, (4.5, 3.5))
        shortcut = (-4.5, -1.0)
        self.simple_goal.publish(goal_pose(*shortcut))
        self.assertEqual(self.first.wait_done(10.0), GoalStatus.PREEMPTED, self.first.text())
        self.assertIsNotNone(self.watcher.wait(lambda s: s.state == "reached" and math.hypot(
            s.goal.x - shortcut[0], s.goal.y - shortcut[1]) < 1e-6, DRIVE_WALL),
            "the goal from move_base_simple/goal was not reached")


if __name__ == "__main__":
    rospy.init_node("move_base_action_test")
    rostest.rosrun("rrt_replanner", "move_base_action", MoveBaseActionTest, sys.argv)
