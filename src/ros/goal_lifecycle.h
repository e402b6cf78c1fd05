// What a move_base goal does to the supervisor, from the moment it starts to its end, in one
// place: planner_node's action server (move_base_server.h) and `experiment replay`
// (experiment/replay_goals.h) both drive the core through it, so that a replay makes the same
// supervisor calls the node made. No actionlib here: which goal is current, and which cancel hits
// it, is the action server's business (or, in a replay, its model of one).
//
// A goal starts: the core takes it (transformed into the global frame) or says why not; a goal
// that fails to start while another was active leaves the robot standing still rather than
// driving on to the old one. A cancelled goal stops the robot. After each control cycle an active
// goal succeeds when the supervisor reached it, aborts when it failed, and aborts when its
// searches have found no path for longer than the patience (the supervisor then gives up).
#pragma once

#include <geometry_msgs/PoseStamped.h>

#include <cstddef>
#include <optional>
#include <string>

#include "ros_replanner.h"

namespace rrt_replanner {

// How an active goal ended after a cycle.
struct GoalEnd {
  bool succeeded;
  std::string text;  // the result's status text: "reached the goal", or the reason it aborted
};

class GoalLifecycle {
 public:
  // `patience`: s (PlannerSettings::planner_patience; 0: for ever).
  GoalLifecycle(RosReplanner& core, double patience);

  // A new goal, replacing the active one if any: "" when the core took it (it is then active),
  // else why not (one line).
  std::string start(const geometry_msgs::PoseStamped& target);
  // The active goal cancelled: the robot stands still.
  void cancel();
  // After every control cycle: the active goal's end, when this cycle brought it.
  std::optional<GoalEnd> onCycle(const ControlCycle& cycle);
  bool active() const { return active_; }

 private:
  // Whether the searches since the goal began have found no path for longer than the patience.
  bool outOfPatience(const ros::Time& now);

  RosReplanner& core_;
  const double patience_;
  bool active_{false};
  std::size_t outcomes_seen_{0};  // of the supervisor's replan outcomes
  ros::Time failing_since_;       // the first failed search in a row; zero: none
};

}  // namespace rrt_replanner
