#include "rrt_replanner/planning/bidirectional_planner.h"

namespace rrt_replanner {

BidirectionalPlanner::BidirectionalPlanner(std::shared_ptr<const MotionChecker> checker,
                                           const PlanningProblem& problem,
                                           const PlannerParams& params, std::mt19937_64& rng)
    : TreePlanner(std::move(checker), problem, params, rng),
      goal_tree_(this->checker().params().timing, TreeDirection::kToRoot) {}

void BidirectionalPlanner::clear() {
  TreePlanner::clear();
  goal_tree_.clear();
  start_tree_first_ = true;
}

void BidirectionalPlanner::iterate() {
  if (goal_tree_.empty()) goal_tree_.addRoot(Pose2{problem().goal.x, problem().goal.y, 0.0});
  const bool in_start_tree = start_tree_first_;
  start_tree_first_ = !start_tree_first_;
  const Pose2& start = problem().start;
  const Point2 target = in_start_tree ? sample() : sample(Point2{start.x, start.y});
  if (!grow(in_start_tree, target)) grow(!in_start_tree, target);
}

GoalTreeChecks BidirectionalPlanner::goalChecks() const {
  const Pose2& start = problem().start;
  // No horizon: predictions are not trusted for a tree whose times are unknown.
  return GoalTreeChecks(goal_tree_, checker(), Point2{start.x, start.y}, problem().start_time, 0.0);
}

bool BidirectionalPlanner::join(const int a, const int b) {
  const Pose2& from = tree_.node(a).pose;
  const Pose2& meeting = goal_tree_.node(b).pose;
  const double gap = planarDistance(from, meeting);
  if (!(tree_.node(a).cost + gap + goal_tree_.node(b).cost < bestCost())) return false;
  const StartTreeChecks checks = edgeChecks(false);
  const int first = tree_.size();
  int parent = a;
  for (int g = gap > 0.0 ? b : goal_tree_.node(b).parent; g >= 0; g = goal_tree_.node(g).parent) {
    const Pose2& next = goal_tree_.node(g).pose;
    const Pose2 pose = tree_.poseUnder(Point2{next.x, next.y}, parent);
    if (!checks.edgeFreeUnder(parent, pose)) {
      // The grafted nodes are the newest, so removing them renumbers no other node.
      if (tree_.size() > first) tree_.removeSubtrees({first});
      return false;
    }
    parent = tree_.addNode(pose, parent);
  }
  for (int n = first; n < tree_.size(); ++n) noteNode(n);
  return true;
}

}  // namespace rrt_replanner
