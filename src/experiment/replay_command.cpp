// experiment replay: planner_node run again on a recording of it, without a master. The bag's
// inputs go to the RosReplanner that planner_node builds (same settings, same translation,
// ros/ros_replanner.h) in the order replay_recording.h explains, and every control cycle's
// command is set beside the lockstep/cmd_vel the planner answered that period with.
//
// The settings come from the bag's /planner/config (planner_node publishes it once, latched), each
// flag overriding its field; a bag without one replays with planner_node's defaults and the flags.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

#include "../ros/planner_settings.h"
#include "../ros/ros_replanner.h"
#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "replay_recording.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {
namespace {

// A replayed command differs from the recorded one beyond this, relative to the larger of 1 and
// the recorded value: the same inputs give the same bits, so any difference is a different run.
constexpr double kTolerance = 1e-9;

const std::set<std::string> kFlags{"compare", "world-goal"};
const std::set<std::string> kOptions{"world", "algorithm",    "iterations",
                                     "seed",  "control-rate", "namespace"};

// An exact stamp: seconds with all nine decimals, a JSON number.
std::string stampJson(const ros::Time& stamp) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%u.%09u", stamp.sec, stamp.nsec);
  return buffer;
}

// The one positional argument (the bag) out of `args`; the rest stays for Arguments.
std::string takeBag(std::vector<std::string>& args) {
  std::vector<std::string> rest;
  std::vector<std::string> positional;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) {
      positional.push_back(arg);
      continue;
    }
    rest.push_back(arg);
    if (kFlags.count(arg.substr(2)) == 0 && i + 1 < args.size()) rest.push_back(args[++i]);
  }
  if (positional.size() != 1) {
    throw UsageError("replay: expected one bag file (experiment replay BAG [options]), got " +
                     std::to_string(positional.size()));
  }
  args = rest;
  return positional.front();
}

// The settings the bag's /planner/config gives, or planner_node's defaults (`from` says which).
PlannerSettings recordedSettings(const Recording& r, const Arguments& arguments,
                                 std::string& from) {
  PlannerSettings s;
  if (r.config) {
    try {
      s = fromConfigMsg(*r.config);
    } catch (const std::invalid_argument& error) {
      throw UsageError(std::string("replay: the bag's /planner/config: ") + error.what());
    }
    from = kConfig;
    if (r.configs > 1) {
      std::cerr << "replay: " << r.configs << " messages on " << kConfig
                << " (the planner was restarted?): the first one's settings" << std::endl;
    }
  } else {
    // Without its settings: planner_node's defaults, lockstep if the simulator ran in lockstep.
    s.lockstep = r.counts.count(kPeriod) > 0;
    from = "defaults";
    if (!arguments.has("world")) {
      throw UsageError("replay: the bag has no " + std::string(kConfig) +
                       " (recorded before planner_node published it, or from a planner in a "
                       "namespace: --namespace NS): give --world and the planner's other settings");
    }
  }
  return s;
}

// A whole number of at least `minimum`; `rule` ends the error message.
double wholeNumber(const Arguments& arguments, const std::string& name, const double minimum,
                   const std::string& rule) {
  const double value = arguments.number(name);
  if (!(value >= minimum) || value != std::floor(value)) {
    throw UsageError("--" + name + " must be " + rule);
  }
  return value;
}

// The settings of the recorded run, each flag overriding its field.
PlannerSettings replaySettings(const Recording& r, const Arguments& arguments, std::string& from) {
  PlannerSettings s = recordedSettings(r, arguments, from);
  if (arguments.has("world")) s.world = arguments.text("world");
  if (arguments.has("algorithm")) s.supervisor.algorithm = arguments.text("algorithm");
  if (arguments.has("iterations")) {
    s.supervisor.iterations =
        static_cast<long>(wholeNumber(arguments, "iterations", 1.0, "a positive whole number"));
  }
  if (arguments.has("seed")) {
    s.seed = static_cast<unsigned long>(
        wholeNumber(arguments, "seed", 0.0, "a non-negative whole number"));
  }
  if (arguments.has("control-rate")) {
    s.control_rate = arguments.number("control-rate");
    if (!(s.control_rate > 0.0)) throw UsageError("--control-rate must be positive");
  }
  if (arguments.flag("world-goal")) s.use_world_goal = true;
  try {
    s.validate();
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("replay: ") + error.what());
  }
  return s;
}

