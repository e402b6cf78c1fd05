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

// Seeds OMPL's global generator; call once, before the first run (OMPL seeds every planner's
// and sampler's generator from it, so a sequence of runs is reproducible as a whole).
void seedOmpl(unsigned long seed);

// `planner`: "RRT" or "RRTstar". Range = step_length; RRTstar keeps OMPL's rewiring radius rule
// (it caps the radius at the range). RRT stops at its first solution, as OMPL's RRT does.
OmplRun runOmpl(const std::string& planner, const std::shared_ptr<const MotionChecker>& checker,
                const PlanningProblem& problem, const PlannerParams& params, long iterations);

}  // namespace rrt_replanner::experiment
