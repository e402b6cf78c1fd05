// The moving obstacles as RRTX sees them: which edges of its graph the tracker's latest
// predictions block. An edge is checked as a goal-rooted tree's edge is (GoalTreeChecks::edgeFree):
// against the moving obstacles alone (walls and blocks were checked when it was added), at the
// earliest time the robot could be at its start, when that is within the horizon the predictions
// are trusted for; otherwise it is free.
//
// Which edges. The graph holds some ten edges per node, and near the traffic most of them meet
// a prediction at one time or another; checking them all every control cycle would cost most of
// the cycle for edges no path of the robot uses. An update checks only
// - edges that leave nodes near an obstacle's predicted sweep (a radius query around each sweep),
// - of nodes that may lie on the robot's way: the straight line from the robot plus their
//   cost-to-go within kCostSlack of the best way the graph offers (the informed set of RRTX's
//   graph, measured from the robot),
// - and of those the parent edge, which carries the cost-to-go; all the out-edges only of a node
//   whose parent edge is blocked, which its new parent is chosen from.
// It blocks those that collide, lets the graph rewire (the best way gets longer), and looks again,
// as far as the new best, until nothing new collides or after kMaxRounds rounds: what remains is
// caught by the exact check of the path handed out, which blocks it too. An edge blocked before
// is freed once it leaves the sweeps, checked again when it would be on a way within the bound,
// and stays blocked otherwise (so that a node behind the robot costs no check).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/nearest_neighbors.h"
#include "rrt_replanner/planning/rrtx_graph.h"

namespace rrt_replanner {

// What one update did, for the planner's report.
struct ObstacleUpdate {
  int checked{0};  // edges checked against the predictions
  int blocked{0};  // edges that became blocked
  int freed{0};    // edges that became free again
};

// The robot's situation an update is made for.
struct RobotMoment {
  Point2 position;
  double now{0.0};
  double horizon{0.0};  // s: how far ahead the predictions are trusted
  double reach{0.0};    // m: how far from the robot its edge onto the graph may go
};

class RrtxObstacles {
 public:
  // Rounds of checking the parent edges that a rewiring chose (see above).
  static constexpr int kMaxRounds = 16;
  // m: how much longer than the best way a way may be and still have its edges checked. The
  // robot's connection ranks ways by time, turns included, and may take one a little longer.
  static constexpr double kCostSlack = 2.0;

  // Forgets every blocked edge (a new graph).
  void clear() {
    blocked_.clear();
    last_best_ = RrtxNode::kInfinity;
  }
  // Brings the graph's blocked flags up to date with `checker`'s predictions. `nodes` indexes the
  // graph's nodes by position (the same numbers); max_edge_length: the longest edge the graph has.
  ObstacleUpdate update(RrtxGraph& graph, const NearestNeighbors& nodes,
                        const MotionChecker& checker, const RobotMoment& robot,
                        double max_edge_length);
  // An edge the exact check of a path found colliding: blocked in the graph now, and checked
  // again with the others on the next update.
  void block(RrtxGraph& graph, int from, int to);
  // The edges blocked now by the predictions, (from, to).
  const std::vector<std::pair<int, int>>& blocked() const { return blocked_; }

 private:
  // How long a way may be and still have its edges checked (see above).
  double wayBound(const RrtxGraph& graph, const NearestNeighbors& nodes, const RobotMoment& robot);

  std::vector<std::pair<int, int>> blocked_;
  double last_best_{RrtxNode::kInfinity};  // m: the best way's length when there was one
};

// Checks edges of one graph against one checker's predictions, each at most once.
class EdgeCollisions {
 public:
  // `graph` and `checker` must outlive this.
  EdgeCollisions(const RrtxGraph& graph, const MotionChecker& checker, const RobotMoment& robot);

  // Whether driving the graph's edge from -> to meets the predictions (see RrtxObstacles).
  bool collides(int from, int to);
  // Whether an edge starting at p could meet them at all: within the horizon, and near a sweep.
  bool mayCollide(const Point2& p, double max_edge_length) const;
  const std::vector<Box2>& sweeps() const { return sweeps_; }
  int checked() const { return checked_; }

 private:
  double earliestTime(const Point2& p) const;

  const RrtxGraph& graph_;
  const MotionChecker& checker_;
  RobotMoment robot_;
  std::vector<Box2> sweeps_;
  std::unordered_map<std::uint64_t, bool> answers_;
  int checked_{0};
};

}  // namespace rrt_replanner
