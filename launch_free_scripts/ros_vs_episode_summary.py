#!/usr/bin/python3
"""Sums up ros_vs_episode.sh's runs (one JSON line each): per world and algorithm, how many runs
of each loop reached the goal and how many had contacts, how many seeds agree (both reached, times
to the goal within 0.05 s, or neither reached), which did not, the medians of the times and the ROS
loop's real-time factor. Exits 1 when a ROS run had a contact or a seed did not agree.

    ros_vs_episode_summary.py RUNS.jsonl
"""
import json
import statistics
import sys

TOLERANCE_S = 0.05


def agree(ros, episode):
    if not ros or not episode:
        return False
    if ros["reached_goal"] != episode["reached_goal"]:
        return False
    return not ros["reached_goal"] or abs(ros["sim_time_s"] - episode["sim_time_s"]) <= TOLERANCE_S


def median(values):
    return round(statistics.median(values), 3) if values else None


def summary(rows):
    ros = [r["ros"] for r in rows if r["ros"]]
    episodes = [r["episode"] for r in rows if r["episode"]]
    rtf = [s["real_time_factor"] for s in ros if s.get("real_time_factor")]
    return {
        "runs": len(rows),
        "ros_reached": sum(s["reached_goal"] for s in ros),
        "ros_contact_runs": sum(s["collisions"] > 0 for s in ros),
        "ros_missing": len(rows) - len(ros),
        "episode_reached": sum(s["reached_goal"] for s in episodes),
        "episode_contact_runs": sum(s["collisions"] > 0 for s in episodes),
        "agreeing_seeds": sum(agree(r["ros"], r["episode"]) for r in rows),
        "other_seeds": [r["seed"] for r in rows if not agree(r["ros"], r["episode"])],
        "ros_time_median": median([s["sim_time_s"] for s in ros if s["reached_goal"]]),
        "episode_time_median": median([s["sim_time_s"] for s in episodes if s["reached_goal"]]),
        "ros_real_time_factor": {"median": median(rtf), "min": min(rtf, default=None),
                                 "max": max(rtf, default=None)},
    }


def main():
    rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
    trusted = True
    for key in dict.fromkeys((r["world"], r["algorithm"]) for r in rows):
        line = summary([r for r in rows if (r["world"], r["algorithm"]) == key])
        print(json.dumps({"world": key[0], "algorithm": key[1], **line}))
        trusted &= line["ros_contact_runs"] == 0 and not line["other_seeds"]
    return 0 if trusted else 1


if __name__ == "__main__":
    sys.exit(main())
