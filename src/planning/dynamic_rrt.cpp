#include "rrt_replanner/planning/dynamic_rrt.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rrt_replanner/collision/edges_from_pose.h"
#include "rrt_replanner/planning/path_check.h"

namespace rrt_replanner {

DynamicRrt::DynamicRrt(const PlannerParams& params, const double horizon, std::mt19937_64& rng)
    : params_(params),
      horizon_(horizon),
      rng_(rng),
      tree_(EdgeTiming{}, TreeDirection::kToRoot),
      step_(params.step_length, NearestRule::kAnyNeighbour) {
  params_.validate();
  if (!(std::isfinite(horizon) && horizon > 0.0)) {
    throw std::invalid_argument("horizon must be positive and finite");
  }
}

void DynamicRrt::reset() {
  tree_.clear();
  from_robot_.reset();
  path_.clear();
  waypoints_.clear();
}

GoalTreeChecks DynamicRrt::checks() const {
  return GoalTreeChecks(tree_, *checker_, Point2{robot_.x, robot_.y}, now_, horizon_);
}

void DynamicRrt::trim(const std::vector<int>& invalid) {
  if (invalid.empty()) return;
  const int before = tree_.size();
  tree_.removeSubtrees(invalid);
  report_.trimmed += before - tree_.size();
}

void DynamicRrt::pruneLeaves(const int size) {
  std::vector<std::pair<double, int>> leaves;
  for (int n = 1; n < tree_.size(); ++n) {
    const TreeNode& node = tree_.node(n);
    if (node.children.empty()) leaves.emplace_back(-planarDistance(node.pose, robot_), n);
  }
  std::sort(leaves.begin(), leaves.end());  // farthest first
  std::vector<int> pruned;
  for (const auto& [distance, n] : leaves) {
    if (tree_.size() - static_cast<int>(pruned.size()) <= size) break;
    pruned.push_back(n);
  }
  tree_.removeSubtrees(pruned);
}

Point2 DynamicRrt::sampleTarget(const bool repairing) {
  if (repairing) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double u = unit(rng_);
    if (u < kRepairRobotBias) return Point2{robot_.x, robot_.y};
    if (u < kRepairRobotBias + kWaypointBias && !waypoints_.empty()) {
      std::uniform_int_distribution<size_t> pick(0, waypoints_.size() - 1);
      std::normal_distribution<double> spread(0.0, kWaypointSpread);
      const Pose2& w = waypoints_[pick(rng_)];
      return Point2{w.x + spread(rng_), w.y + spread(rng_)};
    }
  }
  return sampler_->sample(rng_);
}

int DynamicRrt::extend(const bool repairing) {
  const Point2 target = sampleTarget(repairing);
  // A first plan is the report's RRT* (fixed radius); a repair works in a tree grown dense.
  const double radius = repairing ? shrinkingRadius(params_, sampler_->measure(), tree_.size())
                                  : params_.search_radius;
  return step_.extend(tree_, target, radius, checks());
}

bool DynamicRrt::grow(const Termination& budget, const bool repairing) {
  // A first plan grows for the whole budget. A repair grows a share of it per call: while the
  // robot is boxed in no path exists whatever the effort, and the tree keeps what grew for the next
  // call. A tree grown large through failed repairs loses its leaves farthest from the robot, so
  // that the cost of a call stays bounded and there is room to grow where the robot is.
  long samples = budget.iterations;
  if (repairing) {
    samples = std::max(1L, static_cast<long>(kRepairShare * budget.iterations));
    if (tree_.size() / kMaxTreeSize >= budget.iterations) {
      pruneLeaves(static_cast<int>(kMaxTreeSize * budget.iterations - samples));
    }
  }
  return iterateWithin(Termination{samples, budget.seconds}, [&] {
    ++report_.iterations;
    const int added = extend(repairing);
    return repairing && added >= 0 &&
           planarDistance(tree_.node(added).pose, robot_) <= params_.search_radius &&
           connect(added);
  });
}

bool DynamicRrt::connect(const int only) {
  // Within one replan the robot's pose, the time and the predictions stay: every connection
  // attempt shares what the earlier ones learned about the edges from the robot and the moves.
  if (!from_robot_) {
    from_robot_.emplace(*checker_, robot_, now_);
    from_bridge_.clear();
    from_bridge_.resize(2 * kBridgeDirections);
  }
  EdgesFromPose& from_robot = *from_robot_;
  bool any_edge_free = false;
  if (connectFrom({robot_}, from_robot, only, kConnectionCandidates, any_edge_free)) return true;
  if (only >= 0 || any_edge_free) return false;
  // No tree node is reachable straight from the robot (turning on the spot next to a block, say):
  // try one short first move in each direction, the robot's heading first, then the tree.
  const std::vector<Pose2> moves = shortFirstMoves(robot_, params_.step_length, kBridgeDirections);
  for (size_t k = 0; k < moves.size(); ++k) {
    const Pose2& via = moves[k];
    if (from_robot.check(via).collides) continue;
    std::optional<EdgesFromPose>& from_via = from_bridge_[k];
    if (!from_via) from_via.emplace(*checker_, via, now_ + checker_->edgeDuration(robot_, via));
    bool unused = false;
    if (connectFrom({robot_, via}, *from_via, -1, kBridgeCandidates, unused)) return true;
  }
  return false;
}

