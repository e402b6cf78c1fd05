#!/usr/bin/python3
"""Draws one closed-loop run from its bag (demo.sh --bag, record.sh) into a PNG and prints its
summary figures as one JSON line per robot drawn.

The picture: walls and blocks (from world/markers), the moving obstacles' tracks (their markers
over time), the robot's driven trajectory (ground_truth/odom), the first plan (plan), where
the planner replanned (planner/status), and contacts (collisions).

The robots are those the bag has a ground_truth/odom of: /ground_truth/odom for a robot in the
root namespace, /husky_a/ground_truth/odom for one in husky_a. Every robot is drawn, or with
--namespace NS only the one in NS (the others' trajectories thin, as it met them). The world's
markers are sim_node's, in the robot's namespace or the nearest one above it that has them (a
world of several robots: sim_node's, above the robots').

    plot_bag.py BAG [-o OUT.png] [--title TEXT] [--namespace NS]
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import rosbag  # noqa: E402


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def box(ax, marker, **style):
    """A CUBE marker as its footprint rectangle."""
    yaw = yaw_of(marker.pose.orientation)
    lx, ly = marker.scale.x, marker.scale.y
    c, s = math.cos(yaw), math.sin(yaw)
    # matplotlib rotates about the rectangle's corner: place that corner.
    x = marker.pose.position.x - (c * lx - s * ly) / 2.0
    y = marker.pose.position.y - (s * lx + c * ly) / 2.0
    ax.add_patch(patches.Rectangle((x, y), lx, ly, angle=math.degrees(yaw), **style))


ROBOT_TOPICS = ["ground_truth/odom", "plan", "planner/status", "collisions"]
WORLD_TOPIC = "world/markers"
COLORS = ["tab:blue", "tab:purple", "tab:cyan", "tab:brown", "tab:olive"]


def prefix_of(namespace):
    """The absolute prefix of names in `namespace`: "/", "/husky_a/"."""
    return "/" + namespace.strip("/") + "/" if namespace.strip("/") else "/"


def robot_prefixes(topics):
    """The prefixes of the robots in a bag's topics (those with a ground_truth/odom), sorted."""
    ending = "ground_truth/odom"
    return sorted(t[:-len(ending)] for t in topics if t.endswith("/" + ending))


def world_prefix(topics, robot):
    """The prefix of the world's markers for the robot at prefix `robot`: its own or the nearest
    above it that the bag has them in."""
    prefix = robot
    while prefix != "/" and prefix + WORLD_TOPIC not in topics:
        prefix = prefix[:prefix.rstrip("/").rfind("/") + 1]
    return prefix


def new_run(prefix):
    return {"prefix": prefix, "trajectory": [], "plans": [], "replans": [], "collisions": [],
            "status": None, "reached_at": None}


def take_world(world, msg):
    for m in msg.markers:
        if m.ns in ("walls", "blocks"):
            world["static"][(m.ns, m.id)] = m
        elif m.ns == "moving_obstacles":
            world["tracks"].setdefault(m.id, []).append((m.pose.position.x, m.pose.position.y))


def take_robot(run, topic, msg):
    if topic == "ground_truth/odom":
        p = msg.pose.pose.position
        run["trajectory"].append((msg.header.stamp.to_sec(), p.x, p.y))
    elif topic == "plan":
        if msg.poses:
            run["plans"].append([(q.pose.position.x, q.pose.position.y) for q in msg.poses])
    elif topic == "planner/status":
        last = run["status"]
        if last is not None and msg.replans > last.replans and run["trajectory"]:
            run["replans"].append(run["trajectory"][-1][1:])
        if msg.state == "reached" and run["reached_at"] is None:
            run["reached_at"] = msg.header.stamp.to_sec()
        run["status"] = msg
    elif topic == "collisions":
        run["collisions"].append((msg.position.x, msg.position.y, msg.obstacle))


def read(bag_file):
    """The world (static markers, moving obstacles' tracks) and every robot's run, by prefix."""
    with rosbag.Bag(bag_file) as bag:
        topics = set(bag.get_type_and_topic_info().topics)
        runs = {prefix: new_run(prefix) for prefix in robot_prefixes(topics)}
        world = {"static": {}, "tracks": {}}
        world_topics = {world_prefix(topics, prefix) + WORLD_TOPIC for prefix in runs}
        names = {prefix + name: (runs[prefix], name) for prefix in runs for name in ROBOT_TOPICS}
        for recorded, msg, _ in bag.read_messages(topics=list(names) + list(world_topics)):
            if recorded in world_topics:
                take_world(world, msg)
            else:
                take_robot(names[recorded][0], names[recorded][1], msg)
    return world, runs


