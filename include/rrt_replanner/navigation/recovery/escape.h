// Escape: no plan, and something will reach the standing robot within the recovery's wait. It
// drives straight to a close pose where it can wait safely: sampled within escape.radius, nearest
// the goal first; the first where it can wait out the whole horizon, else the one where it can wait
// longest, if at least the recovery's wait (a pose that is free for a moment in an obstacle's
// lane is no escape).
#pragma once

#include <random>

#include "rrt_replanner/navigation/recovery/recovery_behavior.h"

namespace rrt_replanner {

class Escape : public RecoveryBehavior {
 public:
  // `horizon`: s ahead the predictions are trusted. `rng` is the caller's and must outlive this.
  Escape(const RecoveryParams& params, double horizon, std::mt19937_64& rng);
  // A two-pose path, from the robot to the pose to wait at, heading along the way there.
  std::optional<Manoeuvre> propose(const CycleContext& context) override;

 private:
  // Candidate targets, nearest the goal first.
  std::vector<Pose2> candidates(const CycleContext& context);

  RecoveryParams params_;
  double horizon_;
  std::mt19937_64& rng_;
};

}  // namespace rrt_replanner
