// The tuning of the navigation supervisor (supervisor.h): the planner it runs, the checks of the
// path it drives, and its recovery behaviours.
#pragma once

#include <string>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/control/path_follower.h"
#include "rrt_replanner/navigation/recovery/recovery_params.h"
#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner {

// A tracked obstacle closer than `distance` (centre to centre) slows the robot, linearly down to
// `scale` of its speed at `closest`, where the rest of the path is free at the slower speed too
// (it was checked at cruise speed).
struct SlowingParams {
  double distance{2.5};  // m
  double closest{1.2};   // m
  double scale{0.4};
};

// Every cycle the follower's next `time` seconds are predicted (rollout(), in steps of `step`)
// and checked like the path; where pure pursuit would cut into something, the follower drives
// the path's edges exactly instead, and where that meets something too, the robot replans.
// time 0: pure pursuit only, unchecked.
struct RolloutParams {
  double time{1.5};   // s
  double step{0.05};  // s
};

struct SupervisorParams {
  std::string algorithm{"modified_rrt_star"};  // replanningPlannerNames()
  long iterations{1000};                       // per (re)plan
  PlannerParams planning;
  CheckerParams checker;
  TrackerParams tracker;
  FollowerParams follower;
  double horizon{8.0};         // s of the remaining path checked against predictions
  double goal_tolerance{0.5};  // m: reached
  bool shortcut{true};         // drive the planner's path with the waypoints skipped that can be
                               // (shortcutPath(), checked like the path)
  SlowingParams slowing;
  RolloutParams rollout;
  RecoveryParams recovery;
};

}  // namespace rrt_replanner
