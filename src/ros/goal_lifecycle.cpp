#include "goal_lifecycle.h"

#include <cstdio>
#include <vector>

namespace rrt_replanner {

GoalLifecycle::GoalLifecycle(RosReplanner& core, const double patience)
    : core_(core), patience_(patience) {}

std::string GoalLifecycle::start(const geometry_msgs::PoseStamped& target) {
  const std::string error = core_.onGoal(target);
  outcomes_seen_ = core_.hasStaticMap() ? core_.supervisor().stats().replan_outcomes.size() : 0;
  failing_since_ = ros::Time();
  if (!error.empty() && active_) core_.clearGoal();
  active_ = error.empty();
  return error;
}

void GoalLifecycle::cancel() {
  core_.clearGoal();
  active_ = false;
}

std::optional<GoalEnd> GoalLifecycle::onCycle(const ControlCycle& cycle) {
  if (!active_ || !core_.hasStaticMap()) return std::nullopt;  // a goal waits for the map
  const Supervisor& supervisor = core_.supervisor();
  std::optional<GoalEnd> end;
  if (supervisor.state() == SupervisorState::kReached) {
    end = GoalEnd{true, "reached the goal"};
  } else if (supervisor.state() == SupervisorState::kFailed) {
    end = GoalEnd{false, "the goal failed: " + supervisor.stats().last_reason.toString()};
  } else if (outOfPatience(cycle.stamp)) {
    core_.giveUp();
    char waited[64];
    std::snprintf(waited, sizeof waited,
                  "no path found for %.1f s (~planner_patience): ", patience_);
    end = GoalEnd{false, waited + supervisor.stats().last_reason.toString()};
  }
  if (end) active_ = false;
  return end;
}

bool GoalLifecycle::outOfPatience(const ros::Time& now) {
  if (patience_ <= 0.0) return false;
  const std::vector<ReplanOutcome>& outcomes = core_.supervisor().stats().replan_outcomes;
  for (; outcomes_seen_ < outcomes.size(); ++outcomes_seen_) {
    if (outcomes[outcomes_seen_] != ReplanOutcome::kFailed) {
      failing_since_ = ros::Time();
    } else if (failing_since_.isZero()) {
      failing_since_ = now;
    }
  }
  return !failing_since_.isZero() && (now - failing_since_).toSec() > patience_;
}

}  // namespace rrt_replanner
