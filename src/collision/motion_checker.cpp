#include "rrt_replanner/collision/motion_checker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rrt_replanner/collision/convex_2d.h"
#include "rrt_replanner/collision/fcl_hull.h"

namespace rrt_replanner {
namespace {

// Bounds of the area the robot sweeps in one phase.
Box2 phaseBounds(const MotionPhase& phase, const Box2& robot, const double radius,
                 const double epsilon) {
  Box2 box;
  if (phase.rotation() != 0.0) {  // rotation in place: the disk the footprint turns in
    box = Box2::around(Point2{phase.begin.x, phase.begin.y}).grown(radius);
  } else {
    // A translation: the bounds of the rectangle at the start, stretched by the displacement.
    const auto a = placedCorners(robot, phase.begin);
    box = Box2::bounding(a.data(), 4);
    const double dx = phase.end.x - phase.begin.x, dy = phase.end.y - phase.begin.y;
    box = Box2{box.min_x + std::min(dx, 0.0), box.max_x + std::max(dx, 0.0),
               box.min_y + std::min(dy, 0.0), box.max_y + std::max(dy, 0.0)};
  }
  return box.grown(epsilon);
}

// Bounds of the obstacle's positions at t0, at the breakpoints and at t_end: the bounds of its
// path over [t0, t_end], which is linear between breakpoints.
Box2 positionBounds(const Trajectory& trajectory, const double t0, const std::vector<double>& cuts,
                    const double t_end) {
  const auto position = [&trajectory](const double t) {
    const Pose2 p = trajectory.pose(t);
    return Point2{p.x, p.y};
  };
  Box2 bounds = Box2::around(position(t0));
  for (const double t : cuts) bounds = bounds.including(position(t));
  return bounds.including(position(t_end));
}

void record(CheckResult& result, const double t, const std::string& name) {
  if (!result.collides || t < result.time_of_contact) {
    result.collides = true;
    result.time_of_contact = t;
    result.obstacle = name;
  }
}

// Nothing non-finite is ever valid; saying so is safer than any geometric answer.
CheckResult invalidInput(const double t0) {
  CheckResult result;
  result.collides = true;
  result.time_of_contact = t0;
  result.obstacle = "invalid_input";
  return result;
}

bool insideArena(const Arena& arena, const Box2& robot, const double radius, const Pose2& pose) {
  // Most poses are well inside: the circumscribed disk says so without the corners' sin and cos.
  if (arena.containsDisk(Point2{pose.x, pose.y}, radius)) return true;
  for (const Point2& p : placedCorners(robot, pose)) {
    if (!arena.contains(p)) return false;
  }
  return true;
}

}  // namespace

MotionChecker::MotionChecker(std::shared_ptr<const StaticScene> scene,
                             const Footprint& robot_footprint,
                             std::vector<MovingObstacleModel> moving_obstacles,
                             const CheckerParams& params)
    : scene_(std::move(scene)),
      moving_(std::move(moving_obstacles)),
      params_(params),
      robot_(robot_footprint.inflated(params.margin)),
      robot_radius_(robot_.circumradius()),
      robot_inscribed_radius_(robot_.inscribedRadius()) {
  if (!scene_) throw std::invalid_argument("MotionChecker needs a scene");
  if (!(std::isfinite(params.margin) && params.margin >= 0.0)) {
    throw std::invalid_argument("margin must be finite and >= 0");
  }
  if (!(params.timing.linear_speed > 0.0 && params.timing.angular_speed > 0.0)) {
    throw std::invalid_argument("timing speeds must be positive");
  }
  if (!(params.time_tolerance > 0.0 && params.max_leaf_rotation > 0.0 &&
        params.contact_epsilon >= 0.0)) {
    throw std::invalid_argument("checker tolerances must be positive");
  }
  if (!(robot_.max_x > robot_.min_x && robot_.max_y > robot_.min_y)) {
    throw std::invalid_argument("robot footprint must have a positive area");
  }
  for (const MovingObstacleModel& obstacle : moving_) {
    if (!obstacle.trajectory) {
      throw std::invalid_argument("moving obstacle '" + obstacle.name + "' has no trajectory");
    }
  }
  sweep_.time_tolerance = params.time_tolerance;
  sweep_.max_leaf_rotation = params.max_leaf_rotation;
  sweep_.contact_epsilon = params.contact_epsilon;
  sweep_.overlaps =
      params.narrowphase == Narrowphase::kFclGjk ? &fclHullOverlapsRect : &polygonOverlapsRect;
}

CheckResult MotionChecker::checkPose(const Pose2& pose, const double t) const {
  return checkEdge(pose, pose, t, t);
}

CheckResult MotionChecker::checkEdge(const Pose2& from, const Pose2& to, const double t0) const {
  if (!isFinite(from) || !isFinite(to) || !std::isfinite(t0)) return invalidInput(t0);
  return checkMotion(EdgeMotion(from, to, t0, params_.timing));
}

CheckResult MotionChecker::checkEdge(const Pose2& from, const Pose2& to, const double t0,
                                     const double t1) const {
  if (!isFinite(from) || !isFinite(to) || !std::isfinite(t0) || !std::isfinite(t1)) {
    return invalidInput(t0);
  }
  return checkMotion(EdgeMotion(from, to, t0, t1, params_.timing));
}

CheckResult MotionChecker::checkStaticEdge(const Pose2& from, const Pose2& to) const {
  if (!isFinite(from) || !isFinite(to)) return invalidInput(0.0);
  return checkMotion(EdgeMotion(from, to, 0.0, params_.timing), Against::kStatic);
}

CheckResult MotionChecker::checkMovingEdge(const Pose2& from, const Pose2& to,
                                           const double t0) const {
  if (!isFinite(from) || !isFinite(to) || !std::isfinite(t0)) return invalidInput(t0);
  if (moving_.empty()) return CheckResult{};
  return checkMotion(EdgeMotion(from, to, t0, params_.timing), Against::kMoving);
}

bool MotionChecker::edgeCollides(const Pose2& from, const Pose2& to, const double t0) const {
  if (!isFinite(from) || !isFinite(to) || !std::isfinite(t0)) return true;
  return check(EdgeMotion(from, to, t0, params_.timing), Against::kEverything, Until::kAnyContact)
      .collides;
}

bool MotionChecker::staticEdgeCollides(const Pose2& from, const Pose2& to) const {
  if (!isFinite(from) || !isFinite(to)) return true;
  return check(EdgeMotion(from, to, 0.0, params_.timing), Against::kStatic, Until::kAnyContact)
      .collides;
}

CheckResult MotionChecker::checkMotion(const EdgeMotion& motion, const Against against) const {
  return check(motion, against, Until::kFirstContact);
}

CheckResult MotionChecker::check(const EdgeMotion& motion, const Against against,
                                 const Until until) const {
  CheckResult result;
  const Pose2 start = motion.phase(0).begin;
  if (!isFinite(start) || !isFinite(motion.phase(motion.phaseCount() - 1).end) ||
      !std::isfinite(motion.t0()) || !std::isfinite(motion.t1())) {
    return invalidInput(motion.t0());
  }
  const bool with_static = against != Against::kMoving;
  if (with_static && !insideArena(scene_->arena(), robot_, robot_radius_, start))
    record(result, motion.t0(), "arena");
  if (with_static && !result.collides) checkStatic(motion, until, result);
  if (against != Against::kStatic) {
    for (const MovingObstacleModel& obstacle : moving_) {
      if (until == Until::kAnyContact && result.collides) break;
      checkMoving(motion, obstacle, result);
    }
  }
  if (with_static && !result.collides &&
      !insideArena(scene_->arena(), robot_, robot_radius_,
                   motion.phase(motion.phaseCount() - 1).end)) {
    record(result, motion.t1(), "arena");
  }
  return result;
}

bool MotionChecker::collidesAtEveryYaw(const Point2& p, const double t,
                                       const Against against) const {
  const double r = robot_inscribed_radius_;
  if (!(r > 0.0) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(t)) return false;
  // Strict inequalities: a disk that only touches is left to the exact checks.
  if (against != Against::kMoving) {
    if (!scene_->arena().containsDisk(p, r)) return true;  // some corner is outside at every yaw
    thread_local std::vector<int> candidates;
    candidates.clear();
    scene_->candidates(Box2::around(p).grown(r), candidates);
    for (const int index : candidates) {
      const OrientedBox& box = scene_->boxes()[index];
      if (Box2::centered(box.size_x, box.size_y).distanceTo(inFrame(box.center, p)) < r) {
        return true;
      }
    }
  }
  if (against != Against::kStatic) {
    for (const MovingObstacleModel& obstacle : moving_) {
      if (obstacle.footprint.distanceTo(inFrame(obstacle.trajectory->pose(t), p)) < r) {
        return true;
      }
    }
  }
  return false;
}

bool MotionChecker::diskMeetsAny(const EdgeMotion& motion, const std::vector<int>& boxes) const {
  const double r = robot_inscribed_radius_;
  if (!(r > 0.0)) return false;
  // The disk's centre drives the polyline of the translations; a turn on the spot adds nothing
  // to it, unless the motion is nothing but turns.
  const auto translates = [](const MotionPhase& phase) {
    return phase.begin.x != phase.end.x || phase.begin.y != phase.end.y;
  };
  bool any_translation = false;
  for (int i = 0; i < motion.phaseCount(); ++i) any_translation |= translates(motion.phase(i));
  for (const int index : boxes) {
    const OrientedBox& box = scene_->boxes()[index];
    const Box2 local = Box2::centered(box.size_x, box.size_y);
    const Transform2 frame(box.center);
    for (int i = 0; i < motion.phaseCount(); ++i) {
      const MotionPhase& phase = motion.phase(i);
      if (any_translation && !translates(phase)) continue;
      if (squaredSegmentDistance(local, frame.applyInverse(Point2{phase.begin.x, phase.begin.y}),
                                 frame.applyInverse(Point2{phase.end.x, phase.end.y})) < r * r) {
        return true;
      }
    }
  }
  return false;
}

void MotionChecker::checkStatic(const EdgeMotion& motion, const Until until,
                                CheckResult& result) const {
  // One broadphase query for the whole motion, then each phase against the candidates whose
  // bounds meet its own.
  std::array<Box2, 3> bounds{};
  for (int i = 0; i < motion.phaseCount(); ++i) {
    bounds[i] = phaseBounds(motion.phase(i), robot_, robot_radius_, sweep_.contact_epsilon);
  }
  Box2 all = bounds[0];
  for (int i = 1; i < motion.phaseCount(); ++i) all = all.united(bounds[i]);
  thread_local std::vector<int> candidates;
  candidates.clear();
  if (until == Until::kAnyContact) {
    scene_->candidatesInOrder(all, candidates);
  } else {
    scene_->candidates(all, candidates);
  }
  if (candidates.empty()) return;
  if (until == Until::kAnyContact && diskMeetsAny(motion, candidates)) {
    record(result, motion.t0(), scene_->boxes()[candidates.front()].name);
    return;
  }
  for (int i = 0; i < motion.phaseCount(); ++i) {
    const MotionPhase& phase = motion.phase(i);
    for (const int index : candidates) {
      if (!bounds[i].overlaps(scene_->bounds(index))) continue;
      const OrientedBox& box = scene_->boxes()[index];
      const double t = firstContact(robot_, robot_radius_, inFrame(box.center, phase.begin),
                                    phase.t_begin, inFrame(box.center, phase.end), phase.t_end,
                                    Box2::centered(box.size_x, box.size_y), sweep_);
      if (!std::isnan(t)) record(result, t, box.name);
      if (until == Until::kAnyContact && result.collides) return;
    }
    if (result.collides) return;  // later phases can only touch later
  }
}

Box2 MotionChecker::sweptBounds(const EdgeMotion& motion) const {
  Box2 bounds = phaseBounds(motion.phase(0), robot_, robot_radius_, sweep_.contact_epsilon);
  for (int i = 1; i < motion.phaseCount(); ++i) {
    bounds =
        bounds.united(phaseBounds(motion.phase(i), robot_, robot_radius_, sweep_.contact_epsilon));
  }
  return bounds;
}

double MotionChecker::contactAtTurns(const EdgeMotion& motion, const Trajectory& trajectory,
                                     const std::vector<double>& cuts,
                                     const double obstacle_radius) const {
  double previous = motion.t0();
  for (const double cut : cuts) {
    const double before = trajectory.pose(0.5 * (previous + cut)).yaw;
    const Pose2 after = trajectory.pose(cut);
    previous = cut;
    if (std::abs(shortestRotation(before, after.yaw)) <= 1e-12) continue;
    if (robot_.distanceTo(inFrame(motion.at(cut), Point2{after.x, after.y})) <=
        obstacle_radius + sweep_.contact_epsilon) {
      return cut;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double MotionChecker::contactInPieces(const EdgeMotion& motion, const Trajectory& trajectory,
                                      const std::vector<double>& cuts, const double t_end,
                                      const Box2& shape) const {
  constexpr double kFree = std::numeric_limits<double>::quiet_NaN();
  size_t next_cut = 0;
  for (int i = 0; i < motion.phaseCount(); ++i) {
    const MotionPhase& phase = motion.phase(i);
    const double phase_end = std::min(phase.t_end, t_end);
    if (phase.t_begin > phase_end) return kFree;
    while (next_cut < cuts.size() && cuts[next_cut] <= phase.t_begin) ++next_cut;
    double a = phase.t_begin;
    while (true) {
      const bool at_cut = next_cut < cuts.size() && cuts[next_cut] < phase_end;
      const double b = at_cut ? cuts[next_cut] : phase_end;
      const Pose2 obstacle_a = trajectory.pose(a);
      const Pose2 obstacle_b = trajectory.pose(b);
      // Heading is constant inside a piece; read it in the middle, away from the jumps.
      const double heading = trajectory.pose(0.5 * (a + b)).yaw;
      const double t = firstContact(
          robot_, robot_radius_, inFrame(Pose2{obstacle_a.x, obstacle_a.y, heading}, phase.at(a)),
          a, inFrame(Pose2{obstacle_b.x, obstacle_b.y, heading}, phase.at(b)), b, shape, sweep_);
      if (!std::isnan(t)) return t;
      if (!at_cut) break;
      ++next_cut;
      a = b;
    }
  }
  return kFree;
}

void MotionChecker::checkMoving(const EdgeMotion& motion, const MovingObstacleModel& obstacle,
                                CheckResult& result) const {
  const Trajectory& trajectory = *obstacle.trajectory;
  const double t_end =
      result.collides ? std::min(result.time_of_contact, motion.t1()) : motion.t1();
  const double obstacle_radius = obstacle.footprint.circumradius();
  thread_local std::vector<double> cuts;
  cuts.clear();
  trajectory.breakpoints(motion.t0(), t_end, cuts);

  // Quick rejection: bounds of everything the robot sweeps against bounds of the obstacle's
  // positions (piecewise linear between breakpoints) grown by its radius.
  if (!sweptBounds(motion).overlaps(
          positionBounds(trajectory, motion.t0(), cuts, t_end).grown(obstacle_radius))) {
    return;
  }
  const double at_turn = contactAtTurns(motion, trajectory, cuts, obstacle_radius);
  if (!std::isnan(at_turn)) record(result, at_turn, obstacle.name);
  const double moving = contactInPieces(motion, trajectory, cuts, t_end, obstacle.footprint);
  if (!std::isnan(moving)) record(result, moving, obstacle.name);
}

}  // namespace rrt_replanner
