#!/usr/bin/python3
"""Watches one closed-loop run over ROS and sums it up like `experiment episode`.

Waits until planner_node and robot_state_publisher are up, unpauses sim_node (so the run starts at
the same sim time for every machine and process start-up order), prints progress on stderr (sim
time, distance to the goal, state, replans), and when the planner reports `reached` or `failed`,
or the time limit passes, prints one JSON line on stdout and exits: 0 when the goal was reached
with no message on collisions, 1 otherwise, 2 when the nodes never came up.
Its topics and services are the robot's (relative names: run it in the robot's namespace, as
demo.launch does, or with ROS_NAMESPACE): planner/status, collisions, ground_truth/odom,
ground_truth/clearance, sim/pause.
With --robot NAME=NAMESPACE (once per robot of a world of several) it follows each robot's topics
in NAMESPACE (within its own), waits for every planner, ends when every robot has reached its goal
or failed, and prints one JSON line per robot, its "robot" and "namespace" first, as `experiment
episode` does: each robot's time is when it ended, its other figures cover the whole run. The exit
status is 0 when every robot reached its goal and none had a collision.

    monitor.py [--time-limit SIM_SECONDS] [--wall-limit SECONDS] [--progress SIM_SECONDS] [--bag]
               [--robot NAME=NAMESPACE ...]
"""
import argparse
import json
import math
import sys
import time

import rospy
import rosgraph
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool

from rrt_replanner.msg import Clearance, Collision, PlanningStatus

NEAR = 0.3  # m: the time closer than this to an obstacle is time_within_0.3m_s (clearance_stats.h)


def quantile(values, p):
    """Linear interpolation between order statistics (experiment's statistics.cpp)."""
    if not values:
        return float("nan")
    v = sorted(values)
    h = (len(v) - 1) * p
    lo = math.floor(h)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (h - lo) * (v[hi] - v[lo])


class Monitor:
    """One robot's topics, below `prefix` ("" or "NAMESPACE/")."""

    def __init__(self, prefix=""):
        self.prefix = prefix
        self.status = None
        self.ended = None  # the first status that said reached or failed: when the run ended
        self.collisions = []
        self.replan_ms = []
        self.replans_seen = 0
        self.path_length = 0.0
        self.last_xy = None
        rospy.Subscriber(prefix + "planner/status", PlanningStatus, self.on_status, queue_size=100)
        rospy.Subscriber(prefix + "collisions", Collision, self.on_collision, queue_size=100)
        rospy.Subscriber(prefix + "ground_truth/odom", Odometry, self.on_truth, queue_size=100)
        self.clearances = []  # (stamp, distance, obstacle, period) samples
        rospy.Subscriber(prefix + "ground_truth/clearance", Clearance, self.on_clearance,
                         queue_size=1000)

    @staticmethod
    def paused_clock(wall_seconds):
        """The paused simulation's clock, where the run starts."""
        deadline = time.monotonic() + wall_seconds
        while rospy.get_time() == 0.0:
            if rospy.is_shutdown() or time.monotonic() > deadline:
                raise rospy.ROSException("no /clock from sim_node in %.0f s" % wall_seconds)
            time.sleep(0.005)
        return rospy.get_time()

    def on_status(self, msg):
        # Every replan's wall time, once: the status carries the latest, and its count.
        if msg.replans > self.replans_seen:
            self.replan_ms.append(msg.last_replan_ms)
            self.replans_seen = msg.replans
        if self.ended is None and msg.state in ("reached", "failed"):
            self.ended = msg
        self.status = msg

    def on_collision(self, msg):
        self.collisions.append(msg)
        rospy.logwarn("%scollision with %s at t = %.2f s", self.prefix, msg.obstacle,
                      msg.header.stamp.to_sec())

    def on_truth(self, msg):
        xy = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        if self.last_xy is not None:
            self.path_length += math.hypot(xy[0] - self.last_xy[0], xy[1] - self.last_xy[1])
        self.last_xy = xy

    def on_clearance(self, msg):
        self.clearances.append((msg.header.stamp.to_sec(), msg.distance, msg.obstacle, msg.period))

    def done(self):
        return self.status is not None and self.status.state in ("reached", "failed")

    def summary(self, start, end, wall_time):
        """The run's JSON fields for this robot: its own time, the figures of [start, end]."""
        s = self.status
        sim_time = (self.ended.header.stamp.to_sec() if self.ended is not None else end) - start
        return {
            "reached_goal": self.reached(),
            "collisions": len(self.collisions),
            **safety_margins(self.clearances, start, end),
            "sim_time_s": round(sim_time, 3),
            "wall_time_s": round(wall_time, 3),
            "real_time_factor": round(sim_time / wall_time, 2) if wall_time > 0 else None,
            "path_length": round(self.path_length, 3),
            "replans": s.replans if s is not None else 0,
            "first_plan_ms": s.first_plan_ms if s is not None else None,
            "replan_ms": {"median": finite(quantile(self.replan_ms, 0.5)),
                          "p99": finite(quantile(self.replan_ms, 0.99)),
                          "max": max(self.replan_ms) if self.replan_ms else None},
            "algorithm": s.algorithm if s is not None else None,
            "state": s.state if s is not None else None,
            "last_replan_reason": s.reason if s is not None else "",
        }

    def reached(self):
        return self.status is not None and self.status.state == "reached"


