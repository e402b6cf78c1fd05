#include "rrt_replanner/navigation/supervisor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rrt_replanner/navigation/recovery/back_off.h"
#include "rrt_replanner/navigation/recovery/escape.h"
#include "rrt_replanner/navigation/recovery/go_on.h"
#include "rrt_replanner/navigation/recovery/unstick.h"
#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/planning/path_check.h"

namespace rrt_replanner {
namespace {

using Kind = ReplanReason::Kind;

void require(const bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// What the planner and the checker do not validate themselves.
void validate(const SupervisorParams& p) {
  require(
      p.goal_tolerance > Supervisor::kPathEndTolerance,
      "goal_tolerance must be larger than " + std::to_string(Supervisor::kPathEndTolerance) + " m");
  require(p.iterations >= 1, "iterations must be positive");
  require(p.horizon > 0.0, "horizon must be positive");
  require(p.slowing.distance > p.slowing.closest, "slow distance must be more than slow closest");
  require(p.slowing.scale > 0.0 && p.slowing.scale <= 1.0, "slow scale must be in (0, 1]");
  require(p.rollout.time >= 0.0 && p.rollout.step > 0.0,
          "rollout time must be >= 0 and its step positive");
  const RecoveryParams& r = p.recovery;
  require(r.wait > 0.0, "recovery wait must be positive");
  require(r.escape.radius >= 0.0 && r.escape.candidates >= 0,
          "escape radius and candidates must be >= 0");
  require(r.unstick.distance > 0.0 && r.unstick.speed > 0.0,
          "unstick distance and speed must be positive");
  require(r.back_off.distance > 0.0 && r.back_off.speed > 0.0 && r.back_off.steps >= 0,
          "back-off distance and speed must be positive, its steps >= 0");
}

ReplanReason contactReason(const Kind kind, const CheckResult& contact, const double now) {
  return ReplanReason(kind, contact.obstacle, contact.time_of_contact - now);
}

}  // namespace

Supervisor::Supervisor(const World& world, const Footprint& robot, const SupervisorParams& params,
                       std::mt19937_64& rng)
    : params_(params), world_(world), tracker_(world, params.tracker) {
  validate(params_);
  // Paths are checked as the follower drives them: at its cruise speed.
  params_.checker.timing.linear_speed = params_.follower.max_linear;
  // Arrival is the robot within goal_tolerance of the goal, decided here. The follower only stops
  // at the end of a path, which may end anywhere in the planner's goal region: with a tolerance
  // as wide as the goal's, a path ending that close to the robot would be "reached" before it
  // was driven, and the robot would stop short of the goal. Paths end inside a goal region
  // smaller by as much, so that the end of a path driven is arrival.
  params_.follower.goal_tolerance = std::min(params_.follower.goal_tolerance, kPathEndTolerance);
  params_.planning.goal_tolerance =
      std::min(params_.planning.goal_tolerance, params_.goal_tolerance - kPathEndTolerance);
  follower_ = PathFollower(params_.follower);
  params_.planning.validate();
  planner_ = makeReplanningPlanner(params_.algorithm, params_.planning, params_.horizon, rng);
  checkers_ = CheckerSetup{std::make_shared<const StaticScene>(world), robot, params_.checker,
                           [this](const bool grown) { return tracker_.predictions(grown); }};
  // Away from what comes first; then the lesser moves of a robot that cannot get away.
  recoveries_.push_back(std::make_unique<Escape>(params_.recovery, params_.horizon, rng));
  recoveries_.push_back(
      std::make_unique<GoOn>(params_.recovery, params_.horizon, params_.follower));
  recoveries_.push_back(std::make_unique<Unstick>(params_.recovery));
  recoveries_.push_back(std::make_unique<BackOff>(params_.recovery));
}

void Supervisor::setGoal(const Point2& goal) {
  clearGoal();
  goal_ = goal;
  has_goal_ = true;
  unreachable_checked_ = false;
  state_ = SupervisorState::kPlanning;
}

void Supervisor::clearGoal() {
  has_goal_ = false;
  planner_->reset();
  follower_.setPath({});
  state_ = SupervisorState::kIdle;
}

void Supervisor::giveUp() {
  follower_.setPath({});
  state_ = SupervisorState::kFailed;
}

FollowerCommand Supervisor::control(const Pose2& pose, const double now) {
  last_command_ = decide(pose, now);
  return last_command_;
}

FollowerCommand Supervisor::decide(const Pose2& pose, const double now) {
  FollowerCommand stop;
  if (!has_goal_ || state_ == SupervisorState::kFailed) return stop;
  if (norm(goal_.x - pose.x, goal_.y - pose.y) <= params_.goal_tolerance) {
    state_ = SupervisorState::kReached;
    stop.reached = true;
    return stop;
  }
  const CycleContext context(checkers_, pose, now, goal_, follower_.path());
  const std::optional<ReplanReason> trigger = replanTrigger(context);
  if (trigger) {
    if (trigger->kind == Kind::kNoPath) {
      // The reason the path went (a failed plan's) stays the last one.
      state_ = plans_ == 0 ? SupervisorState::kPlanning : SupervisorState::kReplanning;
    } else {
      stats_.last_reason = *trigger;
      state_ = SupervisorState::kReplanning;
    }
    if (!plan(context)) {
      // Else stop, and try again next cycle (unless failed for good).
      const std::optional<Manoeuvre> manoeuvre = recover(context);
      if (!manoeuvre) return stop;
      if (!manoeuvre->followsPath()) return FollowerCommand{manoeuvre->linear, 0.0, false};
      follower_.setPath(manoeuvre->path);
      path_planned_ = false;
      path_caution_ = Caution::kTight;  // replanned with full caution once it is safe again
    }
  } else {
    improve(context);
  }
  return follow(context);
}

std::optional<ReplanReason> Supervisor::replanTrigger(const CycleContext& context) const {
  if (follower_.path().empty()) return ReplanReason(Kind::kNoPath);
  const Pose2& pose = context.pose();
  const double now = context.now();
  // From the robot to the next waypoint, then along the path, as long as the horizon lasts.
  const PathContact contact =
      firstContactOnPath(context.checker(path_caution_), pose, now, follower_.path(),
                         follower_.segment() + 1, params_.horizon);
  if (contact.result.collides) return contactReason(Kind::kPathBlocked, contact.result, now);
  if (path_caution_ != Caution::kFull &&
      !context.checker(Caution::kFull).checkPose(pose, now).collides) {
    return ReplanReason(Kind::kClearAgain);
  }
  // The edges are free, but the robot would not drive them: pure pursuit cuts a corner and
  // turning on the spot first meets something too (a robot rolling at speed, say).
  const CheckResult driven = rolloutContact(context, Following::kEdges);
  if (driven.collides && rolloutContact(context, Following::kPursuit).collides) {
    return contactReason(Kind::kRolloutBlocked, driven, now);
  }
  return std::nullopt;
}

bool Supervisor::plan(const CycleContext& context) {
  const auto begin = std::chrono::steady_clock::now();
  long samples = 0;
  PlannerStatus status = search(context, samples);
  // Part of the plan, and of its latency: the path the robot will drive.
  std::vector<Pose2> path;
  if (status == PlannerStatus::kSolved) path = pathToDrive(context);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  recordSearch(status, samples, ms);
  if (status == PlannerStatus::kNoSolutionYet && !unreachable_checked_) {
    // Once per goal: a search that fails may just need more time, or the goal is walled off.
    unreachable_checked_ = true;
    const Pose2& pose = context.pose();
    if (goalProvablyUnreachable(world_, checkers_.robot, Point2{pose.x, pose.y}, goal_)) {
      status = PlannerStatus::kGoalUnreachable;
    }
  }
  if (status != PlannerStatus::kSolved) {
    failPlan(status);
    return false;
  }
  follower_.setPath(path);
  path_planned_ = true;
  return true;
}

void Supervisor::improve(const CycleContext& context) {
  // A recovery's manoeuvre is nothing the planner knows of; the path it replaces is replanned.
  if (!path_planned_) return;
  const auto begin = std::chrono::steady_clock::now();
  const PlanningProblem problem{context.pose(), goal_, context.now()};
  const double driving = remainingLength(context.pose(), follower_.path(), follower_.segment() + 1);
  if (planner_->improve(problem, context.sharedChecker(path_caution_),
                        Termination{params_.iterations}, driving - kMinImprovement)) {
    // Shortening only shortens it.
    follower_.setPath(pathToDrive(context));
    ++stats_.improvements;
  }
  stats_.improve_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
}

std::vector<Pose2> Supervisor::pathToDrive(const CycleContext& context) const {
  return params_.shortcut ? shortcutPath(context.checker(path_caution_), planner_->path(),
                                         context.now(), params_.horizon)
                          : planner_->path();
}

PlannerStatus Supervisor::search(const CycleContext& context, long& samples) {
  const Pose2& pose = context.pose();
  const PlanningProblem problem{pose, goal_, context.now()};
  const Termination budget{params_.iterations};
  PlannerStatus status = PlannerStatus::kStartInCollision;
  for (const Caution caution : {Caution::kFull, Caution::kNoMargin, Caution::kTight}) {
    path_caution_ = caution;
    const std::shared_ptr<const MotionChecker> checker = context.sharedChecker(caution);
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
  return status;
}

void Supervisor::recordSearch(const PlannerStatus status, const long samples, const double ms) {
  if (status != PlannerStatus::kSolved && status != PlannerStatus::kNoSolutionYet) {
    ++stats_.rejected;
    return;
  }
  if (plans_++ == 0) {
    stats_.first_plan_ms = ms;
    return;
  }
  stats_.replan_ms.push_back(ms);
  stats_.replan_outcomes.push_back(status != PlannerStatus::kSolved ? ReplanOutcome::kFailed
                                   : samples == 0                   ? ReplanOutcome::kReused
                                                                    : ReplanOutcome::kSearched);
  ++stats_.replans;
}

void Supervisor::failPlan(const PlannerStatus status) {
  stats_.last_reason = ReplanReason::planFailed(status);
  follower_.setPath({});
  // Nothing the robot or the traffic does changes these: stop until a new goal comes.
  if (status == PlannerStatus::kGoalInCollision || status == PlannerStatus::kInvalidInput ||
      status == PlannerStatus::kGoalUnreachable ||
      (status == PlannerStatus::kOutOfBounds && !checkers_.scene->arena().contains(goal_))) {
    state_ = SupervisorState::kFailed;
  }
}

std::optional<Manoeuvre> Supervisor::recover(const CycleContext& context) {
  if (state_ == SupervisorState::kFailed) return std::nullopt;
  for (const std::unique_ptr<RecoveryBehavior>& recovery : recoveries_) {
    std::optional<Manoeuvre> manoeuvre = recovery->propose(context);
    if (!manoeuvre) continue;
    stats_.last_reason = ReplanReason(manoeuvre->kind);
    return manoeuvre;
  }
  return std::nullopt;
}

FollowerCommand Supervisor::follow(const CycleContext& context) {
  state_ = SupervisorState::kFollowing;
  // Pure pursuit where its arcs are free, else the edges as they were checked.
  const Following mode = rolloutContact(context, Following::kPursuit).collides
                             ? Following::kEdges
                             : Following::kPursuit;
  FollowerCommand command = follower_.update(context.pose(), speedScale(context), mode);
  if (command.reached) {
    // The path ends in the goal region but the robot is not there yet: plan the last bit.
    follower_.setPath({});
    command = FollowerCommand{};
  }
  return command;
}

CheckResult Supervisor::rolloutContact(const CycleContext& context, const Following mode) const {
  const MotionChecker& checker = context.checker(path_caution_);
  const double step = params_.rollout.step;
  const std::vector<Pose2> poses =
      rollout(follower_, context.pose(), last_command_, params_.rollout.time, step, mode);
  for (size_t i = 1; i < poses.size(); ++i) {
    const double t = context.now() + (i - 1) * step;
    const CheckResult result = checker.checkEdge(poses[i - 1], poses[i], t, t + step);
    if (result.collides) return result;
  }
  return CheckResult{};
}

double Supervisor::speedScale(const CycleContext& context) const {
  const Pose2& pose = context.pose();
  double closest = std::numeric_limits<double>::infinity();
  for (const MovingObstacleModel& prediction : context.predictions(true)) {
    const Pose2 at = prediction.trajectory->pose(context.now());
    closest = std::min(closest, norm(at.x - pose.x, at.y - pose.y));
  }
  const SlowingParams& slowing = params_.slowing;
  const double f = (closest - slowing.closest) / (slowing.distance - slowing.closest);
  const double scale = std::clamp(slowing.scale + (1.0 - slowing.scale) * f, slowing.scale, 1.0);
  if (scale >= 1.0) return 1.0;
  // The path was checked at cruise speed: driven slower, it meets the traffic at other times. A
  // robot crossing a lane ahead of a Husky must not dawdle in it, so it slows only when the rest
  // of the path, timed at the slower speed, is free as well.
  const PathContact contact =
      firstContactOnPath(context.checker(path_caution_, scale), pose, context.now(),
                         follower_.path(), follower_.segment() + 1, params_.horizon);
  return contact.result.collides ? 1.0 : scale;
}

}  // namespace rrt_replanner
