// The moving obstacles as RRTX sees them: which edges of its graph the tracker's latest
// predictions block. An edge is checked as a goal-rooted tree's edge is (GoalTreeChecks::edgeFree):
// against the moving obstacles alone (walls and blocks were checked when it was added), at the
// earliest time the robot could be at its start, when that is within the horizon the predictions
// are trusted for; otherwise it is free.
//
// Which edges. The graph holds some ten edges per node; checking each one every control cycle
// would cost most of a cycle for edges no path uses. Only the edges that leave nodes near an
// obstacle's predicted sweep can meet it (a radius query around each sweep), and of those only
// the parents' edges carry cost-to-go: a blocked edge that is not a parent changes nothing in the
// graph until the cascade makes it one. So an update checks the parent edges near the sweeps,
// blocks those that collide, lets the graph rewire, and checks the parent edges the rewiring chose,
// until no new parent edge collides (or a bounded number of rounds: what remains is caught by the
// exact check of the path handed out, which blocks it too). The edges blocked before are checked
// again, and freed when the predictions have moved on.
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
};

class RrtxObstacles {
 public:
  // Rounds of checking the parent edges that a rewiring chose (see above).
  static constexpr int kMaxRounds = 8;

  // Forgets every blocked edge (a new graph).
  void clear() { blocked_.clear(); }
  // Brings the graph's blocked flags up to date with `checker`'s predictions. `nodes` indexes the
  // graph's nodes by position (the same numbers); max_edge_length: the longest edge the graph has.
  ObstacleUpdate update(RrtxGraph& graph, const NearestNeighbors& nodes,
                        const MotionChecker& checker, const RobotMoment& robot,
                        double max_edge_length);
  // An edge the exact check of a path found colliding: blocked in the graph now, and checked
  // again with the others on the next update.
  void block(RrtxGraph& graph, int from, int to);
  // The edges blocked now, (from, to).
  const std::vector<std::pair<int, int>>& blocked() const { return blocked_; }

 private:
  std::vector<std::pair<int, int>> blocked_;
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