def safety_margins(samples, start, end):
    """The episode's clearance fields (ClearanceStats) from sim_node's samples in [start, end]."""
    run = [s for s in samples if start - 1e-6 <= s[0] <= end + 1e-6]
    nearest = min(run, key=lambda s: s[1], default=None)  # the first of equals, as in C++
    return {
        "min_clearance_m": finite(nearest[1]) if nearest else None,
        "min_clearance_obstacle": nearest[2] if nearest else "",
        "min_clearance_time_s": round(nearest[0] - start, 3) if nearest else None,
        # A count of samples times the period, as ClearanceStats::timeNear computes it.
        "time_within_0.3m_s": sum(s[1] < NEAR for s in run) * run[0][3] if run else 0.0,
    }


def finite(value):
    """NaN and infinities are not JSON: null, as experiment's JSON writer writes them."""
    return value if value is not None and math.isfinite(value) else None


def published(topic):
    """True when someone publishes `topic` (a relative name: the monitor's namespace's)."""
    topic = rospy.resolve_name(topic)
    try:
        topics = rosgraph.Master("/monitor").getPublishedTopics("")
    except Exception:  # the master is going away: not up
        return False
    return any(name == topic for name, _ in topics)


def recording(topic):
    """True when a rosbag recorder (a node named record*, in any namespace) subscribes to
    `topic`."""
    topic = rospy.resolve_name(topic)
    try:
        _, subscribers, _ = rosgraph.Master("/monitor").getSystemState()
    except Exception:
        return False
    return any(name == topic and any(n.rsplit("/", 1)[-1].startswith("record") for n in nodes)
               for name, nodes in subscribers)


def robot_argument(text):
    """NAME=NAMESPACE, as --robot takes it."""
    name, _, namespace = text.partition("=")
    if not name or not namespace:
        raise argparse.ArgumentTypeError("expected NAME=NAMESPACE, got '%s'" % text)
    return name, namespace


def wait_until_up(monitors, bag):
    """True once every planner publishes its status and the robots' fixed transforms are out (and
    rosbag records, with `bag`); False (after saying why) when that takes more than 60 s."""
    wall_begin = time.monotonic()
    while not (all(published(m.prefix + "planner/status") for m in monitors) and
               published("/tf_static") and
               (not bag or all(recording(m.prefix + "planner/status") for m in monitors))):
        if rospy.is_shutdown():
            return False  # stopped (Ctrl-C, or the script saw a node exit and said why)
        if time.monotonic() - wall_begin > 60.0:
            print("monitor: planner_node or robot_state_publisher (or rosbag) did not come up in 60 s",
                  file=sys.stderr)
            return False
        time.sleep(0.1)
    return True


def follow(monitors, start, args):
    """Until every robot's run has ended, or a limit passed; progress on stderr. Returns the sim
    time (ROS time) of the end."""
    wall_start = time.monotonic()
    next_progress = args.progress
    while not rospy.is_shutdown():
        elapsed = rospy.get_time() - start
        if all(m.done() for m in monitors):
            break
        if elapsed >= args.time_limit or time.monotonic() - wall_start > args.wall_limit:
            break
        if elapsed >= next_progress:
            next_progress += args.progress
            for m in monitors:
                s = m.status
                if s is not None:
                    print("[progress] t = %6.1f s  %s%-10s distance to goal %5.2f m  replans %d  "
                          "obstacles %d" % (elapsed, m.prefix, s.state, s.distance_to_goal,
                                            s.replans, s.tracked_obstacles), file=sys.stderr)
        time.sleep(0.02)
    ends = [m.ended.header.stamp.to_sec() for m in monitors if m.ended is not None]
    return max(ends) if len(ends) == len(monitors) else rospy.get_time()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=300.0, help="sim seconds (300)")
    parser.add_argument("--wall-limit", type=float, default=1800.0, help="wall seconds (1800)")
    parser.add_argument("--progress", type=float, default=5.0, help="sim seconds between lines")
    parser.add_argument("--bag", action="store_true", help="wait for rosbag record to subscribe")
    parser.add_argument("--robot", type=robot_argument, action="append", default=[],
                        metavar="NAME=NAMESPACE", help="one robot of several, in NAMESPACE")
    args = parser.parse_args(rospy.myargv()[1:])

    rospy.init_node("monitor", anonymous=True, disable_signals=False)
    monitors = [Monitor(namespace + "/") for _, namespace in args.robot] or [Monitor()]
    if not wait_until_up(monitors, args.bag):
        return 2
    try:
        rospy.wait_for_service("sim/pause", timeout=60.0)
        start = Monitor.paused_clock(60.0)
        rospy.ServiceProxy("sim/pause", SetBool)(False)
    except (rospy.ROSException, rospy.ServiceException) as error:
        print("monitor: cannot unpause sim_node: %s" % error, file=sys.stderr)
        return 2
    wall_start = time.monotonic()
    end = follow(monitors, start, args)
    wall_time = time.monotonic() - wall_start
    for i, monitor in enumerate(monitors):
        named = {"robot": args.robot[i][0], "namespace": args.robot[i][1]} if args.robot else {}
        print(json.dumps({**named, **monitor.summary(start, end, wall_time)}), flush=True)
    every_one = all(m.reached() and not m.collisions for m in monitors)
    return 0 if every_one else 1


if __name__ == "__main__":
    sys.exit(main())
