// Go on: no plan, no escape, and something will reach the standing robot within the recovery's
// wait. When the path it was driving is free for that long, it drives on along it: leaving a lane
// ahead of the Husky that comes up it beats stopping in it. Declines without such a path.
#pragma once

#include "rrt_replanner/control/path_follower.h"
#include "rrt_replanner/navigation/recovery/recovery_behavior.h"

namespace rrt_replanner {

class GoOn : public RecoveryBehavior {
 public:
  // `horizon`: s of the path checked; `follower`: how the path is followed (which segment the
  // robot is on).
  GoOn(const RecoveryParams& params, double horizon, const FollowerParams& follower);
  // The path of context.driving().
  std::optional<Manoeuvre> propose(const CycleContext& context) override;

 private:
  RecoveryParams params_;
  double horizon_;
  FollowerParams follower_;
};

}  // namespace rrt_replanner
