// What the bidirectional planners share (rrt_connect, birrt_star): a start tree, driven away
// from its root, and a goal tree rooted at the goal position (its yaw free) and driven towards it
// (TreeDirection::kToRoot, its edges checked as GoalTreeChecks checks them, against what never
// moves: the robot's time at a goal-tree node is unknown while the tree grows).
//
// Where the trees meet, the goal tree's way from the meeting node to the goal is grafted onto the
// start tree, each edge checked again as a start-tree edge, at the time the robot drives it, from
// the turn on the spot at the start-tree node on; a graft that collides anywhere is dropped
// whole. So every solution is a path of tree() (the start tree with its grafts), exactly free
// under the checker like any start-tree path, and the goal-region bookkeeping of TreePlanner
// applies unchanged; goalTree() is the other tree, for drawing. Only a meeting that gives a
// cheaper path is grafted.
//
// The trees take turns at the samples (the goal tree's bias aims at the start); a sample the tree
// whose turn it is cannot grow towards (behind a wall from its nearest node) goes to the other
// tree, which may be on its side. Each sample is one iteration.
#pragma once

#include "rrt_replanner/planning/tree_checks.h"
#include "rrt_replanner/planning/tree_planner.h"

namespace rrt_replanner {

class BidirectionalPlanner : public TreePlanner {
 public:
  BidirectionalPlanner(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
                       const PlannerParams& params, std::mt19937_64& rng);
  void clear() override;
  const Tree& goalTree() const { return goal_tree_; }

 protected:
  void iterate() override;
  // Grows the start tree (or the goal tree) towards `target` and tries to join the trees at what
  // it added. Returns whether a node was added.
  virtual bool grow(bool in_start_tree, const Point2& target) = 0;
  GoalTreeChecks goalChecks() const;
  // Joins start-tree node `a` to goal-tree node `b` (the same position, or an edge apart) if the
  // joined path is cheaper than the best one and free. Returns whether it was grafted.
  bool join(int a, int b);

  Tree goal_tree_;

 private:
  bool start_tree_first_{true};
};

}  // namespace rrt_replanner
