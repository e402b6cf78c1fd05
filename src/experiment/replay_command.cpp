// experiment replay: planner_node run again on a recording of it, without a master. The bag's
// inputs go to the RosReplanner that planner_node builds (same settings, same translation,
// ros/ros_replanner.h), and every control cycle's command is set beside the lockstep/cmd_vel the
// planner answered that period with.
//
// The settings come from the bag's /planner/config (planner_node publishes it once, latched), each
// flag overriding its field; a bag without one replays with planner_node's defaults and the flags.
//
// Order. A recorder stamps each message with its own clock when its callback runs (under
// /use_sim_time the /clock it last heard, which lags, and in batches: every message of 0.1 s of
// sim time can carry one time), so the bag's order interleaves lockstep periods. The planner's own
// order is the one the lockstep handshake imposes: everything sim_node publishes for a period
// reaches it before that period's cycle, nothing of the next one does. So the inputs are fed in
// the order of their stamps (the sim time sim_node published them at), at equal stamps /clock
// first, the period last, and otherwise in the bag's order; /tf_static first; a goal at the time
// the recorder received it. In lockstep the replay is then the run, cycle for cycle. Without
// lockstep the cycles ran on whatever had arrived by each tick of /clock, which no recording
// keeps: the replay runs each tick on every input stamped before it.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/PlanningStatus.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <variant>

