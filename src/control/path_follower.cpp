#include "rrt_replanner/control/path_follower.h"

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

// m: a waypoint this close is reached (kEdges), and the next one is driven to.
constexpr double kWaypointReached = 0.1;

}  // namespace

PathFollower::PathFollower(const FollowerParams& params) : params_(params) {}

void PathFollower::setPath(const std::vector<Pose2>& path) {
  path_ = path;
  segment_ = 0;
}

void PathFollower::advance(const Pose2& pose) {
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
}

Point2 PathFollower::lookaheadPoint(const Pose2& pose) {
  advance(pose);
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

FollowerCommand PathFollower::update(const Pose2& pose, const double speed_scale,
                                     const Following mode) {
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
  Point2 target;
  bool target_is_corner = false;  // a waypoint that is not the end of the path
  if (mode == Following::kPursuit) {
    target = lookaheadPoint(pose);
  } else {
    // The end of the segment the robot is on, or the next one's once it stands at that end.
    advance(pose);
    size_t next = std::min(segment_ + 1, path_.size() - 1);
    if (norm(path_[next].x - pose.x, path_[next].y - pose.y) < kWaypointReached &&
        next + 1 < path_.size()) {
      ++next;
    }
    target = Point2{path_[next].x, path_[next].y};
    target_is_corner = next + 1 < path_.size();
  }
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double distance = std::max(norm(dx, dy), 1e-6);
  const double error = shortestRotation(pose.yaw, std::atan2(dy, dx));
  const double turn_above =
      mode == Following::kPursuit ? params_.turn_in_place_above : params_.edge_turn_above;
  if (std::abs(error) > turn_above) {
    command.angular =
        std::clamp(params_.angular_gain * error, -params_.max_angular, params_.max_angular);
    return command;
  }
  const double scale = std::clamp(speed_scale, 0.0, 1.0);
  double linear = params_.max_linear * std::min(1.0, to_goal / params_.slow_down_distance);
  linear = scale * std::max(linear, params_.min_linear);
  if (mode == Following::kEdges && target_is_corner) {
    // Slow enough to stop at the waypoint and turn there.
    const double left = std::max(0.0, distance - kWaypointReached);
    linear = std::min(linear,
                      std::max(params_.min_linear, std::sqrt(2.0 * params_.edge_braking * left)));
  }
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

std::vector<Pose2> rollout(PathFollower follower, const Pose2& pose,
                           const FollowerCommand& velocity, const double duration,
                           const double step, const Following mode) {
  const FollowerParams& params = follower.params();
  const auto approach = [step](const double from, const double to, const double accel) {
    return from + std::clamp(to - from, -accel * step, accel * step);
  };
  std::vector<Pose2> poses{pose};
  Pose2 at = pose;
  double linear = velocity.linear, angular = velocity.angular;
  for (double t = 0.0; t < duration; t += step) {
    const FollowerCommand command = follower.update(at, 1.0, mode);
    linear = approach(linear, command.linear, params.max_linear_accel);
    angular = approach(angular, command.angular, params.max_angular_accel);
    if (command.reached && linear == 0.0 && angular == 0.0) break;
    // Exact unicycle motion over the step: an arc, a straight line or a turn on the spot.
    const double turn = angular * step;
    if (std::abs(turn) < 1e-9) {
      at.x += linear * step * std::cos(at.yaw);
      at.y += linear * step * std::sin(at.yaw);
    } else {
      const double radius = linear / angular;
      at.x += radius * (std::sin(at.yaw + turn) - std::sin(at.yaw));
      at.y -= radius * (std::cos(at.yaw + turn) - std::cos(at.yaw));
    }
    at.yaw = wrapAngle(at.yaw + turn);
    poses.push_back(at);
  }
  return poses;
}

}  // namespace rrt_replanner
