// What `experiment replay` reads from a bag of planner_node's run: the inputs planner_node took,
// in the order to feed them again, and what it answered, to compare with.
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
//
// Names. A planner_node in a namespace (`<group ns="husky_a">`) publishes and takes its topics
// there (/husky_a/odom, /husky_a/planner/config), /clock and tf stay global: the recording is read
// in that namespace, and named below as in the root one. The frames the planner took its inputs
// in are the recording's too: its status's (the global frame) and its odometry's.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/LockstepPeriod.h>
#include <rrt_replanner/PlannerConfig.h>
#include <rrt_replanner/PlanningStatus.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "../ros/robot_frames.h"

namespace rrt_replanner::experiment {

// planner_node's topics, as a recording of it in the root namespace names them.
inline constexpr char kTf[] = "/tf";
inline constexpr char kTfStatic[] = "/tf_static";
inline constexpr char kOdom[] = "/odom";
inline constexpr char kScan[] = "/scan";
inline constexpr char kGoal[] = "/move_base_simple/goal";
inline constexpr char kClock[] = "/clock";
inline constexpr char kPeriod[] = "/lockstep/period";
inline constexpr char kCommand[] = "/lockstep/cmd_vel";
inline constexpr char kConfig[] = "/planner/config";
inline constexpr char kStatus[] = "/planner/status";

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

struct Recording {
  std::optional<rrt_replanner::PlannerConfig> config;
  long configs{0};
  std::vector<Input> inputs;  // in the bag's order, for either mode (filtered when fed)
  std::vector<size_t> order;  // of inputs, in the replay's
  std::map<ros::Time, geometry_msgs::TwistStamped> commands;  // lockstep/cmd_vel by stamp
  std::map<std::string, long> counts;                         // messages per topic
  std::optional<rrt_replanner::PlanningStatus> last_status;
  RobotFrames frames;  // planner_node's defaults for those the recording does not show
};

// A planner_node's in namespace `ns` ("/", "husky_a", "/husky_a/"; its node named `planner`).
// Throws UsageError for a file that is no bag, or one whose topics carry other types, or a bad
// namespace.
Recording readRecording(const std::string& path, const std::string& ns = "/");

}  // namespace rrt_replanner::experiment
