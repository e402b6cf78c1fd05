// The report's "Modified RRT*" (its Algorithms 3-4): whenever the path is no longer safe, discard
// the tree and plan again from the robot's pose and time with a fresh static planner (RRT* or
// informed RRT*) against the current predictions, for the whole iteration budget. With RRT or
// RRT* inside, it is also what a user who asks the node for "rrt" or "rrt_star" gets: the static
// planner, planned again from scratch whenever its path is no longer safe.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/planning/replanning_planner.h"

namespace rrt_replanner {

class ModifiedRrtStar : public ReplanningPlanner {
 public:
  // `name`: what it is called (replanningPlannerNames); `inner`: the static planner each plan
  // runs (makePlanner's names).
  ModifiedRrtStar(std::string name, std::string inner, const PlannerParams& params,
                  std::mt19937_64& rng);

  std::string name() const override { return name_; }
  void reset() override;
  PlannerStatus replan(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker,
                       const Termination& budget) override;
  const std::vector<Pose2>& path() const override { return path_; }
  const Tree* tree() const override { return planner_ ? &planner_->tree() : nullptr; }
  long lastSamples() const override { return planner_ ? planner_->iterations() : 0; }

 private:
  std::string name_;
  std::string inner_;
  PlannerParams params_;
  std::mt19937_64& rng_;
  std::unique_ptr<Planner> planner_;
  std::vector<Pose2> path_;
};

}  // namespace rrt_replanner