// What planner_node subscribes to in this mode, each needed but the goal.
void requireInputs(const Recording& recording, const PlannerSettings& settings,
                   const std::string& bag) {
  std::vector<std::string> needed{kTfStatic, kTf, kOdom, kScan};
  needed.push_back(settings.lockstep ? kPeriod : kClock);
  std::string missing;
  for (const std::string& topic : needed) {
    if (recording.counts.count(topic) == 0) missing += (missing.empty() ? "" : ", ") + topic;
  }
  if (!missing.empty()) {
    throw UsageError("replay: " + bag + " has no messages on " + missing + " (planner_node" +
                     (settings.lockstep ? " in lockstep" : " without lockstep") + " needs them)");
  }
}

// What the replay came to, compared with what was recorded.
struct Tally {
  long cycles{0}, compared{0}, mismatches{0};
  double max_linear{0.0}, max_angular{0.0};
  ros::Time last_cycle;
  std::set<ros::Time> replayed;  // stamps of the cycles run
  long replans{0};
  double first_plan_ms{0.0};
};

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

void onCycle(const ControlCycle& cycle, const RosReplanner& core, const Recording& recording,
             Tally& tally) {
  ++tally.cycles;
  tally.last_cycle = cycle.stamp;
  tally.replayed.insert(cycle.stamp);
  std::cout << cycleJson(cycle, core, recording, tally) << '\n';
  printSearches(cycle, core, tally);
}

// A goal given to the replay, and whether it was taken (`error`: why not).
void printGoal(const Input& input, const geometry_msgs::PoseStamped& goal,
               const std::string& error) {
  std::cout << JsonObject()
                   .add("type", "goal")
                   .addRaw("received", stampJson(input.key))
                   .add("x", goal.pose.position.x)
                   .add("y", goal.pose.position.y)
                   .add("frame", goal.header.frame_id)
                   .add("taken", error.empty())
                   .add("error", error)
                   .str()
            << '\n';
}

// How many inputs went to the core, and how many of them were lockstep periods.
struct Fed {
  long inputs{0}, periods{0};
};

// The inputs in the replay's order, those planner_node listens to in this mode.
Fed feed(RosReplanner& core, const Recording& recording, const bool lockstep) {
  Fed fed;
  for (const size_t index : recording.order) {
    const Input& input = recording.inputs[index];
    const Message& message = input.message;
    if (const auto* tf = std::get_if<tf2_msgs::TFMessage::ConstPtr>(&message)) {
      core.onTf(**tf, input.is_static);
    } else if (const auto* odom = std::get_if<nav_msgs::Odometry::ConstPtr>(&message)) {
      core.onOdom(**odom);
    } else if (const auto* scan = std::get_if<sensor_msgs::LaserScan::ConstPtr>(&message)) {
      core.onScan(**scan);
    } else if (const auto* goal = std::get_if<geometry_msgs::PoseStamped::ConstPtr>(&message)) {
      printGoal(input, **goal, core.onGoal(**goal));
    } else if (const auto* clock = std::get_if<rosgraph_msgs::Clock::ConstPtr>(&message)) {
      if (lockstep) continue;  // planner_node in lockstep does not listen to the clock
      core.onClock((*clock)->clock);
    } else if (const auto* period =
                   std::get_if<rrt_replanner::LockstepPeriod::ConstPtr>(&message)) {
      if (!lockstep) continue;  // nor, without lockstep, to the periods
      ++fed.periods;
      core.onPeriod(**period);
    }
    ++fed.inputs;
  }
  return fed;
}

