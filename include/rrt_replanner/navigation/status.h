// What the navigation supervisor (supervisor.h) reports: the state it is in, what each replan came
// to, and why the robot last left the path it was driving. The JSON output of `experiment` and the
// ROS status message carry these as the strings toString() gives; code compares the enums.
#pragma once

#include <string>
#include <utility>

#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner {

// move_base's states, as the supervisor goes through them: planning a first path for a goal,
// following one, replanning (a path found unsafe, or none), and the two ends.
enum class SupervisorState { kIdle, kPlanning, kFollowing, kReplanning, kReached, kFailed };
const char* toString(SupervisorState state);

// What a replan came to. The kinds cost differently (Dynamic RRT: a reconnection to the repaired
// tree is a tenth of a millisecond, a repair that grows it several tenths, one that fails more):
// the median of all replans moves with their shares.
enum class ReplanOutcome {
  kReused,    // a path, without drawing a sample
  kSearched,  // a path, after drawing samples
  kFailed,    // no path within the budget
};
const char* toString(ReplanOutcome outcome);

// Why the robot last left the path it was driving: what made it replan, why the plan failed, or
// the recovery it took instead.
struct ReplanReason {
  enum class Kind {
    kNone,            // nothing yet
    kNoPath,          // none to check (a new goal, a failed plan, the end of a path)
    kPathBlocked,     // the rest of the path meets `obstacle` within the horizon
    kClearAgain,      // a path planned with less caution, and the robot clear at full caution
    kRolloutBlocked,  // what the follower would drive meets `obstacle`, whichever way it follows
    kPlanFailed,      // no path: `status` says why
    kEscape,          // recoveries (recovery/): to a close pose safe to wait at
    kGoOn,            // on along the path it was driving
    kUnstick,         // straight off a block it touches
    kBackOff,         // straight back from what comes at its front
    kPullAway,        // straight on, away from what comes at its tail
  };

  ReplanReason() = default;
  // A contact's obstacle and its time from the cycle's time, for the kinds that have them.
  explicit ReplanReason(Kind reason_kind, std::string contact_obstacle = "",
                        double contact_time = 0.0)
      : kind(reason_kind), obstacle(std::move(contact_obstacle)), time(contact_time) {}
  static ReplanReason planFailed(PlannerStatus why) {
    ReplanReason reason(Kind::kPlanFailed);
    reason.status = why;
    return reason;
  }

  Kind kind{Kind::kNone};
  std::string obstacle;  // kPathBlocked, kRolloutBlocked: the contact's obstacle
  double time{0.0};      // kPathBlocked, kRolloutBlocked: s from the cycle's time to the contact
  PlannerStatus status{PlannerStatus::kSolved};  // kPlanFailed

  // "husky_obs_1 at t+2.100000 s", "driven: track_3 at t+0.400000 s", "plan: no_solution_yet",
  // "clear again", "escape", "go on", "unstick", "back off", "pull away"; "" for kNone.
  std::string toString() const;
};

// The name of a kind without its data ("path blocked", "plan failed", "escape", ...).
const char* toString(ReplanReason::Kind kind);

}  // namespace rrt_replanner
