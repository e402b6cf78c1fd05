#include "rrt_replanner/planning/bit_star.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrt_replanner {

namespace {

// BIT* samples the informed set once solved and reaches the goal through samples of its own.
PlannerParams bitStarParams(PlannerParams params) {
  params.validate();  // the caller's, before BIT*'s own values replace some
  params.informed = true;
  params.goal_bias = 0.0;
  return params;
}

}  // namespace

BitStar::BitStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
                 const PlannerParams& params, std::mt19937_64& rng, const int batch_size)
    : TreePlanner(checker, problem, bitStarParams(params), rng),
      checker_(std::move(checker)),
      start_{problem.start.x, problem.start.y},
      goal_(problem.goal),
      batch_size_(batch_size) {
  if (batch_size_ < 1) throw std::invalid_argument("batch_size must be at least 1");
  clear();
}

void BitStar::clear() {
  TreePlanner::clear();
  samples_.clear();
  addGoalSamples();
  batch_ = 0;
  pending_ = 0;
  searched_in_.clear();
  queue_.clear();
  searching_ = false;
}

void BitStar::addGoalSamples() {
  // The goal region's centre and points just inside its rim: a path ends where it enters the
  // region, and 16 directions leave at most 1 % of the tolerance to the best entry point.
  addSample(goal_);
  const double rim = 0.99 * params().goal_tolerance;
  for (int k = 0; k < kRimSamples; ++k) {
    const double angle = 2.0 * M_PI * k / kRimSamples;
    addSample(Point2{goal_.x + rim * std::cos(angle), goal_.y + rim * std::sin(angle)});
  }
}

void BitStar::addSample(const Point2& p) {
  // A point where the robot meets a wall or a block at every yaw can join no edge.
  if (!checker_->collidesAtEveryYaw(p, 0.0, Against::kStatic)) {
    samples_.add(p, batch_ + 1);
  }
}

PlannerStatus BitStar::solve(const Termination& termination) {
  const bool timed = std::isfinite(termination.seconds);
  deadline_ = timed ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(termination.seconds))
                    : Clock::time_point::max();
  if (searching_) {
    search();
    if (searching_) {
      return std::isfinite(bestCost()) ? PlannerStatus::kSolved : PlannerStatus::kNoSolutionYet;
    }
  }
  return TreePlanner::solve(termination);
}

void BitStar::iterate() {
  addSample(sample());
  ++pending_;
  if (searching_) {
    search();
  } else if (pending_ >= batchTarget()) {
    startBatch();
    search();
  }
}

int BitStar::batchTarget() const { return batch_ == 0 ? firstBatchSize(batch_size_) : batch_size_; }

double BitStar::costFromStart(const Point2& p) const {
  return norm(p.x - start_.x, p.y - start_.y);
}

double BitStar::costToGoal(const Point2& p) const {
  return std::max(0.0, norm(p.x - goal_.x, p.y - goal_.y) - params().goal_tolerance);
}

void BitStar::search() {
  searching_ = true;
  const StartTreeChecks checks = edgeChecks(false);
  const bool timed = deadline_ != Clock::time_point::max();
  while (!queue_.empty()) {
    if (timed && Clock::now() >= deadline_) return;  // the next solve() resumes here
    if (queue_.vertexFirst()) {
      expand(queue_.popVertex());
      continue;
    }
    const QueuedEdge edge = queue_.popEdge();
    // Every edge left is at least as costly as this one: none can improve the solution.
    if (edge.key >= solutionCost()) break;
    processEdge(edge, checks);
  }
  queue_.clear();
  searching_ = false;
}

void BitStar::startBatch() {
  ++batch_;
  pending_ = 0;
  const double best = solutionCost();
  // Pruning: samples that cannot lie on a cheaper solution.
  samples_.startBatch(batch_,
                      [&](const Point2& p) { return costFromStart(p) + costToGoal(p) < best; });
  // BIT*'s bound on the radius of the random geometric graph, 2 (1 + 1/d)^(1/d) ... (Gammell et
  // al., IJRR 2020, eq. 4, as OMPL's BITstar computes it), is sqrt(2) times RRT*'s with d = 2.
  PlannerParams graph = params();
  graph.rewire_factor *= M_SQRT2;
  radius_ = shrinkingRadius(graph, samplingMeasure(), tree_.size() + samples_.size());
  queue_.clear();
  searched_in_.resize(tree_.size(), -1);
  groupFreshSamplesByNode();
  queueVertices();
}

void BitStar::groupFreshSamplesByNode() {
  std::vector<std::pair<int, int>> pairs;  // (node, sample), by sample
  for (const int i : samples_.fresh()) {
    tree_.near(samples_[i].at, radius_, near_);
    for (const int v : near_) pairs.emplace_back(v, i);
  }
  // A counting sort by node keeps each node's samples in their order.
  fresh_begin_.assign(tree_.size() + 1, 0);
  for (const auto& pair : pairs) ++fresh_begin_[pair.first + 1];
  for (int v = 0; v < tree_.size(); ++v) fresh_begin_[v + 1] += fresh_begin_[v];
  std::vector<int> next(fresh_begin_.begin(), fresh_begin_.end() - 1);
  fresh_near_.resize(pairs.size());
  for (const auto& pair : pairs) fresh_near_[next[pair.first]++] = pair.second;
}

