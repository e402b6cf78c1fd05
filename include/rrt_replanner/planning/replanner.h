// Replanning among moving obstacles: follow a path; at every control cycle check the rest of it,
// time-parameterised from the robot's pose, against the tracked obstacles' predicted motion with
// the swept checker (firstContactOnPath); when it is no longer safe, ask the replanning algorithm
// (Modified RRT* or Dynamic RRT, replanning_planner.h) for a new path from where the robot is, at
// the current time, against the same predictions. Pure C++: the episode runner and planner_node
// feed it scans and poses and send its commands.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/control/path_follower.h"
#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/planning/replanning_planner.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct ReplannerParams {
  std::string algorithm{"modified_rrt_star"};  // replanningPlannerNames()
  long iterations{1000};                       // per (re)plan
  PlannerParams planning;
  CheckerParams checker;
  TrackerParams tracker;
  FollowerParams follower;
  double horizon{8.0};  // s of the remaining path checked against predictions
  // A tracked obstacle closer than slow_distance (centre to centre) slows the robot, linearly
  // down to slow_scale of its speed at slow_closest, where the rest of the path is free at the
  // slower speed too (it was checked at cruise speed).
  double slow_distance{2.5};  // m
  double slow_closest{1.2};   // m
  double slow_scale{0.4};
  // A robot whose footprint touches a block cannot plan from where it stands: it backs straight
  // off (or drives straight on) this far, at this speed, when the pose there is free.
  double unstick_distance{0.3};  // m
  double unstick_speed{0.2};     // m/s
  double goal_tolerance{0.5};    // m: reached
  // When no plan is found and something will reach the standing robot within escape_trigger
  // seconds: move to a close pose where it can wait escape_wait seconds safely (sampled within
  // escape_radius, nearest the goal first).
  double escape_trigger{3.0};
  double escape_wait{3.0};
  double escape_radius{2.5};
  int escape_candidates{40};
  // When no escape is found either, the robot backs straight off (the laser does not see behind
  // it, so only as a last resort), or pulls straight away when what comes is behind it, by the
  // shortest of back_off_steps distances up to back_off_distance after which it can wait
  // escape_wait seconds safely. A robot stopped with its nose (or its tail) in an obstacle's lane
  // cannot turn on the spot without sweeping into it.
  double back_off_distance{1.5};  // m
  int back_off_steps{3};
  double back_off_speed{1.0};  // m/s
  // Every cycle the follower's next rollout_time seconds are predicted (rollout(), in steps of
  // rollout_step) and checked like the path; where pure pursuit would cut into something, the
  // follower drives the path's edges exactly instead, and where that meets something too, the
  // robot replans.
  double rollout_time{1.5};   // s
  double rollout_step{0.05};  // s
  bool shortcut{true};        // drive the planner's path with the waypoints skipped that can be
                              // (shortcutPath(), checked like the path)
};

enum class ReplannerState { kIdle, kPlanning, kFollowing, kReplanning, kReached, kFailed };
const char* toString(ReplannerState state);

// What a replan came to. The kinds cost differently (Dynamic RRT: a reconnection to the repaired
// tree is a tenth of a millisecond, a repair that grows it several tenths, one that fails more):
// the median of all replans moves with their shares.
enum class ReplanOutcome {
  kReused,    // a path, without drawing a sample
  kSearched,  // a path, after drawing samples
  kFailed,    // no path within the budget
};
const char* toString(ReplanOutcome outcome);

struct ReplannerStats {
  long replans{0};                // searches after the first
  double first_plan_ms{0.0};      // wall time of the first search for this goal
  std::vector<double> replan_ms;  // wall time of every later search (a problem rejected at once
                                  // is none)
  std::vector<ReplanOutcome> replan_outcomes;  // of each, in the same order
  long rejected{0};         // plans rejected before any search (start in collision, ...)
  std::string last_reason;  // why the last replan happened, or why planning failed
};

