// Unstick: a robot whose footprint touches a block cannot plan from where it stands. It backs
// straight off, or else drives straight on, unstick.distance at unstick.speed, when the pose there
// is free when it gets there. Declines when it touches nothing.
#pragma once

#include "rrt_replanner/navigation/recovery/recovery_behavior.h"

namespace rrt_replanner {

class Unstick : public RecoveryBehavior {
 public:
  explicit Unstick(const RecoveryParams& params);
  std::optional<Manoeuvre> propose(const CycleContext& context) override;

 private:
  UnstickParams params_;
};

}  // namespace rrt_replanner
