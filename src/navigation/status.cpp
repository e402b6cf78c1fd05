#include "rrt_replanner/navigation/status.h"

namespace rrt_replanner {
namespace {

std::string contact(const std::string& obstacle, const double time) {
  return obstacle + " at t+" + std::to_string(time) + " s";
}

}  // namespace

const char* toString(const SupervisorState state) {
  switch (state) {
    case SupervisorState::kIdle:
      return "idle";
    case SupervisorState::kPlanning:
      return "planning";
    case SupervisorState::kFollowing:
      return "following";
    case SupervisorState::kReplanning:
      return "replanning";
    case SupervisorState::kReached:
      return "reached";
    case SupervisorState::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* toString(const ReplanOutcome outcome) {
  switch (outcome) {
    case ReplanOutcome::kReused:
      return "reused";
    case ReplanOutcome::kSearched:
      return "searched";
    case ReplanOutcome::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* toString(const ReplanReason::Kind kind) {
  using Kind = ReplanReason::Kind;
  switch (kind) {
    case Kind::kNone:
      return "none";
    case Kind::kNoPath:
      return "no path";
    case Kind::kPathBlocked:
      return "path blocked";
    case Kind::kClearAgain:
      return "clear again";
    case Kind::kRolloutBlocked:
      return "driven";
    case Kind::kPlanFailed:
      return "plan";
    case Kind::kEscape:
      return "escape";
    case Kind::kGoOn:
      return "go on";
    case Kind::kUnstick:
      return "unstick";
    case Kind::kBackOff:
      return "back off";
    case Kind::kPullAway:
      return "pull away";
  }
  return "unknown";
}

std::string ReplanReason::toString() const {
  switch (kind) {
    case Kind::kNone:
      return "";
    case Kind::kPathBlocked:
      return contact(obstacle, time);
    case Kind::kRolloutBlocked:
      return std::string(rrt_replanner::toString(kind)) + ": " + contact(obstacle, time);
    case Kind::kPlanFailed:
      return std::string(rrt_replanner::toString(kind)) + ": " + rrt_replanner::toString(status);
    default:
      return rrt_replanner::toString(kind);
  }
}

}  // namespace rrt_replanner
