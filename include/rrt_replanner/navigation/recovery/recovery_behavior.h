// What the navigation supervisor does when it finds no plan: like nav_core::RecoveryBehavior in
// move_base, an ordered list of behaviours, each asked in turn until one proposes a manoeuvre.
// Unlike move_base's, the list is asked afresh on every cycle whose plan fails. A straight drive
// lasts that cycle; a path (escape, go on) is followed and checked like any other, with tight
// caution, until it is unsafe or the robot is clear at full caution again, and then replanned.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rrt_replanner/navigation/cycle_context.h"
#include "rrt_replanner/navigation/recovery/recovery_params.h"
#include "rrt_replanner/navigation/status.h"

namespace rrt_replanner {

struct Manoeuvre {
  static Manoeuvre following(ReplanReason::Kind kind, std::vector<Pose2> path, double distance);
  static Manoeuvre straight(ReplanReason::Kind kind, double linear, double distance);

  ReplanReason::Kind kind{ReplanReason::Kind::kNone};  // which recovery
  // Non-empty: a path for the follower, start first, checked like any path from the next cycle.
  std::vector<Pose2> path;
  // Else a straight drive for this cycle at `linear` m/s (negative: backwards).
  double linear{0.0};
  // m: of the straight drive found free, or from the robot to the end of an escape's path (0 for
  // go on).
  double distance{0.0};

  bool followsPath() const { return !path.empty(); }
};

class RecoveryBehavior {
 public:
  virtual ~RecoveryBehavior() = default;
  // A manoeuvre for the robot of `context`, or none when this behaviour does not apply there.
  virtual std::optional<Manoeuvre> propose(const CycleContext& context) = 0;
};

// The first contact of the robot standing where it is for `seconds` from now, against the
// obstacles' own size (Caution::kTight): what every recovery from traffic asks first.
CheckResult standingContact(const CycleContext& context, double seconds);

}  // namespace rrt_replanner
