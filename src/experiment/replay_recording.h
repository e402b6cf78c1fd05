// What `experiment replay` reads from a bag of planner_node's run: the inputs planner_node took,
// in the order to feed them again, and what it answered, to compare with.
//
// Order. A recorder stamps each message with its own clock when its callback runs (under
// /use_sim_time the /clock it last heard, which lags, and in batches: every message of 0.1 s of
// sim time can carry one time), so the bag's order interleaves lockstep periods. The planner's own
// order is the one the lockstep handshake imposes: everything sim_node publishes for a period
// reaches it before that period's cycle, nothing of the next one does. So the inputs are fed in
// the order of their stamps (the sim time sim_node published them at), at equal stamps /clock
// first, the period last, and otherwise in the bag's order; /tf_static first. A goal or a cancel
// goes where the action's feedback places it, the one stream of the planner's that says which
// cycle saw which goal (the feedback of every cycle names the goal and carries the cycle's stamp):
// a goal just before the cycle of its first feedback, a cancel of a goal just after the cycle of
// that goal's last; without feedback, at the time the recorder received it. In lockstep the replay
// is then the run, cycle for cycle. Without lockstep the cycles ran on whatever had arrived by each
// tick of /clock, which no recording keeps: the replay runs each tick on every input stamped before
// it.
//
// Goals. The action's goals come on move_base/goal, a client's with its id; planner_node puts
// move_base_simple/goal and the world's goal there too, without an id (the server makes one up):
// those the replay takes from their source, once. The server's ids of those are matched to them
// in order (actionlib numbers the ids it makes).
//
// Names. A planner_node in a namespace (`<group ns="husky_a">`) publishes and takes its topics
// there (/husky_a/odom, /husky_a/planner/config), /clock and tf stay global: the recording is read
// in that namespace, and named below as in the root one. The frames the planner took its inputs
// in are the recording's too: its status's (the global frame) and its odometry's.
#pragma once

#include <actionlib_msgs/GoalID.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <move_base_msgs/MoveBaseActionGoal.h>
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
inline constexpr char kActionGoal[] = "/move_base/goal";
inline constexpr char kActionCancel[] = "/move_base/cancel";
inline constexpr char kActionFeedback[] = "/move_base/feedback";
inline constexpr char kActionResult[] = "/move_base/result";
inline constexpr char kClock[] = "/clock";
inline constexpr char kPeriod[] = "/lockstep/period";
inline constexpr char kCommand[] = "/lockstep/cmd_vel";
inline constexpr char kConfig[] = "/planner/config";
inline constexpr char kStatus[] = "/planner/status";

using Message =
    std::variant<tf2_msgs::TFMessage::ConstPtr, nav_msgs::Odometry::ConstPtr,
                 sensor_msgs::LaserScan::ConstPtr, geometry_msgs::PoseStamped::ConstPtr,
                 rosgraph_msgs::Clock::ConstPtr, rrt_replanner::LockstepPeriod::ConstPtr,
                 move_base_msgs::MoveBaseActionGoal::ConstPtr, actionlib_msgs::GoalID::ConstPtr>;

// The place of an input among those of equal keys.
enum Rank : int {
  kStaticRank,       // /tf_static
  kClockRank,        // /clock
  kInputRank,        // the rest
  kBeforeCycleRank,  // a goal, before the cycle of its key
  kPeriodRank,       // the period: its cycle
  kAfterCycleRank,   // a cancel, after the cycle of its key
};

// One message planner_node would have taken, with where it goes in the replay's order.
struct Input {
  ros::Time key;  // the stamp it was published with (see the top of this file)
  Rank rank;
  bool is_static;
  Message message;
  std::string goal_id;  // a goal's id as the action server knew it ("": not known)
};

// A goal's end as move_base/result gave it, or as the replay came to it.
struct GoalResult {
  std::string id;
  std::string status;  // "succeeded", "aborted", "preempted", ...
  std::string text;
};

// The cycles each goal of the action was active in, from its feedback.
struct FeedbackSpan {
  ros::Time first, last;
};

struct Recording {
  std::optional<rrt_replanner::PlannerConfig> config;
  long configs{0};
  std::vector<Input> inputs;  // in the bag's order, for either mode (filtered when fed)
  std::vector<size_t> order;  // of inputs, in the replay's
  std::map<ros::Time, geometry_msgs::TwistStamped> commands;  // lockstep/cmd_vel by stamp
  std::map<std::string, long> counts;                         // messages per topic
  std::optional<rrt_replanner::PlanningStatus> last_status;
  std::map<std::string, FeedbackSpan> feedback;  // by goal id
  std::vector<std::string> made_up_ids;          // in the order the server made them up
  std::string world_goal_id;                     // the first made-up one, if not a simple goal's
  std::vector<GoalResult> results;               // move_base/result, in the bag's order
  RobotFrames frames;  // planner_node's defaults for those the recording does not show
};

// An exact stamp: seconds with all nine decimals, a JSON number.
std::string stampJson(const ros::Time& stamp);

// A planner_node's in namespace `ns` ("/", "husky_a", "/husky_a/"; its node named `planner`).
// Throws UsageError for a file that is no bag, or one whose topics carry other types, or a bad
// namespace.
Recording readRecording(const std::string& path, const std::string& ns = "/");

}  // namespace rrt_replanner::experiment
