#!/usr/bin/python3
"""The driver of soak.sh: runs one phase of the soak test against nodes soak.sh started, and
prints one JSON line on stdout.

  sim:     sim_node alone, as fast as it goes. Random /cmd_vel commands, /sim/reset and /sim/pause
           at random moments (all drawn from --seed), until --sim-seconds of sim time.
  planner: sim_node (lockstep) and planner_node. --goals goals in a row on /move_base_simple/goal,
           each sent when the previous one ended (state reached or failed on /planner/status), or
           after --goal-limit sim seconds without either (then it counts as stuck).

Both phases sample the resident memory (VmRSS in /proc/PID/status) of the nodes given with --pid
NAME=PID and check that /clock never goes backwards. The robot's names are relative: the driver
works in ROS_NAMESPACE (unset: the root), the robot's namespace.

    soak_driver.py sim --pid sim_node=PID [--sim-seconds S] [--seed N]
    soak_driver.py planner --pid planner_node=PID --world FILE [--goals N] [--goal-limit S]
"""
import argparse
import json
import math
import random
import sys
import threading
import time

import rospy
import yaml
from geometry_msgs.msg import PoseStamped, Twist
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Empty, SetBool

from rrt_replanner.msg import Collision, PlanningStatus

WALL_POLL = 0.005  # s between two looks at the clock
SIM_WARMUP = 600.0  # sim s of the sim phase before memory is expected to level off
PLANNER_WARMUP_GOALS = 5  # goals of the planner phase before memory is expected to level off
SERIES_POINTS = 20  # (sim s, MB) samples in the summary, evenly spaced


def say(text):
    print("[soak] " + text, file=sys.stderr, flush=True)


def rss_mb(pid):
    """Resident memory of process PID in MB (VmRSS), or None when it is gone."""
    try:
        with open("/proc/%d/status" % pid) as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def slope_per_hour(samples):
    """Least-squares slope of (sim s, MB) samples, in MB per sim hour; None for fewer than 2."""
    if len(samples) < 2:
        return None
    n = len(samples)
    mean_t = sum(t for t, _ in samples) / n
    mean_m = sum(m for _, m in samples) / n
    var = sum((t - mean_t) ** 2 for t, _ in samples)
    if var == 0.0:
        return None
    cov = sum((t - mean_t) * (m - mean_m) for t, m in samples)
    return 3600.0 * cov / var


class ClockWatch:
    """The latest /clock, and whether it ever went backwards."""

    def __init__(self):
        self.lock = threading.Lock()
        self.now = None
        self.messages = 0
        self.backwards = 0
        self.largest_step_back = 0.0
        rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=1000)

    def on_clock(self, msg):
        t = msg.clock.to_sec()
        with self.lock:
            if self.now is not None and t < self.now:
                self.backwards += 1
                self.largest_step_back = max(self.largest_step_back, self.now - t)
            self.now = t
            self.messages += 1

    def time(self):
        with self.lock:
            return self.now

    def wait_first(self, wall_limit):
        end = time.monotonic() + wall_limit
        while self.time() is None:
            if time.monotonic() > end or rospy.is_shutdown():
                raise RuntimeError("no /clock within %.0f s" % wall_limit)
            time.sleep(0.05)

    def summary(self):
        with self.lock:
            return {"clock_monotonic": self.backwards == 0, "clock_messages": self.messages,
                    "clock_backwards": self.backwards,
                    "clock_largest_step_back_s": self.largest_step_back}