// Recorded commands the replay did not reproduce: before its last cycle, a period it skipped;
// after it, the recording's end (the recorder stops before the nodes).
struct Unreproduced {
  long missing_cycles{0}, after_end{0};
};

Unreproduced unreproduced(const Recording& recording, const Tally& tally) {
  Unreproduced result;
  for (const auto& [stamp, command] : recording.commands) {
    if (tally.replayed.count(stamp) > 0) continue;
    (stamp < tally.last_cycle ? result.missing_cycles : result.after_end) += 1;
  }
  return result;
}

std::string summaryJson(const std::string& bag, const std::string& settings_from,
                        const PlannerSettings& settings, const Fed& fed, const Tally& tally,
                        const Recording& recording, const Unreproduced& unreproduced,
                        const Supervisor& supervisor) {
  JsonObject summary;
  summary.add("type", "summary")
      .add("bag", bag)
      .add("settings_from", settings_from)
      .add("world", settings.world)
      .add("algorithm", settings.supervisor.algorithm)
      .add("iterations", settings.supervisor.iterations)
      .add("seed", static_cast<long>(settings.seed))
      .add("lockstep", settings.lockstep)
      .add("inputs", fed.inputs)
      .add("periods", fed.periods)
      .add("cycles", tally.cycles)
      .add("recorded_commands", static_cast<long>(recording.commands.size()))
      .add("cycles_compared", tally.compared)
      .add("mismatches", tally.mismatches)
      .add("missing_cycles", unreproduced.missing_cycles)
      .add("recorded_after_last_cycle", unreproduced.after_end)
      .add("max_abs_diff_linear", tally.max_linear)
      .add("max_abs_diff_angular", tally.max_angular)
      .add("replans", supervisor.stats().replans)
      .add("state", toString(supervisor.state()))
      .add("last_replan_reason", supervisor.stats().last_reason.toString());
  if (recording.last_status) {
    summary.add("recorded_replans", static_cast<long>(recording.last_status->replans))
        .add("recorded_state", recording.last_status->state);
  } else {
    summary.addNull("recorded_replans").addNull("recorded_state");
  }
  return summary.str();
}

// --compare's verdict: 0 if every recorded command was reproduced, and there was one at least.
int compareStatus(const Tally& tally, const Unreproduced& unreproduced) {
  if (tally.compared == 0) {
    std::cerr << "replay: no recorded " << kCommand << " to compare with (a lockstep run's bag "
              << "has them)" << std::endl;
    return 1;
  }
  if (tally.mismatches > 0 || unreproduced.missing_cycles > 0) {
    std::cerr << "replay: " << tally.mismatches << " of " << tally.compared
              << " commands differ from the recorded ones (max |diff| linear " << tally.max_linear
              << ", angular " << tally.max_angular << "), " << unreproduced.missing_cycles
              << " recorded periods not replayed" << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace

int runReplay(const std::vector<std::string>& all_args) {
  std::vector<std::string> args = all_args;
  const std::string bag = takeBag(args);
  const Arguments arguments(args, kOptions, kFlags);
  // rosconsole's throttled warnings ask ros::Time; no node, no master: wall time.
  ros::Time::init();

  const Recording recording =
      readRecording(bag, arguments.has("namespace") ? arguments.text("namespace") : "/");
  std::string settings_from;
  const PlannerSettings settings = replaySettings(recording, arguments, settings_from);
  const World world = loadWorld(settings.world);
  requireInputs(recording, settings, bag);

  RosReplanner core(world, settings, recording.frames);
  Tally tally;
  core.setHandler([&](const ControlCycle& cycle) { onCycle(cycle, core, recording, tally); });
  const Fed fed = feed(core, recording, settings.lockstep);
  const Unreproduced missed = unreproduced(recording, tally);
  std::cout << summaryJson(bag, settings_from, settings, fed, tally, recording, missed,
                           core.supervisor())
            << std::endl;
  return arguments.flag("compare") ? compareStatus(tally, missed) : 0;
}

}  // namespace rrt_replanner::experiment