#include "../ros/planner_settings.h"
#include "../ros/ros_replanner.h"
#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {
namespace {

constexpr char kTf[] = "/tf";
constexpr char kTfStatic[] = "/tf_static";
constexpr char kOdom[] = "/odom";
constexpr char kScan[] = "/scan";
constexpr char kGoal[] = "/move_base_simple/goal";
constexpr char kClock[] = "/clock";
constexpr char kPeriod[] = "/lockstep/period";
constexpr char kCommand[] = "/lockstep/cmd_vel";
constexpr char kConfig[] = "/planner/config";
constexpr char kStatus[] = "/planner/status";

// A replayed command differs from the recorded one beyond this, relative to the larger of 1 and
// the recorded value: the same inputs give the same bits, so any difference is a different run.
constexpr double kTolerance = 1e-9;

const std::set<std::string> kFlags{"compare", "world-goal"};
const std::set<std::string> kOptions{"world", "algorithm", "iterations", "seed", "control-rate"};

using Message =
    std::variant<tf2_msgs::TFMessage::ConstPtr, nav_msgs::Odometry::ConstPtr,
                 sensor_msgs::LaserScan::ConstPtr, geometry_msgs::PoseStamped::ConstPtr,
                 rosgraph_msgs::Clock::ConstPtr, rrt_replanner::LockstepPeriod::ConstPtr>;

// One message planner_node would have taken, with where it goes in the replay's order.
struct Input {
  ros::Time key;  // the stamp it was published with (see the top of this file)
  int rank;       // at equal keys: /tf_static, /clock, the rest, the period
  bool is_static;
  Message message;
};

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

template <class T>
std::pair<std::string, std::string> typeOf() {
  return {ros::message_traits::DataType<T>::value(), ros::message_traits::MD5Sum<T>::value()};
}

// What a topic the replay reads must carry, so that a bag of something else is named, not
// misread. (The recorded /planner/status, only reported, is skipped when it is of another version.)
void requireType(const rosbag::ConnectionInfo& connection, const std::string& bag) {
  static const std::map<std::string, std::pair<std::string, std::string>> kTypes{
      {kTf, typeOf<tf2_msgs::TFMessage>()},
      {kTfStatic, typeOf<tf2_msgs::TFMessage>()},
      {kOdom, typeOf<nav_msgs::Odometry>()},
      {kScan, typeOf<sensor_msgs::LaserScan>()},
      {kGoal, typeOf<geometry_msgs::PoseStamped>()},
      {kClock, typeOf<rosgraph_msgs::Clock>()},
      {kPeriod, typeOf<rrt_replanner::LockstepPeriod>()},
      {kCommand, typeOf<geometry_msgs::TwistStamped>()},
      {kConfig, typeOf<rrt_replanner::PlannerConfig>()},
  };
  const auto it = kTypes.find(connection.topic);
  if (it == kTypes.end()) return;
  if (connection.datatype != it->second.first || connection.md5sum != it->second.second) {
    throw UsageError("replay: " + bag + ": " + connection.topic + " carries " +
                     connection.datatype + " [" + connection.md5sum + "], not " + it->second.first +
                     " [" + it->second.second + "]");
  }
}

// The last stamp of a tf message (sim_node's and robot_state_publisher's carry one each).
ros::Time tfStamp(const tf2_msgs::TFMessage& msg, const ros::Time& fallback) {
  ros::Time latest;
  for (const geometry_msgs::TransformStamped& t : msg.transforms) {
    latest = std::max(latest, t.header.stamp);
  }
  return latest.isZero() ? fallback : latest;
}

struct Recording {
  std::optional<rrt_replanner::PlannerConfig> config;
  long configs{0};
  std::vector<Input> inputs;  // in the bag's order, for either mode (filtered when fed)
  std::vector<size_t> order;  // of inputs, in the replay's
  std::map<ros::Time, geometry_msgs::TwistStamped> commands;  // lockstep/cmd_vel by stamp
  std::map<std::string, long> counts;                         // messages per topic
  std::optional<rrt_replanner::PlanningStatus> last_status;
};

Recording readBag(const std::string& path) {
  rosbag::Bag bag;
  Recording r;
  try {
    bag.open(path, rosbag::bagmode::Read);
    const std::vector<std::string> topics{kTf,    kTfStatic, kOdom,    kScan,   kGoal,
                                          kClock, kPeriod,   kCommand, kConfig, kStatus};
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
      requireType(*connection, path);
    }
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      ++r.counts[topic];
      Input input{m.getTime(), 2, false, {}};
      if (topic == kTf || topic == kTfStatic) {
        const auto msg = m.instantiate<tf2_msgs::TFMessage>();
        input.is_static = topic == kTfStatic;
        input.key = input.is_static ? ros::Time() : tfStamp(*msg, m.getTime());
        input.rank = input.is_static ? 0 : 2;
        input.message = tf2_msgs::TFMessage::ConstPtr(msg);
      } else if (topic == kOdom) {
        const auto msg = m.instantiate<nav_msgs::Odometry>();
        input.key = msg->header.stamp;
        input.message = nav_msgs::Odometry::ConstPtr(msg);
      } else if (topic == kScan) {
        const auto msg = m.instantiate<sensor_msgs::LaserScan>();
        input.key = msg->header.stamp;
        input.message = sensor_msgs::LaserScan::ConstPtr(msg);
      } else if (topic == kGoal) {
        // Sent by someone outside the loop: taken when the recorder got it.
        input.message =
            geometry_msgs::PoseStamped::ConstPtr(m.instantiate<geometry_msgs::PoseStamped>());
      } else if (topic == kClock) {
        const auto msg = m.instantiate<rosgraph_msgs::Clock>();
        input.key = msg->clock;
        input.rank = 1;
        input.message = rosgraph_msgs::Clock::ConstPtr(msg);
      } else if (topic == kPeriod) {
        const auto msg = m.instantiate<rrt_replanner::LockstepPeriod>();
        input.key = msg->header.stamp;
        input.rank = 3;
        input.message = rrt_replanner::LockstepPeriod::ConstPtr(msg);
      } else {
        if (topic == kCommand) {
          const auto msg = m.instantiate<geometry_msgs::TwistStamped>();
          if (!msg->header.stamp.isZero()) r.commands.emplace(msg->header.stamp, *msg);
        } else if (topic == kConfig) {
          if (r.configs++ == 0) r.config = *m.instantiate<rrt_replanner::PlannerConfig>();
        } else if (topic == kStatus && m.isType<rrt_replanner::PlanningStatus>()) {
          r.last_status = *m.instantiate<rrt_replanner::PlanningStatus>();
        }
        continue;
      }
      r.inputs.push_back(std::move(input));
    }
  } catch (const rosbag::BagException& error) {
    throw UsageError("replay: cannot read bag '" + path + "': " + error.what());
  }
  r.order.resize(r.inputs.size());
  for (size_t i = 0; i < r.order.size(); ++i) r.order[i] = i;
  std::stable_sort(r.order.begin(), r.order.end(), [&r](const size_t a, const size_t b) {
    const Input& x = r.inputs[a];
    const Input& y = r.inputs[b];
    return x.key != y.key ? x.key < y.key : x.rank < y.rank;
  });
  return r;
}

