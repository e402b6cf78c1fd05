"""Shared by the rostests of planner_node's move_base action: a SimpleActionClient that keeps its
goal's feedback, and goals for it."""
import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionFeedback, MoveBaseActionResult
from move_base_msgs.msg import MoveBaseGoal

from ros_test_helpers import goal_pose, wait_for

ACTION = "move_base"  # relative: a test in a robot's namespace drives that robot
DRIVE_WALL = 120.0  # s of wall time for one goal (about 15 s of sim time)


def target(x, y, frame="map"):
    return MoveBaseGoal(target_pose=goal_pose(x, y, frame))


class Client:
    """A SimpleActionClient on the action, with the feedback of its current goal.

    The feedback is read from the action's feedback topic itself: the client's own feedback
    callback stops at the result, which travels on another connection and can overtake the
    last feedback messages when the test runs behind the simulation."""

    def __init__(self):
        self.client = actionlib.SimpleActionClient(ACTION, MoveBaseAction)
        self._goal_id = None
        self._feedback = []  # MoveBaseActionFeedback of every goal, as they come
        self._results = []   # MoveBaseActionResult of every goal
        rospy.Subscriber(ACTION + "/feedback", MoveBaseActionFeedback, self._feedback.append,
                         queue_size=10000)
        rospy.Subscriber(ACTION + "/result", MoveBaseActionResult, self._results.append,
                         queue_size=100)
        ready = wait_for(lambda: self.client.wait_for_server(rospy.Duration(0.2)), 60.0)
        if not ready:
            raise AssertionError("no %s action server in 60 s" % ACTION)

    def send(self, goal):
        self.client.send_goal(goal)
        self._goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id

    @property
    def feedback(self):
        """The robot's poses the server sent as feedback for the current goal."""
        return [f.feedback.base_position for f in list(self._feedback)
                if f.status.goal_id.id == self._goal_id]

    def wait_feedback_complete(self, wall_seconds=10.0):
        """Waits until the feedback sent before the goal's result is in (the last within one
        control period of the result's stamp); False after wall_seconds."""
        def complete():
            results = [r for r in list(self._results) if r.status.goal_id.id == self._goal_id]
            feedback = self.feedback
            return bool(results and feedback) and (
                feedback[-1].header.stamp.to_sec() >= results[-1].header.stamp.to_sec() - 0.051)
        return wait_for(complete, wall_seconds)

    def result_stamp(self):
        """When the server gave the current goal its result (its clock), or None."""
        results = [r for r in list(self._results) if r.status.goal_id.id == self._goal_id]
        return results[-1].header.stamp.to_sec() if results else None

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
