// An independent reference for the motion checker, written from scratch for the tests and the
// benchmark: it samples the motion densely in time and tests every sampled robot rectangle
// against every obstacle rectangle with a plain separating-axis test. Slow and approximate (it
// can miss a contact shallower than its resolution), but it shares no code with the checker
// beyond the Trajectory sources and the world model (Box2 included); its rotations are its own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/trajectory.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner::oracle {

// A rectangle in its own frame, placed at `pose`.
struct PlacedRect {
  Pose2 pose;
  Box2 rect;
};

bool rectanglesOverlap(const PlacedRect& a, const PlacedRect& b);

// Distance between the two rectangles by brute force: 0 when they overlap, otherwise the least
// distance between points sampled at most `spacing` apart along both boundaries (so at most
// `spacing` above the true distance).
double rectanglesDistance(const PlacedRect& a, const PlacedRect& b, double spacing);

struct Obstacle {
  std::string name;
  Footprint footprint;                           // in the obstacle's frame
  std::shared_ptr<const Trajectory> trajectory;  // null for a static box at `fixed`
  Pose2 fixed;
};

// Walls, blocks and moving obstacles of a world.
std::vector<Obstacle> obstaclesOf(const World& world, bool with_moving);

// The edge as doc/design.md defines it ("Planning problem"), computed independently: rotate
// (shortest way) to the direction of travel, translate, rotate to `to.yaw`; durations proportional
// to angle / 1.0 rad/s and distance / 0.5 m/s by default, stretched to [t0, t1] when t1 >= 0.
struct Edge {
  Pose2 from;
  Pose2 to;
  double t0{0.0};
  double t1{-1.0};
  double linear_speed{0.5};
  double angular_speed{1.0};
};

struct Result {
  bool collides{false};
  double first_time{0.0};
  std::string obstacle;
};

// Samples so that no point of the robot moves more than `resolution` (relative to any obstacle)
// between samples. At an obstacle's corner, where its heading jumps, it also samples the headings
// in between at that instant. `grow` enlarges the robot (to tell grazing false alarms from real
// ones). Also checks the arena bounds at both ends.
Result check(const Edge& edge, const Footprint& robot, double margin,
             const std::vector<Obstacle>& obstacles, const Arena& arena, double resolution,
             double grow = 0.0);

}  // namespace rrt_replanner::oracle