// How strictly a path is checked, from the strictest. A robot that finds itself inside its safety
// margin (path following cut a corner) or inside an obstacle's grown prediction (it came close)
// plans its way out with less caution, and returns to full caution as soon as it is clear.
enum class Caution {
  kFull,      // the safety margin, predictions grown by their uncertainty
  kNoMargin,  // no margin
  kTight,     // no margin, predictions of the obstacles' own size
};

class Replanner {
 public:
  static constexpr double kPathEndTolerance = 0.1;  // m: where the follower stops on a path

  // `rng` is the caller's and must outlive the replanner.
  Replanner(const World& world, const Footprint& robot, const ReplannerParams& params,
            std::mt19937_64& rng);

  void setGoal(const Point2& goal);
  void onScan(const LaserScanData& scan) { tracker_.update(scan); }
  // The command for the robot at `pose` at time `now` (planning first if needed).
  FollowerCommand control(const Pose2& pose, double now);

  bool hasGoal() const { return has_goal_; }
  const Point2& goal() const { return goal_; }
  ReplannerState state() const { return state_; }
  const ReplannerStats& stats() const { return stats_; }
  const std::vector<Pose2>& path() const { return follower_.path(); }
  const ObstacleTracker& tracker() const { return tracker_; }
  const ReplanningPlanner& planner() const { return *planner_; }

 private:
  // control(), without remembering the command.
  FollowerCommand decide(const Pose2& pose, double now);
  // Paths timed at speed_scale times the cruise speed.
  std::shared_ptr<const MotionChecker> checkerWithPredictions(Caution caution,
                                                              double speed_scale = 1.0) const;
  // Empty when the rest of the path is safe over the horizon, else why not.
  std::string unsafe(const MotionChecker& checker, const Pose2& pose, double now) const;
  // Plans from `pose` at `now`, with less caution while the start itself is in collision.
  bool plan(const Pose2& pose, double now);
  // The command when no plan and no escape was found: unstick() from a block, else backOff(),
  // else a stop.
  FollowerCommand recover(const Pose2& pose, double now);
  // The command that gets a robot touching a block free (a stop when there is none).
  FollowerCommand unstick(const Pose2& pose, double now);
  // Backing straight off something coming at the robot's front half, or pulling straight away from
  // something coming at its tail (a stop when that is not safe either).
  FollowerCommand backOff(const Pose2& pose, double now);
  // The first contact of the follower driving `mode` from `pose` at `now` within rollout_time,
  // checked as the path is.
  CheckResult rolloutContact(const Pose2& pose, double now, Following mode) const;
  // The follower's speed scale near tracked obstacles at time `now`: 1 where the path timed at
  // the slower speed meets something.
  double speedScale(const Pose2& pose, double now) const;
  // The escape above; false when the robot may stand still or nowhere is safe.
  bool escape(const Pose2& pose, double now);
  // No plan, no escape, and something will reach the standing robot: whether driving on along
  // the path it was driving is free for escape_wait (leaving a lane ahead of the Husky that comes
  // up it beats stopping in it); if so, that path is the follower's again.
  bool goOn(const Pose2& pose, double now, const std::vector<Pose2>& driving);

  ReplannerParams params_;
  std::mt19937_64& rng_;
  World world_;  // the static map, for the unreachability proof
  std::shared_ptr<const StaticScene> scene_;
  Footprint robot_;
  ObstacleTracker tracker_;
  PathFollower follower_;
  std::unique_ptr<ReplanningPlanner> planner_;
  Point2 goal_;
  bool has_goal_{false};
  bool unreachable_checked_{false};
  ReplannerState state_{ReplannerState::kIdle};
  ReplannerStats stats_;
  long plans_{0};
  Caution path_caution_{Caution::kFull};  // how the current path was planned and is checked
  FollowerCommand last_command_;          // what the robot is doing, as far as the rollout knows
};

}  // namespace rrt_replanner
