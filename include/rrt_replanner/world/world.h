// The world robots plan and drive in, as read from a world file (doc/design.md, "World file"): a
// walled arena (centred on the origin, or on a static map's extent), static blocks (or a map's
// occupied cells), the controllable robots, and moving obstacles with an exact pose(t).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/geometry.h"
#include "rrt_replanner/world/path_trajectory.h"

namespace rrt_replanner {

// A box standing on the ground: walls and blocks.
struct OrientedBox {
  std::string name;
  Pose2 center;        // centre of the box on the ground, yaw about z
  double size_x{0.0};  // along the box's own x axis
  double size_y{0.0};
  double height{0.0};

  // The axis-aligned bounds of the box in its parent frame.
  Box2 bounds() const;
  // True when p lies inside the box or on its border.
  bool contains(const Point2& p) const;
};

// The region the robot may be in, and the walls around it: what the planners sample, the checker
// keeps the robot inside and the simulator encloses.
struct Arena {
  double size_x{0.0};  // interior, centred on `center`
  double size_y{0.0};
  double wall_thickness{0.0};
  double wall_height{0.0};
  Point2 center;  // the origin for a world file's arena; a map's extent is anywhere

  bool contains(const Point2& p) const {
    return std::abs(p.x - center.x) <= 0.5 * size_x && std::abs(p.y - center.y) <= 0.5 * size_y;
  }
  // Whether the disk of radius r about p lies inside.
  bool containsDisk(const Point2& p, const double r) const {
    return std::abs(p.x - center.x) + r <= 0.5 * size_x &&
           std::abs(p.y - center.y) + r <= 0.5 * size_y;
  }
  Box2 interior() const {
    return Box2{center.x - 0.5 * size_x, center.x + 0.5 * size_x, center.y - 0.5 * size_y,
                center.y + 0.5 * size_y};
  }

  // The four walls around the interior: wall_north (+y), wall_south, wall_east (+x), wall_west.
  // North and south span the corners.
  std::vector<OrientedBox> walls() const;
};

// A controllable robot: each one runs its own planner, in its own ROS namespace.
struct RobotSpec {
  std::string name;       // "robot" for a world file's single `robot:`
  std::string ns;         // ROS namespace, relative ("" for `robot:`: the root namespace)
  std::string urdf_file;  // resolved, absolute
  Footprint footprint;    // from the URDF's collision geometry, no margin
  Pose2 start;
  Pose2 goal;
};

enum class DriveMode { kKinematic, kWheels };

struct MovingObstacle {
  std::string name;
  std::string urdf_file;  // resolved, absolute
  Footprint footprint;
  std::vector<Point2> path;
  PathMode mode{PathMode::kLoop};
  double speed{0.0};
  DriveMode drive{DriveMode::kKinematic};
  std::shared_ptr<const PathTrajectory> trajectory;  // the exact pose(t)
};

struct World {
  std::string name;
  std::string source_file;
  Arena arena;
  std::vector<OrientedBox> blocks;
  // At least one: the one of `robot:`, or those of `robots:` in the file's order.
  std::vector<RobotSpec> robots{RobotSpec{}};
  std::vector<MovingObstacle> moving_obstacles;

  // The first robot: the only one of a single-robot world, and the one the single-robot tools
  // (experiment plan, check, table1) plan for.
  const RobotSpec& robot() const { return robots.front(); }
  RobotSpec& robot() { return robots.front(); }

  std::vector<OrientedBox> walls() const { return arena.walls(); }
};

}  // namespace rrt_replanner
