// The navigation supervisor: follow a path among moving obstacles, in the shape of move_base.
// Every control cycle (one CycleContext, its checkers shared by every stage) runs
//   1. the path check: the rest of the path, time-parameterised from the robot's pose, against
//      the tracked obstacles' predicted motion over the horizon (firstContactOnPath);
//   2. the rollout check: what the follower will drive in the next moment, the same way;
//   3. the replan, when there is no path or a check failed: the replanning algorithm (Modified
//      RRT* or Dynamic RRT, replanning_planner.h) from where the robot is, at the current time,
//      against the same predictions, with less caution while the start is in collision;
//      or else, on a path the planner found, the planner's improvement of it (a planner that keeps
//      a graph hands out a shorter path when its graph found one);
//   4. when that finds no path, the recovery behaviours in order (recovery/): escape, go on,
//      unstick, back off; the first that proposes a manoeuvre drives it;
//   5. following the path (pure pursuit, or the path's edges where pursuit would cut into
//      something), slower near traffic.
// Pure C++: the episode runner and planner_node feed it scans and poses and send its commands.
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "rrt_replanner/control/path_follower.h"
#include "rrt_replanner/navigation/cycle_context.h"
#include "rrt_replanner/navigation/recovery/recovery_behavior.h"
#include "rrt_replanner/navigation/status.h"
#include "rrt_replanner/navigation/supervisor_params.h"
#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/planning/replanning_planner.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct SupervisorStats {
  long replans{0};                // searches after the first
  double first_plan_ms{0.0};      // wall time of the first search for this goal
  std::vector<double> replan_ms;  // wall time of every later search (a problem rejected at once
                                  // is none)
  std::vector<ReplanOutcome> replan_outcomes;  // of each, in the same order
  // Wall time of every cycle that asked the planner to improve its path instead of replanning
  // (ReplanningPlanner::improve), and how many of them gave the robot a shorter path.
  std::vector<double> improve_ms;
  long improvements{0};
  long rejected{0};          // plans rejected before any search (start in collision, ...)
  ReplanReason last_reason;  // why the robot last left its path, or why planning failed
};

// The seed of the supervisor of robot `robot` (World::robots' index): each robot of a world plans
// with random numbers of its own, the first with the seed itself.
inline unsigned long robotSeed(const unsigned long seed, const std::size_t robot) {
  return seed + robot;
}

class Supervisor {
 public:
  static constexpr double kPathEndTolerance = 0.1;  // m: where the follower stops on a path
  // m: how much shorter an improved path must be than the rest of the path being driven. Less is
  // within what pure pursuit cuts off a corner, and a switch may cost a turn on the spot.
  static constexpr double kMinImprovement = 0.25;

  // `rng` is the caller's and must outlive the supervisor. Throws std::invalid_argument for bad
  // parameters.
  Supervisor(const World& world, const Footprint& robot, const SupervisorParams& params,
             std::mt19937_64& rng);
  // Its checkers read its own tracker.
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  void setGoal(const Point2& goal);
  // No goal: idle, and the robot told to stand still (a goal cancelled or replaced by a bad one).
  void clearGoal();
  // The goal failed for good, its last reason kept: the robot stands still until a new goal (a
  // caller that ran out of patience with failing plans).
  void giveUp();
  void onScan(const LaserScanData& scan) { tracker_.update(scan); }
  // The command for the robot at `pose` at time `now` (planning first if needed).
  FollowerCommand control(const Pose2& pose, double now);

  bool hasGoal() const { return has_goal_; }
  const Point2& goal() const { return goal_; }
  SupervisorState state() const { return state_; }
  const SupervisorStats& stats() const { return stats_; }
  const std::vector<Pose2>& path() const { return follower_.path(); }
  const ObstacleTracker& tracker() const { return tracker_; }
  const ReplanningPlanner& planner() const { return *planner_; }

 private:
  // control(), without remembering the command.
  FollowerCommand decide(const Pose2& pose, double now);
  // Stages 1 and 2: why the path must be replanned this cycle (none: it need not).
  std::optional<ReplanReason> replanTrigger(const CycleContext& context) const;
  // Stage 3: plans from the context's pose and time; false without a path.
  bool plan(const CycleContext& context);
  // Stage 3 without a replan: the planner's shorter path, when it has one, replaces the path.
  void improve(const CycleContext& context);
  // The planner's path as the robot will drive it (shortened when params_.shortcut).
  std::vector<Pose2> pathToDrive(const CycleContext& context) const;
  // The planner's search from the start at the first caution it is free at (see Caution), or
  // at a lower one when it is wedged against a block at full caution.
  PlannerStatus search(const CycleContext& context, long& samples);
  void recordSearch(PlannerStatus status, long samples, double ms);
  // No path: why, and whether for good.
  void failPlan(PlannerStatus status);
  // Stage 4: the first manoeuvre a recovery behaviour proposes (none when the goal failed for
  // good), its reason recorded.
  std::optional<Manoeuvre> recover(const CycleContext& context);
  // Stage 5.
  FollowerCommand follow(const CycleContext& context);
  // The first contact of the follower driving `mode` from the context's pose within the rollout
  // time, checked as the path is.
  CheckResult rolloutContact(const CycleContext& context, Following mode) const;
  // The follower's speed scale near tracked obstacles: 1 where the path timed at the slower
  // speed meets something.
  double speedScale(const CycleContext& context) const;

  SupervisorParams params_;
  World world_;  // the static map, for the unreachability proof
  CheckerSetup checkers_;
  ObstacleTracker tracker_;
  PathFollower follower_;
  std::unique_ptr<ReplanningPlanner> planner_;
  std::vector<std::unique_ptr<RecoveryBehavior>> recoveries_;  // in the order they are asked
  Point2 goal_;
  bool has_goal_{false};
  bool unreachable_checked_{false};
  SupervisorState state_{SupervisorState::kIdle};
  SupervisorStats stats_;
  long plans_{0};
  Caution path_caution_{Caution::kFull};  // how the current path was planned and is checked
  bool path_planned_{false};              // the path is the planner's (not a recovery's)
  FollowerCommand last_command_;          // what the robot is doing, as far as the rollout knows
};

}  // namespace rrt_replanner
