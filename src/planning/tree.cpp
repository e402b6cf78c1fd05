#include "rrt_replanner/planning/tree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrt_replanner {

void Tree::clear() {
  nodes_.clear();
  index_.clear();
}

int Tree::addRoot(const Pose2& pose, const double time) {
  clear();
  nodes_.push_back(TreeNode{pose, -1, 0.0, time, {}});
  index_.add(Point2{pose.x, pose.y});
  return 0;
}

double Tree::arrival(const int from, const Pose2& to) const {
  return nodes_[from].time + EdgeMotion::naturalDuration(nodes_[from].pose, to, timing_);
}

double Tree::edgeTime(const Pose2& child_pose, const int parent) const {
  const TreeNode& p = nodes_[parent];
  if (direction_ == TreeDirection::kFromRoot) {
    return EdgeMotion::naturalDuration(p.pose, child_pose, timing_);
  }
  // Towards the root: no turn at the root (the goal's yaw is free), else the turn at the parent
  // onto its own edge.
  const Pose2 to = p.parent < 0 ? Pose2{p.pose.x, p.pose.y, child_pose.yaw} : p.pose;
  return EdgeMotion::naturalDuration(child_pose, to, timing_);
}

int Tree::addNode(const Pose2& pose, const int parent) {
  const int id = size();
  const TreeNode& p = nodes_[parent];
  nodes_.push_back(TreeNode{
      pose, parent, p.cost + planarDistance(p.pose, pose), p.time + edgeTime(pose, parent), {}});
  nodes_[parent].children.push_back(id);
  index_.add(Point2{pose.x, pose.y});
  return id;
}

Pose2 Tree::poseUnder(const Point2& at, const int parent) const {
  const Pose2& p = nodes_[parent].pose;
  if (direction_ == TreeDirection::kFromRoot) {
    return Pose2{at.x, at.y, std::atan2(at.y - p.y, at.x - p.x)};
  }
  return Pose2{at.x, at.y, std::atan2(p.y - at.y, p.x - at.x)};
}

void Tree::reparent(const int node, const int new_parent, const double new_yaw) {
  TreeNode& n = nodes_[node];
  std::vector<int>& siblings = nodes_[n.parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  n.parent = new_parent;
  n.pose.yaw = new_yaw;
  nodes_[new_parent].children.push_back(node);
  // Propagate the new cost down the subtree (iteratively: subtrees can be deep).
  std::vector<int> pending{node};
  while (!pending.empty()) {
    const int i = pending.back();
    pending.pop_back();
    TreeNode& child = nodes_[i];
    const TreeNode& parent = nodes_[child.parent];
    child.cost = parent.cost + planarDistance(parent.pose, child.pose);
    child.time = parent.time + edgeTime(child.pose, child.parent);
    pending.insert(pending.end(), child.children.begin(), child.children.end());
  }
}

std::vector<int> Tree::removeSubtrees(const std::vector<int>& roots) {
  std::vector<char> removed(nodes_.size(), 0);
  std::vector<int> pending(roots.begin(), roots.end());
  while (!pending.empty()) {
    const int i = pending.back();
    pending.pop_back();
    if (removed[i]) continue;
    removed[i] = 1;
    pending.insert(pending.end(), nodes_[i].children.begin(), nodes_[i].children.end());
  }
  std::vector<int> renumbered(nodes_.size(), -1);
  if (!nodes_.empty() && removed[0]) {
    clear();
    return renumbered;
  }
  std::vector<TreeNode> kept;
  kept.reserve(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (removed[i]) continue;
    renumbered[i] = static_cast<int>(kept.size());
    kept.push_back(std::move(nodes_[i]));
  }
  // A kept node's parent is kept (else the node would be in a removed subtree); children may go.
  for (TreeNode& n : kept) {
    if (n.parent >= 0) n.parent = renumbered[n.parent];
    size_t kept_children = 0;
    for (const int c : n.children) {
      if (renumbered[c] >= 0) n.children[kept_children++] = renumbered[c];
    }
    n.children.resize(kept_children);
  }
  nodes_ = std::move(kept);
  index_.removeAndRenumber(renumbered);
  return renumbered;
}

bool Tree::inSubtree(int node, const int ancestor) const {
  for (; node >= 0; node = nodes_[node].parent) {
    if (node == ancestor) return true;
  }
  return false;
}

std::vector<Pose2> Tree::pathTo(int node) const {
  std::vector<Pose2> path;
  for (; node >= 0; node = nodes_[node].parent) path.push_back(nodes_[node].pose);
  std::reverse(path.begin(), path.end());
  return path;
}

Pose2 steer(const Pose2& from, const Point2& target, const double step_length) {
  const double dx = target.x - from.x, dy = target.y - from.y;
  const double distance = norm(dx, dy);
  const double yaw = std::atan2(dy, dx);
  if (distance <= step_length) return Pose2{target.x, target.y, yaw};
  const double f = step_length / distance;
  return Pose2{from.x + f * dx, from.y + f * dy, yaw};
}

}  // namespace rrt_replanner
