#!/usr/bin/python3
"""Draws one closed-loop run from its bag (demo.sh --bag, record.sh) into a PNG and prints its
summary figures as one JSON line.

The picture: walls and blocks (from /world/markers), the moving obstacles' tracks (their markers
over time), the robot's driven trajectory (/ground_truth/odom), the first plan (/plan), where
the planner replanned (/planner/status), and contacts (/collisions).

The robot's topics are read in --namespace NS (default the root: /ground_truth/odom; with
husky_a: /husky_a/ground_truth/odom), as recorded from a robot in that namespace.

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


TOPICS = ["world/markers", "ground_truth/odom", "plan", "planner/status", "collisions"]


def read(bag_file, namespace="/"):
    run = {"static": {}, "tracks": {}, "trajectory": [], "plans": [], "replans": [],
           "collisions": [], "status": None, "reached_at": None}
    prefix = "/" + namespace.strip("/") + "/" if namespace.strip("/") else "/"
    names = {prefix + name: "/" + name for name in TOPICS}  # as recorded: as in the root
    with rosbag.Bag(bag_file) as bag:
        for recorded, msg, _ in bag.read_messages(topics=list(names)):
            topic = names[recorded]
            if topic == "/world/markers":
                for m in msg.markers:
                    if m.ns in ("walls", "blocks"):
                        run["static"][(m.ns, m.id)] = m
                    elif m.ns == "moving_obstacles":
                        run["tracks"].setdefault(m.id, []).append(
                            (m.pose.position.x, m.pose.position.y))
            elif topic == "/ground_truth/odom":
                p = msg.pose.pose.position
                run["trajectory"].append((msg.header.stamp.to_sec(), p.x, p.y))
            elif topic == "/plan":
                if msg.poses:
                    run["plans"].append([(q.pose.position.x, q.pose.position.y) for q in msg.poses])
            elif topic == "/planner/status":
                last = run["status"]
                if last is not None and msg.replans > last.replans and run["trajectory"]:
                    run["replans"].append(run["trajectory"][-1][1:])
                if msg.state == "reached" and run["reached_at"] is None:
                    run["reached_at"] = msg.header.stamp.to_sec()
                run["status"] = msg
            elif topic == "/collisions":
                run["collisions"].append((msg.position.x, msg.position.y, msg.obstacle))
    return run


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


def draw(run, figures, out, title):
    fig, ax = plt.subplots(figsize=(7, 7))
    for (ns, _), m in sorted(run["static"].items()):
        box(ax, m, facecolor="0.25" if ns == "walls" else "0.55", edgecolor="none")
    for i, track in sorted(run["tracks"].items()):
        xs, ys = zip(*track)
        ax.plot(xs, ys, ".", color="tab:orange", markersize=1.5, alpha=0.4,
                label="moving obstacles" if i == 0 else None)
    if run["plans"]:
        xs, ys = zip(*run["plans"][0])
        ax.plot(xs, ys, "--", color="tab:green", linewidth=1.2, label="first plan")
    if run["trajectory"]:
        _, xs, ys = zip(*run["trajectory"])
        ax.plot(xs, ys, "-", color="tab:blue", linewidth=2.0, label="driven")
        ax.plot(xs[0], ys[0], "o", color="tab:blue", markersize=8, label="start")
    if run["replans"]:
        xs, ys = zip(*run["replans"])
        ax.plot(xs, ys, "x", color="tab:red", markersize=6, label="replans")
    if run["collisions"]:
        xs, ys, _ = zip(*run["collisions"])
        ax.plot(xs, ys, "*", color="magenta", markersize=12, label="contacts")
    if run["status"] is not None and run["status"].has_goal:
        g = run["status"].goal
        ax.plot(g.x, g.y, "*", color="gold", markeredgecolor="k", markersize=16, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or "%s: %s in %s s, %d replans, %d contacts" % (
        figures["algorithm"], "reached" if figures["reached_goal"] else figures["final_state"],
        figures["time_to_goal_s"], figures["replans"], figures["collisions"]))
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bag")
    parser.add_argument("-o", "--output", help="PNG file (default: BAG with .png)")
    parser.add_argument("--title")
    parser.add_argument("--namespace", default="/", help="the robot's (default: the root)")
    args = parser.parse_args()
    try:
        run = read(args.bag, args.namespace)
    except (OSError, rosbag.ROSBagException) as error:
        print("plot_bag.py: cannot read %s: %s" % (args.bag, error), file=sys.stderr)
        return 2
    if not run["trajectory"]:
        print("plot_bag.py: %s has no ground_truth/odom in namespace %s"
              % (args.bag, args.namespace), file=sys.stderr)
        return 2
    figures = summary(run)
    out = args.output or (args.bag[:-4] if args.bag.endswith(".bag") else args.bag) + ".png"
    draw(run, figures, out, args.title)
    figures["picture"] = out
    print(json.dumps(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
