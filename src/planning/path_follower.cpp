#include "rrt_replanner/planning/path_follower.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {
namespace {

// Closest point parameter on segment a-b to p, in [0, 1].
double project(const Pose2& a, const Pose2& b, const Pose2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  if (length2 <= 0.0) return 1.0;
  return std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0);
}

}  // namespace

PathFollower::PathFollower(const FollowerParams& params) : params_(params) {}

void PathFollower::setPath(const std::vector<Pose2>& path) {
  path_ = path;
  segment_ = 0;
}

Point2 PathFollower::lookaheadPoint(const Pose2& pose) {
  // Move forward along the path while the next segment is closer than the current one.
  while (segment_ + 2 < path_.size()) {
    const double here = project(path_[segment_], path_[segment_ + 1], pose);
    const double next = project(path_[segment_ + 1], path_[segment_ + 2], pose);
    const auto distance = [&](const Pose2& a, const Pose2& b, const double t) {
      return norm(a.x + t * (b.x - a.x) - pose.x, a.y + t * (b.y - a.y) - pose.y);
    };
    if (here < 1.0 && distance(path_[segment_], path_[segment_ + 1], here) <
                          distance(path_[segment_ + 1], path_[segment_ + 2], next)) {
      break;
    }
    ++segment_;
  }
  // Walk the lookahead distance along the path from the closest point.
  const Pose2& a = path_[segment_];
  const Pose2& b = path_[std::min(segment_ + 1, path_.size() - 1)];
  const double t = project(a, b, pose);
  Point2 point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  double left = params_.lookahead;
  size_t i = segment_ + 1;
  while (i < path_.size()) {
    const double d = norm(path_[i].x - point.x, path_[i].y - point.y);
    if (d >= left) {
      const double f = left / d;
      return Point2{point.x + f * (path_[i].x - point.x), point.y + f * (path_[i].y - point.y)};
    }
    left -= d;
    point = Point2{path_[i].x, path_[i].y};
    ++i;
  }
  return point;  // the end of the path
}

FollowerCommand PathFollower::update(const Pose2& pose, const double speed_scale) {
  FollowerCommand command;
  if (path_.empty()) {
    command.reached = true;
    return command;
  }
  const Pose2& goal = path_.back();
  const double to_goal = norm(goal.x - pose.x, goal.y - pose.y);
  if (to_goal <= params_.goal_tolerance) {
    command.reached = true;
    return command;
  }
  const Point2 target = lookaheadPoint(pose);
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double distance = std::max(norm(dx, dy), 1e-6);
  const double error = shortestRotation(pose.yaw, std::atan2(dy, dx));
  if (std::abs(error) > params_.turn_in_place_above) {
    command.angular =
        std::clamp(params_.angular_gain * error, -params_.max_angular, params_.max_angular);
    return command;
  }
  const double scale = std::clamp(speed_scale, 0.0, 1.0);
  double linear = params_.max_linear * std::min(1.0, to_goal / params_.slow_down_distance);
  linear = scale * std::max(linear, params_.min_linear);
  // Pure pursuit: the arc through the target point, curvature 2 sin(error) / distance.
  const double curvature = 2.0 * std::sin(error) / distance;
  double angular = linear * curvature;
  if (std::abs(angular) > params_.max_angular) {  // too tight: slow down to keep the arc
    linear *= params_.max_angular / std::abs(angular);
    angular = std::copysign(params_.max_angular, angular);
  }
  command.linear = linear;
  command.angular = angular;
  return command;
}

}  // namespace rrt_replanner
