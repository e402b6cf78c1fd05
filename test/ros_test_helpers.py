"""Shared by the Python rostests: start a paused lockstep simulation once planner_node is up,
wait for planner states, follow the simulator's ground truth, and write goals. Names are
relative: a test in a robot's namespace (<group ns="...">) watches that robot."""
import math
import os
import subprocess
import tempfile
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from std_srvs.srv import SetBool

from rrt_replanner.msg import PlanningStatus


class StatusWatcher:
    """Every planner/status, the latest, and a wait for the first that meets a condition."""

    def __init__(self):
        self.latest = None
        self._history = []
        self._lock = threading.Lock()
        rospy.Subscriber("planner/status", PlanningStatus, self._on_status, queue_size=100)

    def _on_status(self, msg):
        with self._lock:
            self._history.append(msg)
            self.latest = msg

    def wait(self, condition, wall_seconds):
        """The first status, from the latest one at the call on, for which condition(status)
        holds (the planner goes on publishing: at ten times real time a status noticed 10 ms of
        wall time late is 0.1 s of sim time late); None after wall_seconds."""
        deadline = time.monotonic() + wall_seconds
        with self._lock:
            index = max(0, len(self._history) - 1)
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self._lock:
                pending = self._history[index:]
            for status in pending:
                if condition(status):
                    return status
            index += len(pending)
            time.sleep(0.01)
        return None


class GroundTruth:
    """The latest ground_truth/odom of sim_node: where the robot really is, how fast it goes."""

    def __init__(self):
        self.latest = None
        self.history = []  # (stamp s, linear m/s, angular rad/s) of every message, as they come
        rospy.Subscriber("ground_truth/odom", Odometry, self._on_truth, queue_size=1000)

    def _on_truth(self, msg):
        self.latest = msg
        self.history.append((msg.header.stamp.to_sec(),) + self._speed_of(msg))

    def first_stopped_after(self, stamp, limit):
        """The stamp of the first message at or after `stamp` whose speeds are both below
        `limit`, or None: when the robot stopped, in the simulation's own time, however far the
        test's process runs behind the simulation."""
        return next((t for t, linear, angular in list(self.history)
                     if t >= stamp and linear < limit and angular < limit), None)

    def position(self):
        p = self.latest.pose.pose.position
        return p.x, p.y

    def speed(self):
        """(linear m/s, angular rad/s), both >= 0."""
        return self._speed_of(self.latest)

    @staticmethod
    def _speed_of(msg):
        twist = msg.twist.twist
        return math.hypot(twist.linear.x, twist.linear.y), abs(twist.angular.z)


def goal_pose(x, y, frame="map"):
    """A goal at (x, y) in `frame`, stamped now."""
    msg = PoseStamped()
    msg.header.frame_id = frame
    msg.header.stamp = rospy.Time.now()
    msg.pose.position.x = x
    msg.pose.position.y = y
    msg.pose.orientation.w = 1.0
    return msg


def wait_for(condition, wall_seconds):
    """Polls condition() until it holds (True) or wall_seconds of wall time passed (False)."""
    deadline = time.monotonic() + wall_seconds
    while not rospy.is_shutdown():
        if condition():
            return True
        if time.monotonic() > deadline:
            return False
        time.sleep(0.005)
    return False


def paused_clock(wall_seconds):
    """The paused simulation's clock, where the run starts."""
    deadline = time.monotonic() + wall_seconds
    while rospy.get_time() == 0.0 and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.005)
    if rospy.get_time() == 0.0:
        raise AssertionError("no /clock from sim_node in %.0f s" % wall_seconds)
    return rospy.get_time()


def read_map(yaml_file):
    """The map `experiment map` wrote, as map_server publishes it (map_saver's PGM: 0 occupied,
    254 free, 205 unknown)."""
    with open(yaml_file) as stream:
        meta = dict(line.split(": ", 1) for line in stream.read().splitlines() if ": " in line)
    with open(os.path.join(os.path.dirname(yaml_file), meta["image"]), "rb") as stream:
        magic, width, height, _, pixels = stream.read().split(maxsplit=4)
    assert magic == b"P5"
    width, height = int(width), int(height)
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.resolution = float(meta["resolution"])
    grid.info.width, grid.info.height = width, height
    origin = [float(v) for v in meta["origin"].strip("[]").split(",")]
    grid.info.origin.position.x, grid.info.origin.position.y = origin[0], origin[1]
    grid.info.origin.orientation.w = 1.0
    value = {0: 100, 254: 0}
    grid.data = [value.get(pixels[(height - 1 - row) * width + column], -1)
                 for row in range(height) for column in range(width)]
    return grid


def rasterised_map(world_file):
    """The static part of world_file as an OccupancyGrid, through `experiment map`."""
    out = os.path.join(tempfile.mkdtemp(), "map.yaml")
    subprocess.run(["rosrun", "rrt_replanner", "experiment", "map", "--world", world_file,
                    "--out", out], check=True, stdout=subprocess.PIPE)
    return read_map(out)


def start_simulation(watcher, wall_seconds=60.0):
    """Waits for planner_node's first status, then unpauses sim_node; returns the sim time the
    run started at."""
    if not watcher.wait(lambda s: True, wall_seconds):
        raise AssertionError("planner_node published no %s in %.0f s"
                             % (rospy.resolve_name("planner/status"), wall_seconds))
    rospy.wait_for_service("sim/pause", wall_seconds)
    start = paused_clock(wall_seconds)
    rospy.ServiceProxy("sim/pause", SetBool)(False)
    return start