// The settings of the recorded run, each flag overriding its field.
PlannerSettings replaySettings(const Recording& r, const Arguments& arguments, std::string& from) {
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
                       " (recorded before planner_node published it): give --world and the "
                       "planner's other settings");
    }
  }
  if (arguments.has("world")) s.world = arguments.text("world");
  if (arguments.has("algorithm")) s.replanner.algorithm = arguments.text("algorithm");
  if (arguments.has("iterations")) {
    const double iterations = arguments.number("iterations");
    if (!(iterations >= 1.0) || iterations != std::floor(iterations)) {
      throw UsageError("--iterations must be a positive whole number");
    }
    s.replanner.iterations = static_cast<long>(iterations);
  }
  if (arguments.has("seed")) {
    const double seed = arguments.number("seed");
    if (!(seed >= 0.0) || seed != std::floor(seed)) {
      throw UsageError("--seed must be a non-negative whole number");
    }
    s.seed = static_cast<unsigned long>(seed);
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

void onCycle(const ControlCycle& cycle, const RosReplanner& core, const Recording& recording,
             Tally& tally) {
  ++tally.cycles;
  tally.last_cycle = cycle.stamp;
  tally.replayed.insert(cycle.stamp);
  const geometry_msgs::TwistStamped command = toTwistMsg(cycle);
  const Replanner& replanner = core.replanner();
  JsonObject line;
  line.add("type", "cycle")
      .addRaw("stamp", stampJson(cycle.stamp))
      .add("t", core.coreTime(cycle.stamp))
      .add("linear", command.twist.linear.x)
      .add("angular", command.twist.angular.z)
      .add("has_pose", cycle.has_pose)
      .add("state", toString(replanner.state()));
  const auto recorded = recording.commands.find(cycle.stamp);
  if (recorded != recording.commands.end()) {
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
    line.add("recorded_linear", r.linear.x)
        .add("recorded_angular", r.angular.z)
        .add("diff_linear", linear)
        .add("diff_angular", angular);
  } else {
    line.addNull("recorded_linear")
        .addNull("recorded_angular")
        .addNull("diff_linear")
        .addNull("diff_angular");
  }
  std::cout << line.str() << '\n';

  // The searches this cycle made: the first for a goal, then the replans, with the reason.
  const ReplannerStats& stats = replanner.stats();
  if (stats.first_plan_ms != tally.first_plan_ms && stats.first_plan_ms > 0.0) {
    std::cout << JsonObject()
                     .add("type", "plan")
                     .addRaw("stamp", stampJson(cycle.stamp))
                     .add("t", core.coreTime(cycle.stamp))
                     .add("ms", stats.first_plan_ms)
                     .add("state", toString(replanner.state()))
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
                     .add("reason", stats.last_reason)
                     .str()
              << '\n';
  }
  tally.replans = stats.replans;
}

}  // namespace

