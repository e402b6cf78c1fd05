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

int Tree::addNode(const Pose2& pose, const int parent) {
  const int id = size();
  const TreeNode& p = nodes_[parent];
  nodes_.push_back(
      TreeNode{pose, parent, p.cost + planarDistance(p.pose, pose), arrival(parent, pose), {}});
  nodes_[parent].children.push_back(id);
  index_.add(Point2{pose.x, pose.y});
  return id;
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
    child.time = parent.time + EdgeMotion::naturalDuration(parent.pose, child.pose, timing_);
    pending.insert(pending.end(), child.children.begin(), child.children.end());
  }
}

std::vector<Pose2> Tree::pathTo(int node) const {
  std::vector<Pose2> path;
  for (; node >= 0; node = nodes_[node].parent) path.push_back(nodes_[node].pose);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace rrt_replanner
