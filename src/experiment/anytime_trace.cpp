#include "anytime_trace.h"

#include <cmath>
#include <limits>

namespace rrt_replanner::experiment {

void noteImprovement(AnytimeTrace& trace, const double time_ms, const double cost) {
  if (!std::isfinite(cost)) return;
  if (trace.empty() || cost < trace.back().cost) trace.push_back({time_ms, cost});
}

double costAt(const AnytimeTrace& trace, const double time_ms) {
  double cost = std::numeric_limits<double>::infinity();
  for (const SolutionImprovement& s : trace) {
    if (s.time_ms > time_ms) break;
    cost = s.cost;
  }
  return cost;
}

double timeToReach(const AnytimeTrace& trace, const double cost) {
  for (const SolutionImprovement& s : trace) {
    if (s.cost <= cost) return s.time_ms;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace rrt_replanner::experiment
