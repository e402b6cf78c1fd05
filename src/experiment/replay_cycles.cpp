#include "replay_cycles.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "json_writer.h"

namespace rrt_replanner::experiment {
namespace {

// A replayed command differs from the recorded one beyond this, relative to the larger of 1 and
// the recorded value: the same inputs give the same bits, so any difference is a different run.
constexpr double kTolerance = 1e-9;

bool differs(const double replayed, const double recorded) {
  return std::abs(replayed - recorded) > kTolerance * std::max(1.0, std::abs(recorded));
}

// The cycle's line: its command, and the one recorded for its stamp, if any, with the difference.
std::string cycleJson(const ControlCycle& cycle, const RosReplanner& core,
                      const Recording& recording, Tally& tally) {
  const geometry_msgs::TwistStamped command = toTwistMsg(cycle);
  JsonObject line;
  line.add("type", "cycle")
      .addRaw("stamp", stampJson(cycle.stamp))
      .add("t", core.coreTime(cycle.stamp))
      .add("linear", command.twist.linear.x)
      .add("angular", command.twist.angular.z)
      .add("has_pose", cycle.pose.has_value())
      .add("state", toString(core.supervisor().state()));
  const auto recorded = recording.commands.find(cycle.stamp);
  if (recorded == recording.commands.end()) {
    return line.addNull("recorded_linear")
        .addNull("recorded_angular")
        .addNull("diff_linear")
        .addNull("diff_angular")
        .str();
  }
  const geometry_msgs::Twist& r = recorded->second.twist;
  const double linear = command.twist.linear.x - r.linear.x;
  const double angular = command.twist.angular.z - r.angular.z;
  ++tally.compared;
  tally.max_linear = std::max(tally.max_linear, std::abs(linear));
  tally.max_angular = std::max(tally.max_angular, std::abs(angular));
  // Every other field of the command is zero in both: planner_node sends toTwistMsg too.
  if (differs(command.twist.linear.x, r.linear.x) ||
      differs(command.twist.angular.z, r.angular.z) || r.linear.y != 0.0 || r.linear.z != 0.0 ||
      r.angular.x != 0.0 || r.angular.y != 0.0) {
    ++tally.mismatches;
  }
  return line.add("recorded_linear", r.linear.x)
      .add("recorded_angular", r.angular.z)
      .add("diff_linear", linear)
      .add("diff_angular", angular)
      .str();
}

// The searches the cycle made: the first for a goal, then the replans, with the reason.
void printSearches(const ControlCycle& cycle, const RosReplanner& core, Tally& tally) {
  const Supervisor& supervisor = core.supervisor();
  const SupervisorStats& stats = supervisor.stats();
  if (stats.first_plan_ms != tally.first_plan_ms && stats.first_plan_ms > 0.0) {
    std::cout << JsonObject()
                     .add("type", "plan")
                     .addRaw("stamp", stampJson(cycle.stamp))
                     .add("t", core.coreTime(cycle.stamp))
                     .add("ms", stats.first_plan_ms)
                     .add("state", toString(supervisor.state()))
                     .str()
              << '\n';
  }
  tally.first_plan_ms = stats.first_plan_ms;
  for (long i = tally.replans; i < stats.replans; ++i) {
    const size_t at = static_cast<size_t>(i);
    std::cout << JsonObject()
                     .add("type", "replan")
                     .addRaw("stamp", stampJson(cycle.stamp))
                     .add("t", core.coreTime(cycle.stamp))
                     .add("replan", i + 1)
                     .add("outcome", at < stats.replan_outcomes.size()
                                         ? toString(stats.replan_outcomes[at])
                                         : "")
                     .add("ms", at < stats.replan_ms.size() ? stats.replan_ms[at] : 0.0)
                     .add("reason", stats.last_reason.toString())
                     .str()
              << '\n';
  }
  tally.replans = stats.replans;
}

}  // namespace

void reportCycle(const ControlCycle& cycle, const RosReplanner& core, const Recording& recording,
                 Tally& tally) {
  ++tally.cycles;
  tally.last_cycle = cycle.stamp;
  tally.replayed.insert(cycle.stamp);
  std::cout << cycleJson(cycle, core, recording, tally) << '\n';
  printSearches(cycle, core, tally);
}

}  // namespace rrt_replanner::experiment
