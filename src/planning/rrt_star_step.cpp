#include "rrt_replanner/planning/rrt_star_step.h"

#include <algorithm>

namespace rrt_replanner {

int RrtStarStep::extend(Tree& tree, const Point2& target, const double radius,
                        const EdgeChecks& checks) {
  const int nearest = tree.nearest(target);
  const Pose2 steered = steer(tree.node(nearest).pose, target, step_length_);
  if (planarDistance(tree.node(nearest).pose, steered) <= 1e-9) return -1;  // a node already
  if (!checks.admits(steered, nearest)) return -1;
  const Point2 at{steered.x, steered.y};
  if (rule_ == NearestRule::kCheckedFirst &&
      !checks.edgeFreeUnder(nearest, tree.poseUnder(at, nearest))) {
    return -1;
  }
  tree.near(at, radius, near_);
  if (rule_ == NearestRule::kAnyNeighbour &&
      std::find(near_.begin(), near_.end(), nearest) == near_.end()) {
    near_.push_back(nearest);
  }
  // chooseParent needs every neighbour's cost through it, rewire its distance: both in one pass.
  distances_.resize(near_.size());
  costs_through_.resize(near_.size());
  for (size_t k = 0; k < near_.size(); ++k) {
    const TreeNode& node = tree.node(near_[k]);
    distances_[k] = planarDistance(node.pose, at);
    costs_through_[k] = node.cost + distances_[k];
  }
  const int parent = chooseParent(tree, at, nearest, checks);
  if (parent < 0) return -1;
  const int added = tree.addNode(tree.poseUnder(at, parent), parent);
  rewire(tree, added, checks);
  return added;
}

int RrtStarStep::chooseParent(const Tree& tree, const Point2& at, const int nearest,
                              const EdgeChecks& checks) {
  // Candidates are taken cheapest first (ties by index) and the first with a free edge wins, so
  // only as many edges are checked as needed. The cheapest usually wins: one pass finds it, and
  // the others are listed only when its edge is blocked. Then picking the minimum each time beats
  // sorting: when the next one does not win either, every one is often checked anyway.
  const TreeNode& nearest_node = tree.node(nearest);
  const double nearest_cost = nearest_node.cost + planarDistance(nearest_node.pose, at);
  const auto candidate = [&](const size_t k) {
    return std::make_pair(costs_through_[k], near_[k]);
  };
  const auto eligible = [&](const std::pair<double, int>& c) {
    return c.second != nearest && (rule_ == NearestRule::kAnyNeighbour || c.first < nearest_cost);
  };
  std::pair<double, int> cheapest{nearest_cost, nearest};
  for (size_t k = 0; k < near_.size(); ++k) {
    const auto c = candidate(k);
    if (eligible(c) && c < cheapest) cheapest = c;
  }
  if (reaches(tree, at, cheapest.second, nearest, checks)) return cheapest.second;
  candidates_.clear();
  if (cheapest.second != nearest) candidates_.emplace_back(nearest_cost, nearest);
  for (size_t k = 0; k < near_.size(); ++k) {
    const auto c = candidate(k);
    if (eligible(c) && c != cheapest) candidates_.push_back(c);
  }
  while (!candidates_.empty()) {
    const auto best = std::min_element(candidates_.begin(), candidates_.end());
    const int n = best->second;
    *best = candidates_.back();
    candidates_.pop_back();
    if (reaches(tree, at, n, nearest, checks)) return n;
  }
  return -1;
}

bool RrtStarStep::reaches(const Tree& tree, const Point2& at, const int n, const int nearest,
                          const EdgeChecks& checks) const {
  if (n == nearest && rule_ == NearestRule::kCheckedFirst) return true;  // checked in extend
  return checks.edgeFreeUnder(n, tree.poseUnder(at, n));
}

void RrtStarStep::rewire(Tree& tree, const int added, const EdgeChecks& checks) const {
  const double cost_new = tree.node(added).cost;
  const int parent = tree.node(added).parent;
  for (size_t k = 0; k < near_.size(); ++k) {
    const int n = near_[k];
    if (n == parent || n == 0) continue;  // the root has no edge to move
    const TreeNode& neighbour = tree.node(n);
    if (!(cost_new + distances_[k] < neighbour.cost)) continue;
    const Pose2 moved = tree.poseUnder(Point2{neighbour.pose.x, neighbour.pose.y}, added);
    if (checks.reparentFree(n, added, moved)) tree.reparent(n, added, moved.yaw);
  }
}

}  // namespace rrt_replanner
