#include "rrt_replanner/navigation/recovery/back_off.h"

namespace rrt_replanner {
namespace {

// -1 (back) when `obstacle` is level with or ahead of the robot's centre now, else +1 (on): a
// Husky closing in on the robot's tail would meet it backing.
double awayFrom(const MotionChecker& checker, const std::string& obstacle, const Pose2& pose,
                const double now) {
  double away = -1.0;
  for (const MovingObstacleModel& model : checker.movingObstacles()) {
    if (model.name != obstacle) continue;
    const Pose2 there = model.trajectory->pose(now);
    if (inFrame(pose, Point2{there.x, there.y}).x < 0.0) away = 1.0;
  }
  return away;
}

}  // namespace

BackOff::BackOff(const RecoveryParams& params) : params_(params.back_off), wait_(params.wait) {}

std::optional<Manoeuvre> BackOff::propose(const CycleContext& context) {
  const CheckResult standing = standingContact(context, wait_);
  if (!standing.collides) return std::nullopt;
  const MotionChecker& checker = context.checker(Caution::kTight);
  const Pose2& pose = context.pose();
  const double now = context.now();
  const double away = awayFrom(checker, standing.obstacle, pose, now);
  // Go when, some way off, the robot can wait safely, and the way there is free: of blocks, of
  // everything else, and of what is coming except where the robot already is inside its
  // prediction (getting out of it is better than standing there).
  for (int i = 1; i <= params_.steps; ++i) {
    const double d = params_.distance * i / params_.steps;
    const double arrival = now + d / params_.speed;
    const EdgeMotion motion = EdgeMotion::straight(pose, away * d, now, arrival);
    if (checker.checkMotion(motion, Against::kStatic).collides) break;  // a wall or a block
    const CheckResult way = checker.checkMotion(motion);
    if (way.collides && (way.obstacle != standing.obstacle ||
                         way.time_of_contact > now + checker.params().time_tolerance)) {
      continue;
    }
    const Pose2 there = motion.at(arrival);
    if (checker.checkEdge(there, there, arrival, arrival + wait_).collides) continue;
    const ReplanReason::Kind kind =
        away < 0.0 ? ReplanReason::Kind::kBackOff : ReplanReason::Kind::kPullAway;
    return Manoeuvre::straight(kind, away * params_.speed, d);
  }
  return std::nullopt;
}

}  // namespace rrt_replanner