class MemorySampler:
    """VmRSS of named processes every `every` sim seconds."""

    def __init__(self, pids, every):
        self.pids = pids
        self.every = every
        self.samples = {name: [] for name in pids}
        self.next_at = None
        self.died = []

    def sample(self, sim_now, force=False):
        if not force and self.next_at is not None and sim_now < self.next_at:
            return
        self.next_at = sim_now + self.every
        for name, pid in self.pids.items():
            mb = rss_mb(pid)
            if mb is None:
                if name not in self.died:
                    self.died.append(name)
            else:
                self.samples[name].append((sim_now, mb))

    def summary(self, name, warmup_end):
        samples = self.samples[name]
        if not samples:
            return {"samples": 0}
        after = [s for s in samples if s[0] >= warmup_end]
        slope = slope_per_hour(after)
        step = max(1, len(samples) // SERIES_POINTS)
        series = [[round(t, 1), round(m, 2)] for t, m in samples[::step]]
        return {"start": round(samples[0][1], 2),
                "after_warmup": round(after[0][1], 2) if after else None,
                "end": round(samples[-1][1], 2), "max": round(max(m for _, m in samples), 2),
                "slope_mb_per_sim_hour": None if slope is None else round(slope, 3),
                "samples": len(samples), "warmup_end_sim_s": round(warmup_end, 1),
                "series": series}


def random_command(rng):
    cmd = Twist()
    if rng.random() >= 0.1:  # now and then a stop
        cmd.linear.x = rng.uniform(-1.0, 1.0)
        cmd.angular.z = rng.uniform(-1.5, 1.5)
    return cmd


def run_sim(args, pids):
    rng = random.Random(args.seed)
    clock = ClockWatch()
    memory = MemorySampler(pids, args.sample_every)
    cmd_vel = rospy.Publisher("cmd_vel", Twist, queue_size=10)
    rospy.wait_for_service("sim/reset", timeout=30.0)
    rospy.wait_for_service("sim/pause", timeout=30.0)
    reset = rospy.ServiceProxy("sim/reset", Empty, persistent=True)
    pause = rospy.ServiceProxy("sim/pause", SetBool, persistent=True)
    clock.wait_first(30.0)
    start_wall = time.monotonic()
    start = clock.time()
    cmd = Twist()
    next_cmd = start
    next_reset = start + rng.uniform(60.0, 900.0)
    next_pause = start + rng.uniform(60.0, 900.0)
    counts = {"commands": 0, "resets": 0, "pauses": 0}
    advance_while_paused = 0.0
    last_publish = 0.0
    last_progress = start
    while not rospy.is_shutdown():
        now = clock.time()
        if now - start >= args.sim_seconds:
            break
        if now >= next_cmd:
            cmd = random_command(rng)
            counts["commands"] += 1
            next_cmd = now + rng.uniform(0.5, 5.0)
        # The simulator drops a command older than 0.25 s of sim time: say it again often.
        if time.monotonic() - last_publish >= 0.01:
            cmd_vel.publish(cmd)
            last_publish = time.monotonic()
        if now >= next_reset:
            reset()
            counts["resets"] += 1
            next_reset = now + rng.uniform(60.0, 900.0)
        if now >= next_pause:
            pause(True)
            time.sleep(0.1)  # /clock messages already on their way
            paused_at = clock.time()
            time.sleep(rng.uniform(0.05, 1.0))
            advance_while_paused = max(advance_while_paused, clock.time() - paused_at)
            pause(False)
            counts["pauses"] += 1
            next_pause = clock.time() + rng.uniform(60.0, 900.0)
        memory.sample(now)
        if memory.died:
            break
        if now - last_progress >= 600.0:
            last_progress = now
            say("sim phase: %.0f of %.0f sim s, sim_node %.1f MB" %
                (now - start, args.sim_seconds, memory.samples["sim_node"][-1][1]))
        time.sleep(WALL_POLL)
    memory.sample(clock.time(), force=True)
    result = {"phase": "sim", "seed": args.seed, "sim_s": round(clock.time() - start, 1),
              "wall_s": round(time.monotonic() - start_wall, 1)}
    result.update(counts)
    result["clock_advance_while_paused_s"] = round(advance_while_paused, 4)
    result.update(clock.summary())
    for name in pids:
        result["rss_mb_" + name] = memory.summary(name, start + SIM_WARMUP)
    result["died"] = memory.died
    return result


class Arena:
    """The world file's arena and blocks, for drawing goals."""

    def __init__(self, world_file):
        with open(world_file) as stream:
            world = yaml.safe_load(stream)
        self.half_x = 0.5 * world["arena"]["size"][0]
        self.half_y = 0.5 * world["arena"]["size"][1]
        self.blocks = world.get("blocks") or []

    @staticmethod
    def in_block(block, x, y, grow):
        c, s = math.cos(block.get("yaw", 0.0)), math.sin(block.get("yaw", 0.0))
        dx, dy = x - block["center"][0], y - block["center"][1]
        local_x, local_y = c * dx + s * dy, -s * dx + c * dy
        return (abs(local_x) <= 0.5 * block["size"][0] + grow and
                abs(local_y) <= 0.5 * block["size"][1] + grow)

    def free_goal(self, rng, clearance):
        while True:
            x = rng.uniform(-self.half_x + clearance, self.half_x - clearance)
            y = rng.uniform(-self.half_y + clearance, self.half_y - clearance)
            if not any(self.in_block(b, x, y, clearance) for b in self.blocks):
                return x, y

    def block_goal(self, rng):
        block = rng.choice(self.blocks)
        u, v = rng.uniform(-0.4, 0.4) * block["size"][0], rng.uniform(-0.4, 0.4) * block["size"][1]
        c, s = math.cos(block.get("yaw", 0.0)), math.sin(block.get("yaw", 0.0))
        return block["center"][0] + c * u - s * v, block["center"][1] + s * u + c * v, block["name"]


class StatusWatch:
    """The latest /planner/status, and every message on /collisions as [sim s, obstacle]."""

    def __init__(self):
        self.lock = threading.Lock()
        self.status = None
        self.collisions = []
        rospy.Subscriber("planner/status", PlanningStatus, self.on_status, queue_size=100)
        rospy.Subscriber("collisions", Collision, self.on_collision, queue_size=100)

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def on_collision(self, msg):
        with self.lock:
            self.collisions.append([round(msg.header.stamp.to_sec(), 2), msg.obstacle])

    def latest(self):
        """The latest status and the number of collisions so far."""
        with self.lock:
            return self.status, len(self.collisions)

    def collisions_since(self, count):
        with self.lock:
            return list(self.collisions[count:])


def send_goal(publisher, x, y):
    goal = PoseStamped()
    goal.header.frame_id = "map"
    goal.header.stamp = rospy.Time.now()
    goal.pose.position.x = x
    goal.pose.position.y = y
    goal.pose.orientation.w = 1.0
    publisher.publish(goal)


def wait_for_outcome(args, clock, watch, memory, x, y):
    """Sim seconds until the planner ends this goal, its last status for it, and whether it
    ended (reached or failed) within the limit."""
    sent = clock.time()
    last = None
    while not rospy.is_shutdown():
        now = clock.time()
        status, _ = watch.latest()
        if (status is not None and status.has_goal and abs(status.goal.x - x) < 1e-6 and
                abs(status.goal.y - y) < 1e-6):
            last = status
            if status.state in ("reached", "failed"):
                return now - sent, last, True
        if now - sent > args.goal_limit:
            return now - sent, last, False
        memory.sample(now)
        if memory.died:
            return now - sent, last, False
        time.sleep(WALL_POLL)
    return clock.time() - sent, last, False


def run_planner(args, pids):
    rng = random.Random(args.seed)
    arena = Arena(args.world)
    clock = ClockWatch()
    watch = StatusWatch()
    memory = MemorySampler(pids, args.sample_every)
    goals = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    rospy.wait_for_service("sim/pause", timeout=30.0)
    clock.wait_first(30.0)
    end = time.monotonic() + 60.0
    while watch.latest()[0] is None:  # planner_node is up
        if time.monotonic() > end:
            raise RuntimeError("no /planner/status within 60 s")
        time.sleep(0.1)
    while goals.get_num_connections() == 0:
        time.sleep(0.05)
    rospy.ServiceProxy("sim/pause", SetBool)(False)
    start_wall = time.monotonic()
    start = clock.time()
    memory.sample(start, force=True)
    outcomes = []
    warmup_end = None
    for i in range(args.goals):
        if rng.random() < args.block_fraction and arena.blocks:
            x, y, block = arena.block_goal(rng)
        else:
            (x, y), block = arena.free_goal(rng, args.clearance), None
        _, collisions_before = watch.latest()
        send_goal(goals, x, y)
        took, last, ended = wait_for_outcome(args, clock, watch, memory, x, y)
        outcome = {"goal": [round(x, 2), round(y, 2)], "in_block": block,
                   "state": last.state if last else "never acknowledged",
                   "reason": last.reason if last else "", "sim_s": round(took, 1),
                   "replans": last.replans if last else 0,
                   "collisions": watch.collisions_since(collisions_before)}
        if not ended:
            outcome["stuck"] = True
        outcomes.append(outcome)
        say("goal %d/%d %s: %s (%s) after %.1f sim s" %
            (i + 1, args.goals, outcome["goal"], outcome["state"], outcome["reason"], took))
        if i + 1 == PLANNER_WARMUP_GOALS:
            warmup_end = clock.time()
        if memory.died or rospy.is_shutdown():
            break
    memory.sample(clock.time(), force=True)
    result = {"phase": "planner", "seed": args.seed, "world": args.world,
              "sim_s": round(clock.time() - start, 1),
              "wall_s": round(time.monotonic() - start_wall, 1), "goals": len(outcomes),
              "reached": sum(o["state"] == "reached" and "stuck" not in o for o in outcomes),
              "failed": [dict(o, i=i) for i, o in enumerate(outcomes)
                         if o["state"] == "failed" and "stuck" not in o],
              "stuck": [dict(o, i=i) for i, o in enumerate(outcomes) if "stuck" in o],
              "collisions": [dict(goal=o["goal"], i=i, state=o["state"], contacts=o["collisions"])
                             for i, o in enumerate(outcomes) if o["collisions"]],
              "goal_sim_s": [o["sim_s"] for o in outcomes]}
    result.update(clock.summary())
    for name in pids:
        result["rss_mb_" + name] = memory.summary(name, warmup_end if warmup_end else start)
    result["died"] = memory.died
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("phase", choices=["sim", "planner"])
    parser.add_argument("--pid", action="append", default=[], help="NAME=PID to sample")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sample-every", type=float, default=30.0, help="sim s between samples")
    parser.add_argument("--sim-seconds", type=float, default=7200.0)
    parser.add_argument("--world")
    parser.add_argument("--goals", type=int, default=50)
    parser.add_argument("--goal-limit", type=float, default=300.0, help="sim s per goal")
    parser.add_argument("--block-fraction", type=float, default=0.15)
    parser.add_argument("--clearance", type=float, default=1.0, help="m from walls and blocks")
    args = parser.parse_args()
    pids = {}
    for item in args.pid:
        name, _, pid = item.partition("=")
        pids[name] = int(pid)
    rospy.init_node("soak_driver", disable_signals=True)
    result = run_sim(args, pids) if args.phase == "sim" else run_planner(args, pids)
    print(json.dumps(result), flush=True)
    healthy = (result["clock_monotonic"] and not result["died"] and
               not result.get("stuck"))
    sys.exit(0 if healthy else 1)


if __name__ == "__main__":
    main()
