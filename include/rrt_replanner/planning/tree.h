// A search tree of poses: parents, children, costs from the root, and a kd-tree over the
// positions for nearest and radius queries. Costs are path lengths in the plane.
#pragma once

#include <memory>
#include <vector>

#include "rrt_replanner/collision/edge_motion.h"
#include "rrt_replanner/planning/nearest_neighbors.h"
#include "rrt_replanner/world/pose2.h"

namespace rrt_replanner {

struct TreeNode {
  Pose2 pose;        // yaw: the heading of the edge that reaches it (the root: the start's)
  int parent{-1};    // -1 for the root
  double cost{0.0};  // length of the path from the root
  double time{0.0};  // when the robot gets there driving the tree's edges (moving obstacles)
  std::vector<int> children;
};

class Tree {
 public:
  explicit Tree(const EdgeTiming& timing = {}) : timing_(timing) {}
  // The speeds that time edges (those of the checker the tree is checked with).
  void setTiming(const EdgeTiming& timing) { timing_ = timing; }

  void clear();
  int addRoot(const Pose2& pose, double time = 0.0);
  // Adds a node reached from `parent`; its cost is the parent's plus the planar distance, its
  // time the parent's plus the edge's duration at the timing speeds.
  int addNode(const Pose2& pose, int parent);
  // Moves `node` under `new_parent`, with the yaw of the new edge, and propagates the change of
  // cost and time to every descendant (RRT*'s rewire).
  void reparent(int node, int new_parent, double new_yaw);
  // When a robot leaving `from` at its time reaches `to`.
  double arrival(int from, const Pose2& to) const;

  const TreeNode& node(int i) const { return nodes_[i]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }

  int nearest(const Point2& p) const { return index_.nearest(p); }
  // Indices closer than `radius` to p (deterministic order).
  void near(const Point2& p, double radius, std::vector<int>& out) const {
    index_.withinRadius(p, radius, out);
  }

  // Root first.
  std::vector<Pose2> pathTo(int node) const;

 private:
  EdgeTiming timing_;
  std::vector<TreeNode> nodes_;
  NearestNeighbors index_;
};

inline double planarDistance(const Pose2& a, const Pose2& b) { return norm(b.x - a.x, b.y - a.y); }

}  // namespace rrt_replanner
