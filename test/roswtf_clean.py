#!/usr/bin/python3
"""rostest: roswtf on the running closed loop (roswtf_clean.test, the demo's configuration).

roswtf prints a static summary (the installation) and an online one (the running graph), each
as "WARNING <text>" and "ERROR <text>" entries, a list's items on the lines below as " * item".
Fails on any error of the online checks, and on any warning there about our nodes, their topics
or their frames. An unconnected subscription is a name one node gets wrong (a topic nobody
publishes): every one fails but the goal inputs, which wait for a user. The static checks'
errors fail too but one: Debian's ROS has no ROS_ROOT, and roswtf's default for it,
/usr/share/ros, is no directory there (a fact of the installation, not of the loop). Other
warnings are printed, not failures."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest

from ros_test_helpers import StatusWatcher, start_simulation

COLOUR = re.compile(r"\x1b\[[0-9;]*m")
ENTRY = re.compile(r"^(WARNING|ERROR) (.*)$")
DEBIAN_ROS_ROOT = "ROS_ROOT [/usr/share/ros] does not point to a directory"
UNCONNECTED = "The following node subscriptions are unconnected:"
# What only a user sends: goals (rviz's 2D Nav Goal, an action client).
GOAL_INPUTS = re.compile(r"^/move_base_simple/goal$|^/move_base/")
# Our nodes, and the frames and topics they use, as roswtf would name them.
OURS = re.compile(r"/sim\b|/planner\b|/robot_state_publisher\b|\bmap\b|\bodom\b|\bbase_link\b|"
                  r"\blaser\b|/scan\b|/cmd_vel\b|/plan\b|/lockstep/|/clock\b|/tf(_static)?\b")


def findings(output):
    """{"static": [(kind, text)], "online": [(kind, text)]} from roswtf's output."""
    sections = {"static": [], "online": []}
    section, entry = None, None
    for line in COLOUR.sub("", output).splitlines():
        if line.startswith("Static checks summary"):
            section = "static"
        elif line.startswith("Online checks summary"):
            section = "online"
        match = ENTRY.match(line)
        if match and section:
            entry = [match.group(1), match.group(2)]
            sections[section].append(entry)
        elif entry and line.startswith(" "):
            entry[1] += "\n" + line
        else:
            entry = None
    return {name: [tuple(e) for e in entries] for name, entries in sections.items()}


def unconnected_topics(text):
    """The topics of an unconnected-subscriptions warning (" * /node:" then "   * /topic")."""
    return [line.split("* ", 1)[1] for line in text.splitlines() if line.startswith("   * ")]


class Roswtf(unittest.TestCase):
    def test_roswtf_finds_nothing_wrong_with_the_loop(self):
        watcher = StatusWatcher()
        start = start_simulation(watcher)
        # The loop runs: a plan made, the robot under way.
        status = watcher.wait(lambda s: s.header.stamp.to_sec() - start > 2.0 and s.state != "idle",
                              60.0)
        self.assertIsNotNone(status, "the loop did not start")
        # Outside any package: roswtf then checks the environment and the graph, not a package.
        run = subprocess.run(["roswtf"], cwd=tempfile.mkdtemp(), capture_output=True, text=True,
                             timeout=150, env=dict(os.environ))
        rospy.loginfo("roswtf:\n%s", COLOUR.sub("", run.stdout))
        self.assertIn("Online checks summary", run.stdout, run.stdout + run.stderr)
        found = findings(run.stdout)
        failures = [text for kind, text in found["static"]
                    if kind == "ERROR" and text != DEBIAN_ROS_ROOT]
        for kind, text in found["online"]:
            if kind == "WARNING" and text.startswith(UNCONNECTED):
                failures += [t for t in unconnected_topics(text) if not GOAL_INPUTS.match(t)]
            elif kind == "ERROR" or OURS.search(text):
                failures.append(text)
        self.assertEqual(failures, [], "roswtf:\n" + COLOUR.sub("", run.stdout))


if __name__ == "__main__":
    rospy.init_node("roswtf_clean_test")
    rostest.rosrun("rrt_replanner", "roswtf_clean", Roswtf, sys.argv)
