// planner_node's goals as move_base takes them: the move_base_msgs/MoveBaseAction on `move_base`
// (actionlib), and move_base_simple/goal as a shortcut into it (each message becomes an action
// goal that replaces the current one, as move_base does it). Every goal, whatever its source, goes
// the same way: accepted, transformed into the global frame through the core's tf buffer and given
// to the supervisor, or aborted with the reason. The goal then ends with the supervisor's state:
// succeeded when it reached the goal, aborted when it failed (the reason: its last, "plan:
// goal_in_collision", ...), preempted when cancelled (the robot told to stand still) or replaced.
// Feedback, every control cycle with a pose: the robot's pose in the global frame (~global_frame).
// The names are move_base's, relative to the node's namespace: move_base/{goal,cancel,feedback,
// status,result} and move_base_simple/goal.
//
// What each goal does to the supervisor is GoalLifecycle's (goal_lifecycle.h), which
// `experiment replay` runs too. The supervisor fails a goal for good only when nothing can change
// that (in a block, outside the arena, provably walled off); a plan that finds no path in its
// budget is tried again, with recoveries between, as long as traffic may clear the way.
// ~planner_patience (s, 0: for ever, the default) bounds that, as move_base's parameter does: a
// goal whose searches have found no path for longer aborts, and the robot stands still.
//
// Threading: a SimpleActionServer without an execute callback starts no thread of its own; its
// goal and cancel callbacks, like its status timer, run on the node's callback queue, which
// ros::spin serves on one thread. The supervisor therefore sees goals, cancels, sensor messages
// and cycles one at a time, in the order they came, and a lockstep period's cycle is never
// interleaved with a goal.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>

#include <functional>

#include "goal_lifecycle.h"
#include "ros_replanner.h"

namespace rrt_replanner {

class MoveBaseServer {
 public:
  // `on_change` runs whenever a goal starts or ends outside a cycle (planner_node then publishes
  // its status at once). `patience`: PlannerSettings::planner_patience.
  MoveBaseServer(ros::NodeHandle& nh, RosReplanner& core, double patience,
                 std::function<void()> on_change);
  MoveBaseServer(const MoveBaseServer&) = delete;
  MoveBaseServer& operator=(const MoveBaseServer&) = delete;

  // A goal into the server as move_base_simple/goal gives it: the world's goal, for one.
  void sendGoal(const geometry_msgs::PoseStamped& goal);
  // After every control cycle: feedback, or the goal's end.
  void onCycle(const ControlCycle& cycle);

 private:
  using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  void onNewGoal();
  void onPreempt();

  RosReplanner& core_;
  GoalLifecycle lifecycle_;
  std::function<void()> on_change_;
  Server server_;
  ros::Publisher shortcut_;      // into the server's own goal topic
  ros::Subscriber simple_goal_;  // move_base_simple/goal
};

}  // namespace rrt_replanner
