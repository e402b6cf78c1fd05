#include "move_base_server.h"

#include <move_base_msgs/MoveBaseActionGoal.h>

#include <optional>
#include <string>
#include <utility>

#include "pose_messages.h"

namespace rrt_replanner {
namespace {

constexpr char kActionName[] = "move_base";

}  // namespace

MoveBaseServer::MoveBaseServer(ros::NodeHandle& nh, RosReplanner& core, const double patience,
                               std::function<void()> on_change)
    : core_(core),
      lifecycle_(core, patience),
      on_change_(std::move(on_change)),
      server_(nh, kActionName, false) {
  server_.registerGoalCallback([this] { onNewGoal(); });
  server_.registerPreemptCallback([this] { onPreempt(); });
  server_.start();
  // As move_base does it: a simple goal is published to the server's own goal topic, which
  // stamps it with the time it arrives and preempts the current goal like any client's.
  shortcut_ =
      nh.advertise<move_base_msgs::MoveBaseActionGoal>(std::string(kActionName) + "/goal", 10);
  simple_goal_ = nh.subscribe<geometry_msgs::PoseStamped>(
      "move_base_simple/goal", 5,
      [this](const geometry_msgs::PoseStamped::ConstPtr& msg) { sendGoal(*msg); });
}

void MoveBaseServer::sendGoal(const geometry_msgs::PoseStamped& goal) {
  move_base_msgs::MoveBaseActionGoal action_goal;
  action_goal.header.stamp = ros::Time::now();
  action_goal.goal.target_pose = goal;
  shortcut_.publish(action_goal);
}

void MoveBaseServer::onNewGoal() {
  const geometry_msgs::PoseStamped target = server_.acceptNewGoal()->target_pose;
  const std::string error = lifecycle_.start(target);
  if (error.empty()) {
    ROS_INFO("planner_node: new goal (%.2f, %.2f) in frame '%s'", target.pose.position.x,
             target.pose.position.y, target.header.frame_id.c_str());
  } else {
    ROS_ERROR("planner_node: aborted %s", error.c_str());
    server_.setAborted(move_base_msgs::MoveBaseResult(), error);
  }
  on_change_();
}

void MoveBaseServer::onPreempt() {
  // A new goal preempts too: onNewGoal, called next, accepts it and preempts this one.
  if (!server_.isActive() || server_.isNewGoalAvailable()) return;
  lifecycle_.cancel();
  ROS_INFO("planner_node: goal cancelled");
  server_.setPreempted(move_base_msgs::MoveBaseResult(), "cancelled: the robot stops");
  on_change_();
}

void MoveBaseServer::onCycle(const ControlCycle& cycle) {
  if (!server_.isActive()) return;
  if (const std::optional<GoalEnd> end = lifecycle_.onCycle(cycle)) {
    if (end->succeeded) {
      server_.setSucceeded(move_base_msgs::MoveBaseResult(), end->text);
    } else {
      server_.setAborted(move_base_msgs::MoveBaseResult(), end->text);
    }
  } else if (cycle.pose) {
    move_base_msgs::MoveBaseFeedback feedback;
    feedback.base_position.header.stamp = cycle.stamp;
    feedback.base_position.header.frame_id = core_.frames().global;
    feedback.base_position.pose = toPoseMsg(*cycle.pose);
    server_.publishFeedback(feedback);
  }
}

}  // namespace rrt_replanner
