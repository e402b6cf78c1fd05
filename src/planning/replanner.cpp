#include "rrt_replanner/planning/replanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/planning/path_check.h"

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

const char* toString(const ReplanOutcome outcome) {
  switch (outcome) {
    case ReplanOutcome::kReused:
      return "reused";
    case ReplanOutcome::kSearched:
      return "searched";
    case ReplanOutcome::kFailed:
      return "failed";
  }
  return "unknown";
}

Replanner::Replanner(const World& world, const Footprint& robot, const ReplannerParams& params,
                     std::mt19937_64& rng)
    : params_(params),
      rng_(rng),
      world_(world),
      scene_(std::make_shared<const StaticScene>(world)),
      robot_(robot),
      tracker_(world, params.tracker),
      follower_(params.follower) {
  // Paths are checked as the follower drives them: at its cruise speed.
  params_.checker.timing.linear_speed = params_.follower.max_linear;
  // Arrival is the robot within goal_tolerance of the goal, decided here. The follower only stops
  // at the end of a path, which may end anywhere in the planner's goal region: with a tolerance
  // as wide as the goal's, a path ending that close to the robot would be "reached" before it
  // was driven, and the robot would stop short of the goal.
  // Paths end inside a goal region smaller by as much, so that the end of a path driven is
  // arrival.
  if (!(params_.goal_tolerance > kPathEndTolerance)) {
    throw std::invalid_argument("goal_tolerance must be larger than " +
                                std::to_string(kPathEndTolerance) + " m");
  }
  params_.follower.goal_tolerance = std::min(params_.follower.goal_tolerance, kPathEndTolerance);
  params_.planning.goal_tolerance =
      std::min(params_.planning.goal_tolerance, params_.goal_tolerance - kPathEndTolerance);
  follower_ = PathFollower(params_.follower);
  params_.planning.validate();
  planner_ = makeReplanningPlanner(params_.algorithm, params_.planning, params_.horizon, rng_);
}

void Replanner::setGoal(const Point2& goal) {
  goal_ = goal;
  has_goal_ = true;
  unreachable_checked_ = false;
  planner_->reset();
  follower_.setPath({});
  state_ = ReplannerState::kPlanning;
}

std::shared_ptr<const MotionChecker> Replanner::checkerWithPredictions(
    const Caution caution, const double speed_scale) const {
  CheckerParams params = params_.checker;
  if (caution != Caution::kFull) params.margin = 0.0;
  params.timing.linear_speed *= speed_scale;
  return std::make_shared<const MotionChecker>(
      scene_, robot_, tracker_.predictions(caution != Caution::kTight), params);
}

std::string Replanner::unsafe(const MotionChecker& checker, const Pose2& pose,
                              const double now) const {
  // From the robot to the next waypoint, then along the path, as long as the horizon lasts.
  const PathContact contact = firstContactOnPath(checker, pose, now, follower_.path(),
                                                 follower_.segment() + 1, params_.horizon);
  if (!contact.result.collides) return "";
  return contact.result.obstacle + " at t+" + std::to_string(contact.result.time_of_contact - now) +
         " s";
}

