#include "move_base_server.h"

#include <move_base_msgs/MoveBaseActionGoal.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "pose_messages.h"

namespace rrt_replanner {
namespace {

constexpr char kActionName[] = "move_base";

}  // namespace

MoveBaseServer::MoveBaseServer(ros::NodeHandle& nh, const ros::NodeHandle& pnh, RosReplanner& core,
                               std::function<void()> on_change)
    : core_(core),
      on_change_(std::move(on_change)),
      patience_(pnh.param("planner_patience", 0.0)),
      server_(nh, kActionName, false) {
  if (!std::isfinite(patience_) || patience_ < 0.0)
    throw std::invalid_argument("~planner_patience must be a finite number of seconds >= 0");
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
  const bool was_driving = server_.isActive();
  const geometry_msgs::PoseStamped target = server_.acceptNewGoal()->target_pose;
  const std::string error = core_.onGoal(target);
  outcomes_seen_ = core_.hasStaticMap() ? core_.supervisor().stats().replan_outcomes.size() : 0;
  failing_since_ = ros::Time();
  if (error.empty()) {
    ROS_INFO("planner_node: new goal (%.2f, %.2f) in frame '%s'", target.pose.position.x,
             target.pose.position.y, target.header.frame_id.c_str());
  } else {
    // The goal it replaced is preempted: the robot stands still rather than drive on to it.
    if (was_driving) core_.clearGoal();
    ROS_ERROR("planner_node: aborted %s", error.c_str());
    server_.setAborted(move_base_msgs::MoveBaseResult(), error);
  }
  on_change_();
}

void MoveBaseServer::onPreempt() {
  // A new goal preempts too: onNewGoal, called next, accepts it and preempts this one.
  if (!server_.isActive() || server_.isNewGoalAvailable()) return;
  core_.clearGoal();
  ROS_INFO("planner_node: goal cancelled");
  server_.setPreempted(move_base_msgs::MoveBaseResult(), "cancelled: the robot stops");
  on_change_();
}

void MoveBaseServer::onCycle(const ControlCycle& cycle) {
  if (!server_.isActive() || !core_.hasStaticMap()) return;  // a goal waits for the map
  const Supervisor& supervisor = core_.supervisor();
  if (supervisor.state() == SupervisorState::kReached) {
    server_.setSucceeded(move_base_msgs::MoveBaseResult(), "reached the goal");
  } else if (supervisor.state() == SupervisorState::kFailed) {
    server_.setAborted(move_base_msgs::MoveBaseResult(),
                       "the goal failed: " + supervisor.stats().last_reason.toString());
  } else if (outOfPatience(cycle.stamp)) {
    core_.giveUp();
    char waited[64];
    std::snprintf(waited, sizeof waited,
                  "no path found for %.1f s (~planner_patience): ", patience_);
    server_.setAborted(move_base_msgs::MoveBaseResult(),
                       waited + supervisor.stats().last_reason.toString());
  } else if (cycle.pose) {
    move_base_msgs::MoveBaseFeedback feedback;
    feedback.base_position.header.stamp = cycle.stamp;
    feedback.base_position.header.frame_id = core_.frames().global;
    feedback.base_position.pose = toPoseMsg(*cycle.pose);
    server_.publishFeedback(feedback);
  }
}

bool MoveBaseServer::outOfPatience(const ros::Time& now) {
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
