#include "replay_goals.h"

#include <actionlib_msgs/GoalStatus.h>

#include <algorithm>
#include <iostream>
#include <set>
#include <utility>

#include "json_writer.h"

namespace rrt_replanner::experiment {
namespace {

// The number actionlib puts in the ids it makes up ("/husky_1/planner-3-12.500000000": 3; ROS
// names have no '-'), -1 for another id.
long madeUpNumber(const std::string& id) {
  const size_t last = id.rfind('-');
  const size_t first =
      last == std::string::npos || last == 0 ? std::string::npos : id.rfind('-', last - 1);
  if (first == std::string::npos) return -1;
  try {
    return std::stol(id.substr(first + 1, last - first - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

// The stamp actionlib gives a goal sent without one, with the id it makes up for it ("...-3-12.5":
// 12.5 s); zero when `id` is none of those.
ros::Time madeUpStamp(const std::string& id) {
  const size_t last = id.rfind('-');
  if (madeUpNumber(id) < 0) return ros::Time();
  try {
    return ros::Time(std::stod(id.substr(last + 1)));
  } catch (const std::exception&) {
    return ros::Time();
  }
}

// The ids the server made up (for goals sent without one), in the order it made them.
std::vector<std::string> madeUpIds(const Recording& r) {
  std::set<std::string> clients;
  for (const Input& input : r.inputs) {
    if (std::holds_alternative<move_base_msgs::MoveBaseActionGoal::ConstPtr>(input.message))
      clients.insert(input.goal_id);
  }
  std::set<std::pair<long, std::string>> made_up;
  const auto consider = [&](const std::string& id) {
    if (clients.count(id) == 0 && madeUpNumber(id) >= 0) made_up.emplace(madeUpNumber(id), id);
  };
  for (const auto& [id, span] : r.feedback) consider(id);
  for (const GoalResult& result : r.results) consider(result.id);
  std::vector<std::string> ids;
  for (const auto& [number, id] : made_up) ids.push_back(id);
  return ids;
}

// The move_base_simple/goal inputs, in the bag's order.
std::vector<Input*> simpleGoals(Recording& r) {
  std::vector<Input*> goals;
  for (Input& input : r.inputs) {
    if (std::holds_alternative<geometry_msgs::PoseStamped::ConstPtr>(input.message))
      goals.push_back(&input);
  }
  return goals;
}

}  // namespace

std::string goalStatusName(const uint8_t status) {
  static const char* const kNames[] = {"pending",  "active",   "preempted",  "succeeded",
                                       "aborted",  "rejected", "preempting", "recalling",
                                       "recalled", "lost"};
  return status < std::size(kNames) ? kNames[status] : "unknown";
}

void placeGoals(Recording& r) {
  r.made_up_ids = madeUpIds(r);
  // The simple goals' ids are the last ones made up: the first can be the world goal's, sent
  // before a recorder may have been listening.
  const std::vector<Input*> simple = simpleGoals(r);
  if (simple.size() <= r.made_up_ids.size()) {
    const size_t offset = r.made_up_ids.size() - simple.size();
    for (size_t k = 0; k < simple.size(); ++k) simple[k]->goal_id = r.made_up_ids[offset + k];
    if (offset > 0) r.world_goal_id = r.made_up_ids.front();
  }
  for (Input& input : r.inputs) {
    const auto span = r.feedback.find(input.goal_id);
    if (input.goal_id.empty() || span == r.feedback.end()) continue;
    if (std::holds_alternative<actionlib_msgs::GoalID::ConstPtr>(input.message)) {
      input.key = span->second.last;
      input.rank = kAfterCycleRank;
    } else {
      input.key = span->second.first;
      input.rank = kBeforeCycleRank;
    }
  }
}

ReplayedActionServer::ReplayedActionServer(RosReplanner& core, const double patience)
    : lifecycle_(core, patience) {}

void ReplayedActionServer::onGoal(const std::string& source, const std::string& id,
                                  const ros::Time& sent, const geometry_msgs::PoseStamped& target) {
  ros::Time stamp = sent.isZero() ? madeUpStamp(id) : sent;
  if (stamp.isZero()) stamp = current_stamp_;  // not known: as new as the current goal
  JsonObject line;
  line.add("type", "goal")
      .add("source", source)
      .add("id", id)
      .addRaw("stamp", stampJson(stamp))
      .add("x", target.pose.position.x)
      .add("y", target.pose.position.y)
      .add("frame", target.header.frame_id);
  if (lifecycle_.active() && stamp < current_stamp_) {
    // As SimpleActionServer: a goal older than the current one is dropped.
    std::cout << line.add("taken", false).add("error", "older than the current goal").str() << '\n';
    ends_.push_back({id, "recalled", "older than the current goal"});
    return;
  }
  if (lifecycle_.active()) end("preempted", "replaced by a new goal");
  const std::string error = lifecycle_.start(target);
  current_id_ = id;
  current_stamp_ = stamp;
  std::cout << line.add("taken", error.empty()).add("error", error).str() << '\n';
  if (!error.empty()) end("aborted", error);
}

void ReplayedActionServer::onCancel(const actionlib_msgs::GoalID& cancel) {
  const bool hits = (cancel.id.empty() && cancel.stamp.isZero()) ||
                    (!cancel.id.empty() && cancel.id == current_id_) ||
                    (!cancel.stamp.isZero() && current_stamp_ <= cancel.stamp);
  if (!lifecycle_.active() || !hits) return;
  lifecycle_.cancel();
  end("preempted", "cancelled: the robot stops");
}

void ReplayedActionServer::onCycle(const ControlCycle& cycle) {
  if (const std::optional<GoalEnd> e = lifecycle_.onCycle(cycle)) {
    end(e->succeeded ? "succeeded" : "aborted", e->text);
  }
}

void ReplayedActionServer::end(const std::string& status, const std::string& text) {
  ends_.push_back({current_id_, status, text});
  std::cout << JsonObject()
                   .add("type", "goal_end")
                   .add("id", current_id_)
                   .add("status", status)
                   .add("text", text)
                   .str()
            << '\n';
}

}  // namespace rrt_replanner::experiment
