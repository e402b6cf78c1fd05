#!/usr/bin/python3
"""rostest: rviz with rviz/rrt_replanner.rviz on a running demo, under Xvfb
(launch_free_scripts/rviz_screenshot.sh): it loads, keeps running, logs no error, and the screen
it draws is not blank."""
import os
import subprocess
import sys
import tempfile
import unittest

import rospkg
import rostest

REPO = rospkg.RosPack().get_path("rrt_replanner")
SCRIPT = os.path.join(REPO, "launch_free_scripts", "rviz_screenshot.sh")


class RvizLoads(unittest.TestCase):
    def test_rviz_loads_without_errors(self):
        shot = os.path.join(tempfile.mkdtemp(), "rviz.png")
        proc = subprocess.run(["bash", SCRIPT, shot, "--world",
                               os.path.join(REPO, "worlds", "report.yaml"), "--wait", "12"],
                              capture_output=True, text=True, timeout=180,
                              start_new_session=True)
        self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
        # Many colours: rviz drew the world, not an empty window.
        colours = subprocess.run(["identify", "-format", "%k", shot], capture_output=True,
                                 text=True).stdout
        self.assertGreater(int(colours or 0), 50, "the screenshot is (nearly) blank")


if __name__ == "__main__":
    rostest.rosrun("rrt_replanner", "rviz_loads", RvizLoads, sys.argv)