bool DynamicRrt::connectFrom(const std::vector<Pose2>& prefix, EdgesFromPose& edges, const int only,
                             const size_t max_candidates, bool& any_edge_free) {
  const Pose2& from = prefix.back();
  // Connections may trim the tree, which renumbers it: start over after each trim, a bounded
  // number of times (each trim removes at least one node).
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (only >= 0 && attempt > 0) return false;  // the node may be gone
    const GoalTreeChecks check = checks();
    bool trimmed = false;
    for (const auto& [time, s] : connectionCandidates(check, from, only, max_candidates)) {
      ++report_.connections;
      // Onto the tree: to the node and the turn onto its edge, which is only a turn when the robot
      // stands on the node (a repair samples the robot's own position). The tree's edges are free
      // of walls and blocks, so this edge is what the path check below must not skip.
      Pose2 to = check.driveTarget(s, heading(from, tree_.node(s).pose));
      if (tree_.node(s).parent < 0 && planarDistance(from, to) <= 1e-9) to = from;  // at the goal
      if (edges.check(to).collides) continue;
      any_edge_free = true;
      std::vector<Pose2> path = pathUpTree(prefix, s);
      // The prefix and the edge onto the tree were just checked against everything, the tree's
      // edges against walls and blocks when they were added: what is left is the traffic.
      const PathContact contact =
          firstContactOnPath(*checker_, robot_, now_, path, 1, horizon_, Against::kMoving);
      if (!contact.result.collides) {
        path_ = std::move(path);
        waypoints_ = path_;
        return true;
      }
      if (trimContact(path, prefix.size(), contact.waypoint, s)) {
        trimmed = true;
        break;
      }
    }
    if (!trimmed) return false;
  }
  return false;
}

std::vector<std::pair<double, int>> DynamicRrt::connectionCandidates(const GoalTreeChecks& check,
                                                                     const Pose2& from,
                                                                     const int only,
                                                                     const size_t max_candidates) {
  std::vector<std::pair<double, int>> candidates;
  const auto consider = [&](const int n) {
    const Pose2 to = check.driveTarget(n, heading(from, tree_.node(n).pose));
    candidates.emplace_back(checker_->edgeDuration(from, to) + tree_.node(n).time, n);
  };
  if (only >= 0) {
    consider(only);
    return candidates;
  }
  tree_.near(Point2{from.x, from.y}, params_.search_radius, near_);
  if (near_.empty()) near_.push_back(tree_.nearest(Point2{from.x, from.y}));
  for (const int n : near_) consider(n);
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() > max_candidates) candidates.resize(max_candidates);
  return candidates;
}

std::vector<Pose2> DynamicRrt::pathUpTree(const std::vector<Pose2>& prefix, const int s) const {
  std::vector<Pose2> path = prefix;
  for (int n = s; n >= 0; n = tree_.node(n).parent) {
    const Pose2& p = tree_.node(n).pose;
    if (planarDistance(path.back(), p) <= 1e-9) continue;
    path.push_back(Pose2{p.x, p.y, heading(path.back(), p)});
  }
  return path;
}

bool DynamicRrt::trimContact(const std::vector<Pose2>& path, const size_t prefix_size,
                             const int waypoint, const int s) {
  if (waypoint <= static_cast<int>(prefix_size)) return false;  // on the way onto the tree
  // The edge ends at path[waypoint]: it is that of the node at path[waypoint - 1], which goes
  // with all below it.
  const Pose2& a = path[waypoint - 1];
  for (int n = s; n > 0; n = tree_.node(n).parent) {
    if (planarDistance(tree_.node(n).pose, a) > 1e-9) continue;
    ++report_.invalidated;
    trim({n});
    return true;
  }
  return false;
}

PlannerStatus DynamicRrt::replan(const PlanningProblem& problem,
                                 std::shared_ptr<const MotionChecker> checker,
                                 const Termination& budget) {
  report_ = RepairReport{};
  path_.clear();
  from_robot_.reset();
  const PlannerStatus status = checkProblem(*checker, problem);
  if (status != PlannerStatus::kNoSolutionYet) return status;
  checker_ = std::move(checker);
  robot_ = problem.start;
  now_ = problem.start_time;
  prepareTree(problem.goal);
  const std::vector<int> invalid = checks().collidingEdges();
  report_.invalidated += static_cast<int>(invalid.size());
  trim(invalid);
  const bool repairing = !report_.rebuilt;
  if (repairing && connect()) return PlannerStatus::kSolved;
  if (grow(budget, repairing)) return PlannerStatus::kSolved;
  return connect() ? PlannerStatus::kSolved : PlannerStatus::kNoSolutionYet;
}

void DynamicRrt::prepareTree(const Point2& goal) {
  const double margin = checker_->params().margin;
  const bool new_goal = tree_.empty() || goal_.x != goal.x || goal_.y != goal.y;
  if (margin > tree_margin_ && !new_goal) {
    // The full margin is back after a tight spot: what grew without it goes (static checks are
    // cheap next to growing a new tree).
    const std::vector<int> invalid = checks().staticallyCollidingEdges();
    report_.invalidated += static_cast<int>(invalid.size());
    trim(invalid);
    tree_margin_ = margin;
  }
  if (new_goal) {
    tree_.setTiming(checker_->params().timing);
    tree_.addRoot(Pose2{goal.x, goal.y, 0.0});
    goal_ = goal;
    tree_margin_ = margin;
    waypoints_.clear();
    sampler_.emplace(samplingBounds(checker_->scene().arena()), goal, params_.goal_bias);
    report_.rebuilt = true;
  }
  sampler_->setGoal(Point2{robot_.x, robot_.y});
  // Edges checked with a larger margin are free with a smaller one: a smaller margin (getting out
  // of a tight spot) keeps the tree, and what grows now makes it a tree of that margin, checked
  // again once the full margin is back.
  tree_margin_ = std::min(tree_margin_, margin);
}

}  // namespace rrt_replanner
