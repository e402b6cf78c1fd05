// The OMPL planners table1 measures, built by name on a space information (ompl_bridge.cpp runs
// them).
#pragma once

#include <ompl/base/Planner.h>

#include <string>

#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner::experiment {

// Throws std::invalid_argument for a name not in omplPlannerNames().
ompl::base::PlannerPtr makeOmplPlanner(const std::string& name,
                                       const ompl::base::SpaceInformationPtr& si,
                                       const PlannerParams& params);

}  // namespace rrt_replanner::experiment
