#include "rrt_replanner/planning/rrt_star.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {

void RrtStar::iterate() {
  int nearest = -1;
  Pose2 steered;
  if (!sampleAndSteer(nearest, steered)) return;
  // The report checks CollisionFree(x_nearest, x_new) first. Lazily, the cheaper candidates are
  // tried first and the nearest node's edge only when none of them is free; a new pose that is
  // itself in collision is dropped before any edge.
  const bool lazy = params().informed;
  if (lazy ? checker().checkPose(steered, tree_.arrival(nearest, steered)).collides
           : !edgeFree(nearest, steered)) {
    return;
  }

  tree_.near(Point2{steered.x, steered.y}, searchRadius(), near_);
  const int parent = chooseParent(steered, nearest, !lazy, near_);
  if (parent < 0) return;
  const Pose2& p = tree_.node(parent).pose;
  const int added = tree_.addNode(
      Pose2{steered.x, steered.y, std::atan2(steered.y - p.y, steered.x - p.x)}, parent);
  rewire(added, near_);
  noteNode(added);
  updateBest();  // rewiring may have lowered the cost of goal nodes
}

double RrtStar::searchRadius() const {
  if (!params().shrinking_radius) return params().search_radius;
  // Informed sampling raises the density where samples fall: the measure is that of the region
  // sampled, the ellipse once there is one.
  return shrinkingRadius(params(), samplingMeasure(), tree_.size());
}

int RrtStar::chooseParent(const Pose2& new_pose, const int nearest, const bool nearest_free,
                          const std::vector<int>& near) {
  // Candidates cheaper than through the nearest node (whose edge is known to be free), taken
  // cheapest first; the first with a free edge wins, so only as many edges are checked as
  // needed. Picking the minimum each time beats sorting: the first candidate usually wins.
  std::vector<std::pair<double, int>>& candidates = candidates_;
  candidates.clear();
  const double nearest_cost =
      tree_.node(nearest).cost + planarDistance(tree_.node(nearest).pose, new_pose);
  candidates.emplace_back(nearest_cost, nearest);
  for (const int n : near) {
    if (n == nearest) continue;
    const double cost = tree_.node(n).cost + planarDistance(tree_.node(n).pose, new_pose);
    if (cost < nearest_cost) candidates.emplace_back(cost, n);
  }
  while (!candidates.empty()) {
    const auto best = std::min_element(candidates.begin(), candidates.end());
    const int n = best->second;
    if ((n == nearest && nearest_free) || edgeFree(n, new_pose)) return n;
    *best = candidates.back();
    candidates.pop_back();
  }
  return nearest_free ? nearest : -1;
}

bool RrtStar::subtreeFreeFrom(const int node, const Pose2& pose, const double time) const {
  // Depth first over the subtree with the times it would have: each edge from its parent's new
  // pose (only the subtree's root changes heading) at its parent's new time.
  std::vector<std::tuple<int, Pose2, double>> pending{{node, pose, time}};
  while (!pending.empty()) {
    const auto [n, at, t] = pending.back();
    pending.pop_back();
    for (const int child : tree_.node(n).children) {
      const Pose2& c = tree_.node(child).pose;
      if (!edgeFreeAt(at, t, c)) return false;
      pending.emplace_back(child, c, t + checker().edgeDuration(at, c));
    }
  }
  return true;
}

void RrtStar::rewire(const int new_node, const std::vector<int>& near) {
  const Pose2 x_new = tree_.node(new_node).pose;
  const double cost_new = tree_.node(new_node).cost;
  for (const int n : near) {
    if (n == tree_.node(new_node).parent) continue;
    const TreeNode& neighbour = tree_.node(n);
    if (!(cost_new + planarDistance(x_new, neighbour.pose) < neighbour.cost)) continue;
    if (!edgeFree(new_node, neighbour.pose)) continue;
    // Under its new parent the neighbour arrives with a new heading, and earlier: the turns it
    // then makes towards its children must be free, and with moving obstacles every edge below
    // it, which the robot would now drive at other times.
    const double heading = std::atan2(neighbour.pose.y - x_new.y, neighbour.pose.x - x_new.x);
    const Pose2 turned{neighbour.pose.x, neighbour.pose.y, heading};
    const double arrival = tree_.arrival(new_node, turned);
    bool free = true;
    if (checker().movingObstacles().empty()) {
      for (const int child : neighbour.children) {
        const Pose2& c = tree_.node(child).pose;
        if (!rotationFree(turned, arrival, std::atan2(c.y - turned.y, c.x - turned.x))) {
          free = false;
          break;
        }
      }
    } else {
      free = subtreeFreeFrom(n, turned, arrival);
    }
    if (free) tree_.reparent(n, new_node, heading);
  }
}

}  // namespace rrt_replanner
