// OMPL 1.5 (Debian's libompl-dev) on our problems, as the peer our planners are measured against:
// its planners in SE(2), with our MotionChecker as state validity checker and motion validator, a
// goal region of the same radius, and path length in the plane as the objective (ompl_problem.h).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "anytime_trace.h"
#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner::experiment {

// The planners runOmpl knows, in the order the tables list them.
const std::vector<std::string>& omplPlannerNames();

// Throws UsageError naming the first unknown planner of `names`.
void checkOmplPlannerNames(const std::vector<std::string>& names);

// When OMPL's solve() stops: after `iterations` calls of its termination condition (the planners'
// own loop count) if above 0, otherwise after `seconds`; and, when `cost_target` is finite, as
// soon as the objective is satisfied by a path that short (the planners that refine a solution
// check it after each improvement; RRT and RRTConnect stop at their first solution anyway).
struct OmplBudget {
  long iterations{0};
  double seconds{std::numeric_limits<double>::infinity()};
  double cost_target{std::numeric_limits<double>::infinity()};
};

struct OmplRun {
  bool solved{false};
  double cost{0.0};     // planar length of the solution path
  double time_ms{0.0};  // OMPL's solve() only (setup before it excluded)
  // Each new best solution during solve() (the problem's intermediate-solution callback, and the
  // final path for planners that do not call it), times from solve()'s start.
  AnytimeTrace trace;
  long motion_checks{0};  // calls of our motion validator: OMPL checks edges through it
  bool path_free{true};   // every edge of the solution free under our checker's motion
};

// `planner`: one of omplPlannerNames(). Range = step_length for the planners that steer (RRT,
// RRTstar, InformedRRTstar, RRTConnect, RRTsharp), goal bias = goal_bias for those that have one;
// everything else keeps OMPL's defaults (ompl_planners.cpp says which those are).
// OMPL's seed is global to the process and can be set only before its first random number, so
// each run happens in a child process seeded with `seed`: same seed, same OMPL run.
// Throws UsageError for an unknown planner, std::runtime_error if the child cannot be started or
// fails.
OmplRun runOmpl(const std::string& planner, const std::shared_ptr<const MotionChecker>& checker,
                const PlanningProblem& problem, const PlannerParams& params,
                const OmplBudget& budget, unsigned long seed);

}  // namespace rrt_replanner::experiment
