// What RRT and RRT* share: the problem checks before the first iteration, the budget, sampling,
// the start-rooted tree and its edge checks, the goal region and the best solution. Subclasses
// implement one iteration (one sample).
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/planning/sampler.h"
#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {

class TreePlanner : public Planner {
 public:
  TreePlanner(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
              const PlannerParams& params, std::mt19937_64& rng);

  PlannerStatus solve(const Termination& termination) override;
  void clear() override;
  std::vector<Pose2> bestPath() const override;
  double bestCost() const override;
  const Tree& tree() const override { return tree_; }
  long iterations() const override { return iterations_; }

 protected:
  virtual void iterate() = 0;

  Point2 sample() { return sampler_.sample(rng_); }
  // A sample whose bias is towards `biased` instead of the goal.
  Point2 sample(const Point2& biased) { return sampler_.sample(rng_, biased); }
  // Area of the region samples currently come from (shrinks once informed sampling starts).
  double samplingMeasure() const { return sampler_.measure(); }
  // The edge checks of this start-rooted tree (StartTreeChecks; `screen_poses`: see there).
  StartTreeChecks edgeChecks(bool screen_poses) const {
    return StartTreeChecks(tree_, *checker_, screen_poses);
  }
  // Records `node` if it lies in the goal region, and refreshes the best solution (costs may have
  // fallen since the last node: rewiring).
  void noteNode(int node);

  const PlannerParams& params() const { return params_; }
  const MotionChecker& checker() const { return *checker_; }
  const PlanningProblem& problem() const { return problem_; }
  Tree tree_;

 private:
  void updateBest();

  std::shared_ptr<const MotionChecker> checker_;
  PlanningProblem problem_;
  PlannerParams params_;
  std::mt19937_64& rng_;
  Sampler sampler_;
  std::vector<int> goal_nodes_;
  int best_node_{-1};
  long iterations_{0};
  bool problem_checked_{false};
  PlannerStatus problem_status_{PlannerStatus::kNoSolutionYet};
};

}  // namespace rrt_replanner
