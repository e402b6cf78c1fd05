#include "rrt_replanner/planning/tree_checks.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rrt_replanner {
StartTreeChecks::StartTreeChecks(const Tree& tree, const MotionChecker& checker,
                                 const bool screen_poses)
    : tree_(tree), checker_(checker), screen_poses_(screen_poses) {}

bool StartTreeChecks::admits(const Pose2& pose, const int nearest) const {
  return !screen_poses_ || !checker_.checkPose(pose, tree_.arrival(nearest, pose)).collides;
}

bool StartTreeChecks::edgeFreeUnder(const int parent, const Pose2& child) const {
  return edgeFreeAt(tree_.node(parent).pose, tree_.node(parent).time, child);
}

bool StartTreeChecks::edgeFreeAt(const Pose2& from, const double t, const Pose2& to) const {
  return !checker_.edgeCollides(from, Pose2{to.x, to.y, heading(from, to)}, t);
}

bool StartTreeChecks::reparentFree(const int n, const int new_parent, const Pose2& moved) const {
  if (!edgeFreeUnder(new_parent, moved)) return false;
  // Under its new parent the node arrives with a new heading, and earlier.
  const double arrival = tree_.arrival(new_parent, moved);
  if (!checker_.movingObstacles().empty()) return subtreeFreeFrom(n, moved, arrival);
  for (const int child : tree_.node(n).children) {
    const Pose2 turned{moved.x, moved.y, heading(moved, tree_.node(child).pose)};
    if (checker_.edgeCollides(moved, turned, arrival)) return false;
  }
  return true;
}

bool StartTreeChecks::subtreeFreeFrom(const int node, const Pose2& pose, const double time) const {
  // Depth first over the subtree with the times it would have: each edge from its parent's new
  // pose (only the subtree's root changes heading) at its parent's new time.
  std::vector<std::tuple<int, Pose2, double>> pending{{node, pose, time}};
  while (!pending.empty()) {
    const auto [n, at, t] = pending.back();
    pending.pop_back();
    for (const int child : tree_.node(n).children) {
      const Pose2& c = tree_.node(child).pose;
      if (!edgeFreeAt(at, t, c)) return false;
      pending.emplace_back(child, c, t + checker_.edgeDuration(at, c));
    }
  }
  return true;
}

std::vector<Box2> predictedSweeps(const MotionChecker& checker, const double now,
                                  const double horizon) {
  const double robot_radius = checker.robotRect().circumradius();
  std::vector<Box2> sweeps;
  std::vector<double> times;
  for (const MovingObstacleModel& obstacle : checker.movingObstacles()) {
    times = {now, now + horizon};
    obstacle.trajectory->breakpoints(now, now + horizon, times);
    const Pose2 first = obstacle.trajectory->pose(now);
    Box2 box = Box2::around(Point2{first.x, first.y});
    for (const double t : times) {
      const Pose2 p = obstacle.trajectory->pose(t);
      box = box.including(Point2{p.x, p.y});
    }
    sweeps.push_back(box.grown(obstacle.footprint.circumradius() + robot_radius));
  }
  return sweeps;
}

GoalTreeChecks::GoalTreeChecks(const Tree& tree, const MotionChecker& checker, const Point2& robot,
                               const double now, const double horizon)
    : tree_(tree), checker_(checker), robot_(robot), now_(now), horizon_(horizon) {}

bool GoalTreeChecks::admits(const Pose2& pose, int /*nearest*/) const {
  const Point2 p{pose.x, pose.y};
  return checker_.scene().arena().contains(p) && !blockedAt(p);
}

bool GoalTreeChecks::reparentFree(const int n, const int new_parent, const Pose2& moved) const {
  if (!edgeFree(moved, new_parent)) return false;
  for (const int c : tree_.node(n).children) {
    const Pose2& child = tree_.node(c).pose;
    if (checker_.staticEdgeCollides(Pose2{moved.x, moved.y, child.yaw}, moved)) return false;
  }
  return true;
}

Pose2 GoalTreeChecks::driveTarget(const int n, const double yaw) const {
  const TreeNode& node = tree_.node(n);
  return node.parent < 0 ? Pose2{node.pose.x, node.pose.y, yaw} : node.pose;
}

double GoalTreeChecks::earliestTime(const Point2& p) const {
  return now_ + norm(p.x - robot_.x, p.y - robot_.y) / checker_.params().timing.linear_speed;
}

bool GoalTreeChecks::edgeFree(const Pose2& from, const int n) const {
  const Pose2 to = driveTarget(n, from.yaw);
  const double t = earliestTime(Point2{from.x, from.y});
  if (checker_.movingObstacles().empty() || t > now_ + horizon_) {
    return !checker_.staticEdgeCollides(from, to);
  }
  return !checker_.edgeCollides(from, to, t);
}

bool GoalTreeChecks::blockedAt(const Point2& p) const {
  const double t = earliestTime(p);
  const bool with_moving = !checker_.movingObstacles().empty() && t <= now_ + horizon_;
  return checker_.collidesAtEveryYaw(p, t, with_moving ? Against::kEverything : Against::kStatic);
}

std::vector<int> GoalTreeChecks::collidingEdges() const {
  std::vector<int> colliding;
  if (checker_.movingObstacles().empty()) return colliding;
  const std::vector<Box2> sweeps = predictedSweeps(checker_, now_, horizon_);
  for (int n = 1; n < tree_.size(); ++n) {
    const TreeNode& node = tree_.node(n);
    const Pose2& parent = tree_.node(node.parent).pose;
    if (earliestTime(Point2{node.pose.x, node.pose.y}) > now_ + horizon_) continue;
    const Box2 edge =
        Box2::around(Point2{node.pose.x, node.pose.y}).including(Point2{parent.x, parent.y});
    const bool near = std::any_of(sweeps.begin(), sweeps.end(),
                                  [&](const Box2& sweep) { return sweep.overlaps(edge); });
    if (!near) continue;
    // Walls and blocks were checked when the edge was added (and again when the margin grew).
    const Pose2 to = driveTarget(node.parent, node.pose.yaw);
    const double t = earliestTime(Point2{node.pose.x, node.pose.y});
    if (checker_.checkMovingEdge(node.pose, to, t).collides) colliding.push_back(n);
  }
  return colliding;
}

std::vector<int> GoalTreeChecks::staticallyCollidingEdges() const {
  std::vector<int> colliding;
  for (int n = 1; n < tree_.size(); ++n) {
    const TreeNode& node = tree_.node(n);
    if (checker_.staticEdgeCollides(node.pose, driveTarget(node.parent, node.pose.yaw))) {
      colliding.push_back(n);
    }
  }
  return colliding;
}

}  // namespace rrt_replanner
