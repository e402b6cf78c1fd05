// RRTX: M. Otte and E. Frazzoli, "RRTX: Asymptotically optimal single-query sampling-based motion
// planning with quick replanning", IJRR 2016. A shortest-path graph rooted at the goal
// (RrtxGraph) grows with the paper's shrinking ball, min(gamma (log n / n)^(1/2), delta), its
// steering distance (step_length) as delta; the tracker's predictions block the
// edges they meet and free them again when they move on (RrtxObstacles), and the graph's rewiring
// cascade keeps every node's cost-to-go up to date, so that the robot reconnects to a graph that
// already routes round the traffic, instead of regrowing a trimmed tree (Dynamic RRT) or a new one
// (Modified RRT*).
//
// Time, as for Dynamic RRT: an edge is checked against the predictions at the earliest time the
// robot could be at its start, when that is within the horizon, and the path handed out is
// checked exactly, from the robot's pose and time (firstContactOnPath); a graph edge that fails
// there is blocked and the next way tried.
//
// Walls and blocks never move: an edge's static check holds for the graph's lifetime (at the
// margin the graph was grown with), and obstacle updates and path checks look at the traffic
// alone. Parents change as the graph rewires, so the turn the robot makes at a node is not known
// when the node is added: a node joins only where the robot can turn on the spot at every yaw, and
// then every path through the graph is free of walls and blocks, its turns included. The price: no
// node lies in a passage narrower than the robot's circumcircle, and a way through one needs an
// edge across it (report.yaml's way along its top wall, past block_2, is too long for that).
//
// Changes to the paper for a robot among moving obstacles, each for a reason:
// - The robot is not a node: it connects to the graph as Dynamic RRT's robot does (the best free
//   edge from its pose, by time to go, whose path passes the exact check; a short first move when
//   no edge is free). v_bot is the node the robot drives to next, and bounds reduceInconsistency.
// - Obstacles are edges in the predicted sweep over the horizon, checked lazily: only near the
//   robot's best ways, parent edges first (rrtx_obstacles.h).
// - Under a smaller margin than the graph's (a robot in a tight spot) the graph does not grow;
//   a larger one roots a new graph.
// - Growth: the first plan for a goal draws the whole budget, as the other planners do; a replan
//   that finds no path draws a share of it; every control cycle without a replan draws a smaller
//   share (improve()), and the robot switches to the graph's shorter path when one appears. The
//   graph stops growing at a cap, so a long episode keeps its memory and latency bounded.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rrt_replanner/collision/edges_from_pose.h"
#include "rrt_replanner/planning/nearest_neighbors.h"
#include "rrt_replanner/planning/replanning_planner.h"
#include "rrt_replanner/planning/rrtx_graph.h"
#include "rrt_replanner/planning/rrtx_obstacles.h"
#include "rrt_replanner/planning/sampler.h"

namespace rrt_replanner {

// What the last replan or improvement did.
struct RrtxReport {
  bool rebuilt{false};    // a new graph was grown (first plan, new goal, larger margin)
  long iterations{0};     // samples drawn
  int connections{0};     // robot-to-graph connections tried
  int path_blocked{0};    // graph edges the exact path check blocked
  ObstacleUpdate update;  // the last obstacle update
};

class Rrtx : public ReplanningPlanner {
 public:
  Rrtx(const PlannerParams& params, double horizon, std::mt19937_64& rng);

  std::string name() const override { return "rrtx"; }
  void reset() override;
  PlannerStatus replan(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker,
                       const Termination& budget) override;
  bool improve(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker,
               const Termination& budget, double to_beat) override;
  const std::vector<Pose2>& path() const override { return path_; }
  // The graph's shortest-path tree (its parent edges), built when asked.
  const Tree* tree() const override;
  long lastSamples() const override { return report_.iterations; }

  const RrtxGraph& graph() const { return graph_; }
  const RrtxObstacles& obstacles() const { return obstacles_; }
  const RrtxReport& lastReport() const { return report_; }
  // The graph node the robot drives to next (-1: none).
  int robotNode() const { return graph_.robotNode(); }

