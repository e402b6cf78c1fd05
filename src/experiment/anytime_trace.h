// The anytime measure's raw data: each new best solution of one run and when it came. Costs only
// fall along a trace; a run's best cost at time t is its last entry at or before t.
#pragma once

#include <vector>

namespace rrt_replanner::experiment {

struct SolutionImprovement {
  double time_ms{0.0};  // since solve() began
  double cost{0.0};     // planar length of the new best path
};

using AnytimeTrace = std::vector<SolutionImprovement>;

// Appends (time_ms, cost) if it is cheaper than the trace's last cost (or the trace is empty).
void noteImprovement(AnytimeTrace& trace, double time_ms, double cost);

// The best cost at `time_ms` (infinity before the first solution).
double costAt(const AnytimeTrace& trace, double time_ms);

// When the best cost first fell to at most `cost` (infinity if it never did).
double timeToReach(const AnytimeTrace& trace, double cost);

}  // namespace rrt_replanner::experiment
