// The safety check of a path the robot is driving: the rest of it, time-parameterised from the
// robot's pose and the current time, checked continuously against everything the checker knows
// (walls, blocks and the predicted motion of moving obstacles) over a horizon. What the report's
// two rayTests from the front wheels were meant to answer.
#pragma once

#include <vector>

#include "rrt_replanner/collision/motion_checker.h"

namespace rrt_replanner {

struct PathContact {
  CheckResult result;  // collides == false: free over the horizon
  // The waypoint the colliding edge drives to (-1 when free): the edge from waypoint-1, or from
  // the robot's pose for the first one checked.
  int waypoint{-1};
};

// A robot at `pose` at time `now` driving to waypoints[first], waypoints[first + 1], ... (each
// edge timed by the checker's speeds), checked until the edge that starts after now + horizon,
// against what `against` says (kMoving: a path known to be free of walls and blocks).
PathContact firstContactOnPath(const MotionChecker& checker, const Pose2& pose, double now,
                               const std::vector<Pose2>& waypoints, size_t first, double horizon,
                               Against against = Against::kEverything);

// How far a robot at `pose` drives to waypoints[first], waypoints[first + 1], ... in the plane (0
// when first is past the end).
double remainingLength(const Pose2& pose, const std::vector<Pose2>& waypoints, size_t first);

// The path with the waypoints skipped that a straight edge can skip: from each waypoint kept,
// straight on to the next waypoints as long as the edge to them is free at the time the robot
// gets there (driving from path[0] at t0, timed by the checker's speeds; edges that start after
// t0 + horizon against what never moves, as the planners treat them). A skipped-to waypoint takes
// the heading of its new edge. The result is checked again over the horizon (later edges are driven
// earlier than planned); when that fails, the path is returned as it was. Planners' paths zigzag
// round their tree's nodes; the robot need not.
std::vector<Pose2> shortcutPath(const MotionChecker& checker, const std::vector<Pose2>& path,
                                double t0, double horizon);

}  // namespace rrt_replanner
