#include "rrt_replanner/planning/birrt_star.h"

#include <algorithm>

namespace rrt_replanner {

BiRrtStar::BiRrtStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
                     const PlannerParams& params, std::mt19937_64& rng)
    : BidirectionalPlanner(std::move(checker), problem, params, rng),
      step_(params.step_length, NearestRule::kCheckedFirst) {}

bool BiRrtStar::grow(const bool in_start_tree, const Point2& target) {
  const double radius = params().search_radius;
  const GoalTreeChecks goal_checks = goalChecks();
  const int added = in_start_tree
                        ? step_.extend(tree_, target, radius, edgeChecks(false), edgeChecks(true))
                        : step_.extend(goal_tree_, target, radius, goal_checks, goal_checks);
  if (added < 0) return false;
  if (in_start_tree) noteNode(added);
  joinNear(added, in_start_tree);
  return true;
}

void BiRrtStar::joinNear(const int added, const bool in_start_tree) {
  const Tree& grown = in_start_tree ? tree_ : goal_tree_;
  const Tree& other = in_start_tree ? goal_tree_ : tree_;
  const Pose2& at = grown.node(added).pose;
  other.near(Point2{at.x, at.y}, params().search_radius, near_);
  candidates_.clear();
  for (const int n : near_) {
    const TreeNode& node = other.node(n);
    const double cost = grown.node(added).cost + planarDistance(at, node.pose) + node.cost;
    if (cost < bestCost()) candidates_.emplace_back(cost, n);
  }
  std::sort(candidates_.begin(), candidates_.end());
  for (const auto& [cost, n] : candidates_) {
    // join() checks the cost again: a graft before this one may have lowered the best.
    if (in_start_tree ? join(added, n) : join(n, added)) return;
  }
}

}  // namespace rrt_replanner
