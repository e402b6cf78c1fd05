#include "rrt_replanner/planning/replanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rrt_replanner {

const char* toString(const ReplannerState state) {
  switch (state) {
    case ReplannerState::kIdle:
      return "idle";
    case ReplannerState::kPlanning:
      return "planning";
    case ReplannerState::kFollowing:
      return "following";
    case ReplannerState::kReplanning:
      return "replanning";
    case ReplannerState::kReached:
      return "reached";
    case ReplannerState::kFailed:
      return "failed";
  }
  return "unknown";
}

Replanner::Replanner(const World& world, const Footprint& robot, const ReplannerParams& params,
                     std::mt19937_64& rng)
    : params_(params),
      rng_(rng),
      scene_(std::make_shared<const StaticScene>(world)),
      robot_(robot),
      tracker_(world, params.tracker),
      follower_(params.follower) {
  params_.planning.validate();
}

void Replanner::setGoal(const Point2& goal) {
  goal_ = goal;
  has_goal_ = true;
  follower_.setPath({});
  state_ = ReplannerState::kPlanning;
}

std::shared_ptr<const MotionChecker> Replanner::checkerWithPredictions(const double margin) const {
  CheckerParams params = params_.checker;
  params.margin = margin;
  return std::make_shared<const MotionChecker>(scene_, robot_, tracker_.predictions(), params);
}

std::string Replanner::unsafe(const MotionChecker& checker, const Pose2& pose,
                              const double now) const {
  const std::vector<Pose2>& path = follower_.path();
  // From the robot to the next waypoint, then along the path, as long as the horizon lasts.
  Pose2 from = pose;
  double t = now;
  for (size_t i = follower_.segment() + 1; i < path.size() && t < now + params_.horizon; ++i) {
    const CheckResult result = checker.checkEdge(from, path[i], t);
    if (result.collides) {
      return result.obstacle + " at t+" + std::to_string(result.time_of_contact - now) + " s";
    }
    t += checker.edgeDuration(from, path[i]);
    from = path[i];
  }
  return "";
}

bool Replanner::plan(const Pose2& pose, const double now) {
  const auto begin = std::chrono::steady_clock::now();
  const PlanningProblem problem{pose, goal_, now};
  path_margin_ = params_.checker.margin;
  auto planner = makePlanner(params_.planner, checkerWithPredictions(path_margin_), problem,
                             params_.planning, rng_);
  PlannerStatus status = planner->solve(Termination{params_.iterations});
  if (status == PlannerStatus::kStartInCollision && path_margin_ > 0.0) {
    path_margin_ = 0.0;
    planner =
        makePlanner(params_.planner, checkerWithPredictions(0.0), problem, params_.planning, rng_);
    status = planner->solve(Termination{params_.iterations});
  }
  stats_.plan_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
  if (plans_++ > 0) ++stats_.replans;
  if (status != PlannerStatus::kSolved) {
    stats_.last_reason = std::string("plan: ") + toString(status);
    follower_.setPath({});
    return false;
  }
  follower_.setPath(planner->bestPath());
  return true;
}

bool Replanner::escape(const Pose2& pose, const double now) {
  // Standing still is fine unless something is coming at the robot.
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(0.0);
  if (!checker->checkEdge(pose, pose, now, now + params_.escape_trigger).collides) return false;
  // Somewhere close by where the robot can go now and then wait safely; nearest the goal first.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<double, Pose2>> candidates;
  for (int i = 0; i < params_.escape_candidates; ++i) {
    const double r = params_.escape_radius * std::sqrt(unit(rng_));
    const double a = 2.0 * M_PI * unit(rng_);
    const Pose2 to{pose.x + r * std::cos(a), pose.y + r * std::sin(a), a};
    candidates.emplace_back(norm(goal_.x - to.x, goal_.y - to.y), to);
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
  for (const auto& [distance, to] : candidates) {
    if (checker->checkEdge(pose, to, now).collides) continue;
    const double arrival = now + checker->edgeDuration(pose, to);
    const Pose2 there{to.x, to.y, std::atan2(to.y - pose.y, to.x - pose.x)};
    if (checker->checkEdge(there, there, arrival, arrival + params_.escape_wait).collides) continue;
    follower_.setPath({pose, there});
    path_margin_ = 0.0;  // replanned at full margin once it is safe again
    stats_.last_reason = "escape";
    return true;
  }
  return false;
}

FollowerCommand Replanner::control(const Pose2& pose, const double now) {
  FollowerCommand stop;
  if (!has_goal_) return stop;
  if (norm(goal_.x - pose.x, goal_.y - pose.y) <= params_.goal_tolerance) {
    state_ = ReplannerState::kReached;
    stop.reached = true;
    return stop;
  }
  if (follower_.path().empty()) {
    state_ = plans_ == 0 ? ReplannerState::kPlanning : ReplannerState::kReplanning;
    if (!plan(pose, now) && !escape(pose, now)) return stop;  // try again next cycle
  } else {
    std::string reason = unsafe(*checkerWithPredictions(path_margin_), pose, now);
    if (reason.empty() && path_margin_ < params_.checker.margin &&
        !checkerWithPredictions(params_.checker.margin)->checkPose(pose, now).collides) {
      reason = "margin restored";
    }
    if (!reason.empty()) {
      stats_.last_reason = reason;
      state_ = ReplannerState::kReplanning;
      if (!plan(pose, now) && !escape(pose, now)) return stop;
    }
  }
  state_ = ReplannerState::kFollowing;
  FollowerCommand command = follower_.update(pose);
  if (command.reached) {
    // The path ends in the goal region but the robot is not there yet: plan the last bit.
    follower_.setPath({});
    command = FollowerCommand{};
  }
  return command;
}

}  // namespace rrt_replanner
