// OMPL 1.5 (Debian's libompl-dev) on our problems, as the peer our planners are measured against:
// its RRT and RRTstar in SE(2), with our MotionChecker as state validity checker and motion
// validator, a goal region of the same radius, and path length in the plane as the objective.
#pragma once

#include <memory>
#include <string>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner::experiment {

struct OmplRun {
  bool solved{false};
  double cost{0.0};     // planar length of the solution path
  double time_ms{0.0};  // OMPL's solve() only
};

// `planner`: "RRT" or "RRTstar". Range = step_length; RRTstar keeps OMPL's rewiring radius rule
// (it caps the radius at the range). RRT stops at its first solution, as OMPL's RRT does.
// OMPL's seed is global to the process and can be set only before its first random number, so
// each run happens in a child process seeded with `seed`: same seed, same OMPL run.
// Throws std::runtime_error if the child cannot be started or fails.
OmplRun runOmpl(const std::string& planner, const std::shared_ptr<const MotionChecker>& checker,
                const PlanningProblem& problem, const PlannerParams& params, long iterations,
                unsigned long seed);

}  // namespace rrt_replanner::experiment