int runReplay(const std::vector<std::string>& all_args) {
  std::vector<std::string> args = all_args;
  const std::string bag = takeBag(args);
  const Arguments arguments(args, kOptions, kFlags);
  // rosconsole's throttled warnings ask ros::Time; no node, no master: wall time.
  ros::Time::init();

  const Recording recording = readBag(bag);
  std::string settings_from;
  const PlannerSettings settings = replaySettings(recording, arguments, settings_from);
  const World world = loadWorld(settings.world);

  // What planner_node subscribes to in this mode, each needed but the goal.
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

  RosReplanner core(world, settings);
  Tally tally;
  core.setHandler([&](const ControlCycle& cycle) { onCycle(cycle, core, recording, tally); });
  long fed = 0, periods = 0;
  for (const size_t index : recording.order) {
    const Input& input = recording.inputs[index];
    ++fed;
    if (const auto* tf = std::get_if<tf2_msgs::TFMessage::ConstPtr>(&input.message)) {
      core.onTf(**tf, input.is_static);
    } else if (const auto* odom = std::get_if<nav_msgs::Odometry::ConstPtr>(&input.message)) {
      core.onOdom(**odom);
    } else if (const auto* scan = std::get_if<sensor_msgs::LaserScan::ConstPtr>(&input.message)) {
      core.onScan(**scan);
    } else if (const auto* goal =
                   std::get_if<geometry_msgs::PoseStamped::ConstPtr>(&input.message)) {
      const std::string error = core.onGoal(**goal);
      std::cout << JsonObject()
                       .add("type", "goal")
                       .addRaw("received", stampJson(input.key))
                       .add("x", (*goal)->pose.position.x)
                       .add("y", (*goal)->pose.position.y)
                       .add("frame", (*goal)->header.frame_id)
                       .add("taken", error.empty())
                       .add("error", error)
                       .str()
                << '\n';
    } else if (const auto* clock = std::get_if<rosgraph_msgs::Clock::ConstPtr>(&input.message)) {
      if (settings.lockstep) {
        --fed;  // planner_node in lockstep does not listen to the clock
        continue;
      }
      core.onClock((*clock)->clock);
    } else if (const auto* period =
                   std::get_if<rrt_replanner::LockstepPeriod::ConstPtr>(&input.message)) {
      if (!settings.lockstep) {
        --fed;  // nor, without lockstep, to the periods
        continue;
      }
      ++periods;
      core.onPeriod(**period);
    }
  }

  // Recorded commands the replay did not reproduce: before its last cycle, a period it skipped;
  // after it, the recording's end (the recorder stops before the nodes).
  long missing_cycles = 0, after_end = 0;
  for (const auto& [stamp, command] : recording.commands) {
    if (tally.replayed.count(stamp) > 0) continue;
    (stamp < tally.last_cycle ? missing_cycles : after_end) += 1;
  }
  const Replanner& replanner = core.replanner();
  JsonObject summary;
  summary.add("type", "summary")
      .add("bag", bag)
      .add("settings_from", settings_from)
      .add("world", settings.world)
      .add("algorithm", settings.replanner.algorithm)
      .add("iterations", settings.replanner.iterations)
      .add("seed", static_cast<long>(settings.seed))
      .add("lockstep", settings.lockstep)
      .add("inputs", fed)
      .add("periods", periods)
      .add("cycles", tally.cycles)
      .add("recorded_commands", static_cast<long>(recording.commands.size()))
      .add("cycles_compared", tally.compared)
      .add("mismatches", tally.mismatches)
      .add("missing_cycles", missing_cycles)
      .add("recorded_after_last_cycle", after_end)
      .add("max_abs_diff_linear", tally.max_linear)
      .add("max_abs_diff_angular", tally.max_angular)
      .add("replans", replanner.stats().replans)
      .add("state", toString(replanner.state()))
      .add("last_replan_reason", replanner.stats().last_reason);
  if (recording.last_status) {
    summary.add("recorded_replans", static_cast<long>(recording.last_status->replans))
        .add("recorded_state", recording.last_status->state);
  } else {
    summary.addNull("recorded_replans").addNull("recorded_state");
  }
  std::cout << summary.str() << std::endl;

  if (!arguments.flag("compare")) return 0;
  if (tally.compared == 0) {
    std::cerr << "replay: no recorded " << kCommand << " to compare with (a lockstep run's bag "
              << "has them)" << std::endl;
    return 1;
  }
  if (tally.mismatches > 0 || missing_cycles > 0) {
    std::cerr << "replay: " << tally.mismatches << " of " << tally.compared
              << " commands differ from the recorded ones (max |diff| linear " << tally.max_linear
              << ", angular " << tally.max_angular << "), " << missing_cycles
              << " recorded periods not replayed" << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
