#include "rrt_replanner/planning/tree_extension.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace rrt_replanner {
namespace {

constexpr double kSamePosition = 1e-9;  // m

bool atTarget(const Tree& tree, const int node, const Point2& target) {
  const Pose2& pose = tree.node(node).pose;
  return norm(pose.x - target.x, pose.y - target.y) <= kSamePosition;
}

// Adds the edge from `parent` one step towards `to` if it is free; -1 otherwise.
int stepFrom(Tree& tree, const int parent, const Point2& to, const Growth& growth) {
  const Pose2 steered = steer(tree.node(parent).pose, to, growth.step_length);
  const Pose2 pose = tree.poseUnder(Point2{steered.x, steered.y}, parent);
  if (!growth.checks.edgeFreeUnder(parent, pose)) return -1;
  const int node = tree.addNode(pose, parent);
  growth.added(node);
  return node;
}

// `to` reached from the node within the detour radius nearest to it whose straight way there is
// free (one check of the whole way first, then its steps, each checked as an edge of its own).
int detourTo(Tree& tree, const Pose2& to, const int blocked, const Growth& growth) {
  const Point2 at{to.x, to.y};
  std::vector<int> near;
  tree.near(at, growth.detour_radius, near);
  std::vector<std::pair<double, int>> candidates;
  for (const int n : near) {
    if (n != blocked) candidates.emplace_back(planarDistance(tree.node(n).pose, to), n);
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [distance, n] : candidates) {
    if (distance <= kSamePosition) return -1;  // a node there already
    if (!growth.checks.edgeFreeUnder(n, tree.poseUnder(at, n))) continue;
    int last = n;
    while (!atTarget(tree, last, at)) {
      const int node = stepFrom(tree, last, at, growth);
      if (node < 0) break;
      last = node;
    }
    return last == n ? -1 : last;
  }
  return -1;
}

}  // namespace

int extendTowards(Tree& tree, const Point2& target, const Growth& growth) {
  const int nearest = tree.nearest(target);
  if (atTarget(tree, nearest, target)) return -1;
  const Pose2 steered = steer(tree.node(nearest).pose, target, growth.step_length);
  const Pose2 pose = tree.poseUnder(Point2{steered.x, steered.y}, nearest);
  if (!growth.checks.admits(pose, nearest)) return -1;
  if (growth.checks.edgeFreeUnder(nearest, pose)) {
    const int node = tree.addNode(pose, nearest);
    growth.added(node);
    return node;
  }
  return growth.detour_radius > 0.0 ? detourTo(tree, pose, nearest, growth) : -1;
}

Connection connectTowards(Tree& tree, const Point2& target, const Growth& growth) {
  Connection connection;
  for (;;) {
    const int node = extendTowards(tree, target, growth);
    if (node < 0) break;
    connection.last = node;
    if (atTarget(tree, node, target)) {
      connection.reached = true;
      return connection;
    }
  }
  // Blocked at once, or the nearest node was at the target before any step.
  if (connection.last < 0) {
    connection.last = tree.nearest(target);
    connection.reached = atTarget(tree, connection.last, target);
  }
  return connection;
}

}  // namespace rrt_replanner
