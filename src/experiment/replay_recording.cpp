#include "replay_recording.h"

#include <move_base_msgs/MoveBaseActionFeedback.h>
#include <move_base_msgs/MoveBaseActionResult.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "arguments.h"
#include "recorded_config.h"
#include "replay_goals.h"

namespace rrt_replanner::experiment {
namespace {

template <class T>
std::pair<std::string, std::string> typeOf() {
  return {ros::message_traits::DataType<T>::value(), ros::message_traits::MD5Sum<T>::value()};
}

// What a topic the replay reads must carry, so that a bag of something else is named, not
// misread. (The recorded /planner/status, only reported, is skipped when it is of another version;
// /planner/config may be of an older one, recorded_config.h.)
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
      {kActionGoal, typeOf<move_base_msgs::MoveBaseActionGoal>()},
      {kActionCancel, typeOf<actionlib_msgs::GoalID>()},
      {kActionFeedback, typeOf<move_base_msgs::MoveBaseActionFeedback>()},
      {kActionResult, typeOf<move_base_msgs::MoveBaseActionResult>()},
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

// `m` as an input of planner_node, with its place in the replay's order; nothing for the topics
// the replay only compares with. `topic`: m's, named as in the root namespace.
std::optional<Input> inputOf(const rosbag::MessageInstance& m, const std::string& topic) {
  Input input{m.getTime(), kInputRank, false, {}, {}};
  if (topic == kTf || topic == kTfStatic) {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    input.is_static = topic == kTfStatic;
    input.key = input.is_static ? ros::Time() : tfStamp(*msg, m.getTime());
    input.rank = input.is_static ? kStaticRank : kInputRank;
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
    // Sent by someone outside the loop: when the recorder got it, unless placeGoals knows better.
    input.message =
        geometry_msgs::PoseStamped::ConstPtr(m.instantiate<geometry_msgs::PoseStamped>());
  } else if (topic == kActionGoal) {
    const auto msg = m.instantiate<move_base_msgs::MoveBaseActionGoal>();
    // Without an id: planner_node's own, of a goal the replay takes from its source.
    if (msg->goal_id.id.empty()) return std::nullopt;
    input.goal_id = msg->goal_id.id;
    input.message = move_base_msgs::MoveBaseActionGoal::ConstPtr(msg);
  } else if (topic == kActionCancel) {
    const auto msg = m.instantiate<actionlib_msgs::GoalID>();
    input.goal_id = msg->id;
    input.message = actionlib_msgs::GoalID::ConstPtr(msg);
  } else if (topic == kClock) {
    const auto msg = m.instantiate<rosgraph_msgs::Clock>();
    input.key = msg->clock;
    input.rank = kClockRank;
    input.message = rosgraph_msgs::Clock::ConstPtr(msg);
  } else if (topic == kPeriod) {
    const auto msg = m.instantiate<rrt_replanner::LockstepPeriod>();
    input.key = msg->header.stamp;
    input.rank = kPeriodRank;
    input.message = rrt_replanner::LockstepPeriod::ConstPtr(msg);
  } else {
    return std::nullopt;
  }
  return input;
}

// What planner_node answered and said of itself: its commands, settings and status.
void takeAnswer(const rosbag::MessageInstance& m, const std::string& topic, Recording& r) {
  if (topic == kCommand) {
    const auto msg = m.instantiate<geometry_msgs::TwistStamped>();
    if (!msg->header.stamp.isZero()) r.commands.emplace(msg->header.stamp, *msg);
  } else if (topic == kConfig) {
    if (r.configs++ == 0) r.config = recordedConfig(m);
  } else if (topic == kActionFeedback) {
    const auto msg = m.instantiate<move_base_msgs::MoveBaseActionFeedback>();
    const ros::Time stamp = msg->feedback.base_position.header.stamp;
    const auto [span, added] =
        r.feedback.try_emplace(msg->status.goal_id.id, FeedbackSpan{stamp, stamp});
    if (!added) span->second.last = std::max(span->second.last, stamp);
  } else if (topic == kActionResult) {
    const auto msg = m.instantiate<move_base_msgs::MoveBaseActionResult>();
    r.results.push_back(
        {msg->status.goal_id.id, goalStatusName(msg->status.status), msg->status.text});
  } else if (topic == kStatus && m.isType<rrt_replanner::PlanningStatus>()) {
    r.last_status = *m.instantiate<rrt_replanner::PlanningStatus>();
  }
}

// The bag's name of each topic the replay reads, for planner_node in namespace `ns`, to the name
// in the root namespace.
std::map<std::string, std::string> topicsIn(const std::string& ns) {
  std::string prefix = ns;
  if (prefix.empty() || prefix.front() != '/') prefix.insert(0, "/");
  if (prefix.back() != '/') prefix += '/';
  const bool valid = std::all_of(prefix.begin(), prefix.end(), [](const char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
  });
  if (!valid || prefix.find("//") != std::string::npos) {
    throw UsageError("replay: --namespace '" + ns + "' is not a ROS namespace");
  }
  std::map<std::string, std::string> names;
  for (const char* global : {kTf, kTfStatic, kClock}) names.emplace(global, global);
  for (const char* own : {kOdom, kScan, kGoal, kPeriod, kCommand, kConfig, kStatus, kActionGoal,
                          kActionCancel, kActionFeedback, kActionResult}) {
    names.emplace(prefix + (own + 1), own);
  }
  return names;
}

// The frames the recorded planner took its inputs in, where the recording shows them.
void takeFrames(const Input& input, Recording& r) {
  const auto* odom = std::get_if<nav_msgs::Odometry::ConstPtr>(&input.message);
  if (odom == nullptr || r.counts[kOdom] != 1) return;  // the first odometry's
  r.frames.odom = (*odom)->header.frame_id;
  r.frames.base = (*odom)->child_frame_id;
}

// The replay's order of `inputs` (see the top of replay_recording.h).
std::vector<size_t> replayOrder(const std::vector<Input>& inputs) {
  std::vector<size_t> order(inputs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&inputs](const size_t a, const size_t b) {
    const Input& x = inputs[a];
    const Input& y = inputs[b];
    return x.key != y.key ? x.key < y.key : x.rank < y.rank;
  });
  return order;
}

}  // namespace

std::string stampJson(const ros::Time& stamp) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%u.%09u", stamp.sec, stamp.nsec);
  return buffer;
}

Recording readRecording(const std::string& path, const std::string& ns) {
  const std::map<std::string, std::string> names = topicsIn(ns);
  rosbag::Bag bag;
  Recording r;
  try {
    bag.open(path, rosbag::bagmode::Read);
    std::vector<std::string> topics;
    for (const auto& [recorded, name] : names) topics.push_back(recorded);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
      rosbag::ConnectionInfo named = *connection;
      named.topic = names.at(connection->topic);
      requireType(named, path);
    }
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = names.at(m.getTopic());
      ++r.counts[topic];
      if (std::optional<Input> input = inputOf(m, topic)) {
        takeFrames(*input, r);
        r.inputs.push_back(std::move(*input));
      } else {
        takeAnswer(m, topic, r);
      }
    }
  } catch (const rosbag::BagException& error) {
    throw UsageError("replay: cannot read bag '" + path + "': " + error.what());
  }
  if (r.last_status && !r.last_status->header.frame_id.empty()) {
    r.frames.global = r.last_status->header.frame_id;
  }
  placeGoals(r);
  r.order = replayOrder(r.inputs);
  return r;
}

}  // namespace rrt_replanner::experiment
