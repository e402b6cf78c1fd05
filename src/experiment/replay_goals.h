// The move_base action in a replay: the recorded goals and cancels put where the planner took
// them (replay_recording.h), and applied as planner_node's action server applies them. What a
// goal does to the supervisor is GoalLifecycle's, as in the node (ros/goal_lifecycle.h); which goal
// is current, and which cancel hits it, is actionlib's SimpleActionServer's, modelled here: a new
// goal preempts the current one unless it is stamped before it; a cancel hits the current goal
// when it names its id, or names none and is stamped zero (all goals) or after the goal's stamp.
#pragma once

#include <actionlib_msgs/GoalID.h>
#include <geometry_msgs/PoseStamped.h>

#include <cstdint>
#include <string>
#include <vector>

#include "../ros/goal_lifecycle.h"
#include "replay_recording.h"

namespace rrt_replanner::experiment {

// actionlib_msgs/GoalStatus's status as a word: "succeeded", "preempted", ...
std::string goalStatusName(uint8_t status);

// Places the recording's goals and cancels in the replay's order by the action's feedback, and
// names the goals planner_node sent itself with the ids the server made up for them.
void placeGoals(Recording& recording);

class ReplayedActionServer {
 public:
  ReplayedActionServer(RosReplanner& core, double patience);

  // A goal from `source` ("action", "move_base_simple/goal", "world"), with the server's id ("":
  // not known) and the stamp it was sent with (zero: none, the server's made-up id's). Prints
  // its line.
  void onGoal(const std::string& source, const std::string& id, const ros::Time& sent,
              const geometry_msgs::PoseStamped& target);
  void onCancel(const actionlib_msgs::GoalID& cancel);
  void onCycle(const ControlCycle& cycle);
  // Every goal's end, in the order they came.
  const std::vector<GoalResult>& ends() const { return ends_; }

 private:
  void end(const std::string& status, const std::string& text);

  GoalLifecycle lifecycle_;
  std::string current_id_;
  ros::Time current_stamp_;
  std::vector<GoalResult> ends_;
};

}  // namespace rrt_replanner::experiment
