// Our planning problem in OMPL's terms (ompl_bridge.h runs planners on it): SE(2) over the
// arena's interior, our MotionChecker as state validity checker and motion validator, the goal
// region of the same radius, and path length in the plane as the objective.
#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner::experiment {

Pose2 poseOf(const ompl::base::State* state);

ompl::base::SpaceInformationPtr omplSpaceInformation(
    const std::shared_ptr<const MotionChecker>& checker);

// `cost_target`: the objective is satisfied by a path at most that long (infinity: never).
ompl::base::ProblemDefinitionPtr omplProblemDefinition(const ompl::base::SpaceInformationPtr& si,
                                                       const PlanningProblem& problem,
                                                       const PlannerParams& params,
                                                       double cost_target);

// How often the planners called our motion validator on `si` so far.
long motionChecks(const ompl::base::SpaceInformation& si);

}  // namespace rrt_replanner::experiment
