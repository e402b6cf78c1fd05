// Each control cycle of `experiment replay` as one JSON line, beside the command the recorded
// planner answered the same period with, and the searches the cycle made; the tally of both.
#pragma once

#include <ros/time.h>

#include <set>

#include "../ros/ros_replanner.h"
#include "replay_recording.h"

namespace rrt_replanner::experiment {

// What the replay came to, compared with what was recorded.
struct Tally {
  long cycles{0}, compared{0}, mismatches{0};
  double max_linear{0.0}, max_angular{0.0};
  ros::Time last_cycle;
  std::set<ros::Time> replayed;  // stamps of the cycles run
  long replans{0};
  double first_plan_ms{0.0};
};

// Prints the cycle's line and its searches' lines, and counts them in `tally`.
void reportCycle(const ControlCycle& cycle, const RosReplanner& core, const Recording& recording,
                 Tally& tally);

}  // namespace rrt_replanner::experiment
