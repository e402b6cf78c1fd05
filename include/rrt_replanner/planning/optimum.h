// The optimum reference (doc/design.md): the shortest path of a disk robot among the blocks
// inflated by the disk's radius, inside the arena shrunk by it, by a visibility graph over polygons
// that approximate the rounded inflated blocks, and Dijkstra.
//
// The two radii bracket the best path of the rectangular robot:
// - half the footprint's width: a lower bound on any valid path (the rectangle contains that
//   disk); the rounded corners are approximated from inside, so the figure stays a lower bound;
// - the circumscribed radius: a path the robot can drive, turning on the spot anywhere on it;
//   approximated from outside, so the figure stays achievable.
// The goal is a region of radius goal_tolerance: both figures subtract it (a path into the
// region can be no shorter; the achievable path cut where it enters the region is that long).
#pragma once

#include <vector>

#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct DiskPath {
  bool found{false};
  double length{0.0};
  std::vector<Point2> points;  // start first
};

enum class ArcApproximation { kInside, kOutside };

// Shortest path of a disk of `radius` from start to goal. Not found when start or goal is not
// free for the disk or the two are not connected.
DiskPath shortestDiskPath(const Arena& arena, const std::vector<OrientedBox>& blocks,
                          const Point2& start, const Point2& goal, double radius,
                          ArcApproximation arcs);

struct OptimumReference {
  double lower_bound{0.0};  // NaN when the disk of half the width does not fit at start or goal
  double achievable{0.0};   // NaN when the circumscribed disk does not fit or finds no way
  DiskPath achievable_path;
};

// True when no path can exist: a disk of half the footprint's width (which the footprint, centred
// on base_link, contains) finds no way from start to goal, with the blocks' rounded corners
// approximated from inside so that "no way" is certain. For a footprint off base_link's centre it
// proves nothing and returns false. `footprint` as planned with (margin included).
bool goalProvablyUnreachable(const World& world, const Footprint& footprint, const Point2& start,
                             const Point2& goal);

// `footprint` as planned with (margin included).
OptimumReference optimumReference(const World& world, const Footprint& footprint,
                                  const Point2& start, const Point2& goal, double goal_tolerance);

}  // namespace rrt_replanner
