#include "rrt_replanner/navigation/recovery/escape.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rrt_replanner {

Escape::Escape(const RecoveryParams& params, const double horizon, std::mt19937_64& rng)
    : params_(params), horizon_(horizon), rng_(rng) {}

std::vector<Pose2> Escape::candidates(const CycleContext& context) {
  const Pose2& pose = context.pose();
  const Point2& goal = context.goal();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<double, Pose2>> by_distance;
  for (int i = 0; i < params_.escape.candidates; ++i) {
    const double r = params_.escape.radius * std::sqrt(unit(rng_));
    const double a = 2.0 * M_PI * unit(rng_);
    const Pose2 to{pose.x + r * std::cos(a), pose.y + r * std::sin(a), a};
    by_distance.emplace_back(norm(goal.x - to.x, goal.y - to.y), to);
  }
  std::sort(by_distance.begin(), by_distance.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
  std::vector<Pose2> poses;
  poses.reserve(by_distance.size());
  for (const auto& [distance, to] : by_distance) poses.push_back(to);
  return poses;
}

std::optional<Manoeuvre> Escape::propose(const CycleContext& context) {
  // Standing still is fine unless something is coming at the robot.
  if (!standingContact(context, params_.wait).collides) return std::nullopt;
  const MotionChecker& checker = context.checker(Caution::kTight);
  const Pose2& pose = context.pose();
  const double now = context.now();
  double longest = params_.wait;
  std::optional<Manoeuvre> best;
  for (const Pose2& to : candidates(context)) {
    if (checker.checkEdge(pose, to, now).collides) continue;
    const double arrival = now + checker.edgeDuration(pose, to);
    const Pose2 there{to.x, to.y, std::atan2(to.y - pose.y, to.x - pose.x)};
    const CheckResult waiting = checker.checkEdge(there, there, arrival, arrival + horizon_);
    const double wait = waiting.collides ? waiting.time_of_contact - arrival : horizon_;
    if (wait < longest) continue;
    longest = wait;
    best = Manoeuvre::following(ReplanReason::Kind::kEscape, {pose, there},
                                norm(there.x - pose.x, there.y - pose.y));
    if (!waiting.collides) break;
  }
  return best;
}

}  // namespace rrt_replanner
