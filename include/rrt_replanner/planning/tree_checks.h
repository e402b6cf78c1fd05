// The edge checks of a search tree, one class for each direction (TreeDirection), behind the
// questions the RRT* step asks (EdgeChecks). A start-rooted tree knows when the robot is at each
// node, so an edge is checked against the moving obstacles from its parent's time. A goal-rooted
// tree does not (the robot's way onto it is unknown while it grows): an edge is checked at the
// earliest time the robot could be there, when that is within the horizon the predictions are
// trusted for, and against what never moves otherwise.
#pragma once

#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/tree.h"

namespace rrt_replanner {

// What growing a tree (RrtStarStep) asks about its edges, answered for the tree's direction.
class EdgeChecks {
 public:
  virtual ~EdgeChecks() = default;
  // A cheap test, before any edge is checked, that a new node at `pose` (steered from node
  // `nearest`) may join the tree at all.
  virtual bool admits(const Pose2& pose, int nearest) const = 0;
  // Whether the edge between node `parent` and a new node at `child` (its yaw as
  // Tree::poseUnder gives it) is free.
  virtual bool edgeFreeUnder(int parent, const Pose2& child) const = 0;
  // Whether node n may move under `new_parent`, where its pose becomes `moved`: the new edge is
  // free, and so is what the move changes below n.
  virtual bool reparentFree(int n, int new_parent, const Pose2& moved) const = 0;
};

// A start-rooted tree (TreeDirection::kFromRoot): every edge is driven from its parent, leaving
// at the parent's time.
class StartTreeChecks : public EdgeChecks {
 public:
  // `screen_poses`: admits() drops a new pose whose footprint collides when the robot would get
  // there from the nearest node (lazy checking: the edges come later, cheapest first); false,
  // admits() takes every pose. `tree` and `checker` must outlive this.
  StartTreeChecks(const Tree& tree, const MotionChecker& checker, bool screen_poses);

  bool admits(const Pose2& pose, int nearest) const override;
  // The edge arrives with its own heading, whatever child.yaw says.
  bool edgeFreeUnder(int parent, const Pose2& child) const override;
  // The edge from new_parent, then, without moving obstacles, the turns at n onto its children's
  // edges; with them, every edge below n, which the robot would now drive at other times.
  bool reparentFree(int n, int new_parent, const Pose2& moved) const override;

 private:
  // The edge from `from` (a pose, not a node) leaving at time t to (to.x, to.y), arriving with
  // the edge's heading.
  bool edgeFreeAt(const Pose2& from, double t, const Pose2& to) const;
  // Whether every edge below `node` is free when the robot is at `node` with `pose` at `time`.
  bool subtreeFreeFrom(int node, const Pose2& pose, double time) const;

  const Tree& tree_;
  const MotionChecker& checker_;
  bool screen_poses_;
};

// Where each moving obstacle may be between now and now + horizon (the box of its predicted
// positions), grown by its circumradius and the robot's (with the margin): an edge whose box
// misses every sweep cannot meet the predictions, whenever it is driven.
std::vector<Box2> predictedSweeps(const MotionChecker& checker, double now, double horizon);

// A goal-rooted tree (TreeDirection::kToRoot) for a robot at `robot` at time `now`, trusting
// predictions `horizon` seconds ahead: every edge is driven from the child to its parent.
class GoalTreeChecks : public EdgeChecks {
 public:
  // `tree` and `checker` must outlive this.
  GoalTreeChecks(const Tree& tree, const MotionChecker& checker, const Point2& robot, double now,
                 double horizon);

  // Inside the arena, and not where the robot meets something at every yaw (blockedAt): most
  // samples that find no parent lie there (a repair samples around the robot, where the traffic
  // is), and one distance per obstacle says so instead of a swept check for each neighbour's edge.
  bool admits(const Pose2& pose, int nearest) const override;
  bool edgeFreeUnder(int parent, const Pose2& child) const override {
    return edgeFree(child, parent);
  }
  // The edge from n to new_parent, and the turns at n from its children's edges onto it (against
  // walls and blocks: the children's edges are timed from the robot, not from n).
  bool reparentFree(int n, int new_parent, const Pose2& moved) const override;

  // The pose a robot drives to when it reaches node n arriving with `yaw`: the node's own (its
  // yaw is that of its edge to the parent, so the edge ends with the turn onto it), or, at the
  // root, where the goal's yaw is free, no turn.
  Pose2 driveTarget(int n, double yaw) const;
  // The earliest the robot can be at p: now plus the straight line at the timing speed.
  double earliestTime(const Point2& p) const;
  // Whether driving from `from` to node n is free: statically, and against the predictions at
  // earliestTime(from) when that is within the horizon.
  bool edgeFree(const Pose2& from, int n) const;
  // Whether every edge from p fails edgeFree, whatever node it goes to, because the robot meets
  // something at p at every yaw (MotionChecker::collidesAtEveryYaw, under the same rule for the
  // predictions as edgeFree). False says nothing.
  bool blockedAt(const Point2& p) const;
  // The nodes whose edge to their parent the predictions make collide (the root has no edge),
  // against the moving obstacles alone. Only edges near the obstacles' predicted sweep over the
  // horizon are checked.
  std::vector<int> collidingEdges() const;
  // The nodes whose edge to their parent meets a wall or a block (a larger margin than before).
  std::vector<int> staticallyCollidingEdges() const;

 private:
  const Tree& tree_;
  const MotionChecker& checker_;
  Point2 robot_;
  double now_;
  double horizon_;
};

}  // namespace rrt_replanner
