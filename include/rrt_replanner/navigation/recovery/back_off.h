// Back off: no plan, no escape, and something will reach the standing robot within the
// recovery's wait. A robot stopped with its nose (or its tail) in an obstacle's lane cannot turn
// on the spot without sweeping into it: it backs straight off what comes at its front half (the
// laser does not see behind it, so only as a last resort), or pulls straight away from what
// comes at its tail, by the shortest of back_off.steps distances up to back_off.distance after
// which it can wait safely. Declines when standing is safe, or no such distance is free.
#pragma once

#include "rrt_replanner/navigation/recovery/recovery_behavior.h"

namespace rrt_replanner {

class BackOff : public RecoveryBehavior {
 public:
  explicit BackOff(const RecoveryParams& params);
  std::optional<Manoeuvre> propose(const CycleContext& context) override;

 private:
  BackOffParams params_;
  double wait_;
};

}  // namespace rrt_replanner