bool Replanner::plan(const Pose2& pose, const double now) {
  const auto begin = std::chrono::steady_clock::now();
  const PlanningProblem problem{pose, goal_, now};
  const Termination budget{params_.iterations};
  PlannerStatus status = PlannerStatus::kStartInCollision;
  std::shared_ptr<const MotionChecker> checker;
  long samples = 0;
  for (const Caution caution : {Caution::kFull, Caution::kNoMargin, Caution::kTight}) {
    path_caution_ = caution;
    checker = checkerWithPredictions(caution);
    status = planner_->replan(problem, checker, budget);
    samples += planner_->lastSamples();
    if (status == PlannerStatus::kStartInCollision) continue;
    // Free where it stands but wedged against a block by its own margin (it cannot turn on the
    // spot either way): it may leave with less caution.
    const bool wedged =
        status == PlannerStatus::kNoSolutionYet && caution == Caution::kFull &&
        checker->checkStaticEdge(pose, Pose2{pose.x, pose.y, pose.yaw + M_PI}).collides &&
        checker->checkStaticEdge(pose, Pose2{pose.x, pose.y, pose.yaw - M_PI}).collides;
    if (!wedged) break;
  }
  // Part of the plan, and of its latency: the path the robot will drive.
  std::vector<Pose2> path;
  if (status == PlannerStatus::kSolved) {
    path = params_.shortcut ? shortcutPath(*checker, planner_->path(), now, params_.horizon)
                            : planner_->path();
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  if (status == PlannerStatus::kSolved || status == PlannerStatus::kNoSolutionYet) {
    if (plans_++ == 0) {
      stats_.first_plan_ms = ms;
    } else {
      stats_.replan_ms.push_back(ms);
      stats_.replan_outcomes.push_back(status != PlannerStatus::kSolved ? ReplanOutcome::kFailed
                                       : samples == 0                   ? ReplanOutcome::kReused
                                                                        : ReplanOutcome::kSearched);
      ++stats_.replans;
    }
  } else {
    ++stats_.rejected;
  }
  if (status == PlannerStatus::kNoSolutionYet && !unreachable_checked_) {
    // Once per goal: a search that fails may just need more time, or the goal is walled off.
    unreachable_checked_ = true;
    if (goalProvablyUnreachable(world_, robot_, Point2{pose.x, pose.y}, goal_)) {
      status = PlannerStatus::kGoalUnreachable;
    }
  }
  if (status != PlannerStatus::kSolved) {
    stats_.last_reason = std::string("plan: ") + toString(status);
    follower_.setPath({});
    // Nothing the robot or the traffic does changes these: stop until a new goal comes.
    if (status == PlannerStatus::kGoalInCollision || status == PlannerStatus::kInvalidInput ||
        status == PlannerStatus::kGoalUnreachable ||
        (status == PlannerStatus::kOutOfBounds && !scene_->arena().contains(goal_))) {
      state_ = ReplannerState::kFailed;
    }
    return false;
  }
  follower_.setPath(path);
  return true;
}

bool Replanner::escape(const Pose2& pose, const double now) {
  // Standing still is fine unless something is coming at the robot.
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(Caution::kTight);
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
  // The one nearest the goal where the robot can wait out the whole horizon; failing that, the
  // one where it can wait longest, if at least escape_wait (a pose that is free for a few seconds
  // in an obstacle's lane is no escape).
  double longest = params_.escape_wait;
  std::vector<Pose2> best;
  for (const auto& [distance, to] : candidates) {
    if (checker->checkEdge(pose, to, now).collides) continue;
    const double arrival = now + checker->edgeDuration(pose, to);
    const Pose2 there{to.x, to.y, std::atan2(to.y - pose.y, to.x - pose.x)};
    const CheckResult waiting =
        checker->checkEdge(there, there, arrival, arrival + params_.horizon);
    const double wait = waiting.collides ? waiting.time_of_contact - arrival : params_.horizon;
    if (wait < longest) continue;
    longest = wait;
    best = {pose, there};
    if (!waiting.collides) break;
  }
  if (best.empty()) return false;
  follower_.setPath(best);
  path_caution_ = Caution::kTight;  // replanned with full caution once it is safe again
  stats_.last_reason = "escape";
  return true;
}

bool Replanner::goOn(const Pose2& pose, const double now, const std::vector<Pose2>& driving) {
  if (driving.size() < 2) return false;
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(Caution::kTight);
  const CheckResult standing = checker->checkEdge(pose, pose, now, now + params_.escape_trigger);
  if (!standing.collides) return false;  // standing is safe: wait for a plan
  PathFollower follower(params_.follower);
  follower.setPath(driving);
  follower.update(pose);  // finds the segment the robot is on
  const PathContact contact =
      firstContactOnPath(*checker, pose, now, driving, follower.segment() + 1, params_.horizon);
  if (contact.result.collides && contact.result.time_of_contact < now + params_.escape_wait) {
    return false;
  }
  follower_.setPath(driving);
  path_caution_ = Caution::kTight;
  stats_.last_reason = "go on";
  return true;
}

FollowerCommand Replanner::recover(const Pose2& pose, const double now) {
  if (state_ == ReplannerState::kFailed) return FollowerCommand{};
  const FollowerCommand command = unstick(pose, now);
  if (command.linear != 0.0) return command;
  return backOff(pose, now);
}

FollowerCommand Replanner::backOff(const Pose2& pose, const double now) {
  FollowerCommand command;
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(Caution::kTight);
  const CheckResult standing = checker->checkEdge(pose, pose, now, now + params_.escape_trigger);
  if (!standing.collides) return command;
  // Straight away from what is coming: back when it comes at the front half, on when it comes
  // from behind (a Husky closing in on the robot's tail: backing would meet it).
  double away = -1.0;
  for (const MovingObstacleModel& obstacle : checker->movingObstacles()) {
    if (obstacle.name != standing.obstacle) continue;
    const Pose2 there = obstacle.trajectory->pose(now);
    if (std::cos(pose.yaw) * (there.x - pose.x) + std::sin(pose.yaw) * (there.y - pose.y) < 0.0) {
      away = 1.0;
    }
  }
  // Go when, some way off, the robot can wait safely, and the way there is free: of blocks, of
  // everything else, and of what is coming except where the robot already is inside its
  // prediction (getting out of it is better than standing there).
  for (int i = 1; i <= params_.back_off_steps; ++i) {
    const double d = params_.back_off_distance * i / params_.back_off_steps;
    const double arrival = now + d / params_.back_off_speed;
    const EdgeMotion motion = EdgeMotion::straight(pose, away * d, now, arrival);
    if (checker->checkMotion(motion, Against::kStatic).collides) break;  // a wall or a block
    const CheckResult way = checker->checkMotion(motion);
    if (way.collides && (way.obstacle != standing.obstacle ||
                         way.time_of_contact > now + checker->params().time_tolerance)) {
      continue;
    }
    const Pose2 there = motion.at(arrival);
    if (checker->checkEdge(there, there, arrival, arrival + params_.escape_wait).collides) continue;
    command.linear = away * params_.back_off_speed;
    stats_.last_reason = away < 0.0 ? "back off" : "pull away";
    return command;
  }
  return command;
}

FollowerCommand Replanner::unstick(const Pose2& pose, const double now) {
  FollowerCommand command;
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(Caution::kTight);
  if (!checker->checkStaticPose(pose).collides) return command;  // not touching a block: wait
  for (const double d : {-params_.unstick_distance, params_.unstick_distance}) {
    const Pose2 to{pose.x + d * std::cos(pose.yaw), pose.y + d * std::sin(pose.yaw), pose.yaw};
    if (checker->checkPose(to, now + std::abs(d) / params_.unstick_speed).collides) continue;
    command.linear = std::copysign(params_.unstick_speed, d);
    stats_.last_reason = "unstick";
    return command;
  }
  return command;
}

CheckResult Replanner::rolloutContact(const Pose2& pose, const double now,
                                      const Following mode) const {
  const std::shared_ptr<const MotionChecker> checker = checkerWithPredictions(path_caution_);
  const std::vector<Pose2> poses =
      rollout(follower_, pose, last_command_, params_.rollout_time, params_.rollout_step, mode);
  for (size_t i = 1; i < poses.size(); ++i) {
    const double t = now + (i - 1) * params_.rollout_step;
    const CheckResult result =
        checker->checkEdge(poses[i - 1], poses[i], t, t + params_.rollout_step);
    if (result.collides) return result;
  }
  return CheckResult{};
}

double Replanner::speedScale(const Pose2& pose, const double now) const {
  double closest = std::numeric_limits<double>::infinity();
  for (const MovingObstacleModel& prediction : tracker_.predictions()) {
    const Pose2 at = prediction.trajectory->pose(now);
    closest = std::min(closest, norm(at.x - pose.x, at.y - pose.y));
  }
  const double f =
      (closest - params_.slow_closest) / (params_.slow_distance - params_.slow_closest);
  const double scale =
      std::clamp(params_.slow_scale + (1.0 - params_.slow_scale) * f, params_.slow_scale, 1.0);
  if (scale >= 1.0) return 1.0;
  // The path was checked at cruise speed: driven slower, it meets the traffic at other times. A
  // robot crossing a lane ahead of a Husky must not dawdle in it, so it slows only when the rest
  // of the path, timed at the slower speed, is free as well.
  const PathContact contact =
      firstContactOnPath(*checkerWithPredictions(path_caution_, scale), pose, now, follower_.path(),
                         follower_.segment() + 1, params_.horizon);
  return contact.result.collides ? 1.0 : scale;
}

FollowerCommand Replanner::control(const Pose2& pose, const double now) {
  last_command_ = decide(pose, now);
  return last_command_;
}

FollowerCommand Replanner::decide(const Pose2& pose, const double now) {
  FollowerCommand stop;
  if (!has_goal_ || state_ == ReplannerState::kFailed) return stop;
  if (norm(goal_.x - pose.x, goal_.y - pose.y) <= params_.goal_tolerance) {
    state_ = ReplannerState::kReached;
    stop.reached = true;
    return stop;
  }
  if (follower_.path().empty()) {
    state_ = plans_ == 0 ? ReplannerState::kPlanning : ReplannerState::kReplanning;
    if (!plan(pose, now) && (state_ == ReplannerState::kFailed || !escape(pose, now))) {
      return recover(pose, now);  // else stop, and try again next cycle (unless failed for good)
    }
  } else {
    std::string reason = unsafe(*checkerWithPredictions(path_caution_), pose, now);
    if (reason.empty() && path_caution_ != Caution::kFull &&
        !checkerWithPredictions(Caution::kFull)->checkPose(pose, now).collides) {
      reason = "clear again";
    }
    if (reason.empty()) {
      // The edges are free, but the robot would not drive them: pure pursuit cuts a corner and
      // turning on the spot first meets something too (a robot rolling at speed, say).
      const CheckResult driven = rolloutContact(pose, now, Following::kEdges);
      if (driven.collides && rolloutContact(pose, now, Following::kPursuit).collides) {
        reason = "driven: " + driven.obstacle + " at t+" +
                 std::to_string(driven.time_of_contact - now) + " s";
      }
    }
    if (!reason.empty()) {
      stats_.last_reason = reason;
      state_ = ReplannerState::kReplanning;
      const std::vector<Pose2> driving = follower_.path();  // a failed plan clears it
      if (!plan(pose, now) && (state_ == ReplannerState::kFailed ||
                               (!escape(pose, now) && !goOn(pose, now, driving)))) {
        return recover(pose, now);
      }
    }
  }
  state_ = ReplannerState::kFollowing;
  // Pure pursuit where its arcs are free, else the edges as they were checked.
  const Following mode = rolloutContact(pose, now, Following::kPursuit).collides
                             ? Following::kEdges
                             : Following::kPursuit;
  FollowerCommand command = follower_.update(pose, speedScale(pose, now), mode);
  if (command.reached) {
    // The path ends in the goal region but the robot is not there yet: plan the last bit.
    follower_.setPath({});
    command = FollowerCommand{};
  }
  return command;
}

}  // namespace rrt_replanner