def summary(run):
    traj = run["trajectory"]
    length = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(traj, traj[1:]))
    status = run["status"]
    # The simulation's state is published only while it runs: the run starts with the first.
    begin = traj[0][0] if traj else None
    reached = run["reached_at"] is not None
    return {
        "reached_goal": reached,
        "time_to_goal_s": round(run["reached_at"] - begin, 3) if reached and begin is not None
        else None,
        "collisions": len(run["collisions"]),
        "path_length": round(length, 3),
        "replans": status.replans if status else 0,
        "algorithm": status.algorithm if status else None,
        "final_state": status.state if status else None,
        "sim_seconds_recorded": round(traj[-1][0] - traj[0][0], 3) if traj else 0.0,
    }


def draw_run(ax, run, color, label):
    """One robot's first plan, trajectory, replans, contacts and goal."""
    if run["plans"]:
        xs, ys = zip(*run["plans"][0])
        ax.plot(xs, ys, "--", color=color, linewidth=1.0, alpha=0.6, label="first plan" + label)
    if run["trajectory"]:
        _, xs, ys = zip(*run["trajectory"])
        ax.plot(xs, ys, "-", color=color, linewidth=2.0, label="driven" + label)
        ax.plot(xs[0], ys[0], "o", color=color, markersize=8)
    if run["replans"]:
        xs, ys = zip(*run["replans"])
        ax.plot(xs, ys, "x", color="tab:red", markersize=6)
    if run["collisions"]:
        xs, ys, _ = zip(*run["collisions"])
        ax.plot(xs, ys, "*", color="magenta", markersize=12)
    if run["status"] is not None and run["status"].has_goal:
        g = run["status"].goal
        ax.plot(g.x, g.y, "*", color=color, markeredgecolor="k", markersize=16)


def draw(world, runs, others, figures, out, title):
    """`runs` drawn in full, `others` (robots not chosen) as thin trajectories."""
    fig, ax = plt.subplots(figsize=(7, 7))
    for (ns, _), m in sorted(world["static"].items()):
        box(ax, m, facecolor="0.25" if ns == "walls" else "0.55", edgecolor="none")
    for i, track in sorted(world["tracks"].items()):
        xs, ys = zip(*track)
        ax.plot(xs, ys, ".", color="tab:orange", markersize=1.5, alpha=0.4,
                label="moving obstacles" if i == 0 else None)
    for i, run in enumerate(others):
        _, xs, ys = zip(*run["trajectory"])
        ax.plot(xs, ys, "-", color="0.4", linewidth=0.8,
                label="other robots" if i == 0 else None)
    for i, run in enumerate(runs):
        label = "" if len(runs) == 1 else " " + run["prefix"].strip("/")
        draw_run(ax, run, COLORS[i % len(COLORS)], label)
    ax.plot([], [], "x", color="tab:red", label="replans")
    ax.plot([], [], "*", color="0.8", markeredgecolor="k", markersize=12, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or "\n".join("%s%s: %s in %s s, %d replans, %d contacts" % (
        f["robot"] + " " if f["robot"] else "", f["algorithm"],
        "reached" if f["reached_goal"] else f["final_state"], f["time_to_goal_s"], f["replans"],
        f["collisions"]) for f in figures), fontsize=10 if len(figures) > 1 else 12)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bag")
    parser.add_argument("-o", "--output", help="PNG file (default: BAG with .png)")
    parser.add_argument("--title")
    parser.add_argument("--namespace", help="the one robot's to draw (default: every robot)")
    args = parser.parse_args()
    try:
        world, runs = read(args.bag)
    except (OSError, rosbag.ROSBagException) as error:
        print("plot_bag.py: cannot read %s: %s" % (args.bag, error), file=sys.stderr)
        return 2
    chosen = [p for p in runs if args.namespace is None or p == prefix_of(args.namespace)]
    if not chosen or not all(runs[p]["trajectory"] for p in chosen):
        print("plot_bag.py: %s has no ground_truth/odom %s (robots in: %s)"
              % (args.bag, "in namespace %s" % args.namespace if args.namespace else "at all",
                 ", ".join(runs) or "none"), file=sys.stderr)
        return 2
    others = [runs[p] for p in runs if p not in chosen]
    figures = [dict(robot=p.strip("/"), **summary(runs[p])) for p in chosen]
    out = args.output or (args.bag[:-4] if args.bag.endswith(".bag") else args.bag) + ".png"
    draw(world, [runs[p] for p in chosen], others, figures, out, args.title)
    for f in figures:
        f["picture"] = out
        print(json.dumps(f))
    return 0


if __name__ == "__main__":
    sys.exit(main())
