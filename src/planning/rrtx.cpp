#include "rrt_replanner/planning/rrtx.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rrt_replanner/planning/path_check.h"

namespace rrt_replanner {
namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// Distance from p to the segment a-b.
double distanceToSegment(const Pose2& p, const Pose2& a, const Pose2& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  const double s =
      length2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return norm(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

}  // namespace

Rrtx::Rrtx(const PlannerParams& params, const double horizon, std::mt19937_64& rng)
    : params_(params), horizon_(horizon), rng_(rng), graph_(kEpsilon) {
  params_.validate();
  if (!(std::isfinite(horizon) && horizon > 0.0)) {
    throw std::invalid_argument("horizon must be positive and finite");
  }
}

void Rrtx::reset() {
  graph_.clear();
  nodes_.clear();
  obstacles_.clear();
  sampler_.reset();
  max_edge_ = 0.0;
  path_.clear();
  path_nodes_.clear();
  from_robot_.reset();
  shown_.reset();
}

void Rrtx::prepare(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker) {
  checker_ = std::move(checker);
  robot_ = problem.start;
  now_ = problem.start_time;
  from_robot_.reset();
  const double margin = checker_->params().margin;
  const bool new_goal =
      graph_.size() == 0 || goal_.x != problem.goal.x || goal_.y != problem.goal.y;
  // Edges checked with a larger margin are free with a smaller one, not the other way round: a
  // graph grown in a tight spot goes once the full margin is back (the robot had to get into its
  // margin first, so this is rare, and a new graph costs less than a static check of every edge).
  if (new_goal || margin > graph_margin_) {
    reset();
    graph_.addRoot(problem.goal);
    nodes_.add(problem.goal);
    goal_ = problem.goal;
    graph_margin_ = margin;
    sampler_.emplace(samplingBounds(checker_->scene().arena()), problem.goal, params_.goal_bias);
    report_.rebuilt = true;
  }
  // The sample drawn with the goal bias is the robot, which the graph grows towards.
  sampler_->setGoal(Point2{robot_.x, robot_.y});
}

PlannerStatus Rrtx::replan(const PlanningProblem& problem,
                           std::shared_ptr<const MotionChecker> checker,
                           const Termination& budget) {
  report_ = RrtxReport{};
  path_.clear();
  path_nodes_.clear();
  const PlannerStatus status = checkProblem(*checker, problem);
  if (status != PlannerStatus::kNoSolutionYet) return status;
  prepare(problem, std::move(checker));
  max_size_ = maxGraphSize(budget);
  // The robot's node bounds the cascade: here, the node nearest the robot (the one it drove to
  // may be far behind, and a cascade bounded by its key leaves the robot's neighbourhood
  // inconsistent, unreachable for all the graph knows).
  graph_.setRobotNode(nodes_.nearest(Point2{robot_.x, robot_.y}));
  if (report_.rebuilt) growGraph(budget);
  updateObstacles();
  if (connect(kNoLimit, true)) return PlannerStatus::kSolved;
  if (report_.rebuilt) return PlannerStatus::kNoSolutionYet;
  // The graph has no free way from here: it grows, as long as the robot is boxed in by as little
  // as a share of the budget per call (no effort finds a path that does not exist yet), and keeps
  // what grew for the next call.
  const long share = std::max(1L, static_cast<long>(kReplanShare * budget.iterations));
  growGraph(Termination{share, budget.seconds});
  updateObstacles();
  return connect(kNoLimit, true) ? PlannerStatus::kSolved : PlannerStatus::kNoSolutionYet;
}

bool Rrtx::improve(const PlanningProblem& problem, std::shared_ptr<const MotionChecker> checker,
                   const Termination& budget, const double to_beat) {
  report_ = RrtxReport{};
  // Only the path replan() found is improved; a larger margin than the graph's is replan's.
  if (path_.empty() || graph_.size() == 0 || problem.goal.x != goal_.x ||
      problem.goal.y != goal_.y || checker->params().margin > graph_margin_) {
    return false;
  }
  prepare(problem, std::move(checker));
  max_size_ = maxGraphSize(budget);
  graph_.setRobotNode(nodeAhead());
  const long share = std::max(1L, static_cast<long>(kImproveShare * budget.iterations));
  growGraph(Termination{share, budget.seconds});
  updateObstacles();
  // No short first moves: the robot is driving, and a detour through one is no improvement.
  return to_beat > 0.0 && connect(to_beat, false);
}

long Rrtx::maxGraphSize(const Termination& budget) const {
  const double by_area = kMaxDensity * sampler_->measure();
  const double by_budget = static_cast<double>(kMaxGraphBudgets) * budget.iterations;
  return static_cast<long>(std::min({by_area, by_budget, static_cast<double>(INT_MAX)}));
}

void Rrtx::growGraph(const Termination& budget) {
  // Under a smaller margin than the graph's the graph does not grow: what grew would go with the
  // whole graph once the full margin is back.
  if (checker_->params().margin < graph_margin_) return;
  iterateWithin(budget, [&] {
    if (graph_.size() >= max_size_) return true;
    ++report_.iterations;
    extend();
    return false;
  });
  shown_.reset();
}

bool Rrtx::turnFree(const Point2& p) const {
  // Three turns of a third of a circle each (a turn takes the shorter way round): every yaw.
  if (checker_->collidesAtEveryYaw(p, 0.0, Against::kStatic)) return false;
  for (int k = 0; k < 3; ++k) {
    const Pose2 from{p.x, p.y, wrapAngle(k * 2.0 * M_PI / 3.0)};
    const Pose2 to{p.x, p.y, wrapAngle((k + 1) * 2.0 * M_PI / 3.0)};
    if (checker_->checkStaticEdge(from, to).collides) return false;
  }
  return true;
}

bool Rrtx::staticEdgeFree(const Point2& a, const Point2& b) const {
  const double yaw = std::atan2(b.y - a.y, b.x - a.x);
  return !checker_->checkStaticEdge(Pose2{a.x, a.y, yaw}, Pose2{b.x, b.y, yaw}).collides;
}

int Rrtx::extend() {
  const Point2 target = sampler_->sample(rng_);
  const Point2& nearest = graph_.node(nodes_.nearest(target)).position;
  const Pose2 steered = steer(Pose2{nearest.x, nearest.y, 0.0}, target, params_.step_length);
  const Point2 at{steered.x, steered.y};
  if (!checker_->scene().arena().contains(at) || !turnFree(at)) return -1;
  // The paper's ball, min(gamma (log n / n)^(1/2), delta) with the steering distance as delta.
  // Capped at 2 m or at the report's 5 m instead, a graph of thousands of nodes has twenty to
  // thirty edges each, and near the traffic its obstacle updates and cascades cost milliseconds
  // per cycle: on traffic.yaml (20 seeds) replans took 1.0-1.2 ms median and 7-9 ms p99, against
  // 0.4 and 3.3 ms, for under a second less to the goal.
  const double radius =
      std::min(shrinkingRadius(params_, sampler_->measure(), graph_.size()), params_.step_length);
  std::vector<int> near;
  nodes_.withinRadius(at, radius, near);
  if (near.empty()) near.push_back(nodes_.nearest(at));
  // A footprint symmetric about the robot's origin sweeps the same area either way along a
  // straight edge: one check answers both directions.
  const Box2& rect = checker_->robotRect();
  const bool symmetric = rect.min_x == -rect.max_x && rect.min_y == -rect.max_y;
  std::vector<RrtxNeighbour> out, in;
  for (const int u : near) {
    const Point2& q = graph_.node(u).position;
    const double length = norm(q.x - at.x, q.y - at.y);
    if (length <= 1e-9) return -1;  // a node is there already
    const bool out_free = staticEdgeFree(at, q);
    if (out_free) out.push_back(RrtxNeighbour{u, length, false});
    if (symmetric ? out_free : staticEdgeFree(q, at)) in.push_back(RrtxNeighbour{u, length, false});
  }
  graph_.setRadius(radius);
  const int v = graph_.addNode(at, out, in, radius);
  if (v < 0) return -1;
  nodes_.add(at);
  for (const RrtxNeighbour& edge : out) max_edge_ = std::max(max_edge_, edge.length);
  for (const RrtxNeighbour& edge : in) max_edge_ = std::max(max_edge_, edge.length);
  return v;
}

void Rrtx::updateObstacles() {
  const RobotMoment robot{Point2{robot_.x, robot_.y}, now_, horizon_, params_.search_radius};
  report_.update = obstacles_.update(graph_, nodes_, *checker_, robot, max_edge_);
  shown_.reset();
}

bool Rrtx::connect(const double max_length, const bool bridges) {
  if (!from_robot_) {
    from_robot_.emplace(*checker_, robot_, now_);
    from_bridge_.clear();
    from_bridge_.resize(2 * kBridgeDirections);
  }
  bool any_edge_free = false;
  const size_t all = std::numeric_limits<size_t>::max();
  if (connectFrom({robot_}, *from_robot_, all, max_length, any_edge_free)) return true;
  if (!bridges || any_edge_free) return false;
  const std::vector<Pose2> moves = shortFirstMoves(robot_, params_.step_length, kBridgeDirections);
  for (size_t k = 0; k < moves.size(); ++k) {
    if (from_robot_->check(moves[k]).collides) continue;
    std::optional<EdgesFromPose>& from_via = from_bridge_[k];
    if (!from_via) {
      from_via.emplace(*checker_, moves[k], now_ + checker_->edgeDuration(robot_, moves[k]));
    }
    bool unused = false;
    if (connectFrom({robot_, moves[k]}, *from_via, kBridgeCandidates, max_length, unused)) {
      return true;
    }
  }
  return false;
}

bool Rrtx::connectFrom(const std::vector<Pose2>& prefix, EdgesFromPose& edges,
                       const size_t max_candidates, const double max_length, bool& any_edge_free) {
  const Pose2& from = prefix.back();
  const double left = max_length - remainingLength(robot_, prefix, 1);
  // A graph edge the exact check blocks changes the costs to go: the candidates are ranked again.
  for (int attempt = 0; attempt < kMaxReconnections; ++attempt) {
    bool blocked = false;
    size_t tried = 0;
    for (const auto& [time, v] : candidates(from, left)) {
      if (tried++ >= max_candidates) break;
      ++report_.connections;
      const Point2& q = graph_.node(v).position;
      // The prefix and the edge onto the graph against everything, the graph's edges against
      // the traffic (walls and blocks were checked when they were added, turns included).
      if (edges.check(Pose2{q.x, q.y, std::atan2(q.y - from.y, q.x - from.x)}).collides) continue;
      any_edge_free = true;
      std::vector<int> nodes;
      std::vector<Pose2> path = pathThrough(prefix, v, nodes);
      // Cost-to-go is exact to within the graph's epsilon only.
      if (path.empty() || remainingLength(robot_, path, 1) >= max_length) continue;
      const PathContact contact =
          firstContactOnPath(*checker_, robot_, now_, path, 1, horizon_, Against::kMoving);
      if (!contact.result.collides) {
        path_ = std::move(path);
        path_nodes_ = std::move(nodes);
        graph_.setRobotNode(v);
        return true;
      }
      const int w = contact.waypoint;
      if (w >= 1 && nodes[w - 1] >= 0 && nodes[w] >= 0) {
        obstacles_.block(graph_, nodes[w - 1], nodes[w]);
        ++report_.path_blocked;
        blocked = true;
        break;
      }
    }
    if (!blocked) return false;
  }
  return false;
}

std::vector<std::pair<double, int>> Rrtx::candidates(const Pose2& from,
                                                     const double max_length) const {
  std::vector<int> near;
  const Point2 p{from.x, from.y};
  nodes_.withinRadius(p, params_.search_radius, near);
  if (near.empty()) near.push_back(nodes_.nearest(p));
  // Ranked by time to go: the edge onto the graph with its turn, then the graph's path at the
  // timing speed (its turns are small next to the turn onto it).
  std::vector<std::pair<double, int>> ranked;
  for (const int v : near) {
    const RrtxNode& node = graph_.node(v);
    const double onto = norm(node.position.x - p.x, node.position.y - p.y);
    if (!std::isfinite(node.g) || onto + node.g >= max_length) continue;
    const Pose2 to{node.position.x, node.position.y,
                   std::atan2(node.position.y - p.y, node.position.x - p.x)};
    ranked.emplace_back(
        checker_->edgeDuration(from, to) + node.g / checker_->params().timing.linear_speed, v);
  }
  std::sort(ranked.begin(), ranked.end());
  return ranked;
}

std::vector<Pose2> Rrtx::pathThrough(const std::vector<Pose2>& prefix, const int v,
                                     std::vector<int>& nodes) const {
  const std::vector<int> way = graph_.pathToGoal(v);
  if (way.empty() || way.back() != 0) return {};
  std::vector<Pose2> path = prefix;
  nodes.assign(prefix.size(), -1);
  for (const int n : way) {
    const Point2& p = graph_.node(n).position;
    if (planarDistance(path.back(), p) <= 1e-9) continue;
    path.push_back(Pose2{p.x, p.y, std::atan2(p.y - path.back().y, p.x - path.back().x)});
    nodes.push_back(n);
  }
  return path;
}

int Rrtx::nodeAhead() const {
  // The end of the path's edge nearest the robot (the later one of equals), or the next node.
  size_t best = 1;
  double closest = kNoLimit;
  for (size_t i = 1; i < path_.size(); ++i) {
    const double d = distanceToSegment(robot_, path_[i - 1], path_[i]);
    if (d <= closest) {
      closest = d;
      best = i;
    }
  }
  for (size_t i = best; i < path_nodes_.size(); ++i) {
    if (path_nodes_[i] >= 0) return path_nodes_[i];
  }
  return -1;
}

const Tree* Rrtx::tree() const {
  if (graph_.size() == 0) return nullptr;
  if (shown_) return &*shown_;
  shown_.emplace(checker_ ? checker_->params().timing : EdgeTiming{}, TreeDirection::kToRoot);
  const Point2& goal = graph_.node(0).position;
  shown_->addRoot(Pose2{goal.x, goal.y, 0.0});
  std::vector<std::pair<int, int>> pending{{0, 0}};  // graph node, its tree node
  while (!pending.empty() && shown_->size() <= graph_.size()) {
    const auto [v, shown] = pending.back();
    pending.pop_back();
    for (const int child : graph_.children(v)) {
      const Point2& p = graph_.node(child).position;
      pending.emplace_back(child, shown_->addNode(shown_->poseUnder(p, shown), shown));
    }
  }
  return &*shown_;
}

}  // namespace rrt_replanner
