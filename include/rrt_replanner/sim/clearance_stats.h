// A safety margin over one run, from the simulator's ground-truth clearance: the least distance
// between the robot's footprint and any obstacle (which one, and when), and the time spent closer
// than a threshold, as the crowd-navigation and planner benchmarks report next to collision counts
// (CrowdNav's minimum separation and "danger" time, MRPB's safety time).
//
// Sampled on a grid of sim time, every `period` from the run's start, not at every physics step:
// `experiment episode` and the ROS loop (sim_node publishes a sample on ground_truth/clearance at
// the same period, launch_free_scripts/monitor.py sums them up the same way) then see the same
// samples, and a monitor in Python keeps up at ten times real time. The default period is the
// control period, 0.05 s, at which both loops already meet (the episode's control step, the ROS
// lockstep). Between samples the robot and an obstacle close in by at most their relative speed
// times the period (about 7 cm at 0.5 + 0.9 m/s): the least sampled distance is within half of
// that of the true least distance, and each time within the threshold is counted to a period.
#pragma once

#include <limits>
#include <string>

#include "rrt_replanner/sim/simulation.h"

namespace rrt_replanner {

struct ClearanceStatsParams {
  double period{0.05};  // s of sim time between samples
  double near{0.3};     // m: closer than this counts towards timeNear()
};

class ClearanceStats {
 public:
  // Throws std::invalid_argument unless period and near are positive and finite.
  explicit ClearanceStats(const ClearanceStatsParams& params = {});

  // True when a sample is due at sim time `time` (the first at once, then every period).
  bool due(double time) const { return time + 1e-9 >= next_; }
  // Records the clearance at sim time `time`; the next sample is due a period later.
  void add(double time, const ObstacleClearance& clearance);
  // add(sim.time(), sim.clearance(robot)) when a sample is due.
  void sample(const Simulation& sim, std::size_t robot = 0);

  long samples() const { return samples_; }
  double minDistance() const { return min_.distance; }  // infinity before the first sample
  const std::string& minObstacle() const { return min_.obstacle; }
  double minTime() const { return min_time_; }  // when the least distance was first sampled
  double timeNear() const { return near_samples_ * params_.period; }
  const ClearanceStatsParams& params() const { return params_; }

 private:
  ClearanceStatsParams params_;
  double next_{-std::numeric_limits<double>::infinity()};
  long samples_{0};
  long near_samples_{0};
  ObstacleClearance min_;
  double min_time_{std::numeric_limits<double>::quiet_NaN()};
};

}  // namespace rrt_replanner
