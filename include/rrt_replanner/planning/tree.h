// A search tree of poses: parents, children, costs and times along the tree, and a kd-tree over
// the positions for nearest and radius queries. Costs are path lengths in the plane.
//
// Two directions: a start-rooted tree (RRT, RRT*) is driven away from its root, a goal-rooted one
// (Dynamic RRT) towards it. The direction decides what a node's yaw, cost and time mean.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "rrt_replanner/collision/edge_motion.h"
#include "rrt_replanner/planning/nearest_neighbors.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

enum class TreeDirection {
  // The robot drives from the root: a node's yaw is the heading of the edge that reaches it (the
  // root's: the start's), its cost the length from the root, its time when the robot gets there.
  kFromRoot,
  // The robot drives towards the root: a node's yaw is the heading of the edge that leaves it
  // for its parent (the root's is free), its cost the length to the root, its time how long the
  // drive to the root takes from there (turns at the nodes on the way included).
  kToRoot,
};

struct TreeNode {
  Pose2 pose;        // yaw: see TreeDirection
  int parent{-1};    // -1 for the root
  double cost{0.0};  // path length between the node and the root
  double time{0.0};  // see TreeDirection
  std::vector<int> children;
};

class Tree {
 public:
  explicit Tree(const EdgeTiming& timing = {}, TreeDirection direction = TreeDirection::kFromRoot)
      : timing_(timing), direction_(direction) {}
  TreeDirection direction() const { return direction_; }
  // The speeds that time edges (those of the checker the tree is checked with).
  void setTiming(const EdgeTiming& timing) { timing_ = timing; }

  void clear();
  int addRoot(const Pose2& pose, double time = 0.0);
  // Adds a node joined to `parent`; its cost is the parent's plus the planar distance, its time
  // the parent's plus the edge's duration at the timing speeds (driven in the tree's direction).
  int addNode(const Pose2& pose, int parent);
  // The pose of a node at `at` joined to `parent`: its yaw is the heading of the edge between them
  // as the robot drives it, away from the root or towards it (see TreeDirection).
  Pose2 poseUnder(const Point2& at, int parent) const;
  // Moves `node` under `new_parent`, with the yaw of the new edge, and propagates the change of
  // cost and time to every descendant (RRT*'s rewire).
  void reparent(int node, int new_parent, double new_yaw);
  // When a robot leaving `from` at its time reaches `to` (a start-rooted tree).
  double arrival(int from, const Pose2& to) const;
  // Removes every node of the subtrees under `roots` (each root and all its descendants, the
  // report's trimRRT done right) and renumbers the rest, keeping their order. Returns the new
  // index of every old node, -1 for the removed ones. Removing the root empties the tree.
  std::vector<int> removeSubtrees(const std::vector<int>& roots);
  // Whether `node` lies in the subtree under `ancestor` (itself included).
  bool inSubtree(int node, int ancestor) const;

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
  // Time of the edge between `child` (at pose `child_pose`) and `parent`, driven in the tree's
  // direction.
  double edgeTime(const Pose2& child_pose, int parent) const;

  EdgeTiming timing_;
  TreeDirection direction_;
  std::vector<TreeNode> nodes_;
  NearestNeighbors index_;
};

// The direction of travel from a to b.
inline double heading(const Pose2& a, const Pose2& b) { return std::atan2(b.y - a.y, b.x - a.x); }

// How a tree grows towards a sample: the pose at most `step_length` from `from` towards `target`
// (the target itself when it is that close), facing the direction of travel.
Pose2 steer(const Pose2& from, const Point2& target, double step_length);

}  // namespace rrt_replanner
