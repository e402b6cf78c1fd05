// BIT*: J. D. Gammell, T. D. Barfoot and S. S. Srinivasa, "Batch Informed Trees (BIT*):
// Informed asymptotically optimal anytime search", IJRR 39(5), 2020 (ICRA 2015). Samples come in
// batches (uniform, then from the informed ellipse of the best solution); each batch is searched
// like A* over the implicit random geometric graph of the samples and the tree: the candidate
// edges wait in a queue ordered by the cost of the best solution through them, g(v) + c(v, x) +
// h(x), and an edge is collision-checked only when it is the best one left and could still
// improve the solution. A batch ends when no edge left could (or none is left).
//
// Our robot turns on the spot at a node into the heading of the edge it leaves on, so an edge's
// validity depends on the heading its parent arrives with (the edges are checked as RrtStar's
// are, StartTreeChecks). A rewiring that moves a node under a new parent changes its heading,
// and the turns towards its children are checked again before the move (reparentFree); a moved
// node is searched from again with its new heading. Every edge handed out is free as checked.
//
// The budget: Termination::iterations counts samples drawn (one iteration, one sample, whether
// kept or dropped as in collision), so the budget rows of table1 compare planners at equal
// samples. A batch is searched when its last sample is drawn: the tree and the solution change
// in steps of a batch, and solve(1200) then solve(800) grows what solve(2000) grows. A time
// limit is honoured within a batch's search too: the search pauses there, and samples drawn
// while it is paused join the next batch.
#pragma once

#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/planning/bit_star_queue.h"
#include "rrt_replanner/planning/bit_star_samples.h"
#include "rrt_replanner/planning/tree_planner.h"

namespace rrt_replanner {

class BitStar : public TreePlanner {
 public:
  // Samples per batch after the first, which takes one and a half times as many. Measured on
  // report_static.yaml and its diagonal (20 seeds, time to 1.02x the achievable optimum): 150
  // then 100 reaches it soonest of 150 then 75, 100, 150 and of 120/80, 200/100; one size for
  // every batch (50, 100, 150, 200, 300) is slower, 150 the best of them.
  static constexpr int kDefaultBatchSize = 100;
  // The first batch's samples: it covers the whole arena, the later ones only the informed set,
  // which they sample as densely with fewer.
  static constexpr int firstBatchSize(const int batch_size) { return (3 * batch_size + 1) / 2; }

  // params.goal_bias is ignored: the goal region's centre and points on its rim are samples of
  // the first batch (not counted as iterations). Throws std::invalid_argument for bad params or
  // a batch_size below 1.
  BitStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
          const PlannerParams& params, std::mt19937_64& rng, int batch_size = kDefaultBatchSize);
  std::string name() const override { return "bit_star"; }
  // A time limit ends a batch's search too (the next solve() resumes it), checked between edges.
  PlannerStatus solve(const Termination& termination) override;
  void clear() override;

 protected:
  void iterate() override;

 private:
  using Clock = std::chrono::steady_clock;

  static constexpr int kRimSamples = 16;
  // m: the screen of blockedOnTheWay. Any spacing is sound; at half a metre a wall of any
  // thickness is found (the disk the screen tests has a radius of about 0.45 m).
  static constexpr double kScreenSpacing = 0.5;

  void addGoalSamples();
  void addSample(const Point2& p);
  void startBatch();
  // Searches the batch until no queued edge can improve the solution, or until deadline_.
  void search();
  // Queues the edges from tree node v that could improve the solution: to the samples near it
  // (those drawn since it was last searched from) and, the first time, to the tree's nodes it
  // would make cheaper (rewiring).
  void expand(int v);
  // The unconnected samples within the radius of node v drawn since batch `searched`.
  void nearSamples(int v, int searched);
  // Queues the nodes that could be on a better solution and may have new edges this batch.
  void queueVertices();
  // Fills fresh_near_ and fresh_begin_.
  void groupFreshSamplesByNode();
  void processEdge(const QueuedEdge& edge, const StartTreeChecks& checks);
  // Whether a point of the straight way between the two, kScreenSpacing apart, is where the
  // robot meets a wall or a block at every yaw: then any edge between them collides, and one
  // distance per nearby block says so before the swept check. Most edges BIT* checks in walled
  // worlds cross a wall (the heuristic does not see walls), and fail: this is their test.
  bool blockedOnTheWay(const Point2& from, const Point2& to) const;
  void connect(int v, int sample, const StartTreeChecks& checks);
  void rewire(int v, int node, const StartTreeChecks& checks);
  void queueVertex(int v);

  // Samples the batch being drawn takes before its search.
  int batchTarget() const;
  // Admissible estimates of the cost from the start and to the goal region.
  double costFromStart(const Point2& p) const;
  double costToGoal(const Point2& p) const;
  double solutionCost() const { return bestCost(); }

  std::shared_ptr<const MotionChecker> checker_;
  Point2 start_;
  Point2 goal_;
  int batch_size_;

  BitStarSamples samples_;
  int batch_{0};
  int pending_{0};         // samples drawn for the next batch
  bool searching_{false};  // a batch's search was cut short by a time limit
  Clock::time_point deadline_{Clock::time_point::max()};
  double radius_{0.0};
  // Per tree node: the batch it was last searched from in, -1 when never with its current heading.
  std::vector<int> searched_in_;
  // For each node searched from in the last batch, the new batch's samples within the radius:
  // node v's are fresh_near_[fresh_begin_[v], fresh_begin_[v + 1]). One query per new sample
  // instead of one per node.
  std::vector<int> fresh_near_;
  std::vector<int> fresh_begin_;
  SearchQueue queue_;
  std::vector<int> near_;  // scratch
};

}  // namespace rrt_replanner
