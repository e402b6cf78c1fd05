#include "rrt_replanner/planning/tree_planner.h"

#include <limits>

namespace rrt_replanner {

TreePlanner::TreePlanner(std::shared_ptr<const MotionChecker> checker,
                         const PlanningProblem& problem, const PlannerParams& params,
                         std::mt19937_64& rng)
    : checker_(std::move(checker)),
      problem_(problem),
      params_(params),
      rng_(rng),
      sampler_(samplingBounds(checker_->scene().arena()), problem.goal, params.goal_bias) {
  tree_.setTiming(checker_->params().timing);
  params_.validate();
}

PlannerStatus TreePlanner::solve(const Termination& termination) {
  if (!problem_checked_) {
    problem_status_ = checkProblem(*checker_, problem_);
    problem_checked_ = true;
  }
  if (problem_status_ != PlannerStatus::kNoSolutionYet) return problem_status_;
  if (tree_.empty()) {
    tree_.addRoot(problem_.start, problem_.start_time);
    noteNode(0);
  }
  iterateWithin(termination, [this] {
    ++iterations_;
    iterate();
    return false;
  });
  return best_node_ >= 0 ? PlannerStatus::kSolved : PlannerStatus::kNoSolutionYet;
}

void TreePlanner::clear() {
  tree_.clear();
  goal_nodes_.clear();
  best_node_ = -1;
  iterations_ = 0;
  sampler_.setInformed(Point2{problem_.start.x, problem_.start.y},
                       std::numeric_limits<double>::infinity());
}

void TreePlanner::noteNode(const int node) {
  const TreeNode& n = tree_.node(node);
  if (norm(n.pose.x - problem_.goal.x, n.pose.y - problem_.goal.y) <= params_.goal_tolerance) {
    goal_nodes_.push_back(node);
  }
  updateBest();
}

void TreePlanner::updateBest() {
  for (const int node : goal_nodes_) {
    if (best_node_ < 0 || tree_.node(node).cost < tree_.node(best_node_).cost) best_node_ = node;
  }
  if (params_.informed && best_node_ >= 0) {
    // Any node of a cheaper path to the goal region lies within this ellipse.
    sampler_.setInformed(Point2{problem_.start.x, problem_.start.y},
                         tree_.node(best_node_).cost + params_.goal_tolerance);
  }
}

std::vector<Pose2> TreePlanner::bestPath() const {
  return best_node_ >= 0 ? tree_.pathTo(best_node_) : std::vector<Pose2>{};
}

double TreePlanner::bestCost() const {
  return best_node_ >= 0 ? tree_.node(best_node_).cost : std::numeric_limits<double>::infinity();
}

}  // namespace rrt_replanner
