// What RRT and RRT* share: the problem checks before the first iteration, sampling, steering,
// edge checks through the MotionChecker, the tree, the goal region and the best solution.
// Subclasses implement one iteration (one sample).
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/planning/sampler.h"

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
  // Area of the region samples currently come from (shrinks once informed sampling starts).
  double samplingMeasure() const { return sampler_.measure(); }
  // One sample, its nearest node and the pose steered from it towards the sample. False when the
  // sample is a node already (nothing to add).
  bool sampleAndSteer(int& nearest, Pose2& steered);
  // The pose at most step_length from `from` towards `target`, facing the direction of travel.
  Pose2 steer(const Pose2& from, const Point2& target) const;
  // The edge from node `from` to (to.x, to.y), arriving with the edge's heading, leaving at the
  // node's time (what moving obstacles are checked at).
  bool edgeFree(int from, const Pose2& to) const;
  // The same leaving `from` (a pose, not a node) at time t.
  bool edgeFreeAt(const Pose2& from, double t, const Pose2& to) const;
  // Whether turning in place at `at` from its yaw to `yaw`, from time t, is free.
  bool rotationFree(const Pose2& at, double t, double yaw) const;
  // Records `node` if it lies in the goal region, and refreshes the best solution.
  void noteNode(int node);
  // Refreshes the best solution after costs changed (rewiring).
  void updateBest();

  const PlannerParams& params() const { return params_; }
  const MotionChecker& checker() const { return *checker_; }
  Tree tree_;

 private:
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
