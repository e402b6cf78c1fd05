#include "rrt_replanner/navigation/recovery/unstick.h"

#include <cmath>

namespace rrt_replanner {

Unstick::Unstick(const RecoveryParams& params) : params_(params.unstick) {}

std::optional<Manoeuvre> Unstick::propose(const CycleContext& context) {
  const MotionChecker& checker = context.checker(Caution::kTight);
  const Pose2& pose = context.pose();
  if (!checker.checkStaticPose(pose).collides) return std::nullopt;  // not touching a block: wait
  for (const double d : {-params_.distance, params_.distance}) {
    const Pose2 to = ahead(pose, d);
    if (checker.checkPose(to, context.now() + std::abs(d) / params_.speed).collides) continue;
    return Manoeuvre::straight(ReplanReason::Kind::kUnstick, std::copysign(params_.speed, d),
                               params_.distance);
  }
  return std::nullopt;
}

}  // namespace rrt_replanner
