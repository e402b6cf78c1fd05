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
#include "../ros/pose_messages.h"
#include "../ros/ros_replanner.h"
#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "replay_cycles.h"
#include "replay_goals.h"
#include "replay_recording.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {
namespace {

const std::set<std::string> kFlags{"compare", "world-goal"};
const std::set<std::string> kOptions{"world",        "algorithm", "iterations", "seed",
                                     "control-rate", "namespace", "robot"};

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
  if (arguments.has("robot")) s.robot = arguments.text("robot");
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

// How many inputs went to the core, and how many of them were lockstep periods.
struct Fed {
  long inputs{0}, periods{0};
};

// The inputs in the replay's order, those planner_node listens to in this mode.
Fed feed(RosReplanner& core, ReplayedActionServer& goals, const Recording& recording,
         const bool lockstep) {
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
      goals.onGoal(kGoal + 1, input.goal_id, ros::Time(), **goal);
    } else if (const auto* action =
                   std::get_if<move_base_msgs::MoveBaseActionGoal::ConstPtr>(&message)) {
      goals.onGoal("action", input.goal_id, (*action)->goal_id.stamp, (*action)->goal.target_pose);
    } else if (const auto* cancel = std::get_if<actionlib_msgs::GoalID::ConstPtr>(&message)) {
      goals.onCancel(**cancel);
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
// And the goals' ends on move_base/result the replay did not come to.
struct Unreproduced {
  long missing_cycles{0}, after_end{0}, goal_ends{0};
};

Unreproduced unreproduced(const Recording& recording, const Tally& tally,
                          const std::vector<GoalResult>& ends) {
  Unreproduced result;
  for (const auto& [stamp, command] : recording.commands) {
    if (tally.replayed.count(stamp) > 0) continue;
    (stamp < tally.last_cycle ? result.missing_cycles : result.after_end) += 1;
  }
  for (const GoalResult& recorded : recording.results) {
    const bool reproduced = std::any_of(ends.begin(), ends.end(), [&](const GoalResult& end) {
      return end.id == recorded.id && end.status == recorded.status;
    });
    if (!reproduced) ++result.goal_ends;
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
      .add("robot", settings.robot)
      .add("lockstep", settings.lockstep)
      .add("inputs", fed.inputs)
      .add("periods", fed.periods)
      .add("cycles", tally.cycles)
      .add("recorded_commands", static_cast<long>(recording.commands.size()))
      .add("cycles_compared", tally.compared)
      .add("mismatches", tally.mismatches)
      .add("missing_cycles", unreproduced.missing_cycles)
      .add("recorded_after_last_cycle", unreproduced.after_end)
      .add("recorded_goal_ends", static_cast<long>(recording.results.size()))
      .add("goal_ends_not_reproduced", unreproduced.goal_ends)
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
  if (tally.mismatches > 0 || unreproduced.missing_cycles > 0 || unreproduced.goal_ends > 0) {
    std::cerr << "replay: " << tally.mismatches << " of " << tally.compared
              << " commands differ from the recorded ones (max |diff| linear " << tally.max_linear
              << ", angular " << tally.max_angular << "), " << unreproduced.missing_cycles
              << " recorded periods not replayed, " << unreproduced.goal_ends
              << " goal results not reproduced" << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace

// The index of the world's robot the recorded planner drove: the one its config names, else (a
// config older than its robot field) the one planner_node picks in the recording's namespace, else
// the first. `settings.robot` is then its name.
std::size_t replayedRobot(const World& world, PlannerSettings& settings, const std::string& ns) {
  std::string node_namespace = "/" + ns;
  while (node_namespace.size() > 1 && node_namespace.back() == '/') node_namespace.pop_back();
  std::size_t robot = 0;
  try {
    robot = robotIndex(world, settings, node_namespace);
  } catch (const std::invalid_argument& error) {
    if (!settings.robot.empty()) throw UsageError(std::string("replay: ") + error.what());
  }
  settings.robot = world.robots.at(robot).name;
  return robot;
}

// The world's goal, as planner_node sends it to its action server at start.
void sendWorldGoal(const World& world, const std::size_t robot, const RosReplanner& core,
                   const Recording& recording, ReplayedActionServer& goals) {
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = core.frames().global;
  goal.pose = toPoseMsg(world.robots[robot].goal);
  goals.onGoal("world", recording.world_goal_id, ros::Time(), goal);
}

int runReplay(const std::vector<std::string>& all_args) {
  std::vector<std::string> args = all_args;
  const std::string bag = takeBag(args);
  const Arguments arguments(args, kOptions, kFlags);
  // rosconsole's throttled warnings ask ros::Time; no node, no master: wall time.
  ros::Time::init();

  const std::string ns = arguments.has("namespace") ? arguments.text("namespace") : "/";
  const Recording recording = readRecording(bag, ns);
  std::string settings_from;
  PlannerSettings settings = replaySettings(recording, arguments, settings_from);
  const World world = loadWorld(settings.world);
  requireInputs(recording, settings, bag);
  const std::size_t robot = replayedRobot(world, settings, ns);

  // As planner_node: the world's goal comes in through the action server, as any goal does.
  PlannerSettings without_world_goal = settings;
  without_world_goal.use_world_goal = false;
  RosReplanner core(world, without_world_goal, recording.frames, robot);
  ReplayedActionServer goals(core, settings.planner_patience);
  Tally tally;
  core.setHandler([&](const ControlCycle& cycle) {
    reportCycle(cycle, core, recording, tally);
    goals.onCycle(cycle);
  });
  if (settings.use_world_goal) sendWorldGoal(world, robot, core, recording, goals);
  const Fed fed = feed(core, goals, recording, settings.lockstep);
  const Unreproduced missed = unreproduced(recording, tally, goals.ends());
  std::cout << summaryJson(bag, settings_from, settings, fed, tally, recording, missed,
                           core.supervisor())
            << std::endl;
  return arguments.flag("compare") ? compareStatus(tally, missed) : 0;
}

}  // namespace rrt_replanner::experiment
