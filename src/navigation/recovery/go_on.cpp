#include "rrt_replanner/navigation/recovery/go_on.h"

#include "rrt_replanner/planning/path_check.h"

namespace rrt_replanner {

GoOn::GoOn(const RecoveryParams& params, const double horizon, const FollowerParams& follower)
    : params_(params), horizon_(horizon), follower_(follower) {}

std::optional<Manoeuvre> GoOn::propose(const CycleContext& context) {
  const std::vector<Pose2>& driving = context.driving();
  if (driving.size() < 2) return std::nullopt;
  // Standing is safe: wait for a plan.
  if (!standingContact(context, params_.wait).collides) return std::nullopt;
  PathFollower follower(follower_);
  follower.setPath(driving);
  follower.update(context.pose());  // finds the segment the robot is on
  const PathContact contact =
      firstContactOnPath(context.checker(Caution::kTight), context.pose(), context.now(), driving,
                         follower.segment() + 1, horizon_);
  if (contact.result.collides && contact.result.time_of_contact < context.now() + params_.wait) {
    return std::nullopt;
  }
  return Manoeuvre::following(ReplanReason::Kind::kGoOn, driving, 0.0);
}

}  // namespace rrt_replanner
