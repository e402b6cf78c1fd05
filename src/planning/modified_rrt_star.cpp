#include "rrt_replanner/planning/modified_rrt_star.h"

namespace rrt_replanner {

ModifiedRrtStar::ModifiedRrtStar(std::string name, std::string inner, const PlannerParams& params,
                                 std::mt19937_64& rng)
    : name_(std::move(name)), inner_(std::move(inner)), params_(params), rng_(rng) {
  params_.validate();
}

void ModifiedRrtStar::reset() {
  planner_.reset();
  path_.clear();
}

PlannerStatus ModifiedRrtStar::replan(const PlanningProblem& problem,
                                      std::shared_ptr<const MotionChecker> checker,
                                      const Termination& budget) {
  planner_ = makePlanner(inner_, std::move(checker), problem, params_, rng_);
  const PlannerStatus status = planner_->solve(budget);
  path_ = status == PlannerStatus::kSolved ? planner_->bestPath() : std::vector<Pose2>{};
  return status;
}

}  // namespace rrt_replanner