  // m: the graph's epsilon-consistency. Cost differences below it change nothing the robot
  // drives (the follower stops 0.1 m short of a path's end), and a smaller one makes every
  // update cascade further.
  static constexpr double kEpsilon = 0.05;
  // Samples of a replan that finds no path at once, and of an improvement, as shares of the
  // iteration budget (the first plan draws all of it).
  static constexpr double kReplanShare = 0.1;
  static constexpr double kImproveShare = 0.01;
  // The graph's cap: four iteration budgets, and at most two nodes per square metre of the arena
  // (some six neighbours in the 1 m ball, 1800 nodes in a 30 m x 30 m arena). Then it stops
  // growing: the robot reconnects within the search radius, so a denser graph buys little, and
  // every obstacle update and cascade pays for it. Measured over 20 seeds at 1000 iterations,
  // against four per square metre: short_crossing.yaml (14 m x 10 m) 13.4 s to the goal
  // against 16.4 s, replans 0.4 / 1.7 ms median / p99 against 2.5 / 15 ms; traffic.yaml 35.0 s
  // against 34.2 s, replans 0.5 / 2.6 ms against 0.9 / 15 ms. One per square metre was slower on
  // both (15.8 s, 38.5 s).
  static constexpr long kMaxGraphBudgets = 4;
  static constexpr double kMaxDensity = 2.0;  // nodes per square metre
  // Connections tried from the end of each short first move (see DynamicRrt).
  static constexpr size_t kBridgeCandidates = 4;
  static constexpr int kBridgeDirections = 12;
  // Times the exact path check may block an edge and send the connection round again.
  static constexpr int kMaxReconnections = 16;

 private:
  // Takes the problem's robot, time and checker; roots a new graph at a new goal, or when the
  // margin grew beyond the one the graph was checked with.
  void prepare(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker);
  void growGraph(const Termination& budget);
  // Whether the robot can turn on the spot at p, at every yaw, among walls and blocks.
  bool turnFree(const Point2& p) const;
  // Whether the straight drive from a to b is free of walls and blocks.
  bool staticEdgeFree(const Point2& a, const Point2& b) const;
  // One sample: a node added, or -1.
  int extend();
  void updateObstacles();
  // Connects the robot to the graph through a path shorter than max_length that passes the exact
  // check; path_ has it. `bridges`: through a short first move when no edge from the robot is free.
  bool connect(double max_length, bool bridges);
  bool connectFrom(const std::vector<Pose2>& prefix, EdgesFromPose& edges, size_t max_candidates,
                   double max_length, bool& any_edge_free);
  // The nodes near `from` with a way to the goal shorter than max_length from there, fastest first.
  std::vector<std::pair<double, int>> candidates(const Pose2& from, double max_length) const;
  // `prefix`, then the graph's path from node v to the goal; `nodes` gets the graph node of each
  // waypoint (-1 for the prefix).
  std::vector<Pose2> pathThrough(const std::vector<Pose2>& prefix, int v,
                                 std::vector<int>& nodes) const;
  // The node of path_ the robot at robot_ drives to next.
  int nodeAhead() const;
  long maxGraphSize(const Termination& budget) const;

  PlannerParams params_;
  double horizon_;
  std::mt19937_64& rng_;
  RrtxGraph graph_;
  NearestNeighbors nodes_;  // the graph's node positions, by the graph's numbers
  RrtxObstacles obstacles_;
  std::optional<Sampler> sampler_;
  long max_size_{0};
  double max_edge_{0.0};  // m: the longest edge added
  // This call's inputs.
  std::shared_ptr<const MotionChecker> checker_;
  Pose2 robot_;
  double now_{0.0};
  Point2 goal_;
  double graph_margin_{0.0};  // the margin the graph's edges were checked with
  std::vector<Pose2> path_;
  std::vector<int> path_nodes_;  // the graph node of each waypoint of path_, -1 for none
  RrtxReport report_;
  std::optional<EdgesFromPose> from_robot_;
  std::vector<std::optional<EdgesFromPose>> from_bridge_;
  mutable std::optional<Tree> shown_;  // tree()'s, until the graph changes
};

}  // namespace rrt_replanner
