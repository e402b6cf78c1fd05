#include "rrt_replanner/world/path_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rrt_replanner {
namespace {

bool samePoint(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

}  // namespace

PathTrajectory::PathTrajectory(std::vector<Point2> path, const PathMode mode, const double speed) {
  if (!(std::isfinite(speed) && speed > 0.0)) {
    throw std::invalid_argument("speed must be positive and finite");
  }
  for (const Point2& p : path) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("path points must be finite");
    }
  }
  // A closed polyline may be written with its first point repeated at the end.
  if (mode == PathMode::kLoop && path.size() > 2 && samePoint(path.front(), path.back())) {
    path.pop_back();
  }
  if (path.size() < 2) throw std::invalid_argument("path needs at least two distinct points");

  std::vector<std::pair<Point2, Point2>> legs;  // (from, to) in driving order
  for (size_t i = 0; i + 1 < path.size(); ++i) legs.emplace_back(path[i], path[i + 1]);
  if (mode == PathMode::kLoop) legs.emplace_back(path.back(), path.front());
  const size_t forward_legs = legs.size();
  if (mode == PathMode::kPatrol) {
    for (size_t i = forward_legs; i-- > 0;) legs.emplace_back(legs[i].second, legs[i].first);
  }

  double time = 0.0;
  for (size_t i = 0; i < legs.size(); ++i) {
    const auto& [from, to] = legs[i];
    // std::hypot, not planarDistance: a world file's legs may be as short as 1e-300 m, whose
    // squares underflow to zero.
    const double length = std::hypot(to.x - from.x, to.y - from.y);
    if (length <= 0.0) {
      throw std::invalid_argument("path has a zero-length segment (repeated point)");
    }
    // Driving a patrol's way back in reverse keeps the heading of the forward leg.
    const auto& heading_leg = i < forward_legs ? legs[i] : legs[2 * forward_legs - 1 - i];
    const double yaw = std::atan2(heading_leg.second.y - heading_leg.first.y,
                                  heading_leg.second.x - heading_leg.first.x);
    // A long path at a tiny speed overflows; a tiny segment at a huge speed rounds to no time.
    const double duration = length / speed;
    if (!(std::isfinite(duration) && duration > 0.0)) {
      throw std::invalid_argument("path segment " + std::to_string(i) + " takes " +
                                  (duration > 0.0 ? "an infinite" : "no") + " time at this speed");
    }
    segments_.push_back(Segment{from, to, yaw, time, duration});
    time += duration;
  }
  if (!std::isfinite(time)) {
    throw std::invalid_argument("path takes an infinite time at this speed");
  }
  period_ = time;
}

Pose2 PathTrajectory::pose(const double t) const {
  double tau = std::fmod(t, period_);
  if (tau < 0.0) tau += period_;
  // Last segment whose start time is <= tau.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), tau,
                             [](double value, const Segment& s) { return value < s.start_time; });
  const Segment& s = *std::prev(it);
  const double fraction = std::clamp((tau - s.start_time) / s.duration, 0.0, 1.0);
  return Pose2{s.from.x + fraction * (s.to.x - s.from.x), s.from.y + fraction * (s.to.y - s.from.y),
               s.yaw};
}

void PathTrajectory::breakpoints(const double t0, const double t1, std::vector<double>& out) const {
  if (!(t1 > t0)) return;
  const double first_cycle = std::floor(t0 / period_);
  for (double cycle = first_cycle;; cycle += 1.0) {
    const double base = cycle * period_;
    if (base >= t1) return;
    for (const Segment& s : segments_) {
      const double t = base + s.start_time;
      if (t >= t1) return;
      if (t > t0) out.push_back(t);
    }
  }
}

}  // namespace rrt_replanner