void BitStar::queueVertices() {
  const double best = solutionCost();
  for (int v = 0; v < tree_.size(); ++v) {
    const TreeNode& node = tree_.node(v);
    if (!(node.cost + costToGoal(Point2{node.pose.x, node.pose.y}) < best)) continue;
    if (searched_in_[v] == batch_ - 1 && fresh_begin_[v] == fresh_begin_[v + 1]) {
      searched_in_[v] = batch_;  // no new sample near: nothing new to queue from it
    } else {
      queueVertex(v);
    }
  }
}

void BitStar::queueVertex(const int v) {
  const TreeNode& node = tree_.node(v);
  queue_.pushVertex(node.cost + costToGoal(Point2{node.pose.x, node.pose.y}), v);
}

void BitStar::expand(const int v) {
  const TreeNode& node = tree_.node(v);
  const Point2 p{node.pose.x, node.pose.y};
  const double g = node.cost;
  const double best = solutionCost();
  const int searched = searched_in_[v];
  // Samples searched towards from this node with its current heading are not queued again.
  nearSamples(v, searched);
  for (const int i : near_) {
    const BitStarSamples::Sample& s = samples_[i];
    const double d = norm(s.at.x - p.x, s.at.y - p.y);
    const double key = g + d + costToGoal(s.at);
    if (key < best) queue_.pushEdge(QueuedEdge{key, g + d, v, i, true});
  }
  searched_in_[v] = batch_;
  if (searched >= 0) return;
  tree_.near(p, radius_, near_);
  for (const int w : near_) {
    const TreeNode& other = tree_.node(w);
    if (w == v || w == node.parent || other.parent == v) continue;
    const Point2 q{other.pose.x, other.pose.y};
    const double d = norm(q.x - p.x, q.y - p.y);
    if (g + d < other.cost && costFromStart(p) + d + costToGoal(q) < best) {
      queue_.pushEdge(QueuedEdge{g + d + costToGoal(q), g + d, v, w, false});
    }
  }
}

void BitStar::nearSamples(const int v, const int searched) {
  if (searched != batch_ - 1) {
    const TreeNode& node = tree_.node(v);
    samples_.near(Point2{node.pose.x, node.pose.y}, radius_, searched, near_);
    return;
  }
  near_.clear();
  for (int k = fresh_begin_[v]; k < fresh_begin_[v + 1]; ++k) {
    const int i = fresh_near_[k];
    if (samples_[i].node < 0) near_.push_back(i);
  }
}

void BitStar::processEdge(const QueuedEdge& edge, const StartTreeChecks& checks) {
  // A queued sample may have joined the tree since: the edge is then a rewiring.
  const int node = edge.to_sample ? samples_[edge.to].node : edge.to;
  const Point2 to =
      node >= 0 ? Point2{tree_.node(node).pose.x, tree_.node(node).pose.y} : samples_[edge.to].at;
  const TreeNode& from = tree_.node(edge.from);
  const double d = norm(to.x - from.pose.x, to.y - from.pose.y);
  // A sample on a node has no edge to it with a heading (as RrtStarStep drops one).
  if (d <= 1e-9) return;
  // The keys were computed when the edge was queued; the costs may have fallen since.
  if (from.cost + d + costToGoal(to) >= solutionCost()) return;
  if (node < 0) {
    connect(edge.from, edge.to, checks);
  } else if (node != edge.from && from.cost + d < tree_.node(node).cost) {
    rewire(edge.from, node, checks);
  }
}

bool BitStar::blockedOnTheWay(const Point2& from, const Point2& to) const {
  const double length = norm(to.x - from.x, to.y - from.y);
  const int steps = static_cast<int>(std::ceil(length / kScreenSpacing));
  for (int k = 1; k < steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    const Point2 p{from.x + f * (to.x - from.x), from.y + f * (to.y - from.y)};
    if (checker_->collidesAtEveryYaw(p, 0.0, Against::kStatic)) return true;
  }
  return false;
}

void BitStar::connect(const int v, const int sample, const StartTreeChecks& checks) {
  const Pose2 pose = tree_.poseUnder(samples_[sample].at, v);
  const Point2 from{tree_.node(v).pose.x, tree_.node(v).pose.y};
  if (blockedOnTheWay(from, samples_[sample].at) || !checks.edgeFreeUnder(v, pose)) return;
  const int node = tree_.addNode(pose, v);
  samples_[sample].node = node;
  searched_in_.push_back(-1);
  noteNode(node);
  queueVertex(node);
}

void BitStar::rewire(const int v, const int node, const StartTreeChecks& checks) {
  const Pose2 moved = tree_.poseUnder(Point2{tree_.node(node).pose.x, tree_.node(node).pose.y}, v);
  const Point2 from{tree_.node(v).pose.x, tree_.node(v).pose.y};
  if (blockedOnTheWay(from, Point2{moved.x, moved.y}) || !checks.reparentFree(node, v, moved)) {
    return;
  }
  // Cheaper than before, so v is not below it: no cycle.
  tree_.reparent(node, v, moved.yaw);
  // With its new heading the node's edges to samples are worth checking again.
  searched_in_[node] = -1;
  // The costs below it fell: the best solution may have (a goal node noted twice is harmless).
  noteNode(node);
  queueVertex(node);
}

}  // namespace rrt_replanner
