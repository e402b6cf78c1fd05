"""Shared by the rostests of planner_node's move_base action: a SimpleActionClient that keeps its
goal's feedback, and goals for it."""
import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from ros_test_helpers import goal_pose, wait_for

ACTION = "move_base"  # relative: a test in a robot's namespace drives that robot
DRIVE_WALL = 120.0  # s of wall time for one goal (about 15 s of sim time)


def target(x, y, frame="map"):
    return MoveBaseGoal(target_pose=goal_pose(x, y, frame))


class Client:
    """A SimpleActionClient on the action, with the feedback of its current goal."""

    def __init__(self):
        self.client = actionlib.SimpleActionClient(ACTION, MoveBaseAction)
        self.feedback = []
        ready = wait_for(lambda: self.client.wait_for_server(rospy.Duration(0.2)), 60.0)
        if not ready:
            raise AssertionError("no %s action server in 60 s" % ACTION)

    def send(self, goal):
        self.feedback = []
        self.client.send_goal(goal, feedback_cb=lambda f: self.feedback.append(f.base_position))

    def state(self):
        return self.client.get_state()

    def wait_done(self, wall_seconds=DRIVE_WALL):
        """The goal's terminal state (None if still pending or active after wall_seconds)."""
        terminal = (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.PREEMPTED,
                    GoalStatus.REJECTED, GoalStatus.RECALLED, GoalStatus.LOST)
        if wait_for(lambda: self.state() in terminal, wall_seconds):
            return self.state()
        return None

    def text(self):
        return self.client.get_goal_status_text()
