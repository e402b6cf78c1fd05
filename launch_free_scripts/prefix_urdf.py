#!/usr/bin/python3
"""Prints a URDF with PREFIX put before every link's name, as robot_state_publisher then names
the robot's tf frames (husky_a/base_link, husky_a/laser, ...): the robot_description of a robot
whose frames carry a prefix (sim.launch frame_prefix:=PREFIX), robot_state_publisher having no
tf_prefix. Joints keep their names: joint_states name them.

    prefix_urdf.py URDF PREFIX
"""
import sys
import xml.etree.ElementTree as ElementTree


def prefixed(root, prefix):
    """`root` (a <robot>) with `prefix` before each link's name and each joint's links."""
    for link in root.iter("link"):
        link.set("name", prefix + link.get("name"))
    for joint in root.iter("joint"):
        for end in ("parent", "child"):
            for element in joint.findall(end):
                element.set("link", prefix + element.get("link"))
    return root


def main():
    if len(sys.argv) != 3:
        print("usage: prefix_urdf.py URDF PREFIX", file=sys.stderr)
        return 2
    path, prefix = sys.argv[1], sys.argv[2]
    try:
        root = ElementTree.parse(path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        print("prefix_urdf.py: cannot read URDF '%s': %s" % (path, error), file=sys.stderr)
        return 2
    if root.tag != "robot" or any(link.get("name") is None for link in root.iter("link")):
        print("prefix_urdf.py: '%s' is not a URDF (a <robot> of named links)" % path,
              file=sys.stderr)
        return 2
    sys.stdout.write(ElementTree.tostring(prefixed(root, prefix), encoding="unicode"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
