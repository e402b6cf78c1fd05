// What `plan` and `table1` share: a static world (walls and blocks; moving obstacles ignored),
// its checker, the problem and the planner parameters, read from the command line.
#pragma once

#include <memory>
#include <set>
#include <string>

#include "arguments.h"
#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner::experiment {

// The options this reads (callers add their own to the set they pass to Arguments).
std::set<std::string> staticPlanningOptions();

struct StaticPlanning {
  World world;
  CheckerParams checker_params;
  std::shared_ptr<const MotionChecker> checker;
  PlanningProblem problem;
  PlannerParams params;

  explicit StaticPlanning(const Arguments& arguments);
  OptimumReference optimum() const;
};

// An integer option of at least `minimum`.
long integerOption(const Arguments& arguments, const std::string& name, long fallback,
                   long minimum);

}  // namespace rrt_replanner::experiment
