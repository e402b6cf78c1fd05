// Dynamic RRT: D. Ferguson, N. Kalra and A. Stentz, "Replanning with RRTs", ICRA 2006 (the
// report's Algorithms 5-8). The tree is rooted at the goal and grown towards the robot, which
// drives up it towards the root. On every replan the edges that the latest predictions make
// collide are invalidated, every node below an invalid one is trimmed with it (the report's
// trimRRT marked only direct children), and the tree regrows until it reaches the robot
// again, its samples biased towards the robot and the old path's waypoints (the waypoint cache of
// Bruce & Veloso's ERRT, 2002).
//
// Time. In a goal-rooted tree a node's time depends on the path the robot takes to it, unknown
// while growing: tree edges are checked against the predictions at the earliest time the robot
// could be there (now plus the straight-line distance at the timing speed), when that is within
// the horizon. The path handed out is then checked exactly, from the robot's pose and time
// (firstContactOnPath); a tree edge that fails there is invalidated and trimmed too. Walls and
// blocks never change, so an edge's static validity holds for the tree's lifetime (at the margin
// the tree was grown with): invalidation and the path check of a repair look at the traffic alone,
// and the one edge they do not cover, from the robot onto the tree, is checked against everything.
//
// Growth is RRT*'s step (RrtStarStep) with costs as lengths to the goal, so the tree the robot
// keeps reusing stays a good one; repairs use Karaman & Frazzoli's shrinking radius (a tree
// that lives long gets dense: the report's fixed 5 m would make every sample meet hundreds of
// neighbours). The first plan grows for the whole budget with the report's fixed radius, as the
// Modified RRT* plans do; a repair stops as soon as the robot is reached, or after a share of the
// budget (the tree keeps what grew: the next call goes on from there).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rrt_replanner/collision/edges_from_pose.h"
#include "rrt_replanner/planning/replanning_planner.h"
#include "rrt_replanner/planning/rrt_star_step.h"
#include "rrt_replanner/planning/sampler.h"
#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {

// What one replan did.
struct RepairReport {
  bool rebuilt{false};  // a new tree was grown (first plan, new goal, larger margin)
  int invalidated{0};   // edges found colliding with the predictions
  int trimmed{0};       // nodes removed with them (invalid nodes and their descendants)
  long iterations{0};   // samples drawn
  int connections{0};   // robot-to-tree connections tried
};

class DynamicRrt : public ReplanningPlanner {
 public:
  DynamicRrt(const PlannerParams& params, double horizon, std::mt19937_64& rng);

  std::string name() const override { return "drrt"; }
  void reset() override;
  PlannerStatus replan(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker,
                       const Termination& budget) override;
  const std::vector<Pose2>& path() const override { return path_; }
  const Tree* tree() const override { return &tree_; }
  long lastSamples() const override { return report_.iterations; }
  const RepairReport& lastRepair() const { return report_; }

  // Probability of sampling the robot while repairing (growing: PlannerParams::goal_bias).
  static constexpr double kRepairRobotBias = 0.2;
  // Probability of sampling near a waypoint of the previous path while repairing.
  static constexpr double kWaypointBias = 0.3;
  static constexpr double kWaypointSpread = 1.0;  // m, standard deviation around a waypoint
  // Samples of a repair, as a share of the iteration budget (the first plan draws all of it).
  static constexpr double kRepairShare = 0.1;
  // A repair prunes a tree of this many times the iteration budget (farthest leaves first).
  static constexpr long kMaxTreeSize = 2;
  // Connections tried per attempt, nearest in time to the goal first: from the robot, every node
  // within the search radius (edges that turn into something cost next to nothing, see
  // EdgesFromPose; the 16 best alone left robots waiting: 892 failed replans in 40 zero-latency
  // traffic episodes against 589), from the end of each short first move the first few.
  static constexpr size_t kConnectionCandidates = std::numeric_limits<size_t>::max();
  static constexpr size_t kBridgeCandidates = 4;
  // Directions of the short first moves tried when no node is reachable straight from the robot.
  static constexpr int kBridgeDirections = 12;

 private:
  GoalTreeChecks checks() const;
  // Keeps the tree for the same goal (trimming what a larger margin makes collide), or roots a new
  // one at a new goal.
  void prepareTree(const Point2& goal);
  void trim(const std::vector<int>& invalid);
  // Removes leaves, farthest from the robot first, until the tree has `size` nodes or no leaves
  // are left to remove in one pass.
  void pruneLeaves(int size);
  // Grows the tree within `budget` (a repair: a share of it, and only until the robot is reached).
  // Returns whether it connected the robot.
  bool grow(const Termination& budget, bool repairing);
  // One sample: a node added (the RRT* step), or -1.
  int extend(bool repairing);
  Point2 sampleTarget(bool repairing);
  // Connects the robot to the tree through the best free edge whose whole path is free over
  // the horizon, or, when no edge from the robot is free, through one short move first; trims
  // tree edges that fail the exact check. `only`: try that node alone, straight from the robot.
  bool connect(int only = -1);
  // The same from the end of `prefix` (the robot's pose first), where `edges` start, trying at
  // most `max_candidates` nodes; any_edge_free: whether some edge from there was free.
  bool connectFrom(const std::vector<Pose2>& prefix, EdgesFromPose& edges, int only,
                   size_t max_candidates, bool& any_edge_free);
  // The nodes to try connecting `from` to, by the time from there to the goal, fastest first.
  std::vector<std::pair<double, int>> connectionCandidates(const GoalTreeChecks& check,
                                                           const Pose2& from, int only,
                                                           size_t max_candidates);
  // `prefix`, then up the tree from node s to the root.
  std::vector<Pose2> pathUpTree(const std::vector<Pose2>& prefix, int s) const;
  // `path` (pathUpTree(prefix, s)) meets the traffic on its edge into path[waypoint]: if that is
  // a tree edge, trims it with all below it. Returns whether it did.
  bool trimContact(const std::vector<Pose2>& path, size_t prefix_size, int waypoint, int s);

  PlannerParams params_;
  double horizon_;
  std::mt19937_64& rng_;
  Tree tree_;
  RrtStarStep step_;
  std::optional<Sampler> sampler_;
  // This replan's inputs.
  std::shared_ptr<const MotionChecker> checker_;
  Pose2 robot_;
  double now_{0.0};
  Point2 goal_;
  double tree_margin_{0.0};  // the margin the tree's edges were checked with
  std::vector<Pose2> path_;
  std::vector<Pose2> waypoints_;  // of the last path found, for the sampling bias
  RepairReport report_;
  // This replan's edges from the robot and from the end of each short first move (connect()).
  std::optional<EdgesFromPose> from_robot_;
  std::vector<std::optional<EdgesFromPose>> from_bridge_;
  std::vector<int> near_;  // scratch
};

}  // namespace rrt_replanner
