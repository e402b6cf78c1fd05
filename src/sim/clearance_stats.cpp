#include "rrt_replanner/sim/clearance_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrt_replanner {

ClearanceStats::ClearanceStats(const ClearanceStatsParams& params) : params_(params) {
  if (!(params.period > 0.0 && std::isfinite(params.period))) {
    throw std::invalid_argument("clearance sample period must be positive and finite");
  }
  if (!(params.near > 0.0 && std::isfinite(params.near))) {
    throw std::invalid_argument("clearance threshold must be positive and finite");
  }
}

void ClearanceStats::add(const double time, const ObstacleClearance& clearance) {
  // On the grid of the first sample's time plus whole periods; after a gap, the next point of the
  // grid (no burst of samples to catch up).
  if (samples_ == 0) next_ = time;
  if (next_ <= time + 1e-9) {
    next_ += params_.period * (std::floor((time + 1e-9 - next_) / params_.period) + 1.0);
  }
  ++samples_;
  if (clearance.distance < params_.near) ++near_samples_;
  if (clearance.distance < min_.distance) {
    min_ = clearance;
    min_time_ = time;
  }
}

void ClearanceStats::sample(const Simulation& sim, const std::size_t robot) {
  if (due(sim.time())) add(sim.time(), sim.clearance(robot));
}

}  // namespace rrt_replanner
