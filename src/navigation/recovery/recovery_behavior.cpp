#include "rrt_replanner/navigation/recovery/recovery_behavior.h"

#include <utility>

namespace rrt_replanner {

Manoeuvre Manoeuvre::following(const ReplanReason::Kind kind, std::vector<Pose2> path,
                               const double distance) {
  Manoeuvre manoeuvre;
  manoeuvre.kind = kind;
  manoeuvre.path = std::move(path);
  manoeuvre.distance = distance;
  return manoeuvre;
}

Manoeuvre Manoeuvre::straight(const ReplanReason::Kind kind, const double linear,
                              const double distance) {
  Manoeuvre manoeuvre;
  manoeuvre.kind = kind;
  manoeuvre.linear = linear;
  manoeuvre.distance = distance;
  return manoeuvre;
}

CheckResult standingContact(const CycleContext& context, const double seconds) {
  const Pose2& pose = context.pose();
  return context.checker(Caution::kTight)
      .checkEdge(pose, pose, context.now(), context.now() + seconds);
}

}  // namespace rrt_replanner
